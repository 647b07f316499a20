// Decision time of the policy: grid encoding and the Q-network's forward pass (30 aircraft).
#include <benchmark/benchmark.h>

#include "atc/policy/q_network.hpp"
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

}  // namespace
}  // namespace atc::policy
