// Conflict detection over predicted trajectories: exact loss intervals and CPA between samples.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "atc/simulator/category.hpp"
#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/separation_minima.hpp"
#include "atc/simulator/trajectory.hpp"

namespace atc::simulator {

// Geometry. Within each sample interval both aircraft move linearly (ECEF of the ground point and
// altitude linear in time), so the horizontal distance is the norm of a linear 3-vector: the
// instants with distance < H are the roots of a quadratic, those with |dh| < V'
// (separation_minima.hpp) the roots of a linear function, and their intersection is the exact loss
// interval, found between samples, not only at them.
//
// Time grids. Both trajectories of a pair must have the same dt_s and t0_s differing by a whole
// number of steps (|dt_a - dt_b| <= 1e-9 dt, grid offset within 1 us); this is an always-on check
// that aborts with a message naming the trajectories. The sample times are t0_s + k * dt_s (the
// samples' own t_s are not read). Only the overlap of the two grids is examined: the window
// [t_from_s, t_to_s] (closed, trajectory time) is clipped to the span both trajectories cover.

/// The first loss of separation of a pair in a window.
struct LossOfSeparation {
  double los_t_s = 0.0;      ///< first loss: the earliest instant (infimum) in loss, s
  double los_end_t_s = 0.0;  ///< end of that loss: the first instant after los_t_s at which the
                             ///< pair is separated again, or the end of the (clipped) window, s
  double cpa_t_s = 0.0;      ///< closest approach: the instant of minimum horizontal distance
                             ///< within [los_t_s, los_end_t_s] (the earliest one, to 1 um), s
  double cpa_h_m = 0.0;      ///< horizontal distance at cpa_t_s, m
  double cpa_v_m = 0.0;      ///< vertical distance of the reported altitudes at cpa_t_s, m
  LatLon los_position;       ///< midpoint of the pair's ground points at los_t_s
  double los_alt_m = 0.0;    ///< mean of the pair's altitudes at los_t_s, m
  Category category = Category::kCrossing;  ///< categorize() of the two tracks at los_t_s
};

/// How one pair's separation develops over a window.
struct PairSeparation {
  std::optional<LossOfSeparation> loss;  ///< the first loss in the window, if any
  /// Minimum horizontal distance over the instants when the pair is vertically within the
  /// threshold (|dh| < V'), m; empty if it never is.
  std::optional<double> min_h_m;
  /// Minimum vertical distance over the instants when the pair is horizontally within the
  /// minimum (< H), m; empty if it never is.
  std::optional<double> min_v_m;
};

/// A pair of a set in loss of separation, by indices into the set (a < b).
struct PairConflict {
  std::size_t a = 0;
  std::size_t b = 0;
  LossOfSeparation loss;  ///< the pair's first loss in the window
  double min_h_m = 0.0;   ///< as PairSeparation::min_h_m (always defined for a pair in loss), m
  double min_v_m = 0.0;   ///< as PairSeparation::min_v_m (always defined for a pair in loss), m
};

/// Analyses one pair over [t_from_s, t_to_s]: its first loss, if any, and the minimum distances.
/// Usable alone, e.g. for one re-predicted trajectory against a cached neighbour. Symmetric in
/// a and b. Pure, allocation-free; aborts if the grids are not aligned (see above).
PairSeparation analyze_pair(const Trajectory& a, const Trajectory& b, double t_from_s,
                            double t_to_s, const SeparationMinima& minima = {}) noexcept;

/// Whether any loss of separation between a and b occurs in [t_from_s, t_to_s]; stops at the
/// first loss found. Same result as analyze_pair(...).loss.has_value(), cheaper: each sample
/// interval is first rejected on its bounding box (vertical, then per ECEF axis).
bool any_loss(const Trajectory& a, const Trajectory& b, double t_from_s, double t_to_s,
              const SeparationMinima& minima = {}) noexcept;

/// Whether any loss of separation occurs in [t_from_s, t_to_s] between two of the subjects or
/// between a subject and one of the others (others are not checked against each other; a
/// trajectory is never checked against itself, by address). Early exits before the exact test:
/// bounding boxes per time block of 8 sample intervals (the subjects' computed once; each
/// other's altitude range first, its full box only where it is vertically near a subject), then
/// per sample interval; stops at the first loss. All trajectories must share one time grid
/// (checked). Allocates only the subjects' boxes.
bool any_loss(std::span<const Trajectory* const> subjects,
              std::span<const Trajectory* const> others, double t_from_s, double t_to_s,
              const SeparationMinima& minima = {});

/// The same as any_loss(subjects, others, ...) for the trajectories traffic[i], i in `subjects`,
/// against the rest of `traffic` (indices must be < traffic.size(), checked).
bool any_loss_involving(std::span<const Trajectory> traffic, std::span<const std::size_t> subjects,
                        double t_from_s, double t_to_s, const SeparationMinima& minima = {});

/// All pairs of `traffic` in loss of separation in [t_from_s, t_to_s], sorted by (a, b), with
/// the same figures as analyze_pair. Candidate pairs come from a spatial index
/// (overlapping_pairs) of the bounding boxes swept in time blocks of 12 sample intervals, in a
/// plane perpendicular to the traffic's mean position; only candidates are analysed. All
/// trajectories must share one time grid (checked).
std::vector<PairConflict> detect_conflicts(std::span<const Trajectory> traffic, double t_from_s,
                                           double t_to_s, const SeparationMinima& minima = {});

}  // namespace atc::simulator
