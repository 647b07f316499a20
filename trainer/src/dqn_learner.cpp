// The DQN learner: Stable-Baselines 2's DQN.learn() loop on the conflict environment.
#include "atc/trainer/dqn_learner.hpp"

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "atc/trainer/prioritized_replay.hpp"

namespace atc::trainer {

namespace {

constexpr std::size_t kRecentEpisodes = 100;

/// Start labels must be the pool's, scenario by scenario.
void check_labels_match(const StartLabels& labels, const std::vector<simulator::Scenario>& pool) {
  if (labels.labels.size() != pool.size())
    throw std::invalid_argument(std::to_string(labels.labels.size()) + " start labels for " +
                                std::to_string(pool.size()) + " scenarios");
  for (std::size_t i = 0; i < pool.size(); ++i)
    if (labels.labels[i].scenario_id != pool[i].id)
      throw std::invalid_argument("start label " + std::to_string(i) + " is scenario " +
                                  labels.labels[i].scenario_id + "'s, the pool's is " + pool[i].id);
}

/// Each action's return as its start label knows it: a resolving or failing action's exact
/// return, NaN for the others (open, masked).
std::vector<float> known_returns(const StartLabel& label) {
  std::vector<float> out(label.outcomes.size(), std::numeric_limits<float>::quiet_NaN());
  for (std::size_t k = 0; k < out.size(); ++k)
    if (label.outcomes[k] == StartOutcome::kResolves || label.outcomes[k] == StartOutcome::kLoss)
      out[k] = static_cast<float>(label.rewards[k]);
  return out;
}

/// The feasible action with the largest value (the first of equals).
std::size_t masked_argmax(const Eigen::VectorXf& q, const std::vector<bool>& mask) {
  std::size_t best = 0;  // no command: always feasible
  for (std::size_t i = 1; i < mask.size(); ++i)
    if (mask[i] && q[static_cast<Eigen::Index>(i)] > q[static_cast<Eigen::Index>(best)]) best = i;
  return best;
}

}  // namespace

TrainingSeeds TrainingSeeds::from(std::uint64_t seed) {
  TrainingSeeds s;
  s.seed = seed;
  s.network = simulator::derive_seed(seed, "network-init");
  s.exploration = simulator::derive_seed(seed, "exploration");
  s.replay = simulator::derive_seed(seed, "replay");
  s.scenarios = simulator::derive_seed(seed, "scenario-order");
  return s;
}

nlohmann::json TrainingSeeds::to_json() const {
  return {{"seed", seed},
          {"network-init", network},
          {"exploration", exploration},
          {"replay", replay},
          {"scenario-order", scenarios}};
}

/// Uniform or prioritised replay behind one face.
struct DqnLearner::Replay {
  std::optional<ReplayBuffer> uniform;
  std::optional<PrioritizedReplay> prioritized;
  std::size_t size() const { return uniform ? uniform->size() : prioritized->size(); }
  const Transition& at(std::size_t i) const { return uniform ? (*uniform)[i] : (*prioritized)[i]; }
};

DqnLearner::DqnLearner(const TrainingConfig& config, std::uint64_t seed)
    : config_(config),
      seeds_(TrainingSeeds::from(seed)),
      actions_(action_table_of(config)),
      encoder_(config.encoder),
      online_(network_of(config)),
      target_(online_),
      adam_(std::as_const(online_).layers(), config.learner.adam),
      exploration_rng_(seeds_.exploration),
      replay_rng_(seeds_.replay),
      scenario_rng_(seeds_.scenarios),
      replay_(std::make_unique<Replay>()),
      grads_(online_.zero_gradients()) {
  simulator::Rng init_rng(seeds_.network);
  online_.initialise(init_rng);
  target_ = online_;  // as OpenAI Baselines: the target starts as a copy of the online network
  const auto capacity = static_cast<std::size_t>(config.learner.buffer_size);
  if (config.learner.prioritized_replay.enabled)
    replay_->prioritized.emplace(capacity, config.learner.prioritized_replay.alpha);
  else
    replay_->uniform.emplace(capacity);
}

DqnLearner::~DqnLearner() = default;

double DqnLearner::epsilon_at(long step) const {
  const LearnerSettings& l = config_.learner;
  const auto schedule =
      static_cast<long>(l.exploration_fraction * static_cast<double>(l.steps));  // SB2: int()
  const double fraction =
      schedule <= 0 ? 1.0
                    : std::min(static_cast<double>(step) / static_cast<double>(schedule), 1.0);
  return l.exploration_initial_eps +
         fraction * (l.exploration_final_eps - l.exploration_initial_eps);
}

std::size_t DqnLearner::act(const policy::EncodedState& state, const std::vector<bool>& mask,
                            double epsilon, double* max_q) {
  online_.forward(state, act_);
  const std::size_t greedy = masked_argmax(act_.q, mask);
  *max_q = act_.q[static_cast<Eigen::Index>(greedy)];
  // SB2 draws the choice every step; random actions are drawn among the feasible ones only
  // (SB2 would draw among all, but an infeasible command cannot be flown).
  if (simulator::uniform(exploration_rng_, 0.0, 1.0) >= epsilon) return greedy;
  const auto feasible = static_cast<std::int64_t>(std::count(mask.begin(), mask.end(), true));
  std::int64_t pick = simulator::uniform_int(exploration_rng_, 0, feasible - 1);
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i] && pick-- == 0) return i;
  return greedy;
}

void DqnLearner::store(Transition t) {
  if (replay_->uniform)
    replay_->uniform->push(std::move(t));
  else
    replay_->prioritized->push(std::move(t));
}

double DqnLearner::update(long step) {
  const LearnerSettings& l = config_.learner;
  const auto batch = static_cast<std::size_t>(l.batch_size);
  std::vector<std::size_t> slots;
  std::vector<double> weights(batch, 1.0);
  if (replay_->uniform) {
    slots = replay_->uniform->sample(batch, replay_rng_);
  } else {
    // SB2: beta rises linearly from beta0 to 1 over the whole run.
    const double progress = std::min(static_cast<double>(step) / static_cast<double>(l.steps), 1.0);
    const double beta = l.prioritized_replay.beta0 + progress * (1.0 - l.prioritized_replay.beta0);
    slots = replay_->prioritized->sample(batch, beta, replay_rng_, &weights);
  }
  grads_ = online_.zero_gradients();
  std::vector<double> priorities(batch);
  double loss = 0.0;
  Eigen::VectorXf dloss_dq = Eigen::VectorXf::Zero(static_cast<Eigen::Index>(actions_.size()));
  for (std::size_t j = 0; j < batch; ++j) {
    const Transition& t = replay_->at(slots[j]);
    double y = t.reward;
    if (!t.done) {
      target_.forward(t.next_state, act_next_);
      std::size_t best;
      if (l.double_q) {
        online_.forward(t.next_state, act_next_online_);
        best = masked_argmax(act_next_online_.q, t.next_mask);
      } else {
        best = masked_argmax(act_next_.q, t.next_mask);
      }
      y += std::pow(l.gamma, t.horizon) *
           static_cast<double>(act_next_.q[static_cast<Eigen::Index>(best)]);
    }
    online_.forward(t.state, act_);
    const auto a = static_cast<Eigen::Index>(t.action);
    const double td = static_cast<double>(act_.q[a]) - y;
    loss += weights[j] * huber(td, l.huber_delta);
    dloss_dq.setZero();
    dloss_dq[a] = static_cast<float>(weights[j] * huber_derivative(td, l.huber_delta) /
                                     static_cast<double>(batch));  // mean over the batch
    for (std::size_t k = 0; k < t.known_returns.size(); ++k) {
      const auto i = static_cast<Eigen::Index>(k);
      if (i == a || std::isnan(t.known_returns[k])) continue;
      const auto error = static_cast<double>(act_.q[i] - t.known_returns[k]);
      loss += weights[j] * huber(error, l.huber_delta);
      dloss_dq[i] = static_cast<float>(weights[j] * huber_derivative(error, l.huber_delta) /
                                       static_cast<double>(batch));
    }
    online_.backward(t.state, act_, dloss_dq, grads_);
    priorities[j] = std::abs(td) + l.prioritized_replay.epsilon;
  }
  clip_each_tensor(grads_, l.grad_norm_clipping);
  adam_.step(online_.layers(), grads_);
  if (replay_->prioritized) replay_->prioritized->update(slots, priorities);
  return loss / static_cast<double>(batch);
}

void DqnLearner::train(const std::vector<simulator::Scenario>& pool, const Callbacks& callbacks) {
  if (pool.empty()) throw std::invalid_argument("training needs at least one scenario");
  const LearnerSettings& l = config_.learner;
  if (start_labels_) check_labels_match(*start_labels_, pool);
  ConflictEnvironment env(actions_, config_.environment);
  std::vector<std::size_t> order(pool.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::size_t next = order.size();
  std::size_t scenario_index = 0;  // in the pool, of the episode flown
  const auto next_scenario = [&]() -> const simulator::Scenario& {
    if (next == order.size()) {  // a new pass: Fisher-Yates with the scenario stream
      for (std::size_t i = order.size() - 1; i > 0; --i)
        std::swap(order[i], order[static_cast<std::size_t>(simulator::uniform_int(
                                scenario_rng_, 0, static_cast<std::int64_t>(i)))]);
      next = 0;
    }
    scenario_index = order[next++];
    return pool[scenario_index];
  };

  struct Pending {
    policy::EncodedState state;
    std::size_t action;
    double reward;
    std::vector<float> known_returns;
  };
  const auto known_returns_at_start = [&]() -> std::vector<float> {
    if (!start_labels_ || env.period() != 0) return {};
    return known_returns(start_labels_->labels[scenario_index]);
  };
  std::vector<Pending> pending;  // the last n steps of this episode (n-step returns)
  const auto n = static_cast<std::size_t>(l.n_step);
  policy::EncodedState state, next_state;  // the environment's, encoded once per step
  const auto transition_from = [&](std::size_t first, bool done) {
    double reward = 0.0, discount = 1.0;
    for (std::size_t k = first; k < pending.size(); ++k) {
      reward += discount * pending[k].reward;
      discount *= l.gamma;
    }
    return Transition{pending[first].state,
                      pending[first].action,
                      reward,
                      next_state,
                      env.mask(),
                      done,
                      static_cast<int>(pending.size() - first),
                      pending[first].known_returns};
  };

  env.reset(next_scenario());
  state = encoder_.encode(env.input());
  EpisodeRecord episode;
  double q_sum = 0.0, loss_sum = 0.0;
  int losses = 0;
  for (long step = 1; step <= l.steps; ++step) {
    const double epsilon = epsilon_at(step - 1);
    double max_q = 0.0;
    const std::size_t action = act(state, env.mask(), epsilon, &max_q);
    pending.push_back({state, action, 0.0, known_returns_at_start()});
    const StepResult r = env.step(action);
    next_state = encoder_.encode(env.input());
    pending.back().reward = r.reward;
    steps_done_ = step;
    q_sum += max_q;
    episode.epsilon = epsilon;
    if (r.done) {
      for (std::size_t k = 0; k < pending.size(); ++k) store(transition_from(k, true));
      pending.clear();
    } else if (pending.size() == n) {
      store(transition_from(0, false));
      pending.erase(pending.begin());
    }

    // SB2: learn once the buffer holds a batch and learning_starts steps have passed.
    const bool can_sample = replay_->size() >= static_cast<std::size_t>(l.batch_size);
    if (can_sample && step > l.learning_starts && step % l.train_freq == 0) {
      loss_sum += update(step);
      ++losses;
    }
    if (can_sample && step > l.learning_starts && step % l.target_update_interval == 0)
      target_ = online_;

    if (r.done) {
      episode.step = step;
      episode.reward = env.episode_reward();
      episode.periods = env.period();
      episode.max_q = q_sum / env.period();
      episode.success = env.outcome() == PeriodOutcome::kSuccess;
      episode.loss = losses > 0 ? std::optional<double>(loss_sum / losses) : std::nullopt;
      episode.scenario = env.scenario().id;
      if (recent_.size() == kRecentEpisodes) recent_.erase(recent_.begin());
      recent_.push_back(episode);
      if (callbacks.on_episode) callbacks.on_episode(episode);
      episode = EpisodeRecord{};
      q_sum = loss_sum = 0.0;
      losses = 0;
      env.reset(next_scenario());
      next_state = encoder_.encode(env.input());
    }
    state = std::move(next_state);
    if (callbacks.on_step) callbacks.on_step(step, *this);
  }
}

void DqnLearner::start_from(const policy::QFunction& network) {
  const policy::QFunction want = network_of(config_);
  if (!network.same_shape(want))
    throw std::invalid_argument("the warm start's network is " + network.describe() +
                                ", the configuration's " + want.describe());
  online_ = network;
  target_ = network;
  adam_ = Adam(std::as_const(online_).layers(), config_.learner.adam);
}

void DqnLearner::use_start_labels(StartLabels labels) {
  if (labels.actions != actions_.size())
    throw std::invalid_argument("the start labels are for " + std::to_string(labels.actions) +
                                " actions, the action table has " +
                                std::to_string(actions_.size()));
  start_labels_ = std::move(labels);
}

policy::Policy DqnLearner::policy(nlohmann::json training) const {
  return atc::policy::Policy(actions_, online_, std::move(training));
}

double DqnLearner::recent_mean_reward() const {
  if (recent_.empty()) return 0.0;
  double sum = 0.0;
  for (const EpisodeRecord& e : recent_) sum += e.reward;
  return sum / static_cast<double>(recent_.size());
}

double DqnLearner::recent_success_rate() const {
  if (recent_.empty()) return 0.0;
  const auto solved = std::count_if(recent_.begin(), recent_.end(),
                                    [](const EpisodeRecord& e) { return e.success; });
  return static_cast<double>(solved) / static_cast<double>(recent_.size());
}

}  // namespace atc::trainer
