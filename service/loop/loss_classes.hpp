// Losses of separation of a flown scenario, and their classes: the loop's against the baseline's.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/separation_minima.hpp"

namespace atc::service::loop {

/// One position of an aircraft as flown (or as tracked).
struct FlownSample {
  double t_s = 0.0;            ///< data time, s from the scenario's start (t = 0)
  simulator::LatLon position;  ///< WGS-84, degrees
  double alt_m = 0.0;          ///< pressure altitude (as reported, if reported), m
};

/// One aircraft's positions as flown (or as tracked), in strictly increasing t_s.
struct FlownTrack {
  std::string id;              ///< track id or call sign; distinct within one flight
  double alt_quantum_m = 0.0;  ///< reporting resolution of alt_m, m (0 = true states)
  std::vector<FlownSample> samples;
};

/// One loss of separation: a maximal run of consecutive grid instants at which one pair is in
/// loss (see losses_of()).
struct Loss {
  std::string pair;      ///< the two ids in sorted order joined by '~' (the ICD's conflict id)
  double begin_s = 0.0;  ///< first grid instant in loss, s from the scenario's start
  double end_s = 0.0;    ///< last grid instant in loss, s (== begin_s for a single instant)
  double min_h_m = 0.0;  ///< smallest horizontal distance over the loss's grid instants, m
  double min_v_m = 0.0;  ///< smallest |dh| over the loss's grid instants, m
};

/// Margin within which a distance counts as *on* its threshold, m: a pair is in loss when
/// h < H - kOnThresholdM and |dh| < V' - kOnThresholdM, so that the rounding of the ECEF chord and
/// of interpolation cannot flip a pair that is exactly at a minimum (ICD "Separation").
inline constexpr double kOnThresholdM = 1e-6;

/// The losses of separation of every pair of `tracks` (ICD "Separation"): a pair is in loss at an
/// instant when its horizontal distance h (the chord between the two ground points at height 0,
/// as simulator::to_ecef gives them) is under minima.horizontal_m and
/// |dh| < simulator::vertical_threshold_m(minima, q_a, q_b) (the minima's altimetry tolerance
/// included), q being each track's alt_quantum_m; both tests strict (see kOnThresholdM), so
/// exactly 10 km or exactly 300 m apart (q = 0, T = 0) is separated.
///
/// Grid: the instants k * step_s (integer k) that lie within [first, last sample time] of both
/// aircraft; no extrapolation. Between its two bracketing samples an aircraft's ground point
/// (ECEF at height 0) and altitude are interpolated linearly in time, as the simulator's
/// detector does (valid anywhere on earth, across the antimeridian and the poles); an instant
/// that is a sample's own time takes that sample as it is. A track without samples has no
/// instants. Samples that are not later than the track's previous kept sample, or that hold a
/// non-finite number, are skipped.
///
/// Returns the losses sorted by (begin_s, pair); empty if step_s is not positive and finite.
/// Pure (no I/O, no state); O(aircraft^2 x instants) time, O(aircraft x instants) memory.
std::vector<Loss> losses_of(const std::vector<FlownTrack>& tracks,
                            const simulator::SeparationMinima& minima, double step_s = 1.0);

/// The class of a loss of the loop flight (advice given) against the baseline (no advice).
/// A pair's closest approach over a flight, as a controller reads it: the smallest horizontal
/// distance while vertically within the threshold, and the smallest vertical distance while
/// horizontally within the minimum (each nullopt when the pair never was), on the same grid and
/// with the same threshold as losses_of().
struct PairApproach {
  std::optional<double> min_h_m;
  std::optional<double> min_v_m;
};
PairApproach closest_approach(const FlownTrack& a, const FlownTrack& b,
                              const simulator::SeparationMinima& minima, double step_s = 1.0);

enum class LossClass {
  kPresent,     ///< the baseline lost this pair too, too early to warn (see compare_losses())
  kUnresolved,  ///< the baseline lost this pair later: warnable, and the advice did not help
  kInduced,     ///< the baseline did not lose this pair then: the advice caused it
};

/// "present", "unresolved", "induced".
std::string_view to_string(LossClass loss_class) noexcept;

/// A loss of the loop flight, classed.
struct ClassedLoss {
  Loss loss;
  LossClass cls = LossClass::kInduced;
};

/// A loss of the baseline flight, and what the loop made of it.
struct BaselineLoss {
  Loss loss;
  bool resolvable = false;  ///< it began after the minimum warning time
  bool resolved = false;    ///< resolvable, and no loop loss of the pair overlaps it
};

/// The loop's losses classed against the baseline's, in the order given.
struct LossComparison {
  std::vector<ClassedLoss> loop;       ///< every loop loss, classed
  std::vector<BaselineLoss> baseline;  ///< every baseline loss
  /// Baseline losses that are resolvable.
  std::size_t resolvable() const noexcept;
  /// Baseline losses that are resolved.
  std::size_t resolved() const noexcept;
  /// Loop losses of class `loss_class`.
  std::size_t count(LossClass loss_class) const noexcept;
};

/// Classes the losses of the loop flight against the baseline flight of the same scenario (both
/// as losses_of() gives them; times in s from the scenario's start).
///
/// Two losses l and b of one pair *overlap within s seconds* when
/// b.begin_s <= l.end_s + s and l.begin_s <= b.end_s + s (s = overlap_slack_s, inclusive).
/// A loop loss is kPresent if an overlapping baseline loss of its pair began at or before
/// min_warning_s (begin_s <= min_warning_s); else kUnresolved if an overlapping baseline loss of
/// its pair began after min_warning_s; otherwise kInduced. A baseline loss is resolvable if it
/// began after min_warning_s, and resolved if resolvable and no loop loss of its pair overlaps it.
/// Pure; O(loop x baseline).
LossComparison compare_losses(const std::vector<Loss>& loop, const std::vector<Loss>& baseline,
                              double min_warning_s = 120.0, double overlap_slack_s = 30.0);

}  // namespace atc::service::loop
