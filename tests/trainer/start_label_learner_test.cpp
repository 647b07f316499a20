// Supervised learning at the scenarios' starts: targets from the labels, and a network that
// learns which actions resolve.
#include "atc/trainer/start_label_learner.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "atc/simulator/encounter.hpp"
#include "atc/simulator/scenario_generator.hpp"

namespace atc::trainer {
namespace {

ScenarioPool small_pool() {
  ScenarioPool pool;
  pool.source = "generate";
  pool.seed = 11;
  simulator::ScenarioGenerator generator(11);
  for (std::size_t i = 0; i < 4; ++i) pool.scenarios.push_back(generator.generate(i));
  pool.digest = pool_digest(pool.scenarios);
  return pool;
}

TEST(StartLabelLearner, TargetsAreTheLabelsExactReturnsAndTheOpenStandIn) {
  const ScenarioPool pool = small_pool();
  const TrainingConfig config = reference_config();
  const StartLabels labels = label_start_states(pool, config, 1);
  const std::vector<StartSample> samples =
      start_samples(pool.scenarios, labels, config, {1, -0.25});
  ASSERT_EQ(samples.size(), 4U);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const StartLabel& label = labels.labels[i];
    for (std::size_t a = 0; a < label.outcomes.size(); ++a) {
      const float target = samples[i].targets[static_cast<Eigen::Index>(a)];
      switch (label.outcomes[a]) {
        case StartOutcome::kOpen:
          EXPECT_FLOAT_EQ(target, -0.25F);
          break;
        case StartOutcome::kMasked:
          EXPECT_FALSE(samples[i].mask[a]);
          break;
        default:
          EXPECT_FLOAT_EQ(target, static_cast<float>(label.rewards[a]));
      }
    }
  }
}

TEST(StartLabelLearner, LabelsThatDisagreeWithTheMaskAreRefused) {
  const ScenarioPool pool = small_pool();
  const TrainingConfig config = reference_config();
  StartLabels labels = label_start_states(pool, config, 1);
  std::vector<StartOutcome>& outcomes = labels.labels[2].outcomes;
  outcomes[0] = StartOutcome::kMasked;  // no command is always feasible
  try {
    start_samples(pool.scenarios, labels, config, {});
    FAIL() << "a label masking no command was taken";
  } catch (const StartLabelsError& e) {
    EXPECT_NE(std::string(e.what()).find(pool.scenarios[2].id + ": action 0 is feasible"),
              std::string::npos)
        << e.what();
  }
}

// Four starts learnt by heart: the best feasible output of each resolves, and the same seed gives
// the same network.
TEST(StartLabelLearner, TheNetworkLearnsWhichActionsResolveAtTheStart) {
  const ScenarioPool pool = small_pool();
  const TrainingConfig config = reference_config();
  const StartLabels labels = label_start_states(pool, config, 1);
  const StartLabelSettings settings{300, 0.0};
  const std::vector<StartSample> samples = start_samples(pool.scenarios, labels, config, settings);
  for (const StartLabel& l : labels.labels) ASSERT_GT(l.resolving(), 0U) << l.scenario_id;

  StartLabelLearner learner(config, 5);
  const double before = start_success(learner.network(), samples);
  std::vector<StartEpoch> epochs;
  learner.train(samples, settings, [&](const StartEpoch& e) { epochs.push_back(e); });
  ASSERT_EQ(epochs.size(), 300U);
  EXPECT_LT(epochs.back().loss, epochs.front().loss / 10.0);
  EXPECT_DOUBLE_EQ(epochs.back().start_success, 1.0) << "before training: " << before;

  StartLabelLearner again(config, 5);
  again.train(samples, settings);
  policy::QFunction::Activations x, y;
  learner.network().forward(samples[0].state, x);
  again.network().forward(samples[0].state, y);
  EXPECT_EQ(x.q, y.q);
}

}  // namespace
}  // namespace atc::trainer
