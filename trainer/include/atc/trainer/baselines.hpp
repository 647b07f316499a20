// The deciders atc-eval compares: the trained policy and the baselines (no command, random, a
// controller's rules, a search over the decision process).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "atc/policy/action_table.hpp"
#include "atc/policy/policy.hpp"
#include "atc/policy/q_network.hpp"
#include "atc/simulator/random.hpp"
#include "atc/trainer/conflict_environment.hpp"

namespace atc::trainer {

class SearchDecider;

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
  virtual const policy::ActionTable& actions() const = 0;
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
/// first that keeps separation is given. "No command" is ranked like any other action, so it is
/// given when the network prefers it and it is already separated. `verification` says how a
/// command is checked; when no command verifies at the performance bounds, the first that
/// verifies on the nominal model is given. When none verifies at all, the service's rule: the
/// search (SearchDecider's, from the period now, with its budget of `search_checks_per_s`) gives
/// the first command of the plan it finds, and if it finds none, no command is given this period
/// (the service tells the controller that nothing verifies): never an unverified command. Under
/// uncertainty (re-flights) there is no search: it would fly the true, perturbed aircraft.
class ModelDecider : public Decider {
 public:
  /// `policy` must outlive the decider.
  explicit ModelDecider(const policy::Policy& policy, std::size_t verify_top = 0,
                        Verification verification = Verification::kNominal,
                        double search_checks_per_s = 2.0);
  ~ModelDecider() override;
  ModelDecider(const ModelDecider&) = delete;
  ModelDecider& operator=(const ModelDecider&) = delete;
  std::string name() const override { return verify_top_ == 0 ? "model" : "model-verified"; }
  const policy::ActionTable& actions() const override { return policy_->actions(); }
  std::size_t decide(ConflictEnvironment& env) override;
  const std::vector<double>& decision_us() const override { return decision_us_; }
  /// Verified mode: decisions whose command was not among the k best (found further down the
  /// ranking), decisions verified on the nominal model only (none at the bounds), decisions whose
  /// command the search found (no single command verified), and decisions where nothing was
  /// found (no command given).
  std::size_t beyond_top() const { return beyond_top_; }
  std::size_t found_by_search() const { return found_by_search_; }
  /// Verified mode: decisions whose first-ranked command verified (as `verification` checks).
  std::size_t first_ranked() const { return first_ranked_; }
  /// Wall time of each command's check (verdict_if), microseconds.
  const std::vector<double>& verification_us() const { return verification_us_; }
  std::size_t nominal_only() const { return nominal_only_; }
  std::size_t none_verified() const { return none_verified_; }

 private:
  const policy::Policy* policy_;
  std::size_t verify_top_;
  Verification verification_;
  std::unique_ptr<SearchDecider> search_;  // verified mode only
  policy::QFunction::Activations scratch_;
  std::vector<double> decision_us_, verification_us_;
  std::size_t beyond_top_ = 0, nominal_only_ = 0, found_by_search_ = 0, none_verified_ = 0;
  std::size_t first_ranked_ = 0;
};

/// Never gives a command (output 0, A's "no command").
class NoopDecider : public Decider {
 public:
  explicit NoopDecider(policy::ActionTable actions);
  std::string name() const override { return "noop"; }
  const policy::ActionTable& actions() const override { return actions_; }
  std::size_t decide(ConflictEnvironment& env) override;

 private:
  policy::ActionTable actions_;
};

/// Uniform among the feasible outputs (both "no command" outputs included, as the network sees
/// them), from the stream derive_seed(seed, "random-policy"): the same seed and scenarios give
/// the same decisions.
class RandomDecider : public Decider {
 public:
  RandomDecider(policy::ActionTable actions, std::uint64_t seed);
  std::string name() const override { return "random"; }
  const policy::ActionTable& actions() const override { return actions_; }
  std::size_t decide(ConflictEnvironment& env) override;

 private:
  policy::ActionTable actions_;
  simulator::Rng rng_;
};

/// A controller's habit: the commands in a controller's order of preference
/// (ActionTable::controller_order), and each period the first feasible one that
/// env.verdict_if() judges separated (no command if none is).
class RulesDecider : public Decider {
 public:
  explicit RulesDecider(policy::ActionTable actions);
  std::string name() const override { return "rules"; }
  const policy::ActionTable& actions() const override { return actions_; }
  std::size_t decide(ConflictEnvironment& env) override;
  /// The outputs in the order they are tried (no "no command" among them).
  const std::vector<std::size_t>& preference() const { return preference_; }

 private:
  policy::ActionTable actions_;
  std::vector<std::size_t> preference_;
};

/// The search of atc-advisor (ResolutionSearch: one command per aircraft) on the decision
/// process, from the episode's first period, then the replay of the plan it found.
///
/// When decide() is called at period 0 it searches, branching with env.snapshot()/restore():
///  - First the episode with no command at all (one check): a pair that separates alone needs
///    nothing.
///  - Then the plans of search_order: the pair's feasible commands (no "no command"), ordered by
///    the points each would earn on success now (period_points with kSuccess: among single
///    commands, the first that succeeds has the highest reward of all that succeed), each alone,
///    then one for A with one for B. A plan's first command is given at period 0, its second
///    (if any) at period 1, then no command to the episode's end; a plan succeeds when the
///    episode does.
///  - Budget: search_budget(first loss - now, checks_per_s, the number of single commands)
///    checks, each one episode flown; budget_hits() counts the searches it stopped before they
///    found a plan or had checked every one.
/// The first plan that succeeds is kept; when none does, the checked plan with the best episode
/// reward (the earliest on ties). env is restored to period 0, and decide() returns the plan's
/// actions one period after another (an action that is no longer feasible, which only
/// uncertainty can cause, becomes no command).
///
/// Under uncertainty (env.uncertain()) the search does not search again when it already holds
/// a plan for the scenario (by id) from a search without uncertainty: stepping an uncertain
/// environment flies the true, perturbed aircraft, so a search there would plan with knowledge
/// no controller has (and costs far more: every neighbour is re-predicted each step). It
/// replays the nominal plan instead, which is what atc-eval's re-flights measure. Without such
/// a plan it searches the uncertain environment as it is.
class SearchDecider : public Decider {
 public:
  /// `checks_per_s`: checks per data second between the decision and the first loss.
  SearchDecider(policy::ActionTable actions, double checks_per_s = kChecksPerS);
  static constexpr double kChecksPerS = 2.0;
  std::string name() const override { return "search"; }
  const policy::ActionTable& actions() const override { return actions_; }
  std::size_t decide(ConflictEnvironment& env) override;
  /// Searches from env's period now as decide() does at period 0 (env left as it was) and gives
  /// the first action of the plan found if that plan succeeds (no command when the pair
  /// separates without one); nullopt when no plan within the budget succeeds.
  std::optional<std::size_t> first_action_of_a_plan(ConflictEnvironment& env);

  /// Searches stopped by the budget before they were finished.
  std::size_t budget_hits() const { return budget_hits_; }
  /// The last search: the episode reward of its plan, the plan (one output per period), and the
  /// episodes it flew.
  double best_reward() const { return best_reward_; }
  const std::vector<std::size_t>& plan() const { return plan_; }
  std::size_t checks() const { return checks_; }

 private:
  void search(ConflictEnvironment& env);
  // Flies `outputs` (one per period from period 0, then no command) from env's state and keeps
  // it as the plan if it is the first to succeed or, with none so far, the best reward. True if
  // the episode succeeded.
  bool fly(ConflictEnvironment& env, const std::vector<std::size_t>& outputs);
  std::vector<std::size_t> choices(const ConflictEnvironment& env) const;

  policy::ActionTable actions_;
  double checks_per_s_;
  std::size_t budget_hits_ = 0;
  std::vector<std::size_t> plan_;
  std::map<std::string, std::vector<std::size_t>> nominal_plans_;  // by scenario id
  double best_reward_ = 0.0;
  bool have_best_ = false;
  bool succeeded_ = false;  // plan_ succeeds
  std::size_t checks_ = 0;
};

}  // namespace atc::trainer
