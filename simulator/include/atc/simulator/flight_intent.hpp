// What an aircraft is flying: its state, its flight plan and the ATC commands in force.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/scenario.hpp"

namespace atc::simulator {

/// The point-mass state (no wind: ground speed = TAS cos(gamma), track = heading).
struct AircraftState {
  LatLon position;
  double alt_m = 0.0;  ///< pressure altitude = geopotential altitude in ISA
  double tas_mps = 0.0;
  double heading_deg = 0.0;  ///< true heading, [0, 360)
  double mass_kg = 0.0;
};

/// The ground speed of `s` climbing or descending at vs_mps, m/s: with no wind, TAS cos(gamma)
/// with sin(gamma) = vs / TAS (0 if |vs| exceeds the TAS).
inline double ground_speed_mps(const AircraftState& s, double vs_mps) {
  return std::sqrt(std::max(0.0, s.tas_mps * s.tas_mps - vs_mps * vs_mps));
}

/// The flight plan with the ATC commands in force: what guidance flies.
struct FlightIntent {
  std::vector<Waypoint> route;        ///< at least 2 points
  std::size_t active_waypoint = 1;    ///< 0-based index of the TO waypoint
  std::optional<LatLon> direct_from;  ///< start of a direct leg to the active waypoint
  double filed_alt_m = 0.0;           ///< the plan's own level, restored by resume
  double cleared_alt_m = 0.0;         ///< the level cleared now
  double cleared_cas_mps = 0.0;       ///< 0 = the type's own speed schedule
  double offset_m = 0.0;              ///< lateral offset in force, + right of track
};

/// Performance error of the flown aircraft against the predictor's model (--perturb); identity
/// by default. Mass and speed factors scale the flown aircraft; rate factors its vertical rates.
struct PerformanceScaling {
  double mass = 1.0;
  double climb_rate = 1.0;
  double descent_rate = 1.0;
  double speed = 1.0;
};

}  // namespace atc::simulator
