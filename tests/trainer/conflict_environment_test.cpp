// The decision process: periods, success and failure by the separation check, reward, masking.
#include "atc/trainer/conflict_environment.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "atc/simulator/encounter.hpp"
#include "atc/simulator/scenario_generator.hpp"
#include "atc/simulator/units.hpp"

namespace atc::trainer {
namespace {

using simulator::AtcCommand;
using simulator::CommandKind;

ConflictEnvironment paper_environment() {
  return ConflictEnvironment(policy::ActionTable::paper(), EnvironmentSettings{});
}

std::size_t index_of(const policy::ActionTable& t, policy::PairMember m, CommandKind kind,
                     double change) {
  const std::size_t i = t.index_of(m, AtcCommand{kind, change});
  EXPECT_LT(i, t.size());
  return i;
}

TEST(ConflictEnvironment, HeadOnWithoutCommandsFailsAfterFivePeriods) {
  const simulator::Scenario s = simulator::make_encounter({});
  ConflictEnvironment env = paper_environment();
  env.reset(s);
  ASSERT_NEAR(env.first_loss_s(), 300.0, 15.0);
  double total = 0.0;
  for (int k = 0; k < 5; ++k) {
    ASSERT_FALSE(env.done());
    const StepResult r = env.step(0);
    total += r.reward;
    EXPECT_EQ(r.done, k == 4);
  }
  EXPECT_EQ(env.outcome(), PeriodOutcome::kFailure);
  EXPECT_DOUBLE_EQ(total, -1.0);  // p_fail / scale
  EXPECT_DOUBLE_EQ(env.episode_reward(), -1.0);
  EXPECT_THROW(env.step(0), std::logic_error);
}

TEST(ConflictEnvironment, A300mClimbInTheFirstMinuteEarnsOnePointFour) {
  const simulator::Scenario s = simulator::make_encounter({});
  ConflictEnvironment env = paper_environment();
  env.reset(s);
  const std::size_t climb =
      index_of(env.actions(), policy::PairMember::kA, CommandKind::kClimb, 300.0);
  EXPECT_TRUE(env.verdict_if(climb).separated);
  EXPECT_FALSE(env.verdict_if(0).separated);
  const StepResult r = env.step(climb);
  EXPECT_EQ(r.outcome, PeriodOutcome::kSuccess);
  EXPECT_TRUE(r.done);
  EXPECT_NEAR(r.reward, 1.40, 1e-12);
  ASSERT_TRUE(env.resolved_separation().has_value());
  EXPECT_FALSE(env.resolved_separation()->loss.has_value());
  ASSERT_EQ(env.commands().size(), 1u);
  EXPECT_EQ(env.commands()[0].action.command.kind, CommandKind::kClimb);
}

TEST(ConflictEnvironment, AnUnsolvedEpisodeScoresItsCommandsAndTheFailure) {
  // A speed change does not resolve a head-on encounter: the last period fails, and its reward
  // is the command's r3 plus r7.
  const simulator::Scenario s = simulator::make_encounter({});
  ConflictEnvironment env = paper_environment();
  env.reset(s);
  for (int k = 0; k < 4; ++k) env.step(0);
  const std::size_t slow = index_of(env.actions(), policy::PairMember::kB, CommandKind::kSlowDown,
                                    -simulator::kt_to_mps(10.0));
  const StepResult r = env.step(slow);
  EXPECT_EQ(r.outcome, PeriodOutcome::kFailure);
  EXPECT_NEAR(r.reward, (30.0 - 100.0) / 100.0, 1e-12);
}

TEST(ConflictEnvironment, ALossDuringAPeriodEndsTheEpisodeAtOnce) {
  simulator::EncounterSpec spec;
  spec.t_centre_s = 150.0;  // the loss comes during the third period
  const simulator::Scenario s = simulator::make_encounter(spec);
  ConflictEnvironment env = paper_environment();
  env.reset(s);
  ASSERT_GT(env.first_loss_s(), 120.0);
  ASSERT_LT(env.first_loss_s(), 180.0);
  EXPECT_FALSE(env.step(0).done);
  EXPECT_FALSE(env.step(0).done);
  const StepResult r = env.step(0);
  EXPECT_TRUE(r.done);
  EXPECT_EQ(r.outcome, PeriodOutcome::kFailure);
  EXPECT_EQ(env.period(), 3);
}

TEST(ConflictEnvironment, MaskedActionsAreRefused) {
  simulator::EncounterSpec spec;
  spec.alt_a_m = spec.alt_b_m = spec.cleared_a_m = spec.cleared_b_m = 11900.0;
  const simulator::Scenario s = simulator::make_encounter(spec);
  ConflictEnvironment env = paper_environment();
  env.reset(s);
  const std::size_t climb600 =
      index_of(env.actions(), policy::PairMember::kA, CommandKind::kClimb, 600.0);
  EXPECT_FALSE(env.mask()[climb600]);  // 12,500 m: outside the band
  EXPECT_THROW(env.step(climb600), std::invalid_argument);
  EXPECT_THROW(env.step(env.actions().size()), std::invalid_argument);
}

// The environment's state now as the grid encoder gives it.
policy::SparseState grid_state(const ConflictEnvironment& env) {
  return std::get<policy::SparseState>(policy::StateEncoder().encode(env.input()));
}

TEST(ConflictEnvironment, GeneratedScenariosAreSolvableAndDeterministic) {
  simulator::ScenarioGenerator generator(7);
  ConflictEnvironment env = paper_environment();
  int solved = 0;
  for (std::size_t i = 0; i < 5; ++i) {
    const simulator::Scenario s = generator.generate(i);
    env.reset(s);
    EXPECT_GT(grid_state(env).index.size(), 16u);  // the pair and some neighbours are encoded
    std::size_t chosen = env.actions().size();
    for (std::size_t a = 1; a < env.actions().size() && chosen == env.actions().size(); ++a)
      if (env.mask()[a] && env.verdict_if(a).separated) chosen = a;
    if (chosen == env.actions().size()) continue;
    const StepResult first = env.step(chosen);
    EXPECT_EQ(first.outcome, PeriodOutcome::kSuccess) << s.id << " action " << chosen;
    solved += first.outcome == PeriodOutcome::kSuccess;
    env.reset(s);
    const policy::SparseState before = grid_state(env);
    const StepResult again = env.step(chosen);
    EXPECT_EQ(again.reward, first.reward);
    env.reset(s);
    EXPECT_EQ(grid_state(env).index, before.index);
    EXPECT_EQ(grid_state(env).value, before.value);
  }
  EXPECT_GE(solved, 4);
}

TEST(ConflictEnvironment, RestoringASnapshotReplaysTheSameEpisode) {
  simulator::ScenarioGenerator generator(7);
  const simulator::Scenario s = generator.generate(1);
  ConflictEnvironment env = paper_environment();
  env.reset(s);
  env.step(0);
  const auto saved = env.snapshot();
  const std::vector<float> values = grid_state(env).value;
  const policy::StateEncoder relative(policy::EncoderKind::kRelative);
  const auto own_of_a = [&] {
    return std::get<policy::RelativeState>(relative.encode(env.input())).views[0].own;
  };
  const std::vector<float> own = own_of_a();  // with A's intent
  StepResult r1;
  for (int k = 0; k < 4 && !env.done(); ++k) r1 = env.step(0);
  const double reward1 = env.episode_reward();
  env.restore(*saved);
  EXPECT_EQ(env.period(), 1);
  EXPECT_EQ(grid_state(env).value, values);
  EXPECT_EQ(own_of_a(), own);
  for (int k = 0; k < 4 && !env.done(); ++k) env.step(0);
  EXPECT_DOUBLE_EQ(env.episode_reward(), reward1);
}

TEST(ConflictEnvironment, WithoutADesignatedPairTheFirstPredictedLossIsTaken) {
  simulator::Scenario s = simulator::make_encounter({});
  const double t_los = s.conflict->t_los_s;
  s.conflict.reset();
  ConflictEnvironment env = paper_environment();
  env.reset(s);
  EXPECT_NEAR(env.first_loss_s(), t_los, 1e-6);
  EXPECT_EQ(env.pair_index(policy::PairMember::kA), 0u);
}

TEST(ConflictEnvironment, ScenariosWithoutAPairToResolveAreRefusedByName) {
  simulator::Scenario s = simulator::make_encounter({});
  s.conflict->b = "NOSUCH";
  ConflictEnvironment env = paper_environment();
  try {
    env.reset(s);
    FAIL() << "expected EnvironmentError";
  } catch (const EnvironmentError& e) {
    EXPECT_NE(std::string(e.what()).find("NOSUCH"), std::string::npos) << e.what();
  }
  s.conflict.reset();
  s.aircraft.pop_back();
  EXPECT_THROW(env.reset(s), EnvironmentError);
}

TEST(ConflictEnvironment, PerturbedFlightDiffersFromTheNominalOne) {
  simulator::ScenarioGenerator generator(7);
  const simulator::Scenario s = generator.generate(2);
  ConflictEnvironment env = paper_environment();
  env.reset(s);
  for (int k = 0; k < 5 && !env.done(); ++k) env.step(0);
  const simulator::TrajectorySample nominal = env.flown(policy::PairMember::kA).samples.back();
  env.reset(s, Uncertainty{true, true, 3});
  for (int k = 0; k < 5 && !env.done(); ++k) env.step(0);
  const simulator::TrajectorySample perturbed = env.flown(policy::PairMember::kA).samples.back();
  EXPECT_EQ(nominal.t_s, perturbed.t_s);
  EXPECT_GT(simulator::distance_m(nominal.position, perturbed.position), 10.0);
}

// In g1001_000239 B is climbing through A's level; climbing 300 m more, B is clear on the
// predictor's model but not when it climbs 20 % slower (and is 10 % heavier): the check at the
// performance bounds is the stricter one, and never accepts what the nominal check refuses.
TEST(ConflictEnvironment, TheCheckAtThePerformanceBoundsIsStricter) {
  simulator::ScenarioGenerator generator(1001);
  const simulator::Scenario s = generator.generate(239);
  ConflictEnvironment env = paper_environment();
  env.reset(s);
  const std::size_t climb =
      index_of(env.actions(), policy::PairMember::kB, CommandKind::kClimb, 300.0);
  EXPECT_TRUE(env.verdict_if(climb).separated);
  EXPECT_FALSE(env.verdict_if(climb, Verification::kPerformanceBounds).separated);
  std::size_t robust = 0;
  for (std::size_t a = 0; a < env.actions().size(); ++a) {
    if (!env.mask()[a]) continue;
    const bool nominal = env.verdict_if(a).separated;
    const bool bounded = env.verdict_if(a, Verification::kPerformanceBounds).separated;
    EXPECT_TRUE(nominal || !bounded) << "action " << a;
    robust += bounded ? 1 : 0;
  }
  EXPECT_GT(robust, 0u);  // some command is clear at the bounds too
}

// verdict_if holds the predictions without a new command for the period: the verdicts do not
// depend on the order of the checks, nor on the checks of the period before.
TEST(ConflictEnvironment, ChecksDoNotDependOnEachOther) {
  simulator::ScenarioGenerator generator(1001);
  const simulator::Scenario s = generator.generate(239);
  ConflictEnvironment env = paper_environment();
  env.reset(s);
  const std::size_t n = env.actions().size();
  std::vector<double> forward(n, -1.0), backward(n, -1.0);
  for (std::size_t a = 0; a < n; ++a)
    if (env.mask()[a]) forward[a] = env.verdict_if(a).pair.min_h_m.value_or(0.0);
  env.reset(s);
  for (std::size_t a = n; a-- > 0;)
    if (env.mask()[a]) backward[a] = env.verdict_if(a).pair.min_h_m.value_or(0.0);
  EXPECT_EQ(forward, backward);
  env.step(0);
  ConflictEnvironment fresh = paper_environment();
  fresh.reset(s);
  fresh.step(0);
  for (std::size_t a = 0; a < n; ++a) {
    if (env.mask()[a]) {
      EXPECT_EQ(env.verdict_if(a).pair.min_h_m, fresh.verdict_if(a).pair.min_h_m) << a;
    }
  }
}

}  // namespace
}  // namespace atc::trainer
