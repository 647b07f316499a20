// atc-train's run: the configuration and the pool, training with checkpoints and progress, the
// model, the log, the curves and the plots.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace atc::trainer::app {

/// The command line's choices (atc-train --help).
struct TrainOptions {
  std::string config;
  std::string scenarios;
  std::optional<std::size_t> generate;
  std::uint64_t seed = 0;
  std::optional<long> steps;
  std::string out;
  std::vector<long> checkpoints;
  bool no_plots = false;
};

/// Trains as the options say and writes run.json (before training), checkpoints, model.bin,
/// train.csv and the curves into --out; returns 0. Throws common::InputError for bad input.
int run_training(const TrainOptions& o);

}  // namespace atc::trainer::app
