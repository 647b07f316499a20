// Decision time of the policy (30 aircraft): grid encoding and the Q-network's forward pass, and
// a whole ranking, as the service and atc-eval ask for it, with either encoder.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "atc/policy/policy.hpp"
#include "atc/simulator/scenario_generator.hpp"
#include "atc/simulator/scenario_traffic.hpp"

namespace atc::policy {
namespace {

// The 30 aircraft of generated scenario g7_000000 as the encoder sees them at its start.
std::vector<Observation> scenario_traffic() {
  simulator::ScenarioGeneratorConfig config;
  config.aircraft_min = config.aircraft_max = 30;
  simulator::ScenarioGenerator generator(7, config);
  const simulator::Scenario s = generator.generate(0);
  std::vector<Observation> out;
  for (const simulator::AircraftInit& a : s.aircraft) {
    out.push_back({a.position, a.alt_m, a.tas_mps, a.heading_deg, a.vs_mps, a.type});
  }
  return out;
}

const std::vector<Observation>& traffic() {
  static const std::vector<Observation> t = scenario_traffic();
  return t;
}

const QNetwork& network(bool dueling) {
  static const auto make = [](bool d) {
    QNetworkShape shape;
    shape.dueling = d;
    QNetwork net(shape);
    simulator::Rng rng(1);
    net.initialise(rng);
    return net;
  };
  static const QNetwork plain = make(false), duel = make(true);
  return dueling ? duel : plain;
}

void BM_Encode(benchmark::State& state) {
  const GridEncoder encoder;
  for (auto _ : state) benchmark::DoNotOptimize(encoder.encode(traffic(), 0, 1));
}
BENCHMARK(BM_Encode);

void BM_Forward(benchmark::State& state) {
  const SparseState s = GridEncoder().encode(traffic(), 0, 1);
  const QNetwork& net = network(state.range(0) != 0);
  QNetwork::Activations act;
  for (auto _ : state) {
    net.forward(s, act);
    benchmark::DoNotOptimize(act.q.data());
  }
  state.counters["nonzeros"] = static_cast<double>(s.index.size());
}
BENCHMARK(BM_Forward)->Arg(0)->Arg(1)->ArgName("dueling");

// One decision: encode the picture and evaluate the network (the budget: <= 20 us).
void BM_Decision(benchmark::State& state) {
  const GridEncoder encoder;
  const QNetwork& net = network(state.range(0) != 0);
  QNetwork::Activations act;
  for (auto _ : state) {
    net.forward(encoder.encode(traffic(), 0, 1), act);
    benchmark::DoNotOptimize(act.q.data());
  }
}
BENCHMARK(BM_Decision)->Arg(0)->Arg(1)->ArgName("dueling");

// The service's call: encode the input with the policy's encoder and rank the feasible actions
// (all 40 here), for the grid (0) and the relative encoder (1) at the reference sizes. With
// `cold`, 64 MB are written before each decision (untimed), as a prediction or a flight between
// two decisions evicts the network from the caches in the service and in atc-eval: the grid's
// first layer is 16 MB, of which a state touches 240 scattered rows.
void rank(benchmark::State& state, bool cold) {
  const bool relative = state.range(0) != 0;
  QFunction net =
      relative ? QFunction(SetQNetwork(SetQNetworkShape{})) : QFunction(QNetwork(QNetworkShape{}));
  simulator::Rng rng(1);
  net.initialise(rng);
  const Policy policy(ActionTable::paper(), std::move(net));
  const DecisionInput input{traffic(), {ReferenceIntent{9000.0, 60000.0, 20.0}, ReferenceIntent{}}};
  const std::vector<bool> mask(40, true);
  QFunction::Activations act;
  std::vector<std::uint8_t> evict(cold ? 64U << 20U : 0U);
  std::uint8_t round = 0;
  for (auto _ : state) {
    if (cold) {
      state.PauseTiming();
      std::fill(evict.begin(), evict.end(), ++round);
      benchmark::ClobberMemory();
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(policy.rank(policy.encoder().encode(input), mask, act));
  }
  if (relative) {
    const auto s = std::get<RelativeState>(policy.encoder().encode(input));
    state.counters["elements"] = static_cast<double>(s.views[0].count() + s.views[1].count());
  }
}
void BM_Rank(benchmark::State& state) { rank(state, false); }
void BM_RankCold(benchmark::State& state) { rank(state, true); }
BENCHMARK(BM_Rank)->Arg(0)->Arg(1)->ArgName("relative");
BENCHMARK(BM_RankCold)->Arg(0)->Arg(1)->ArgName("relative")->Iterations(2000);

}  // namespace
}  // namespace atc::policy
