// The route of a flight plan with a direct-to's turn point, and back.
#include "atc/simulator/plan_route.hpp"

#include <iterator>
#include <string>
#include <utility>

namespace atc::simulator {

PlanRoute plan_route(const FlightIntent& intent) {
  PlanRoute plan{intent.route, intent.active_waypoint};
  if (intent.direct_from && intent.active_waypoint < plan.route.size()) {
    const auto to =
        std::next(plan.route.begin(), static_cast<std::ptrdiff_t>(intent.active_waypoint));
    plan.route.insert(to, Waypoint{std::string(kTurnPointName), *intent.direct_from});
    ++plan.active_waypoint;
  }
  return plan;
}

void set_route_from_plan(FlightIntent& intent, PlanRoute plan) {
  intent.direct_from.reset();
  const std::size_t to = plan.active_waypoint;
  if (to >= 1 && to < plan.route.size() && plan.route[to - 1].name == kTurnPointName) {
    intent.direct_from = plan.route[to - 1].position;
    plan.route.erase(std::next(plan.route.begin(), static_cast<std::ptrdiff_t>(to - 1)));
    --plan.active_waypoint;
  }
  intent.route = std::move(plan.route);
  intent.active_waypoint = plan.active_waypoint;
}

}  // namespace atc::simulator
