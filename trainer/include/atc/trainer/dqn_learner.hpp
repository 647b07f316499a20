// The Deep Q-Network learner with Stable-Baselines 2's semantics (PAPER_NOTES, Learner): replay
// of sparse states, target network, epsilon-greedy over the feasible actions, Adam, Huber loss,
// per-tensor clipping, double Q; switches for vanilla, dueling, prioritised replay, n-step.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "atc/policy/policy.hpp"
#include "atc/simulator/random.hpp"
#include "atc/simulator/scenario.hpp"
#include "atc/trainer/conflict_environment.hpp"
#include "atc/trainer/optimisation.hpp"
#include "atc/trainer/replay_buffer.hpp"
#include "atc/trainer/start_labels.hpp"
#include "atc/trainer/training_config.hpp"

namespace atc::trainer {

/// One finished training episode (a line of train.csv).
struct EpisodeRecord {
  long step = 0;        ///< training steps done when the episode ended
  double reward = 0.0;  ///< episode reward R
  double max_q = 0.0;   ///< mean over its decisions of the largest feasible Q (online network)
  bool success = false;
  std::optional<double> loss;  ///< mean Huber loss of the updates made during it, if any
  double epsilon = 0.0;        ///< exploration rate at its last decision
  int periods = 0;
  std::string scenario;
};

/// The random streams of a run, each derived from the one --seed by name (derive_seed).
struct TrainingSeeds {
  std::uint64_t seed = 0;
  std::uint64_t network = 0;      ///< "network-init": Glorot initialisation
  std::uint64_t exploration = 0;  ///< "exploration": epsilon draws and random actions
  std::uint64_t replay = 0;       ///< "replay": batch draws
  std::uint64_t scenarios = 0;    ///< "scenario-order": the shuffles of the pool
  static TrainingSeeds from(std::uint64_t seed);
  nlohmann::json to_json() const;
};

/// Trains a policy on a pool of scenarios. Single-threaded by design (no Eigen or other threads):
/// with one generator per stream the same seed, configuration and pool give the same model bit
/// for bit on the same machine and build.
class DqnLearner {
 public:
  DqnLearner(const TrainingConfig& config, std::uint64_t seed);
  ~DqnLearner();

  struct Callbacks {
    std::function<void(const EpisodeRecord&)> on_episode;
    /// After each step; `step` counts from 1. Checkpoints and progress hook in here.
    std::function<void(long step, const DqnLearner&)> on_step;
  };
  /// Runs config.learner.steps environment steps over the pool: episodes take the pool's
  /// scenarios in an order reshuffled each pass (every scenario once per pass).
  /// @throws std::invalid_argument for an empty pool; EnvironmentError for a bad scenario.
  void train(const std::vector<simulator::Scenario>& pool, const Callbacks& callbacks);

  /// Starts from `network` instead of the Glorot initialisation (a warm start, e.g. from
  /// atc-train --start-labels): the online and the target network become it, Adam starts anew.
  /// Call before train(). @throws std::invalid_argument when its shape is not the
  /// configuration's (both named).
  void start_from(const policy::QFunction& network);
  /// Label targets (issue 17, part 3): at each scenario's start, every action whose start label
  /// resolves or fails is also regressed on its exact return, beside the TD target of the action
  /// taken. `labels` must be the pool's (train() checks the scenario ids), in the pool's order.
  /// Call before train().
  void use_start_labels(StartLabels labels);
  /// The online network with the configuration's action table; `training` goes in the header.
  policy::Policy policy(nlohmann::json training) const;
  const policy::QFunction& online() const { return online_; }
  double epsilon_at(long step) const;
  long steps_done() const { return steps_done_; }
  const TrainingSeeds& seeds() const { return seeds_; }
  /// Of the last 100 episodes: mean reward and success rate (0 with no episode).
  double recent_mean_reward() const;
  double recent_success_rate() const;

 private:
  struct Replay;
  double update(long step);  // one gradient step; returns the batch's mean Huber loss
  std::size_t act(const policy::EncodedState& state, const std::vector<bool>& mask, double epsilon,
                  double* max_q);
  void store(Transition t);

  TrainingConfig config_;
  TrainingSeeds seeds_;
  policy::ActionTable actions_;
  policy::StateEncoder encoder_;
  policy::QFunction online_, target_;
  Adam adam_;
  simulator::Rng exploration_rng_, replay_rng_, scenario_rng_;
  std::unique_ptr<Replay> replay_;
  policy::QFunction::Activations act_, act_next_, act_next_online_;
  policy::Gradients grads_;
  long steps_done_ = 0;
  std::vector<EpisodeRecord> recent_;
  std::optional<StartLabels> start_labels_;
};

}  // namespace atc::trainer
