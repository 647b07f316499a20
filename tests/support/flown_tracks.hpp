// Test support: flown tracks for the ground truth's tests (tests/shadow, atc-loop's loss
// classes): the ICD's horizontal distance, a point at a given chord, a track flown by functions.
#pragma once

#include <functional>
#include <string>

#include "atc/shadow/ground_truth.hpp"
#include "atc/simulator/geodesy.hpp"

namespace atc::test {

/// The horizontal distance as the ICD defines it: the chord between the ground points.
inline double chord_m(simulator::LatLon a, simulator::LatLon b) {
  using simulator::operator-;  // Vec3 arithmetic, not found by argument-dependent lookup
  return simulator::norm(simulator::to_ecef(a, 0.0) - simulator::to_ecef(b, 0.0));
}

/// The point on the geodesic from `from` with initial bearing `bearing_deg` whose chord from
/// `from` is `chord_target_m` (the geodesic is ~1 mm longer at 10 km; a few corrections suffice).
inline simulator::LatLon at_chord(simulator::LatLon from, double bearing_deg,
                                  double chord_target_m) {
  double d_m = chord_target_m;
  simulator::LatLon p = simulator::destination(from, bearing_deg, d_m);
  for (int i = 0; i < 4; ++i) {
    d_m += chord_target_m - chord_m(from, p);
    p = simulator::destination(from, bearing_deg, d_m);
  }
  return p;
}

/// An aircraft flying `where(t)` at `alt(t)`, sampled every dt_s over [t0_s, t1_s].
inline shadow::FlownTrack flown(const std::string& id, double t0_s, double t1_s, double dt_s,
                                const std::function<simulator::LatLon(double)>& where,
                                const std::function<double(double)>& alt, double quantum_m = 0.0) {
  shadow::FlownTrack track{id, quantum_m, {}};
  for (int k = 0; t0_s + k * dt_s <= t1_s + 1e-9; ++k) {
    const double t = t0_s + k * dt_s;
    track.samples.push_back({t, where(t), alt(t)});
  }
  return track;
}

}  // namespace atc::test
