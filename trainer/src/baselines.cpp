// The deciders of atc-eval: the model, no command, random, a controller's rules, a search.
#include "atc/trainer/baselines.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "atc/policy/resolution_search.hpp"
#include "atc/trainer/reward.hpp"

namespace atc::trainer {

using simulator::CommandKind;

const std::vector<double>& Decider::decision_us() const {
  static const std::vector<double> kNone;
  return kNone;
}

ModelDecider::ModelDecider(const policy::Policy& policy, std::size_t verify_top,
                           Verification verification, double search_checks_per_s)
    : policy_(&policy),
      verify_top_(verify_top),
      verification_(verification),
      search_(verify_top > 0
                  ? std::make_unique<SearchDecider>(policy.actions(), search_checks_per_s)
                  : nullptr) {}

ModelDecider::~ModelDecider() = default;

std::size_t ModelDecider::decide(ConflictEnvironment& env) {
  const auto t0 = std::chrono::steady_clock::now();
  const policy::EncodedState state = policy_->encoder().encode(env.input());
  const std::vector<policy::RankedAction> ranked = policy_->rank(state, env.mask(), scratch_);
  const auto t1 = std::chrono::steady_clock::now();
  decision_us_.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  if (ranked.empty()) return 0;
  if (verify_top_ == 0) return ranked.front().index;
  const auto first_verified = [&](Verification v) -> std::optional<std::size_t> {
    for (std::size_t r = 0; r < ranked.size(); ++r) {
      const auto started = std::chrono::steady_clock::now();
      const bool separated = env.verdict_if(ranked[r].index, v).separated;
      verification_us_.push_back(
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started)
              .count());
      if (!separated) continue;
      if (r >= verify_top_) ++beyond_top_;
      return ranked[r].index;
    }
    return std::nullopt;
  };
  std::optional<std::size_t> chosen = first_verified(verification_);
  if (chosen && *chosen == ranked.front().index) ++first_ranked_;
  if (!chosen && verification_ != Verification::kNominal) {
    chosen = first_verified(Verification::kNominal);
    if (chosen) ++nominal_only_;
  }
  if (chosen) return *chosen;
  // Under uncertainty the search would fly the true, perturbed aircraft (SearchDecider): not
  // what a controller knows.
  const std::optional<std::size_t> planned =
      env.uncertain() ? std::nullopt : search_->first_action_of_a_plan(env);
  if (planned) {
    ++found_by_search_;
    return *planned;
  }
  ++none_verified_;
  return 0;  // nothing verifies: no command this period, never an unverified one
}

NoopDecider::NoopDecider(policy::ActionTable actions) : actions_(std::move(actions)) {}

std::size_t NoopDecider::decide(ConflictEnvironment& /*env*/) { return 0; }

RandomDecider::RandomDecider(policy::ActionTable actions, std::uint64_t seed)
    : actions_(std::move(actions)), rng_(simulator::derive_seed(seed, "random-policy")) {}

std::size_t RandomDecider::decide(ConflictEnvironment& env) {
  std::vector<std::size_t> feasible;
  const std::vector<bool>& mask = env.mask();
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) feasible.push_back(i);
  if (feasible.empty()) return 0;
  const auto k = simulator::uniform_int(rng_, 0, static_cast<std::int64_t>(feasible.size()) - 1);
  return feasible[static_cast<std::size_t>(k)];
}

RulesDecider::RulesDecider(policy::ActionTable actions)
    : actions_(std::move(actions)), preference_(actions_.controller_order()) {}

std::size_t RulesDecider::decide(ConflictEnvironment& env) {
  const std::vector<bool>& mask = env.mask();
  for (const std::size_t i : preference_)
    if (i < mask.size() && mask[i] && env.verdict_if(i).separated) return i;
  return 0;
}

SearchDecider::SearchDecider(policy::ActionTable actions, double checks_per_s)
    : actions_(std::move(actions)), checks_per_s_(checks_per_s) {}

std::size_t SearchDecider::decide(ConflictEnvironment& env) {
  if (env.period() == 0) {
    const auto known = nominal_plans_.find(env.scenario().id);
    if (env.uncertain() && known != nominal_plans_.end()) {
      plan_ = known->second;
    } else {
      search(env);
      if (!env.uncertain()) nominal_plans_[env.scenario().id] = plan_;
    }
  }
  const auto k = static_cast<std::size_t>(env.period());
  if (k >= plan_.size()) return 0;
  const std::size_t a = plan_[k];
  return a < env.mask().size() && env.mask()[a] ? a : 0;
}

std::optional<std::size_t> SearchDecider::first_action_of_a_plan(ConflictEnvironment& env) {
  search(env);
  if (!succeeded_) return std::nullopt;
  return plan_.empty() ? 0 : plan_.front();
}

std::vector<std::size_t> SearchDecider::choices(const ConflictEnvironment& env) const {
  const std::vector<bool>& mask = env.mask();
  std::vector<std::pair<double, std::size_t>> scored;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    const policy::PolicyAction a = actions_.action(i);
    if (a.command.kind == CommandKind::kNone) continue;
    scored.emplace_back(period_points(env.settings().reward, a.command, std::nullopt,
                                      PeriodOutcome::kSuccess, env.period() + 1),
                        i);
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& x, const auto& y) { return x.first > y.first; });
  std::vector<std::size_t> out;
  out.reserve(scored.size());
  for (const auto& s : scored) out.push_back(s.second);
  return out;
}

bool SearchDecider::fly(ConflictEnvironment& env, const std::vector<std::size_t>& outputs) {
  ++checks_;
  for (std::size_t k = 0; !env.done(); ++k) {
    const std::size_t a = k < outputs.size() ? outputs[k] : 0;
    if (a >= env.mask().size() || !env.mask()[a]) return false;  // not feasible then
    env.step(a);
  }
  const bool success = env.outcome() == PeriodOutcome::kSuccess;
  // The plan kept: the first that succeeds; until one does, the best reward so far.
  if (!have_best_ || (success && !succeeded_) ||
      (!succeeded_ && env.episode_reward() > best_reward_)) {
    have_best_ = true;
    succeeded_ = success;
    best_reward_ = env.episode_reward();
    plan_ = outputs;
  }
  return success;
}

void SearchDecider::search(ConflictEnvironment& env) {
  plan_.clear();
  have_best_ = false;
  succeeded_ = false;
  best_reward_ = 0.0;
  checks_ = 0;
  const std::shared_ptr<const ConflictEnvironment::Snapshot> root = env.snapshot();
  const bool alone = fly(env, {});
  env.restore(*root);
  if (alone) return;
  policy::SearchSpace space;
  for (const std::size_t i : choices(env))
    space.pair_moves.push_back({actions_.action(i).member == policy::PairMember::kA ? 0U : 1U, i});
  policy::ResolutionSearch plans(space, 1);
  const auto check = [&](const policy::SearchPlan& p) {
    std::vector<std::size_t> outputs{p.first.option};
    if (p.second) outputs.push_back(p.second->option);
    const bool success = fly(env, outputs);
    env.restore(*root);
    return success;
  };
  const std::size_t budget = policy::search_budget(env.first_loss_s() - env.time_s(), checks_per_s_,
                                                   space.pair_moves.size());
  if (!plans.run(check, budget)) ++budget_hits_;
}

}  // namespace atc::trainer
