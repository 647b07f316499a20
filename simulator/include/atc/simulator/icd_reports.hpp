// What an aircraft flown by the model says on the ICD's topics: its track (identified by its call
// sign) and its flight plan (the route as plan_route shows it, with the clearances in force).
#pragma once

#include <cstdint>
#include <string>

#include "atc/icd/types.hpp"
#include "atc/simulator/flight_intent.hpp"

namespace atc::simulator {

/// The track of an aircraft in `state` climbing at `vs_mps`, at data time `time_ns`: true
/// position, altitude reported to `alt_quantum_m` (0: exact), no-wind ground speed, heading as
/// track. Source SIMULATED, ICAO address unknown.
icd::Track track_report(const std::string& callsign, const std::string& aircraft_type,
                        std::int64_t time_ns, const AircraftState& state, double vs_mps,
                        double alt_quantum_m);

/// The flight plan of an aircraft flying `intent`, holding at `time_ns`.
icd::FlightPlan flight_plan_report(const std::string& callsign, const std::string& aircraft_type,
                                   const FlightIntent& intent, std::int64_t time_ns);

}  // namespace atc::simulator
