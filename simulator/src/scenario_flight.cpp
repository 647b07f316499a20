// A scenario flown aircraft by aircraft, with the pseudo-pilot's clearances.
#include "atc/simulator/scenario_flight.hpp"

#include <algorithm>
#include <stdexcept>

#include "atc/simulator/scenario_traffic.hpp"
#include "atc/simulator/uncertainty.hpp"

namespace atc::simulator {

ScenarioFlight::ScenarioFlight(const Scenario& scenario, const PerformanceTable& table,
                               Rng* perturb) {
  flights_.reserve(scenario.aircraft.size());
  for (const AircraftInit& a : scenario.aircraft) {
    TrafficAircraft flown = traffic_of(a, table);
    PerformanceScaling scaling;
    if (perturb != nullptr) {
      scaling = draw_performance_perturbation(*perturb);
      flown.state.mass_kg *= scaling.mass;
    }
    Flight f{a.callsign, a.type, FlightIntegrator(*flown.perf, scaling), {}};
    f.integrator.reset(0.0, flown.state, flown.intent);
    flights_.push_back(std::move(f));
  }
}

std::size_t ScenarioFlight::index_of(const std::string& callsign) const {
  for (std::size_t i = 0; i < flights_.size(); ++i)
    if (flights_[i].callsign == callsign) return i;
  return flights_.size();
}

double ScenarioFlight::sample_time_s(double second, std::size_t i) const {
  return second + static_cast<double>(i) / static_cast<double>(flights_.size());
}

void ScenarioFlight::obey_at(std::size_t i, double at_s, const AtcCommand& command) {
  flights_.at(i).pending.emplace_back(at_s, command);
}

FlightStep ScenarioFlight::fly_to(std::size_t i, double t_s, std::vector<PilotAction>* actions) {
  Flight& f = flights_.at(i);
  const auto advance = [&f](double to_s) {
    if (f.integrator.advance_to(to_s) != IntegrationStatus::kOk)
      throw std::runtime_error("the integration of " + f.callsign + " failed");
  };
  FlightStep step;
  for (auto it = f.pending.begin(); it != f.pending.end();) {
    if (it->first > t_s) {
      ++it;
      continue;
    }
    advance(std::max(it->first, f.integrator.t_s()));
    PilotAction action{i, f.integrator.t_s(), it->second, f.integrator.apply(it->second)};
    if (action.outcome.accepted()) step.plan_changed = true;
    if (actions != nullptr) actions->push_back(std::move(action));
    it = f.pending.erase(it);
  }
  const std::size_t active_before = f.integrator.intent().active_waypoint;
  advance(t_s);
  if (f.integrator.intent().active_waypoint != active_before) step.plan_changed = true;
  step.state = f.integrator.state();
  step.vs_mps = f.integrator.controls().vs_mps;
  return step;
}

}  // namespace atc::simulator
