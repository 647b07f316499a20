// An aircraft's track and flight plan as the ICD carries them.
#include "atc/simulator/icd_reports.hpp"

#include "atc/simulator/plan_route.hpp"

namespace atc::simulator {

icd::Track track_report(const std::string& callsign, const std::string& aircraft_type,
                        std::int64_t time_ns, const AircraftState& state, double vs_mps,
                        double alt_quantum_m) {
  icd::Track t;
  t.track_id = callsign;
  t.callsign = callsign;
  t.aircraft_type = aircraft_type;
  t.time_ns = time_ns;
  t.lat_deg = state.position.lat_deg;
  t.lon_deg = state.position.lon_deg;
  t.alt_m = state.alt_m;
  t.alt_quantum_m = alt_quantum_m;
  t.gs_mps = ground_speed_mps(state, vs_mps);
  t.track_deg = state.heading_deg;
  t.vs_mps = vs_mps;
  t.source = icd::TrackSource::kSimulated;
  return t;
}

icd::FlightPlan flight_plan_report(const std::string& callsign, const std::string& aircraft_type,
                                   const FlightIntent& intent, std::int64_t time_ns) {
  const PlanRoute shown = plan_route(intent);
  icd::FlightPlan p;
  p.callsign = callsign;
  p.aircraft_type = aircraft_type;
  p.route.reserve(shown.route.size());
  for (const Waypoint& w : shown.route)
    p.route.push_back({w.name, w.position.lat_deg, w.position.lon_deg});
  p.active_waypoint = static_cast<std::uint16_t>(shown.active_waypoint);
  p.cleared_alt_m = intent.cleared_alt_m;
  p.cleared_cas_mps = intent.cleared_cas_mps;
  p.offset_m = intent.offset_m;
  p.time_ns = time_ns;
  return p;
}

}  // namespace atc::simulator
