// What a resolution leads to, as the advisor describes it (resolution_advisor.cpp and its parts).
#pragma once

#include <algorithm>
#include <optional>
#include <string>

#include "atc/service/resolution_advisor.hpp"
#include "atc/simulator/plan_route.hpp"

namespace atc::service::detail {

using simulator::CommandKind;

/// What an instruction calls the aircraft: its call sign, or its track id while it has none
/// (a real track not yet identified).
inline const std::string& spoken_name(const PairAircraft& a) {
  return a.callsign.empty() ? a.track_id : a.callsign;
}

/// The level or CAS a command leads to, and the fix of a direct-to.
inline void describe_target(const simulator::TrafficAircraft& a, Resolution& r) {
  const simulator::FlightIntent& intent = a.intent;
  switch (r.command.kind) {
    case CommandKind::kClimb:
    case CommandKind::kDescend:
      r.target = intent.cleared_alt_m + r.command.change;
      break;
    case CommandKind::kSpeedUp:
    case CommandKind::kSlowDown:
      r.target =
          simulator::current_cas_target_mps(intent, *a.perf, a.state.alt_m) + r.command.change;
      break;
    case CommandKind::kDirectTo: {
      const std::size_t fix = intent.active_waypoint + 1;
      if (fix < intent.route.size()) r.waypoint = intent.route[fix].name;
      // Its index in the flight plan's route, which shows a direct leg's turn point before the
      // TO waypoint (simulator/plan_route.hpp).
      r.waypoint_index = simulator::plan_route(intent).active_waypoint + 1;
      break;
    }
    default:
      break;
  }
}

/// The nearer of two closest approaches, either of which may be undefined.
inline std::optional<double> nearer(std::optional<double> a, std::optional<double> b) {
  return a && b ? std::optional<double>(std::min(*a, *b)) : a ? a : b;
}

}  // namespace atc::service::detail
