// The deciders atc-eval compares: the trained policy and the baselines (no command, random, a
// controller's rules, a search over the decision process).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "atc/simulator/random.hpp"
#include "atc/trainer/action_table.hpp"
#include "atc/trainer/conflict_environment.hpp"
#include "atc/trainer/policy.hpp"
#include "atc/trainer/q_network.hpp"

namespace atc::trainer {

/// Chooses the action of each period of an episode. The environment must have been built with
/// actions(): decide() returns an index into that table that is feasible in env.mask() (an
/// always-on check in evaluate()). Not thread-safe: one decider per thread, like the
/// environment.
class Decider {
 public:
  virtual ~Decider() = default;
  /// "model", "noop", "random", "rules", "search".
  virtual std::string name() const = 0;
  /// The action table the indices refer to.
  virtual const ActionTable& actions() const = 0;
  /// The action for the period that starts now (env not done). May step, snapshot and restore
  /// env on the way (search), but returns with env in the state it was called with.
  virtual std::size_t decide(ConflictEnvironment& env) = 0;
  /// Wall time of each decision so far, microseconds (the model only; empty for baselines).
  virtual const std::vector<double>& decision_us() const;
};

/// The trained policy. Each decision re-encodes env.observations() with the policy's encoder
/// (aircraft 0 and 1 the pair) and ranks the feasible actions by the network's Q-values; the
/// time of both (steady_clock) is kept as one sample of decision_us().
///
/// With verify_top = 0 (the paper's policy, "model") the decision is the action with the highest
/// Q-value. With verify_top = k > 0 ("model-verified") it is the service's advisory procedure
/// (DESIGN.md, Decisions): the k best commands by Q-value are checked with the separation check
/// (env.verdict_if), then, if none of them keeps separation, the remaining ones in Q order; the
/// first that keeps separation is given, and the best by Q-value if none does. "No command" is
/// ranked like any other action, so it is given when the network prefers it and it is already
/// separated. `verification` says how a command is checked; when no command verifies at the
/// performance bounds, the first that verifies on the nominal model is given.
class ModelDecider : public Decider {
 public:
  /// `policy` must outlive the decider.
  explicit ModelDecider(const Policy& policy, std::size_t verify_top = 0,
                        Verification verification = Verification::kNominal);
  std::string name() const override { return verify_top_ == 0 ? "model" : "model-verified"; }
  const ActionTable& actions() const override { return policy_->actions(); }
  std::size_t decide(ConflictEnvironment& env) override;
  const std::vector<double>& decision_us() const override { return decision_us_; }
  /// Verified mode: decisions whose command was not among the k best (found by the fallback
  /// search), decisions verified on the nominal model only (none at the bounds), and decisions
  /// where no command verified.
  std::size_t beyond_top() const { return beyond_top_; }
  /// Wall time of each command's check (verdict_if), microseconds.
  const std::vector<double>& verification_us() const { return verification_us_; }
  std::size_t nominal_only() const { return nominal_only_; }
  std::size_t none_verified() const { return none_verified_; }

 private:
  const Policy* policy_;
  std::size_t verify_top_;
  Verification verification_;
  QNetwork::Activations scratch_;
  std::vector<double> decision_us_, verification_us_;
  std::size_t beyond_top_ = 0, nominal_only_ = 0, none_verified_ = 0;
};

/// Never gives a command (output 0, A's "no command").
class NoopDecider : public Decider {
 public:
  explicit NoopDecider(ActionTable actions);
  std::string name() const override { return "noop"; }
  const ActionTable& actions() const override { return actions_; }
  std::size_t decide(ConflictEnvironment& env) override;

 private:
  ActionTable actions_;
};

/// Uniform among the feasible outputs (both "no command" outputs included, as the network sees
/// them), from the stream derive_seed(seed, "random-policy"): the same seed and scenarios give
/// the same decisions.
class RandomDecider : public Decider {
 public:
  RandomDecider(ActionTable actions, std::uint64_t seed);
  std::string name() const override { return "random"; }
  const ActionTable& actions() const override { return actions_; }
  std::size_t decide(ConflictEnvironment& env) override;

 private:
  ActionTable actions_;
  simulator::Rng rng_;
};

/// A controller's habit: the commands in a controller's order of preference
/// (ActionTable::controller_order), and each period the first feasible one that
/// env.verdict_if() judges separated (no command if none is).
class RulesDecider : public Decider {
 public:
  explicit RulesDecider(ActionTable actions);
  std::string name() const override { return "rules"; }
  const ActionTable& actions() const override { return actions_; }
  std::size_t decide(ConflictEnvironment& env) override;
  /// The outputs in the order they are tried (no "no command" among them).
  const std::vector<std::size_t>& preference() const { return preference_; }

 private:
  ActionTable actions_;
  std::vector<std::size_t> preference_;
};

/// A search of the decision process from the episode's first period, then the replay of the
/// best action sequence found.
///
/// When decide() is called at period 0 it searches, branching with env.snapshot()/restore():
///  - Choices at a period: every feasible output, except that "no command" appears once (A's
///    output 0, B's is the same command).
///  - Greedy continuation from a period: try the choices in decreasing order of the points the
///    command would earn on success now (period_points with kSuccess, so the first choice that
///    succeeds has the highest reward of all that succeed); take the first whose step succeeds;
///    if none does, step with no command; repeat until the episode ends.
///  - Level d (d = 1, 2, ..., max_periods): every sequence whose first d periods are any
///    choices (each branch stops where its episode ends) and whose later periods are the greedy
///    continuation. Level d + 1 contains level d's sequences (the greedy choice is among the
///    choices), so the best reward never gets worse as the search deepens: it widens at later
///    periods.
///  - Budget: level 1 always runs to completion (it is the minimum search and it already
///    contains the rules baseline's choices); deeper levels run while the wall time since the
///    search started is below budget_s (checked before every step). The search is exhaustive
///    when a level completes at d = max_periods or no branch of level d outlived period d;
///    budget_hits() counts the searches the budget stopped before that.
/// The episode reward of every complete sequence flown is compared; the best (the earliest found
/// on ties) is kept, env is restored to period 0, and decide() returns the sequence's actions
/// one period after another (an action that is no longer feasible, which only uncertainty can
/// cause, becomes no command).
///
/// Under uncertainty (env.uncertain()) the search does not search again when it already holds
/// a plan for the scenario (by id) from a search without uncertainty: stepping an uncertain
/// environment flies the true, perturbed aircraft, so a search there would plan with knowledge
/// no controller has (and costs far more: every neighbour is re-predicted each step). It
/// replays the nominal plan instead, which is what atc-eval's re-flights measure. Without such
/// a plan it searches the uncertain environment as it is.
class SearchDecider : public Decider {
 public:
  SearchDecider(ActionTable actions, double budget_s = 1.0);
  std::string name() const override { return "search"; }
  const ActionTable& actions() const override { return actions_; }
  std::size_t decide(ConflictEnvironment& env) override;

  /// Searches stopped by the budget before they were exhaustive.
  std::size_t budget_hits() const { return budget_hits_; }
  /// The best episode reward the last search found, and its sequence (one output per period).
  double best_reward() const { return best_reward_; }
  const std::vector<std::size_t>& plan() const { return plan_; }
  /// Deepest level the last search completed; steps it flew.
  int levels_completed() const { return levels_completed_; }
  std::size_t steps_flown() const { return steps_; }

 private:
  void search(ConflictEnvironment& env);
  // Explores from env's state (the path so far in path_); false if the budget stopped it.
  bool explore(ConflictEnvironment& env, int depth, int level, bool& outlived);
  bool greedy(ConflictEnvironment& env);  // false if the budget stopped it
  void record(const ConflictEnvironment& env);
  std::vector<std::size_t> choices(const ConflictEnvironment& env) const;
  bool out_of_time() const;

  ActionTable actions_;
  double budget_s_;
  std::size_t budget_hits_ = 0;
  bool limited_ = false;  // the budget applies (levels > 1)
  std::chrono::steady_clock::time_point started_;
  std::vector<std::size_t> path_, plan_;
  std::map<std::string, std::vector<std::size_t>> nominal_plans_;  // by scenario id
  double best_reward_ = 0.0;
  bool have_best_ = false;
  int levels_completed_ = 0;
  std::size_t steps_ = 0;
};

}  // namespace atc::trainer
