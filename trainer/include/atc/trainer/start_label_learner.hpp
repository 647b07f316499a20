// Supervised learning on start-state labels: the Q-network regressed, at each scenario's start,
// on every feasible action's known value (a resolving or failing action's exact return, an open
// one's fixed stand-in), to find whether the network and its encoder can tell the resolving
// actions apart at all (the ceiling of the reproduction, trainer/README.md).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "atc/policy/policy.hpp"
#include "atc/simulator/scenario.hpp"
#include "atc/trainer/optimisation.hpp"
#include "atc/trainer/start_labels.hpp"
#include "atc/trainer/training_config.hpp"

namespace atc::trainer {

/// How the labels become targets, and how long to learn.
struct StartLabelSettings {
  long epochs = 30;
  /// The target of an action that neither resolves nor fails in period 0 (its return depends on
  /// what follows): between a failure's -1 and a success's 1 and more.
  double open_target = 0.0;
};

/// One scenario's start, encoded, with its targets.
struct StartSample {
  policy::EncodedState state;
  std::vector<bool> mask;
  std::vector<StartOutcome> outcomes;
  Eigen::VectorXf targets;  ///< per action; 0 where masked (never trained)
};

/// One epoch's figures.
struct StartEpoch {
  long epoch = 0;              ///< from 1
  double loss = 0.0;           ///< mean Huber loss over the feasible outputs of the epoch's samples
  double start_success = 0.0;  ///< share of the samples whose best feasible output resolves
};

/// The network's best feasible action (the first of equals; no command always feasible).
std::size_t best_feasible(const Eigen::VectorXf& q, const std::vector<bool>& mask);

/// The starts of `pool` encoded by the configuration's encoder, with `labels`' targets.
/// @throws StartLabelsError when a label's mask disagrees with the environment's (labels made
/// under another action table or simulator).
std::vector<StartSample> start_samples(const std::vector<simulator::Scenario>& pool,
                                       const StartLabels& labels, const TrainingConfig& config,
                                       const StartLabelSettings& settings);

/// The share of `samples` whose best feasible output by `network` resolves.
double start_success(const policy::QFunction& network, const std::vector<StartSample>& samples);

/// Trains a fresh network (the configuration's encoder and shape, Glorot-initialised from the
/// "network-init" stream of `seed`) on the samples: epochs in an order reshuffled each one
/// ("scenario-order" stream), batches of learner.batch_size, Huber loss over every feasible output,
/// per-tensor clipping and Adam at learner.learning_rate. Single-threaded: the same inputs give the
/// same network bit for bit.
class StartLabelLearner {
 public:
  StartLabelLearner(const TrainingConfig& config, std::uint64_t seed);

  void train(const std::vector<StartSample>& samples, const StartLabelSettings& settings,
             const std::function<void(const StartEpoch&)>& on_epoch = {});

  const policy::QFunction& network() const { return network_; }
  /// The network with the configuration's action table; `training` goes in the header.
  policy::Policy policy(nlohmann::json training) const;

 private:
  TrainingConfig config_;
  std::uint64_t seed_;
  policy::QFunction network_;
  Adam adam_;
};

}  // namespace atc::trainer
