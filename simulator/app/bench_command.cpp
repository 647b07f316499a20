// atc-sim bench: the flight model's speed, measured in this process on one core (medians).
#include <algorithm>
#include <array>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "atc/common/log.hpp"
#include "atc/simulator/conflict_detection.hpp"
#include "atc/simulator/flight_integrator.hpp"
#include "atc/simulator/scenario_generator.hpp"
#include "atc/simulator/scenario_traffic.hpp"
#include "atc/simulator/state_detection.hpp"
#include "atc/simulator/trajectory_predictor.hpp"
#include "sim_commands.hpp"

namespace atc::simulator::app {
namespace {

using Clock = std::chrono::steady_clock;

template <typename F>
double median_s(int repeats, F&& f) {
  std::vector<double> t;
  for (int i = 0; i < repeats; ++i) {
    const auto start = Clock::now();
    f();
    t.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

std::vector<StateVector> random_states(std::size_t n, Rng& rng) {
  // 1500 km box centred on 32N 112E, FL200-FL400, 200-250 m/s, any track.
  std::vector<StateVector> out;
  const LatLon centre{32.0, 112.0};
  for (std::size_t i = 0; i < n; ++i) {
    const LatLon p = destination(destination(centre, 90.0, uniform(rng, -750e3, 750e3)), 0.0,
                                 uniform(rng, -750e3, 750e3));
    out.push_back({0.0, p, uniform(rng, 6096.0, 12192.0), 0.0, uniform(rng, 200.0, 250.0),
                   uniform(rng, 0.0, 360.0), 0.0});
  }
  return out;
}

}  // namespace

int run_bench(const BenchOptions& options) {
  ScenarioGeneratorConfig config;
  config.aircraft_min = 30;
  config.aircraft_max = 30;
  ScenarioGenerator generator(7, config);
  const Scenario scenario = generator.generate(0);
  const PerformanceTable& table = PerformanceTable::builtin();
  const std::vector<TrafficAircraft> traffic = traffic_of(scenario, table);
  common::log_info("bench: {} aircraft of scenario {}, {} repeats", traffic.size(), scenario.id,
                   options.repeats);

  // Simulation: every aircraft sampled at 1 Hz for an hour, as atc-sim run flies them.
  constexpr double kSimulated_s = 3600.0;
  const double sim_s = median_s(options.repeats, [&] {
    std::vector<FlightIntegrator> fleet;
    for (const TrafficAircraft& a : traffic) {
      fleet.emplace_back(*a.perf);
      fleet.back().reset(0.0, a.state, a.intent);
    }
    for (double t = 1.0; t <= kSimulated_s; t += 1.0) {
      for (FlightIntegrator& f : fleet) {
        if (f.advance_to(t) != IntegrationStatus::kOk) std::abort();
      }
    }
  });

  TrajectoryPredictor predictor;
  std::vector<Trajectory> cached;
  const double predict_s = median_s(options.repeats, [&] {
    cached = predictor.predict_all(traffic, 0.0, {600.0, 5.0});
  });

  // What-if: each aircraft in turn re-predicted under a 300 m climb (a descent where the climb
  // leaves the level band) and checked against the other 29 cached predictions; the figure is
  // the mean over the 30 aircraft.
  const std::vector<Trajectory> neighbours =
      predictor.predict_all(traffic, 0.0, {kPredictionHorizonS, 5.0});
  std::vector<std::vector<const Trajectory*>> others(traffic.size());
  for (std::size_t i = 0; i < traffic.size(); ++i) {
    for (std::size_t j = 0; j < traffic.size(); ++j) {
      if (j != i) others[i].push_back(&neighbours[j]);
    }
  }
  std::size_t whatif_losses = 0;
  const double whatif_s = median_s(options.repeats, [&] {
    whatif_losses = 0;
    for (std::size_t i = 0; i < traffic.size(); ++i) {
      auto t = predictor.what_if(traffic[i], {CommandKind::kClimb, 300.0}, 0.0,
                                 {kPredictionHorizonS, 5.0});
      if (!t)
        t = predictor.what_if(traffic[i], {CommandKind::kDescend, -300.0}, 0.0,
                              {kPredictionHorizonS, 5.0});
      if (!t) std::abort();
      const std::array<const Trajectory*, 1> subject{&*t};
      if (any_loss(subject, others[i], 0.0, kPredictionHorizonS)) ++whatif_losses;
    }
  });

  Rng rng(derive_seed(7, "bench"));
  const std::vector<StateVector> states = random_states(5000, rng);
  std::size_t found = 0;
  const double state_s =
      median_s(options.repeats, [&] { found = detect_state_conflicts(states, 0.0, 600.0).size(); });

  nlohmann::json j{{"realtime_factor_30ac", kSimulated_s / sim_s},
                   {"predict_30ac_600s_ms", predict_s * 1e3},
                   {"whatif_us", whatif_s / static_cast<double>(traffic.size()) * 1e6},
                   {"whatif_with_loss", whatif_losses},
                   {"state_detect_5000ac_ms", state_s * 1e3},
                   {"state_detect_5000ac_conflicts", found},
                   {"aircraft", traffic.size()},
                   {"repeats", options.repeats}};
  if (options.json) {
    std::cout << j.dump() << std::endl;
  } else {
    std::cout << j.dump(2) << std::endl;
  }
  return 0;
}

}  // namespace atc::simulator::app
