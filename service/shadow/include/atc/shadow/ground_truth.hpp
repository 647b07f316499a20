// Ground truth: the losses of separation of flown or tracked aircraft on a time grid, and a
// pair's closest approach, by the ICD's separation test. Shared by atc-loop (its flights) and the
// shadow evaluation (a recording's tracks), so that both count the same losses.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/separation_minima.hpp"

namespace atc::shadow {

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

/// A max_gap_s that bridges every gap between samples (a simulated flight has none).
inline constexpr double kEveryGap = std::numeric_limits<double>::infinity();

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
/// that is a sample's own time takes that sample as it is. Two samples more than max_gap_s apart
/// are not bridged: the instants strictly between them have no position (a track lost, then
/// found again). A track without samples has no instants. Samples that are not later than the
/// track's previous kept sample, or that hold a non-finite number, are skipped.
///
/// Returns the losses sorted by (begin_s, pair); empty if step_s is not positive and finite.
/// Pure (no I/O, no state); O(aircraft^2 + pairs x common instants) time, O(aircraft x
/// instants) memory.
std::vector<Loss> losses_of(const std::vector<FlownTrack>& tracks,
                            const simulator::SeparationMinima& minima, double step_s = 1.0,
                            double max_gap_s = kEveryGap);

/// A pair's closest approach over a flight, as a controller reads it: the smallest horizontal
/// distance while vertically within the threshold, and the smallest vertical distance while
/// horizontally within the minimum (each nullopt when the pair never was), on the same grid and
/// with the same threshold as losses_of().
struct PairApproach {
  std::optional<double> min_h_m;
  std::optional<double> min_v_m;
};
PairApproach closest_approach(const FlownTrack& a, const FlownTrack& b,
                              const simulator::SeparationMinima& minima, double step_s = 1.0,
                              double max_gap_s = kEveryGap);

/// Two aircraft level on adjacent levels near each other: the smallest |dh| seen while both held
/// their levels within `near_m` horizontally. How far apart real altimetry reads adjacent levels,
/// from which the altimetry tolerance is set (docs/ICD.md "Separation").
struct LevelPair {
  std::string pair;   ///< the two ids in sorted order joined by '~'
  double at_s = 0.0;  ///< the grid instant of the smallest |dh|, s
  double dh_m = 0.0;  ///< that |dh|, m
  double h_m = 0.0;   ///< the horizontal distance then, m
};

/// The pairs of `tracks` that were at some instant both level (each altitude within its track's
/// quantum, at least 1 cm, of every altitude it had over the `level_for_s` before), under
/// `near_m` apart horizontally and between minima.vertical_m / 2 and 1.5 x minima.vertical_m
/// apart vertically: one pair a line, its smallest |dh| over those instants. Grid, interpolation
/// and gaps as losses_of(). Sorted by pair; empty if step_s is not positive and finite.
std::vector<LevelPair> adjacent_level_pairs(const std::vector<FlownTrack>& tracks,
                                            const simulator::SeparationMinima& minima,
                                            double near_m, double level_for_s = 60.0,
                                            double step_s = 1.0, double max_gap_s = kEveryGap);

}  // namespace atc::shadow
