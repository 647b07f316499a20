// atc-train's run: the configuration and the pool, training with checkpoints and progress, the
// model, the log, the curves and the plots.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "atc/trainer/scenario_pool.hpp"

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
  /// DQN from this model file's network instead of a fresh one.
  std::string warm_start;
  /// DQN with label targets at the scenarios' starts from this labels file.
  std::string label_targets;
  /// Supervised on start-state labels instead of DQN (supervised_run.cpp).
  std::string start_labels;
  long epochs = 30;
  double open_target = 0.0;
};

/// Trains as the options say and writes run.json (before training), checkpoints, model.bin,
/// train.csv and the curves into --out; returns 0. Throws common::InputError for bad input.
int run_training(const TrainOptions& o);

/// The training pool the options name: --scenarios FILE, else --generate N (default the paper's
/// 16,865) --seed S.
ScenarioPool training_pool(const TrainOptions& o);

/// Trains on o.start_labels (atc-label's file for the pool) as StartLabelLearner does and writes
/// run.json (before training), epochs.csv (epoch, loss, start_success) and model.bin into --out;
/// returns 0. Throws common::InputError for bad input (labels of another pool included).
int run_supervised(const TrainOptions& o);

}  // namespace atc::trainer::app
