// A conflict scenario: the traffic at its start and the designated conflicting pair (ICD scenario
// file).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "atc/simulator/category.hpp"
#include "atc/simulator/geodesy.hpp"

namespace atc::simulator {

/// A named fix of a route.
struct Waypoint {
  std::string name;
  LatLon position;
};

/// One aircraft at the scenario start and its flight plan.
struct AircraftInit {
  std::string callsign;
  std::string type;  ///< ICAO designator, known to the performance table
  LatLon position;
  double alt_m = 0.0;
  double tas_mps = 0.0;
  double heading_deg = 0.0;
  double vs_mps = 0.0;
  double cleared_alt_m = 0.0;       ///< defaults to alt_m when absent in a file
  std::optional<double> mass_kg;    ///< the type's typical mass when absent
  double alt_quantum_m = 0.0;       ///< reporting resolution of its altitude (0 = exact)
  std::vector<Waypoint> route;      ///< at least 2 points
  std::size_t active_waypoint = 1;  ///< 0-based index of the TO waypoint
};

/// The designated pair and its predicted first loss of separation.
struct ScenarioConflict {
  std::string a;         ///< call sign
  std::string b;         ///< call sign
  double t_los_s = 0.0;  ///< seconds after the scenario start
  Category category = Category::kCrossing;
};

struct Scenario {
  std::string id;
  std::optional<std::int64_t> start_time_ns;  ///< Unix epoch ns (UTC)
  std::optional<ScenarioConflict> conflict;
  std::vector<AircraftInit> aircraft;
};

}  // namespace atc::simulator
