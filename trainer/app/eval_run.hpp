// atc-eval's run: the policy or baseline chosen, the scenarios, the evaluation, the report.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "atc/trainer/baselines.hpp"
#include "pool_options.hpp"

namespace atc::trainer::app {

/// The command line's choices (atc-eval --help).
struct EvalOptions {
  std::string model;
  std::string policy;
  PoolOptions pool;
  bool json = false;
  bool noise = false;
  bool perturb = false;
  bool solvable = false;
  std::uint64_t seed_uncertainty = 0;
  std::uint64_t policy_seed = 1;
  double search_checks_per_s = SearchDecider::kChecksPerS;
  std::size_t verify_top = 0;
  bool verify_bounds = false;
  std::string out;
};

/// Loads the model (or makes the baseline) and the scenarios, refuses test scenarios the model
/// was trained on, evaluates, writes --out, prints the report (one JSON line with --json, else a
/// summary) and returns 0. Throws common::UsageError or common::InputError for bad options or
/// input.
int run_eval(const EvalOptions& o);

}  // namespace atc::trainer::app
