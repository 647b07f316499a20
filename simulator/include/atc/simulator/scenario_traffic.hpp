// From a scenario's aircraft to the traffic the predictor and the simulator fly, and back.
#pragma once

#include <vector>

#include "atc/simulator/performance.hpp"
#include "atc/simulator/scenario.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::simulator {

/// The aircraft as traffic: state, flight plan (filed level = its cleared level) and type
/// (the fallback type when the table does not know it; scenario files reject unknown types).
TrafficAircraft traffic_of(const AircraftInit& aircraft, const PerformanceTable& table);
std::vector<TrafficAircraft> traffic_of(const Scenario& scenario, const PerformanceTable& table);

/// Index of a call sign in the scenario, or aircraft.size() when absent.
std::size_t index_of(const Scenario& scenario, std::string_view callsign);

}  // namespace atc::simulator
