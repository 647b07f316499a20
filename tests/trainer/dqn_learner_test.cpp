// The DQN learner: it learns the head-on encounter, deterministically, with SB2's schedules.
#include "atc/trainer/dqn_learner.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "atc/simulator/encounter.hpp"
#include "atc/simulator/scenario_generator.hpp"

namespace atc::trainer {
namespace {

/// Two aircraft head-on, no neighbours: level, type, track and timing drawn from `seed`.
std::vector<simulator::Scenario> head_on_pool(std::size_t n, std::uint64_t seed) {
  simulator::Rng rng(seed);
  const std::vector<double> levels = simulator::metric_flight_levels(6600.0, 11300.0);
  const std::vector<std::string> types{"A320", "B738", "A333", "B788", "E190"};
  std::vector<simulator::Scenario> pool;
  for (std::size_t i = 0; i < n; ++i) {
    simulator::EncounterSpec spec;
    spec.id = "headon" + std::to_string(seed) + "_" + std::to_string(i);
    spec.centre = {simulator::uniform(rng, 20.0, 40.0), simulator::uniform(rng, 100.0, 120.0)};
    spec.track_a_deg = simulator::uniform(rng, 0.0, 360.0);
    spec.angle_deg = simulator::uniform(rng, 170.0, 190.0);
    const double level = levels[static_cast<std::size_t>(
        simulator::uniform_int(rng, 0, static_cast<std::int64_t>(levels.size()) - 1))];
    spec.alt_a_m = spec.alt_b_m = spec.cleared_a_m = spec.cleared_b_m = level;
    spec.type_a = types[static_cast<std::size_t>(simulator::uniform_int(rng, 0, 4))];
    spec.type_b = types[static_cast<std::size_t>(simulator::uniform_int(rng, 0, 4))];
    spec.t_centre_s = simulator::uniform(rng, 310.0, 350.0);
    pool.push_back(simulator::make_encounter(spec));
  }
  return pool;
}

/// Share of the scenarios the greedy policy solves.
double greedy_success(const policy::Policy& policy, const std::vector<simulator::Scenario>& tests) {
  ConflictEnvironment env(policy.actions(), reference_config().environment);
  policy::QFunction::Activations scratch;
  int solved = 0;
  for (const simulator::Scenario& s : tests) {
    env.reset(s);
    while (!env.done())
      env.step(
          policy.rank(policy.encoder().encode(env.input()), env.mask(), scratch).front().index);
    solved += env.outcome() == PeriodOutcome::kSuccess;
  }
  return static_cast<double>(solved) / static_cast<double>(tests.size());
}

TEST(DqnLearner, LearnsTheHeadOnEncounterIn5000StepsOnEachOf3SeedsWithEitherEncoder) {
  const std::vector<simulator::Scenario> pool = head_on_pool(400, 1);
  const std::vector<simulator::Scenario> tests = head_on_pool(100, 2);
  for (const policy::EncoderKind encoder :
       {policy::EncoderKind::kGrid, policy::EncoderKind::kRelative}) {
    TrainingConfig config = reference_config();
    config.encoder = encoder;
    config.learner.steps = 5000;
    const char* const name = encoder == policy::EncoderKind::kGrid ? "grid" : "relative";
    for (const std::uint64_t seed : {11u, 12u, 13u}) {
      DqnLearner learner(config, seed);
      const auto start = std::chrono::steady_clock::now();
      learner.train(pool, {});
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const policy::Policy policy = learner.policy({});
      EXPECT_EQ(policy.encoder().kind(), encoder);
      const double success = greedy_success(policy, tests);
      std::printf(
          "%s, seed %llu: %.0f %% of 100 held-out head-on encounters solved after 5000 steps "
          "(%.1f s, %.0f steps/s)\n",
          name, static_cast<unsigned long long>(seed), 100.0 * success, seconds, 5000.0 / seconds);
      EXPECT_GE(success, 0.95) << name << ", seed " << seed;
    }
  }
}

TEST(DqnLearner, TheSameSeedGivesTheSameNetworkBitForBit) {
  const std::vector<simulator::Scenario> pool = head_on_pool(20, 3);
  TrainingConfig config = reference_config();
  config.learner.steps = 300;
  config.learner.learning_starts = 50;
  config.learner.target_update_interval = 40;
  std::vector<std::vector<policy::Tensor>> runs;
  for (const std::uint64_t seed : {5u, 5u, 6u}) {
    DqnLearner learner(config, seed);
    learner.train(pool, {});
    runs.push_back(learner.online().to_tensors());
  }
  ASSERT_EQ(runs[0].size(), runs[1].size());
  for (std::size_t i = 0; i < runs[0].size(); ++i)
    EXPECT_TRUE(runs[0][i].values == runs[1][i].values) << runs[0][i].name << " differs";
  EXPECT_FALSE(runs[0][0].values == runs[2][0].values);
}

// A warm start: the run begins from the given network (its greedy policy before any update is
// that network's), and a network of another shape is refused naming both.
TEST(DqnLearner, AWarmStartBeginsFromTheGivenNetwork) {
  const std::vector<simulator::Scenario> pool = head_on_pool(20, 3);
  TrainingConfig config = reference_config();
  config.learner.steps = 300;
  config.learner.learning_starts = 50;
  DqnLearner trained(config, 5);
  trained.train(pool, {});
  DqnLearner warm(config, 6);
  DqnLearner cold(config, 6);
  warm.start_from(trained.online());
  EXPECT_TRUE(warm.online().to_tensors()[0].values == trained.online().to_tensors()[0].values);
  EXPECT_FALSE(cold.online().to_tensors()[0].values == trained.online().to_tensors()[0].values);
  warm.train(pool, {});
  EXPECT_FALSE(warm.online().to_tensors()[0].values == trained.online().to_tensors()[0].values)
      << "it learns on from there";

  TrainingConfig narrow = config;
  narrow.hidden1 = 32;
  DqnLearner other(narrow, 5);
  try {
    warm.start_from(other.online());
    FAIL() << "a 32-unit network was taken for a 64-unit one";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-32-64-40"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-64-64-40"), std::string::npos) << e.what();
  }
  TrainingConfig relative = config;
  relative.encoder = policy::EncoderKind::kRelative;
  DqnLearner set(relative, 5);
  try {
    warm.start_from(set.online());
    FAIL() << "a relative network was taken for a grid one";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("relative"), std::string::npos) << e.what();
  }
}

TEST(DqnLearner, LabelTargetsTeachTheValuesOfTheActionsNotTaken) {
  // The relative encoder (seconds, not minutes), 1,500 steps on 30 head-on starts.
  const std::vector<simulator::Scenario> pool = head_on_pool(30, 4);
  TrainingConfig config = reference_config();
  config.encoder = policy::EncoderKind::kRelative;
  config.learner.steps = 1500;
  config.learner.learning_starts = 100;
  ScenarioPool labelled_pool;
  labelled_pool.source = "file";
  labelled_pool.scenarios = pool;
  labelled_pool.digest = pool_digest(pool);
  const StartLabels labels = label_start_states(labelled_pool, config, 1);
  // Mean |Q - exact return| over the labelled (resolving or failing) actions at the starts.
  const auto label_error = [&](const DqnLearner& learner) {
    ConflictEnvironment env(action_table_of(config), config.environment);
    const policy::StateEncoder encoder(config.encoder);
    policy::QFunction::Activations act;
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < pool.size(); ++i) {
      env.reset(pool[i]);
      learner.online().forward(encoder.encode(env.input()), act);
      for (std::size_t a = 0; a < labels.labels[i].outcomes.size(); ++a) {
        const StartOutcome o = labels.labels[i].outcomes[a];
        if (o != StartOutcome::kResolves && o != StartOutcome::kLoss) continue;
        sum += std::abs(static_cast<double>(act.q[static_cast<Eigen::Index>(a)]) -
                        labels.labels[i].rewards[a]);
        ++n;
      }
    }
    return sum / n;
  };
  DqnLearner plain(config, 7), labelled(config, 7);
  labelled.use_start_labels(labels);
  plain.train(pool, {});
  labelled.train(pool, {});
  const double without = label_error(plain), with = label_error(labelled);
  std::printf("mean |Q - return| at the starts: %.3f without label targets, %.3f with\n", without,
              with);
  EXPECT_LT(with, 0.5 * without);

  StartLabels other = labels;
  other.labels[3].scenario_id = "elsewhere";
  DqnLearner mismatched(config, 7);
  mismatched.use_start_labels(other);
  EXPECT_THROW(mismatched.train(pool, {}), std::invalid_argument);
}

TEST(DqnLearner, ExplorationFallsLinearlyOverTheFirstTenthAsInSB2) {
  TrainingConfig config = reference_config();
  const DqnLearner learner(config, 1);
  EXPECT_DOUBLE_EQ(learner.epsilon_at(0), 1.0);
  EXPECT_DOUBLE_EQ(learner.epsilon_at(1500), 1.0 + 0.5 * (0.02 - 1.0));
  EXPECT_NEAR(learner.epsilon_at(3000), 0.02, 1e-15);
  EXPECT_NEAR(learner.epsilon_at(29999), 0.02, 1e-15);
}

TEST(DqnLearner, EpisodesAreReportedWithTheirFigures) {
  const std::vector<simulator::Scenario> pool = head_on_pool(10, 4);
  TrainingConfig config = reference_config();
  config.learner.steps = 200;
  config.learner.learning_starts = 20;
  DqnLearner learner(config, 2);
  std::vector<EpisodeRecord> episodes;
  long last_step = 0;
  learner.train(pool, {[&](const EpisodeRecord& e) { episodes.push_back(e); },
                       [&](long step, const DqnLearner&) { last_step = step; }});
  EXPECT_EQ(last_step, 200);
  ASSERT_GT(episodes.size(), 40u);  // at most 5 steps each
  long previous = 0;
  for (const EpisodeRecord& e : episodes) {
    EXPECT_GT(e.step, previous);
    EXPECT_LE(e.step - previous, 5);
    EXPECT_EQ(e.step - previous, e.periods);
    previous = e.step;
    EXPECT_TRUE(e.success ? e.reward > 0.0 : e.reward <= -0.9) << e.reward;
    EXPECT_GE(e.epsilon, 0.02);
    EXPECT_EQ(e.scenario.rfind("headon4_", 0), 0u);
  }
  EXPECT_FALSE(episodes.front().loss.has_value());  // before learning starts
  EXPECT_TRUE(episodes.back().loss.has_value());
}

TEST(DqnLearner, EverySwitchTrains) {
  const std::vector<simulator::Scenario> pool = head_on_pool(10, 5);
  TrainingConfig base = reference_config();
  base.learner.steps = 120;
  base.learner.learning_starts = 20;
  std::vector<TrainingConfig> variants(4, base);
  variants[0].learner.double_q = false;                   // vanilla
  variants[1].dueling = true;                             // dueling
  variants[2].learner.prioritized_replay.enabled = true;  // prioritised replay
  variants[3].learner.n_step = 3;                         // n-step returns
  DqnLearner reference(base, 9);
  reference.train(pool, {});
  for (const TrainingConfig& c : variants) {
    DqnLearner learner(c, 9);
    learner.train(pool, {});
    EXPECT_EQ(learner.steps_done(), 120);
    if (!c.dueling) {  // same initial weights: every switch changes what is learnt
      EXPECT_FALSE(learner.online().to_tensors()[4].values ==
                   reference.online().to_tensors()[4].values);
    } else {
      EXPECT_EQ(learner.online().to_tensors().size(), 12u);
    }
  }
}

}  // namespace
}  // namespace atc::trainer
