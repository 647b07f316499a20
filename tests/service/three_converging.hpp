// A designed cluster for the service's tests: three aircraft converging on one point at one
// level, 120 degrees apart, so that each pair is in conflict and one command separates no pair
// from the third.
#pragma once

#include "atc/simulator/encounter.hpp"

namespace atc::service::test {

/// encounterA and encounterB (make_encounter at 120 degrees), and encounterC on the track 240
/// degrees from A's, all passing the centre at the same time.
inline simulator::Scenario three_converging() {
  simulator::EncounterSpec spec;
  spec.angle_deg = 120.0;
  simulator::Scenario s = simulator::make_encounter(spec);
  spec.angle_deg = 240.0;
  simulator::AircraftInit c = simulator::make_encounter(spec).aircraft.at(1);
  c.callsign = "encounterC";
  s.aircraft.push_back(c);
  return s;
}

}  // namespace atc::service::test
