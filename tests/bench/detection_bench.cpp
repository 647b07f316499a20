// Benchmarks of conflict detection: state-based and trajectory-based sets, the any-loss check.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "atc/simulator/conflict_detection.hpp"
#include "atc/simulator/random.hpp"
#include "atc/simulator/state_detection.hpp"
#include "atc/simulator/units.hpp"

namespace atc::simulator {
namespace {

constexpr double kPi = 3.141592653589793;

/// n aircraft at random positions in a box_m x box_m square around (30 N, 110 E), FL200-FL400,
/// 200-250 m/s, random tracks, level.
std::vector<StateVector> random_states(std::size_t n, double box_m, std::uint64_t seed) {
  Rng rng(seed);
  const LocalFrame frame({30.0, 110.0});
  std::vector<StateVector> states;
  states.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    double h = 0.0;
    const LatLon p = frame.to_geodetic(
        {uniform(rng, -box_m / 2, box_m / 2), uniform(rng, -box_m / 2, box_m / 2), 0.0}, &h);
    states.push_back({0.0, p, uniform(rng, fl_to_m(200), fl_to_m(400)), 0.0,
                      uniform(rng, 200.0, 250.0), uniform(rng, 0.0, 360.0), 0.0});
  }
  return states;
}

/// The straight-line trajectories of random_states over 0..600 s at 5 s (121 samples); a share
/// of them climbing or descending, to sweep levels as predictions do.
std::vector<Trajectory> random_trajectories(std::size_t n, double box_m, double alt_band_m,
                                            std::uint64_t seed) {
  Rng rng(seed);
  const LocalFrame frame({30.0, 110.0});
  std::vector<Trajectory> traffic;
  traffic.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double e0 = uniform(rng, -box_m / 2, box_m / 2), n0 = uniform(rng, -box_m / 2, box_m / 2);
    const double alt0 = uniform(rng, fl_to_m(300) - alt_band_m / 2, fl_to_m(300) + alt_band_m / 2);
    const double gs = uniform(rng, 200.0, 250.0), trk = uniform(rng, 0.0, 2 * kPi);
    const double vs = uniform(rng, 0.0, 1.0) < 0.2 ? uniform(rng, -10.0, 10.0) : 0.0;
    Trajectory t{"T" + std::to_string(i), 0.0, 0.0, 5.0, {}};
    t.samples.reserve(121);
    for (int k = 0; k <= 120; ++k) {
      const double ts = 5.0 * k;
      double h = 0.0;
      const LatLon p =
          frame.to_geodetic({e0 + gs * std::sin(trk) * ts, n0 + gs * std::cos(trk) * ts, 0.0}, &h);
      t.samples.push_back(make_sample(ts, p, alt0 + vs * ts, gs, rad_to_deg(trk), vs));
    }
    traffic.push_back(std::move(t));
  }
  return traffic;
}

void BM_StateDetection(benchmark::State& bm) {
  const std::vector<StateVector> states =
      random_states(static_cast<std::size_t>(bm.range(0)), 1.5e6, 1);
  std::size_t conflicts = 0;
  for (auto _ : bm) {
    const std::vector<PairConflict> found = detect_state_conflicts(states, 0.0, kStateHorizonS);
    conflicts = found.size();
    benchmark::DoNotOptimize(found.data());
  }
  bm.counters["conflicts"] = static_cast<double>(conflicts);
}
BENCHMARK(BM_StateDetection)->Arg(1000)->Arg(5000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_StatePair(benchmark::State& bm) {
  const std::vector<StateVector> states = random_states(2, 20000, 2);
  for (auto _ : bm) {
    benchmark::DoNotOptimize(analyze_state_pair(states[0], states[1], 0.0));
  }
}
BENCHMARK(BM_StatePair);

const std::vector<Trajectory>& cached_trajectories(std::size_t n, double box_m, double band_m) {
  static std::map<std::string, std::vector<Trajectory>> cache;
  const std::string key =
      std::to_string(n) + "/" + std::to_string(box_m) + "/" + std::to_string(band_m);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, random_trajectories(n, box_m, band_m, 3)).first;
  return it->second;
}

void BM_TrajectoryDetection(benchmark::State& bm) {
  const std::vector<Trajectory>& traffic =
      cached_trajectories(static_cast<std::size_t>(bm.range(0)), 1.5e6, fl_to_m(200));
  std::size_t conflicts = 0;
  for (auto _ : bm) {
    const std::vector<PairConflict> found = detect_conflicts(traffic, 0.0, 600.0);
    conflicts = found.size();
    benchmark::DoNotOptimize(found.data());
  }
  bm.counters["conflicts"] = static_cast<double>(conflicts);
}
BENCHMARK(BM_TrajectoryDetection)->Arg(1000)->Arg(5000)->Unit(benchmark::kMillisecond);

void BM_TrajectoryPair(benchmark::State& bm) {
  const std::vector<Trajectory>& traffic = cached_trajectories(2, 20000, 600);
  for (auto _ : bm) {
    benchmark::DoNotOptimize(analyze_pair(traffic[0], traffic[1], 0.0, 600.0));
  }
}
BENCHMARK(BM_TrajectoryPair);

/// The trainer's and service's separation check: the pair against 28 neighbours in a
/// 200 km x 200 km x 6 km scenario, 600 s at 5 s. Arg: seed (different traffic).
void BM_AnyLossInvolvingPair(benchmark::State& bm) {
  const std::vector<Trajectory> traffic =
      random_trajectories(30, 200000, 6000, static_cast<std::uint64_t>(bm.range(0)));
  const std::size_t subjects[] = {0, 1};
  bool loss = false;
  for (auto _ : bm) {
    loss = any_loss_involving(traffic, subjects, 0.0, 600.0);
    benchmark::DoNotOptimize(loss);
  }
  bm.counters["loss"] = loss ? 1.0 : 0.0;
}
BENCHMARK(BM_AnyLossInvolvingPair)->DenseRange(1, 4)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace atc::simulator
