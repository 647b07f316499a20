// atc-sim detect: a conflict probe over each scenario's traffic, by intent or by state.
#include <iostream>
#include <nlohmann/json.hpp>

#include "atc/common/input_error.hpp"
#include "atc/simulator/conflict_detection.hpp"
#include "atc/simulator/scenario_traffic.hpp"
#include "atc/simulator/state_detection.hpp"
#include "atc/simulator/trajectory_predictor.hpp"
#include "scenario_source.hpp"
#include "sim_commands.hpp"

namespace atc::simulator::app {

int run_detect(const DetectOptions& options) {
  if (options.method != "intent" && options.method != "state") {
    throw common::UsageError("--method: '" + options.method + "' is not intent or state");
  }
  if (!(options.horizon_s > 0.0 && options.horizon_s <= 3600.0)) {
    throw common::UsageError("--horizon: must be in (0, 3600] s");
  }
  ScenarioSource source;
  source.file = options.scenarios;
  const std::vector<Scenario> scenarios = load_scenarios(source);
  const PerformanceTable& table = PerformanceTable::builtin();
  TrajectoryPredictor predictor;
  for (const Scenario& s : scenarios) {
    std::vector<PairConflict> conflicts;
    if (options.method == "intent") {
      const std::vector<Trajectory> t =
          predictor.predict_all(traffic_of(s, table), 0.0, {options.horizon_s, 5.0});
      conflicts = detect_conflicts(t, 0.0, options.horizon_s);
    } else {
      std::vector<StateVector> states;
      for (const AircraftInit& a : s.aircraft) {
        states.push_back(
            {0.0, a.position, a.alt_m, a.alt_quantum_m, a.tas_mps, a.heading_deg, a.vs_mps});
      }
      conflicts = detect_state_conflicts(states, 0.0, options.horizon_s);
    }
    nlohmann::json list = nlohmann::json::array();
    for (const PairConflict& c : conflicts) {
      list.push_back({{"a", s.aircraft[c.a].callsign},
                      {"b", s.aircraft[c.b].callsign},
                      {"t_los_s", c.loss.los_t_s},
                      {"t_los_end_s", c.loss.los_end_t_s},
                      {"t_cpa_s", c.loss.cpa_t_s},
                      {"cpa_h_m", c.loss.cpa_h_m},
                      {"cpa_v_m", c.loss.cpa_v_m},
                      {"category", std::string(to_string(c.loss.category))}});
    }
    std::cout << nlohmann::json{{"id", s.id}, {"conflicts", list}}.dump() << '\n';
  }
  return 0;
}

}  // namespace atc::simulator::app
