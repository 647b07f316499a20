// The training configuration: the reference profile (the defaults below; its commented file is
// trainer/profiles/reference.toml) overlaid by an optional TOML file, checked key by key, and its
// hash.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "atc/common/config_keys.hpp"
#include "atc/policy/action_table.hpp"
#include "atc/policy/q_function.hpp"
#include "atc/trainer/environment_settings.hpp"
#include "atc/trainer/optimisation.hpp"

namespace atc::trainer {

/// A configuration file that cannot be used: names the file, the line and the key.
using TrainingConfigError = common::ConfigError;

/// Stable-Baselines 2's prioritised replay (Schaul et al.): priorities |TD error| + epsilon
/// raised to alpha, importance weights with an exponent rising linearly from beta0 to 1.
struct PrioritizedReplaySettings {
  bool enabled = false;
  double alpha = 0.6;
  double beta0 = 0.4;
  double epsilon = 1e-6;
};

/// The learner (PAPER_NOTES, Learner; names as in Stable-Baselines 2's DQN).
struct LearnerSettings {
  long steps = 30000;
  double learning_rate = 5e-4;
  long buffer_size = 50000;
  long batch_size = 16;
  double gamma = 0.99;
  long learning_starts = 1000;
  long train_freq = 1;
  long target_update_interval = 500;
  double exploration_fraction = 0.1;
  double exploration_initial_eps = 1.0;
  double exploration_final_eps = 0.02;
  double grad_norm_clipping = 10.0;
  double huber_delta = 1.0;
  Adam::Settings adam;  ///< learning_rate is copied from above
  bool double_q = true;
  long n_step = 1;
  std::vector<long> checkpoints{1000, 5000, 10000, 20000, 30000};
  PrioritizedReplaySettings prioritized_replay;
};

/// Everything a training run depends on besides its seed and its scenarios.
struct TrainingConfig {
  LearnerSettings learner;
  policy::EncoderKind encoder = policy::EncoderKind::kGrid;
  long hidden1 = 64, hidden2 = 64;
  long set_hidden1 = 64, set_hidden2 = 64;  ///< relative encoder: the element network's
  bool dueling = false;
  EnvironmentSettings environment;
  std::string action_table = "paper";
};

/// The reference profile: TrainingConfig's defaults.
TrainingConfig reference_config();
/// The reference profile as its commented TOML file (trainer/profiles/reference.toml).
std::string default_training_file();
/// The reference profile overlaid by the TOML file at `path` (only the keys it sets change).
/// @throws TrainingConfigError naming the file, line and key: unreadable or malformed file,
/// unknown key, wrong type, a value out of range, or a rule between keys broken.
TrainingConfig read_training_config(const std::string& path);
/// The same from text; `source` names it in errors.
TrainingConfig parse_training_config(std::string_view toml_text, const std::string& source,
                                     const TrainingConfig& base);

/// The resolved configuration as JSON (the keys of the TOML file, tables as objects).
nlohmann::json to_json(const TrainingConfig& config);
/// SHA-256 (hex) of to_json(config).dump(): equal configurations, equal hashes.
std::string config_hash(const TrainingConfig& config);

/// The action table the configuration names ("paper").
policy::ActionTable action_table_of(const TrainingConfig& config);
/// A network (all zeros) of the configuration's encoder and shape, for that table.
policy::QFunction network_of(const TrainingConfig& config);

}  // namespace atc::trainer
