// A flight plan's route as an FMS shows it: after a direct-to, the leg to the fix starts at the
// turn point, a waypoint named "T-P" (where the aircraft turned direct), and the skipped
// waypoint is gone from the leg. The ICD's FlightPlan carries a direct-to this way (docs/ICD.md,
// FlightPlan), with no field of its own.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "atc/simulator/flight_intent.hpp"
#include "atc/simulator/scenario.hpp"

namespace atc::simulator {

/// The turn point's name: a hyphen no published fix or navaid name has.
inline constexpr std::string_view kTurnPointName = "T-P";

struct PlanRoute {
  std::vector<Waypoint> route;
  std::size_t active_waypoint = 1;  ///< 0-based index of the TO waypoint in `route`
};

/// The route a flight plan shows for `intent`: the intent's, with the turn point inserted
/// before the TO waypoint while a direct leg (direct_from) is flown.
PlanRoute plan_route(const FlightIntent& intent);

/// The inverse, into `intent`: its route, active waypoint and direct_from from a plan's route.
/// A turn point right before the TO waypoint is the direct leg's start; anywhere else it is an
/// ordinary point of the route.
void set_route_from_plan(FlightIntent& intent, PlanRoute plan);

}  // namespace atc::simulator
