// State-based (straight-line) conflict detection in closed form, spatial index for large sets.
#pragma once

#include <span>
#include <vector>

#include "atc/simulator/conflict_detection.hpp"
#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/separation_minima.hpp"

namespace atc::simulator {

/// The current state of one aircraft, as a surveillance track reports it.
struct StateVector {
  double t_s = 0.0;            ///< data time of the state, s (the detector's clock)
  LatLon position;             ///< degrees
  double alt_m = 0.0;          ///< pressure altitude, m
  double alt_quantum_m = 0.0;  ///< reporting resolution of alt_m, m (0 = exact)
  double gs_mps = 0.0;         ///< ground speed, m/s
  double track_deg = 0.0;      ///< true track, degrees
  double vs_mps = 0.0;         ///< vertical speed, m/s, + up
};

/// The default look-ahead of the state-based detector, s.
inline constexpr double kStateHorizonS = 600.0;

// Model. Each aircraft flies the straight line tangent to the ellipsoid at its reported position
// (ECEF), with the velocity given by ground speed and track in its local east-north-up frame,
// and climbs linearly at its vertical speed; each state is first projected from its own t_s to
// t_from_s. The horizontal distance is the ECEF distance between the two lines' points, so the
// loss interval, closest approach and minima come in closed form (no sampling) over
// [t_from_s, t_from_s + horizon_s] and have the meanings of LossOfSeparation and PairSeparation.
// The lines rise s^2 / 2R above the ground after s metres flown: aircraft that have flown
// different distances s_a, s_b see their distance overestimated by about
// ((s_a^2 - s_b^2) / 2R)^2 / (2 d), e.g. 20 m at d = 10 km for 250 against 200 m/s after 600 s,
// under 2 m within 300 s; acceptable for the fall-back detector (the trajectory-based one has
// no such error). Altitudes are not bounded (a climb goes on for the whole horizon).

/// Analyses one pair of states over [t_from_s, t_from_s + horizon_s]. Symmetric in a and b.
/// Pure, allocation-free.
PairSeparation analyze_state_pair(const StateVector& a, const StateVector& b, double t_from_s,
                                  double horizon_s = kStateHorizonS,
                                  const SeparationMinima& minima = {}) noexcept;

/// All pairs of `states` in loss of separation over [t_from_s, t_from_s + horizon_s], sorted by
/// (a, b), with the figures of analyze_state_pair. Candidates come from a spatial index
/// (overlapping_pairs) of the boxes swept in time slices short enough that the fastest
/// aircraft moves about one horizontal minimum per slice; only candidates are solved.
std::vector<PairConflict> detect_state_conflicts(std::span<const StateVector> states,
                                                 double t_from_s, double horizon_s = kStateHorizonS,
                                                 const SeparationMinima& minima = {});

}  // namespace atc::simulator
