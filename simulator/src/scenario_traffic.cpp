// Scenario aircraft to predictor traffic.
#include "atc/simulator/scenario_traffic.hpp"

namespace atc::simulator {

TrafficAircraft traffic_of(const AircraftInit& a, const PerformanceTable& table) {
  TrafficAircraft t;
  t.id = a.callsign;
  t.perf = &table.find_or_fallback(a.type);
  t.state = {a.position, a.alt_m, a.tas_mps, a.heading_deg,
             a.mass_kg.value_or(t.perf->typical_mass_kg)};
  t.intent.route = a.route;
  t.intent.active_waypoint = a.active_waypoint;
  t.intent.filed_alt_m = a.cleared_alt_m;
  t.intent.cleared_alt_m = a.cleared_alt_m;
  t.alt_quantum_m = a.alt_quantum_m;
  return t;
}

std::vector<TrafficAircraft> traffic_of(const Scenario& scenario, const PerformanceTable& table) {
  std::vector<TrafficAircraft> out;
  out.reserve(scenario.aircraft.size());
  for (const AircraftInit& a : scenario.aircraft) out.push_back(traffic_of(a, table));
  return out;
}

std::size_t index_of(const Scenario& scenario, std::string_view callsign) {
  for (std::size_t i = 0; i < scenario.aircraft.size(); ++i) {
    if (scenario.aircraft[i].callsign == callsign) return i;
  }
  return scenario.aircraft.size();
}

}  // namespace atc::simulator
