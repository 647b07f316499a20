// The deciders of atc-eval on real episodes: rules, no command, random, search, the model.
#include "atc/trainer/baselines.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "atc/simulator/encounter.hpp"
#include "atc/simulator/scenario_generator.hpp"
#include "atc/simulator/units.hpp"
#include "atc/trainer/training_config.hpp"
#include "tiny_policy.hpp"

namespace atc::trainer {
namespace {

using simulator::CommandKind;

policy::ActionTable reference_table() { return action_table_of(reference_config()); }

// 200 m level changes only: too small alone for a pair at one level.
policy::ActionTable small_steps() {
  return policy::ActionTable(
      "small-steps",
      {{CommandKind::kNone, 0.0}, {CommandKind::kClimb, 200.0}, {CommandKind::kDescend, -200.0}});
}

ConflictEnvironment reference_environment(const policy::ActionTable& table) {
  return ConflictEnvironment(table, reference_config().environment);
}

const std::vector<simulator::Scenario>& generated() {
  static const std::vector<simulator::Scenario> scenarios = [] {
    simulator::ScenarioGenerator generator(7);
    std::vector<simulator::Scenario> out;
    for (std::size_t i = 0; i < 3; ++i) out.push_back(generator.generate(i));
    return out;
  }();
  return scenarios;
}

// Flies one episode, checking that every decision is feasible; returns the outputs chosen.
std::vector<std::size_t> fly(ConflictEnvironment& env, Decider& decider,
                             const simulator::Scenario& s) {
  env.reset(s);
  std::vector<std::size_t> chosen;
  while (!env.done()) {
    const std::size_t a = decider.decide(env);
    EXPECT_LT(a, env.mask().size());
    EXPECT_TRUE(env.mask().at(a)) << decider.name() << " chose infeasible output " << a;
    chosen.push_back(a);
    env.step(a);
  }
  return chosen;
}

TEST(Baselines, RulesTryTheSmallestLevelChangeFirstAndSpeedLast) {
  const RulesDecider rules(reference_table());
  const policy::ActionTable& t = rules.actions();
  const std::vector<std::size_t>& order = rules.preference();
  ASSERT_EQ(order.size(), t.size() - 2);  // every command but the two "no command" outputs
  const auto at = [&](std::size_t k) { return t.action(order.at(k)); };
  EXPECT_EQ(at(0).member, policy::PairMember::kA);
  EXPECT_EQ(at(0).command.kind, CommandKind::kClimb);
  EXPECT_DOUBLE_EQ(at(0).command.change, 300.0);
  EXPECT_EQ(at(1).command.kind, CommandKind::kDescend);
  EXPECT_DOUBLE_EQ(at(1).command.change, -300.0);
  EXPECT_EQ(at(2).member, policy::PairMember::kB);
  EXPECT_EQ(at(2).command.kind, CommandKind::kClimb);
  EXPECT_EQ(at(3).member, policy::PairMember::kB);
  EXPECT_DOUBLE_EQ(at(4).command.change, 600.0);
  // 5 sizes x 2 directions x 2 aircraft of level changes, then 4 offsets, then 2 direct-to.
  EXPECT_EQ(at(20).command.kind, CommandKind::kOffsetLeft);
  EXPECT_EQ(at(24).command.kind, CommandKind::kDirectTo);
  EXPECT_EQ(at(26).command.kind, CommandKind::kSpeedUp);
  EXPECT_NEAR(at(26).command.change, simulator::kt_to_mps(10.0), 1e-9);
  EXPECT_NEAR(std::abs(at(order.size() - 1).command.change), simulator::kt_to_mps(30.0), 1e-9);
}

TEST(Baselines, RulesSolveAHeadOnEncounterWithA300mLevelChange) {
  const simulator::Scenario s = simulator::make_encounter({});
  RulesDecider rules(reference_table());
  ConflictEnvironment env = reference_environment(rules.actions());
  fly(env, rules, s);
  EXPECT_EQ(env.outcome(), PeriodOutcome::kSuccess);
  ASSERT_FALSE(env.commands().empty());
  const GivenCommand& first = env.commands().front();
  EXPECT_EQ(first.period, 0);
  EXPECT_TRUE(first.action.command.kind == CommandKind::kClimb ||
              first.action.command.kind == CommandKind::kDescend);
  EXPECT_NEAR(std::abs(first.action.command.change), 300.0, 1e-9);
  EXPECT_NEAR(env.episode_reward(), 1.40, 1e-9);
}

TEST(Baselines, NoCommandSolvesNoGeneratedConflict) {
  NoopDecider noop(reference_table());
  ConflictEnvironment env = reference_environment(noop.actions());
  for (const simulator::Scenario& s : generated()) {
    const std::vector<std::size_t> chosen = fly(env, noop, s);
    EXPECT_EQ(env.outcome(), PeriodOutcome::kFailure) << s.id;
    EXPECT_TRUE(env.commands().empty()) << s.id;
    for (const std::size_t a : chosen) EXPECT_EQ(a, 0u);
  }
}

TEST(Baselines, RandomIsReproducibleBySeed) {
  const auto decisions = [](std::uint64_t seed) {
    RandomDecider random(reference_table(), seed);
    ConflictEnvironment env = reference_environment(random.actions());
    std::vector<std::size_t> all;
    for (const simulator::Scenario& s : generated()) {
      const std::vector<std::size_t> chosen = fly(env, random, s);
      all.insert(all.end(), chosen.begin(), chosen.end());
    }
    return all;
  };
  const std::vector<std::size_t> first = decisions(11);
  EXPECT_EQ(first, decisions(11));
  EXPECT_NE(first, decisions(12));
}

TEST(Baselines, SearchSolvesWhatRulesSolveWithAtLeastTheirReward) {
  RulesDecider rules(reference_table());
  SearchDecider search(reference_table());
  ConflictEnvironment env = reference_environment(rules.actions());
  for (const simulator::Scenario& s : generated()) {
    fly(env, rules, s);
    const bool rules_solved = env.outcome() == PeriodOutcome::kSuccess;
    const double rules_reward = env.episode_reward();
    const std::vector<std::size_t> given = fly(env, search, s);
    EXPECT_GE(search.checks(), 1U) << s.id;
    // The replay of the plan earns what the search found; one command per aircraft.
    EXPECT_NEAR(env.episode_reward(), search.best_reward(), 1e-9) << s.id;
    ASSERT_LE(search.plan().size(), 2U) << s.id;
    if (search.plan().size() == 2) {
      EXPECT_NE(search.actions().action(search.plan()[0]).member,
                search.actions().action(search.plan()[1]).member)
          << s.id;
    }
    for (std::size_t k = search.plan().size(); k < given.size(); ++k)
      EXPECT_EQ(given[k], 0U) << s.id << " period " << k;
    if (rules_solved) {
      EXPECT_EQ(env.outcome(), PeriodOutcome::kSuccess) << s.id;
      // Rules give one command: the single commands in the order of their points find the best.
      EXPECT_GE(env.episode_reward(), rules_reward - 1e-9) << s.id;
    }
  }
}

TEST(Baselines, SearchFindsTwoCommandsWhenNoSingleOneSeparates) {
  // A head-on pair at one level, and a table of 200 m level changes: one leaves the pair 200 m
  // apart (a loss), one for each aircraft in opposite senses 400 m.
  const simulator::Scenario s = simulator::make_encounter({});
  const policy::ActionTable table = small_steps();
  SearchDecider search(table);
  ConflictEnvironment env = reference_environment(table);
  fly(env, search, s);
  ASSERT_EQ(search.plan().size(), 2U);
  EXPECT_EQ(env.outcome(), PeriodOutcome::kSuccess);
  const policy::PolicyAction first = table.action(search.plan()[0]),
                             second = table.action(search.plan()[1]);
  EXPECT_NE(first.member, second.member);
  EXPECT_NE(first.command.kind, second.command.kind);  // one climbs, the other descends
}

TEST(Baselines, SearchCountsTheSearchesItsBudgetCutShort) {
  // A budget of one check per command: the single commands of a scenario none of which
  // resolves, then the budget is spent before the two-command plans.
  const simulator::Scenario s = simulator::make_encounter({});
  SearchDecider search(small_steps(), 1e-9);
  ConflictEnvironment env = reference_environment(search.actions());
  fly(env, search, s);
  EXPECT_EQ(search.budget_hits(), 1U);
  EXPECT_EQ(search.checks(), 1U + 4U);  // no command at all, then the 4 single commands
  EXPECT_NE(env.outcome(), PeriodOutcome::kSuccess);
}

TEST(Baselines, SearchReplaysItsNominalPlanUnderUncertainty) {
  // Searching an uncertain environment would fly the true, perturbed aircraft (an oracle); the
  // re-flight of a scenario already searched replays the nominal plan.
  const simulator::Scenario s = simulator::make_encounter({});
  SearchDecider search(reference_table());
  ConflictEnvironment env = reference_environment(search.actions());
  const std::vector<std::size_t> nominal = fly(env, search, s);
  const std::size_t checks = search.checks();
  env.reset(s, Uncertainty{false, true, 3});
  std::vector<std::size_t> reflown;
  while (!env.done()) {
    reflown.push_back(search.decide(env));
    env.step(reflown.back());
  }
  EXPECT_EQ(search.checks(), checks);  // no search the second time
  ASSERT_FALSE(reflown.empty());
  for (std::size_t k = 0; k < reflown.size(); ++k)
    EXPECT_EQ(reflown[k], k < nominal.size() ? nominal[k] : 0u) << "period " << k;
}

TEST(Baselines, TheModelRanksFeasibleActionsAndTimesEachDecision) {
  const policy::Policy policy = test::tiny_policy();
  ModelDecider model(policy);
  ConflictEnvironment env = reference_environment(model.actions());
  const std::vector<std::size_t> chosen = fly(env, model, simulator::make_encounter({}));
  ASSERT_EQ(model.decision_us().size(), chosen.size());
  for (const double us : model.decision_us()) {
    EXPECT_GT(us, 0.0);
    EXPECT_LT(us, 1e6);
  }
  EXPECT_TRUE(NoopDecider(reference_table()).decision_us().empty());
}

// The untrained tiny network fails the generated conflicts on its own; verified as the service
// verifies, every command it gives keeps separation, so each episode ends in the first period,
// and the first-ranked command is given whenever it verifies.
// A head-on pair 25 s from meeting, already all but in loss: nothing can resolve it.
simulator::Scenario imminent_head_on() {
  simulator::EncounterSpec spec;
  spec.id = "imminent";
  spec.t_centre_s = 25.0;
  return simulator::make_encounter(spec);
}

TEST(Baselines, TheSearchFromThePeriodNowGivesItsPlansFirstCommandOrNothing) {
  SearchDecider search(reference_table());
  ConflictEnvironment env = reference_environment(search.actions());
  env.reset(simulator::make_encounter({}));
  env.step(0);  // a minute without a command: the search starts from period 1
  const std::optional<std::size_t> first = search.first_action_of_a_plan(env);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(env.period(), 1) << "the environment is left as it was";
  ASSERT_TRUE(env.mask()[*first]);
  EXPECT_TRUE(env.verdict_if(*first).separated);

  env.reset(imminent_head_on());
  EXPECT_FALSE(search.first_action_of_a_plan(env).has_value());
}

// The service's rule: when no command verifies and the search finds no plan, no command is
// given, never the network's unverified best.
TEST(Baselines, TheVerifiedModelGivesNoCommandWhenNothingVerifies) {
  const policy::Policy policy = test::tiny_policy();
  ModelDecider verified(policy, 3, Verification::kPerformanceBounds);
  ConflictEnvironment env = reference_environment(verified.actions());
  env.reset(imminent_head_on());
  for (std::size_t i = 0; i < env.mask().size(); ++i) {
    if (env.mask()[i]) {
      ASSERT_FALSE(env.verdict_if(i).separated) << i;
    }
  }
  policy::QFunction::Activations scratch;
  const std::vector<policy::RankedAction> ranked =
      policy.rank(policy.encoder().encode(env.input()), env.mask(), scratch);
  ASSERT_FALSE(ranked.empty());
  ASSERT_NE(ranked.front().index, 0U) << "the network's best is a command";
  EXPECT_EQ(verified.decide(env), 0U);
  EXPECT_EQ(verified.none_verified(), 1U);
  EXPECT_EQ(verified.found_by_search(), 0U);
}

TEST(Baselines, TheVerifiedModelGivesTheBestRankedCommandThatKeepsSeparation) {
  const policy::Policy policy = test::tiny_policy();
  ModelDecider verified(policy, 3, Verification::kPerformanceBounds);
  EXPECT_EQ(verified.name(), "model-verified");
  ConflictEnvironment env = reference_environment(verified.actions());
  policy::QFunction::Activations scratch;
  std::size_t first_ranked = 0;
  for (const simulator::Scenario& s : generated()) {
    env.reset(s);
    const std::vector<policy::RankedAction> ranked =
        policy.rank(policy.encoder().encode(env.input()), env.mask(), scratch);
    const std::size_t chosen = verified.decide(env);
    ASSERT_FALSE(ranked.empty());
    if (chosen == ranked.front().index) ++first_ranked;
    EXPECT_TRUE(env.verdict_if(chosen, Verification::kPerformanceBounds).separated) << s.id;
    for (const policy::RankedAction& r : ranked) {
      if (r.index == chosen) break;
      EXPECT_FALSE(env.verdict_if(r.index, Verification::kPerformanceBounds).separated)
          << s.id << ": a better-ranked command " << r.index << " keeps separation";
    }
    EXPECT_EQ(env.step(chosen).outcome, PeriodOutcome::kSuccess) << s.id;
  }
  EXPECT_EQ(verified.none_verified(), 0u);
  EXPECT_EQ(verified.first_ranked(), first_ranked);

  ModelDecider raw(policy);
  EXPECT_EQ(raw.name(), "model");
  std::size_t raw_solved = 0;
  for (const simulator::Scenario& s : generated()) {
    fly(env, raw, s);
    raw_solved += env.outcome() == PeriodOutcome::kSuccess ? 1U : 0U;
  }
  EXPECT_LT(raw_solved, generated().size());
}

}  // namespace
}  // namespace atc::trainer
