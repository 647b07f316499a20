// One scenario flown as atc-sim flies it: every aircraft by its own integrator, sampled once a
// second, and the pseudo-pilot obeying clearances at the times it is given.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "atc/simulator/atc_command.hpp"
#include "atc/simulator/flight_integrator.hpp"
#include "atc/simulator/random.hpp"
#include "atc/simulator/scenario.hpp"

namespace atc::simulator {

/// What one aircraft's flight to one sample time gave.
struct FlightStep {
  AircraftState state;        ///< the true state at the sample time
  double vs_mps = 0.0;        ///< the vertical speed its controls give (what a track reports)
  bool plan_changed = false;  ///< a clearance was obeyed or a waypoint passed on the way
};

/// A clearance the pilot acted on during a step: obeyed, or refused (`outcome.refusal`).
struct PilotAction {
  std::size_t aircraft = 0;
  double t_s = 0.0;  ///< scenario time at which it was acted on
  AtcCommand command;
  CommandOutcome outcome;
};

/// The aircraft of one scenario in flight, on scenario time (seconds from its start). Aircraft i
/// is sampled at second + i / n (sample_time_s): the reports of n aircraft are spread evenly over
/// each second. atc-sim (with clearances) and atc-loop's baseline (without) fly through this
/// class, so that the two flights differ only by the clearances. Not thread-safe.
class ScenarioFlight {
 public:
  /// Every aircraft of `scenario` at its initial state at t = 0. With `perturb`, each draws its
  /// performance error (mass, rates, speed: draw_performance_perturbation) from it in scenario
  /// order, so that the same stream gives the same aircraft in every program.
  ScenarioFlight(const Scenario& scenario, const PerformanceTable& table, Rng* perturb = nullptr);

  std::size_t size() const { return flights_.size(); }
  const std::string& callsign(std::size_t i) const { return flights_.at(i).callsign; }
  const std::string& type(std::size_t i) const { return flights_.at(i).type; }
  /// The index of `callsign`, or size() when it is not in the scenario.
  std::size_t index_of(const std::string& callsign) const;
  /// Aircraft i's sample time in data second `second`: second + i / n.
  double sample_time_s(double second, std::size_t i) const;
  const FlightIntegrator& integrator(std::size_t i) const { return flights_.at(i).integrator; }

  /// The pilot of aircraft i acts on `command` at scenario time `at_s` (the clearance's time
  /// plus the pilot's reaction), at the first step that reaches it; several due in one step are
  /// acted on in the order given.
  void obey_at(std::size_t i, double at_s, const AtcCommand& command);
  /// Flies aircraft i to t_s (not before its current time), acting on the clearances due by then
  /// on the way (appended to `actions` when given). Throws std::runtime_error naming the aircraft
  /// when the integration fails.
  FlightStep fly_to(std::size_t i, double t_s, std::vector<PilotAction>* actions = nullptr);

 private:
  struct Flight {
    std::string callsign, type;
    FlightIntegrator integrator;
    std::vector<std::pair<double, AtcCommand>> pending;  ///< (scenario time to act, command)
  };
  std::vector<Flight> flights_;
};

}  // namespace atc::simulator
