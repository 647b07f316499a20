// Seeded random streams: one generator per stream, passed explicitly; portable distributions.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <string>

namespace atc::simulator {

/// The generator of every random stream in the project (bit-identical on every platform).
using Rng = std::mt19937_64;

/// Uniform in [lo, hi), computed by us so that it is the same with every standard library.
inline double uniform(Rng& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

/// Uniform integer in [lo, hi] (inclusive), without the modulo bias that matters here.
inline std::int64_t uniform_int(Rng& rng, std::int64_t lo, std::int64_t hi) {
  const auto span = static_cast<std::uint64_t>(hi - lo) + 1u;
  return lo + static_cast<std::int64_t>(rng() % span);
}

/// Standard normal by Box-Muller (portable, unlike std::normal_distribution).
inline double normal(Rng& rng, double mean, double sigma) {
  double u1 = uniform(rng, 0.0, 1.0);
  while (u1 <= 0.0) u1 = uniform(rng, 0.0, 1.0);
  const double u2 = uniform(rng, 0.0, 1.0);
  return mean + sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.141592653589793 * u2);
}

/// Derives an independent stream's seed from a run seed and a stream name (SplitMix64 of the
/// seed mixed with a FNV-1a hash of the name): every stream of a run follows from one --seed.
inline std::uint64_t derive_seed(std::uint64_t seed, const char* stream) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char* c = stream; *c != '\0'; ++c)
    h = (h ^ static_cast<unsigned char>(*c)) * 1099511628211ull;
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ull * (h | 1u);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// The seed of one scenario's stream of a run: the same run seed, stream name and scenario id
/// give the same draws whichever scenarios are flown before it, so that a scenario flown alone
/// meets the same surveillance errors and performance errors as in its set.
inline std::uint64_t scenario_seed(std::uint64_t seed, const char* stream,
                                   const std::string& scenario_id) {
  return derive_seed(derive_seed(seed, stream), scenario_id.c_str());
}

}  // namespace atc::simulator
