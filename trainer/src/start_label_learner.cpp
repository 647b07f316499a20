// Supervised learning on start-state labels: targets, samples, epochs.
#include "atc/trainer/start_label_learner.hpp"

#include <numeric>
#include <string>
#include <utility>

#include "atc/simulator/random.hpp"
#include "atc/trainer/conflict_environment.hpp"

namespace atc::trainer {
namespace {

Adam::Settings adam_settings(const TrainingConfig& config) {
  Adam::Settings s = config.learner.adam;
  s.learning_rate = config.learner.learning_rate;
  return s;
}

policy::QFunction initialised(const TrainingConfig& config, std::uint64_t seed) {
  policy::QFunction net = network_of(config);
  simulator::Rng rng(simulator::derive_seed(seed, "network-init"));
  net.initialise(rng);
  return net;
}

}  // namespace

std::size_t best_feasible(const Eigen::VectorXf& q, const std::vector<bool>& mask) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < mask.size(); ++i)
    if (mask[i] && q[static_cast<Eigen::Index>(i)] > q[static_cast<Eigen::Index>(best)]) best = i;
  return best;
}

std::vector<StartSample> start_samples(const std::vector<simulator::Scenario>& pool,
                                       const StartLabels& labels, const TrainingConfig& config,
                                       const StartLabelSettings& settings) {
  if (labels.labels.size() != pool.size())
    throw StartLabelsError(std::to_string(labels.labels.size()) + " labels for " +
                           std::to_string(pool.size()) + " scenarios");
  ConflictEnvironment env(action_table_of(config), config.environment);
  const policy::StateEncoder encoder(config.encoder);
  std::vector<StartSample> samples;
  samples.reserve(pool.size());
  for (std::size_t i = 0; i < pool.size(); ++i) {
    const StartLabel& label = labels.labels[i];
    env.reset(pool[i]);
    StartSample s{encoder.encode(env.input()), env.mask(), label.outcomes,
                  Eigen::VectorXf::Zero(static_cast<Eigen::Index>(label.outcomes.size()))};
    if (s.mask.size() != label.outcomes.size())
      throw StartLabelsError("scenario " + label.scenario_id + ": " +
                             std::to_string(label.outcomes.size()) + " labels for " +
                             std::to_string(s.mask.size()) + " actions");
    for (std::size_t a = 0; a < s.mask.size(); ++a) {
      const StartOutcome o = label.outcomes[a];
      if ((o == StartOutcome::kMasked) == s.mask[a])
        throw StartLabelsError(
            "scenario " + label.scenario_id + ": action " + std::to_string(a) +
            (s.mask[a] ? " is feasible but labelled masked" : " is masked but labelled flown"));
      const double y = o == StartOutcome::kOpen ? settings.open_target : label.rewards[a];
      s.targets[static_cast<Eigen::Index>(a)] = static_cast<float>(y);
    }
    samples.push_back(std::move(s));
  }
  return samples;
}

double start_success(const policy::QFunction& network, const std::vector<StartSample>& samples) {
  if (samples.empty()) return 0.0;
  policy::QFunction::Activations act;
  std::size_t resolved = 0;
  for (const StartSample& s : samples) {
    network.forward(s.state, act);
    if (s.outcomes[best_feasible(act.q, s.mask)] == StartOutcome::kResolves) ++resolved;
  }
  return static_cast<double>(resolved) / static_cast<double>(samples.size());
}

StartLabelLearner::StartLabelLearner(const TrainingConfig& config, std::uint64_t seed)
    : config_(config),
      seed_(seed),
      network_(initialised(config, seed)),
      adam_(std::as_const(network_).layers(), adam_settings(config)) {}

void StartLabelLearner::train(const std::vector<StartSample>& samples,
                              const StartLabelSettings& settings,
                              const std::function<void(const StartEpoch&)>& on_epoch) {
  if (samples.empty()) throw std::invalid_argument("supervised training needs samples");
  const LearnerSettings& l = config_.learner;
  simulator::Rng order_rng(simulator::derive_seed(seed_, "scenario-order"));
  std::vector<std::size_t> order(samples.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto batch = static_cast<std::size_t>(l.batch_size);
  policy::QFunction::Activations act;
  Eigen::VectorXf dloss_dq;
  for (long epoch = 1; epoch <= settings.epochs; ++epoch) {
    for (std::size_t i = order.size() - 1; i > 0; --i)
      std::swap(order[i], order[static_cast<std::size_t>(
                              simulator::uniform_int(order_rng, 0, static_cast<std::int64_t>(i)))]);
    double loss = 0.0;
    std::size_t terms = 0;
    for (std::size_t first = 0; first < order.size(); first += batch) {
      const std::size_t end = std::min(first + batch, order.size());
      policy::Gradients grads = network_.zero_gradients();
      for (std::size_t k = first; k < end; ++k) {
        const StartSample& s = samples[order[k]];
        network_.forward(s.state, act);
        dloss_dq = Eigen::VectorXf::Zero(act.q.size());
        for (std::size_t a = 0; a < s.mask.size(); ++a) {
          if (!s.mask[a]) continue;
          const auto i = static_cast<Eigen::Index>(a);
          const auto error = static_cast<double>(act.q[i] - s.targets[i]);
          loss += huber(error, l.huber_delta);
          ++terms;
          dloss_dq[i] = static_cast<float>(huber_derivative(error, l.huber_delta) /
                                           static_cast<double>(end - first));
        }
        network_.backward(s.state, act, dloss_dq, grads);
      }
      clip_each_tensor(grads, l.grad_norm_clipping);
      adam_.step(network_.layers(), grads);
    }
    if (on_epoch)
      on_epoch({epoch, terms == 0 ? 0.0 : loss / static_cast<double>(terms),
                start_success(network_, samples)});
  }
}

policy::Policy StartLabelLearner::policy(nlohmann::json training) const {
  return policy::Policy(action_table_of(config_), network_, std::move(training));
}

}  // namespace atc::trainer
