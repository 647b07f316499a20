// Separation minima, and the vertical threshold that allows for quantised altitude reports.
#pragma once

namespace atc::simulator {

/// The separation minima. Two aircraft are in loss of separation at an instant when their
/// horizontal distance is below `horizontal_m` *and* their vertical distance below the vertical
/// threshold (vertical_threshold_m()); both tests are strict, so aircraft exactly 10 km or
/// exactly 300 m apart are separated.
struct SeparationMinima {
  double horizontal_m = 10000.0;  ///< horizontal minimum H, m (chord between the ground points)
  double vertical_m = 300.0;      ///< vertical minimum V, m
  /// The altimetry tolerance T, m: aircraft level on adjacent levels report altitudes nearer than
  /// the levels are (altimetry system error: 900-950 ft apart on 1000 ft levels), so reported
  /// altitudes count as a loss only T inside the quantised threshold. 0 in training, in the
  /// simulator and by default (docs/ICD.md "Separation").
  double altimetry_tolerance_m = 0.0;
};

/// The vertical threshold V' = V - (q_a + q_b) / 2 - T applied to reported altitudes, m, where
/// q_a and q_b are the pair's altitude reporting quanta (Trajectory::alt_quantum_m: 7.62 m Mode
/// S, 30.48 m Mode C, 0 exact) and T the altimetry tolerance. A report may differ from the truth
/// by up to half its quantum, so a loss is declared only when |dh| < V' (two Mode C aircraft
/// reported 975 ft = 297.18 m apart on levels 1000 ft apart are not in conflict); with both
/// quanta and T 0 the threshold is exactly V. A threshold <= 0 means that no vertical distance is
/// within the minimum.
constexpr double vertical_threshold_m(const SeparationMinima& minima, double quantum_a_m,
                                      double quantum_b_m) noexcept {
  return minima.vertical_m - 0.5 * (quantum_a_m + quantum_b_m) - minima.altimetry_tolerance_m;
}

}  // namespace atc::simulator
