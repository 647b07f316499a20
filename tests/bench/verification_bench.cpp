// Benchmarks of one command verified as the service verifies it (DESIGN.md budget: 200 us): the
// what-if flown by CVODE, the separation check against the neighbours, and the two together,
// on the designed conflicts of tests/data/designed_100.jsonl (each with its neighbours); and each
// kind of command apart.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "atc/service/resolution_advisor.hpp"
#include "atc/simulator/scenario_file.hpp"
#include "atc/simulator/scenario_traffic.hpp"
#include "atc/simulator/separation_check.hpp"

namespace atc::service {
namespace {

using simulator::AtcCommand;
using simulator::CommandKind;

/// The commands checked in turn: a level change, a speed change, an offset (as flown).
const std::vector<AtcCommand> kCommands{{CommandKind::kClimb, 600.0},
                                        {CommandKind::kSlowDown, -10.0},
                                        {CommandKind::kOffsetRight, 9260.0}};

/// A scenario's traffic predicted from t = 0 on the shared grid, and its conflict's picture.
struct Encounter {
  explicit Encounter(simulator::Scenario s) : scenario(std::move(s)) {
    traffic = simulator::traffic_of(scenario, simulator::PerformanceTable::builtin());
    predictions = simulator::TrajectoryPredictor().predict_all(traffic, 0.0, {720.0, 5.0, true});
    const simulator::ScenarioConflict& c = scenario.conflict.value();
    picture.t_los_s = c.t_los_s;
    picture.window_end_s = c.t_los_s + 300.0;
    for (std::size_t i = 0; i < traffic.size(); ++i) {
      const std::string& id = traffic[i].id;
      const int m = id == c.a ? 0 : id == c.b ? 1 : -1;
      if (m < 0) {
        picture.neighbours.push_back(&predictions[i]);
      } else {
        picture.pair.at(static_cast<std::size_t>(m)) =
            PairAircraft{id, id, traffic[i], 0.0, &predictions[i]};
      }
    }
  }
  Encounter(const Encounter&) = delete;
  Encounter& operator=(const Encounter&) = delete;

  simulator::Scenario scenario;
  std::vector<simulator::TrafficAircraft> traffic;
  std::vector<simulator::Trajectory> predictions;
  ConflictPicture picture;
};

std::vector<std::unique_ptr<Encounter>> encounters() {
  std::vector<std::unique_ptr<Encounter>> out;
  for (const simulator::Scenario& s : simulator::read_scenarios(
           ATC_TEST_DATA_DIR "/designed_100.jsonl",
           [](std::string_view t) { return simulator::PerformanceTable::builtin().contains(t); }))
    out.push_back(std::make_unique<Encounter>(s));
  return out;
}

const std::vector<std::unique_ptr<Encounter>>& all() {
  static const std::vector<std::unique_ptr<Encounter>> e = encounters();
  return e;
}

simulator::PredictionSettings what_if_settings(const ConflictPicture& p) {
  return {p.window_end_s, 5.0, true};
}

// The what-if of aircraft A alone, at the service's verification tolerances.
void BM_WhatIf(benchmark::State& state) {
  all();  // read and predicted before timing
  simulator::TrajectoryPredictor predictor(simulator::kVerificationTolerances);
  double steps = 0.0, rhs = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const Encounter& e = *all()[i % all().size()];
    const AtcCommand& c = kCommands[(i / all().size()) % kCommands.size()];
    benchmark::DoNotOptimize(
        predictor.what_if(e.picture.pair[0].traffic, c, 0.0, what_if_settings(e.picture)));
    const simulator::IntegratorStats st = predictor.last_stats();
    steps += static_cast<double>(st.steps);
    rhs += static_cast<double>(st.rhs_evaluations);
    ++i;
  }
  // CVODE's work per what-if: independent of the machine's load.
  state.counters["steps"] = benchmark::Counter(steps, benchmark::Counter::kAvgIterations);
  state.counters["rhs"] = benchmark::Counter(rhs, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_WhatIf)->Unit(benchmark::kMicrosecond);

// The separation check of a what-if already flown, against B and the neighbours.
void BM_SeparationCheck(benchmark::State& state) {
  simulator::TrajectoryPredictor predictor;
  std::vector<simulator::Trajectory> what_ifs;  // the first command each aircraft A accepts
  std::vector<const ConflictPicture*> pictures;
  for (const auto& e : all()) {
    for (const AtcCommand& c : kCommands) {
      if (auto t =
              predictor.what_if(e->picture.pair[0].traffic, c, 0.0, what_if_settings(e->picture))) {
        what_ifs.push_back(std::move(*t));
        pictures.push_back(&e->picture);
        break;
      }
    }
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i % what_ifs.size();
    const ConflictPicture& p = *pictures[k];
    benchmark::DoNotOptimize(simulator::check_pair_separation(
        what_ifs[k], *p.pair[1].prediction, p.neighbours, p.t_s, p.window_end_s, {}));
    ++i;
  }
}
BENCHMARK(BM_SeparationCheck)->Unit(benchmark::kMicrosecond);

// One command verified as the service does it (ResolutionAdvisor::verify): the budget.
void BM_VerifyCommand(benchmark::State& state) {
  all();
  ResolutionAdvisor advisor(nullptr, AdviceSettings{});
  std::size_t i = 0;
  for (auto _ : state) {
    const Encounter& e = *all()[i % all().size()];
    const AtcCommand& c = kCommands[(i / all().size()) % kCommands.size()];
    benchmark::DoNotOptimize(advisor.verify(e.picture, policy::PairMember::kA, c));
    ++i;
  }
}
BENCHMARK(BM_VerifyCommand)->Unit(benchmark::kMicrosecond);

/// The commands apart (argument: the index in kByKind), both aircraft of each conflict.
const std::vector<AtcCommand> kByKind{{CommandKind::kClimb, 600.0},
                                      {CommandKind::kSlowDown, -10.0},
                                      {CommandKind::kOffsetRight, 9260.0},
                                      {CommandKind::kDirectTo, 0.0}};

void BM_VerifyCommandOfKind(benchmark::State& state) {
  all();
  const AtcCommand& c = kByKind.at(static_cast<std::size_t>(state.range(0)));
  state.SetLabel(std::string(simulator::to_string(c.kind)));
  ResolutionAdvisor advisor(nullptr, AdviceSettings{});
  std::size_t i = 0;
  for (auto _ : state) {
    const Encounter& e = *all()[(i / 2) % all().size()];
    const auto member = i % 2 == 0 ? policy::PairMember::kA : policy::PairMember::kB;
    benchmark::DoNotOptimize(advisor.verify(e.picture, member, c));
    ++i;
  }
}
BENCHMARK(BM_VerifyCommandOfKind)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace atc::service
