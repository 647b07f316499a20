// Each action's outcome at a scenario's start: period 0 flown with the action's command, then the
// environment's own separation check to the window's end (ConflictEnvironment::step, nominal
// model). Labelled once per pool and kept in a file that names the pool by its digest and the
// decision process it was labelled under, so that every later run and ablation reuses it.
#pragma once

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atc/common/input_error.hpp"
#include "atc/trainer/conflict_environment.hpp"
#include "atc/trainer/scenario_pool.hpp"
#include "atc/trainer/training_config.hpp"

namespace atc::trainer {

/// A labels file that cannot be used: unreadable, malformed (file and line named), or made for
/// another pool or another decision process (both values named).
class StartLabelsError : public common::InputError {
 public:
  using common::InputError::InputError;
};

/// What one action given at the start does (its letter in the labels file).
enum class StartOutcome : char {
  kMasked = '-',    ///< not feasible at the start: never flown
  kResolves = 'r',  ///< success: the pair keeps separation to the window's end
  kLoss = 'l',      ///< failure: a loss of separation during the period
  kOpen = 'o',      ///< neither: a loss is still predicted and the episode goes on
};

/// One scenario's labels, one per action in the action table's order.
struct StartLabel {
  std::string scenario_id;
  std::vector<StartOutcome> outcomes;
  /// The period's reward (the environment's, scaled) of each action flown; 0 where masked. For a
  /// resolving action it is the episode's whole return.
  std::vector<double> rewards;

  /// How many actions resolve the conflict at the start.
  std::size_t resolving() const;
};

/// A pool's labels and what they were made under.
// nlohmann::json's destructor may allocate (it flattens nested values), hence the NOLINT.
struct StartLabels {               // NOLINT(bugprone-exception-escape)
  nlohmann::json pool;             ///< describe() of the pool labelled (its digest included)
  nlohmann::json environment;      ///< the configuration's "environment" and "reward" tables
  std::size_t actions = 0;         ///< the action table's size
  std::vector<StartLabel> labels;  ///< in the pool's order
};

/// What the labels say: {"scenarios", "resolvable" (scenarios with at least one resolving
/// action), "resolvable_share", "resolving_per_scenario" (the mean), "outcomes" (actions by
/// outcome letter)}.
nlohmann::json summarize(const StartLabels& labels);

/// The decision process a labelling depends on: to_json(config)'s "environment" and "reward".
nlohmann::json labelling_environment(const TrainingConfig& config);

/// Labels the start of `scenario` on `env` (reset to it; left at its start).
StartLabel label_start(ConflictEnvironment& env, const simulator::Scenario& scenario);

/// Progress of a labelling: scenarios done of total.
using LabelProgress = std::function<void(std::size_t done, std::size_t total)>;

/// Labels every scenario of `pool` under `config`'s decision process, on `threads` threads (each
/// with its own environment; 0: one per core). The labels do not depend on the thread count.
StartLabels label_start_states(const ScenarioPool& pool, const TrainingConfig& config,
                               unsigned threads = 0, const LabelProgress& progress = {});

/// Writes JSON Lines: a header {"start_labels": 1, "pool", "environment", "actions"}, then one
/// {"id", "outcomes" (one letter per action), "rewards"} per scenario.
/// @throws StartLabelsError when the file cannot be written.
void write_start_labels(const std::string& path, const StartLabels& labels);

/// Reads the labels of `pool` under `config` from `path`.
/// @throws StartLabelsError naming the file (and line): unreadable, not a labels file, a bad
/// line, or labels of another pool (digest) or decision process, or another scenario order.
StartLabels read_start_labels(const std::string& path, const ScenarioPool& pool,
                              const TrainingConfig& config);

}  // namespace atc::trainer
