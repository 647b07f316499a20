// Start-state labels: each action flown for period 0 and judged by the environment's own test,
// and the file that keeps them for a pool.
#include "atc/trainer/start_labels.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "atc/simulator/encounter.hpp"
#include "atc/simulator/scenario_generator.hpp"

namespace atc::trainer {
namespace {

using simulator::AtcCommand;
using simulator::CommandKind;

ScenarioPool small_pool(std::uint64_t seed) {
  ScenarioPool pool;
  pool.source = "generate";
  pool.seed = seed;
  simulator::ScenarioGenerator generator(seed);
  for (std::size_t i = 0; i < 3; ++i) pool.scenarios.push_back(generator.generate(i));
  pool.digest = pool_digest(pool.scenarios);
  return pool;
}

std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "-" + std::to_string(::getpid()) + ".jsonl"))
      .string();
}

// The paper's head-on pair at one level, loss 300 s ahead: a 300 m climb resolves it in the first
// minute (1.40 points, ConflictEnvironment's test), no command leaves it open, and a command the
// simulator refuses is masked.
TEST(StartLabels, TheHeadOnPairIsResolvedByAClimbAndLeftOpenWithoutACommand) {
  const simulator::Scenario s = simulator::make_encounter({});
  ConflictEnvironment env(policy::ActionTable::paper(), reference_config().environment);
  const StartLabel label = label_start(env, s);
  const policy::ActionTable& table = env.actions();
  ASSERT_EQ(label.outcomes.size(), table.size());
  ASSERT_EQ(label.rewards.size(), table.size());
  EXPECT_EQ(label.scenario_id, s.id);
  EXPECT_EQ(label.outcomes[0], StartOutcome::kOpen);
  const std::size_t climb = table.index_of(policy::PairMember::kA, {CommandKind::kClimb, 300.0});
  EXPECT_EQ(label.outcomes[climb], StartOutcome::kResolves);
  EXPECT_NEAR(label.rewards[climb], 1.40, 1e-12);
  EXPECT_GE(label.resolving(), 4U) << "each aircraft's climbs and descents of 300 m at least";
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(label.outcomes[i] == StartOutcome::kMasked, !env.mask()[i]) << i;
    if (label.outcomes[i] == StartOutcome::kMasked) {
      EXPECT_EQ(label.rewards[i], 0.0) << i;
    }
  }
  EXPECT_EQ(env.period(), 0) << "left at the start";
  EXPECT_TRUE(env.commands().empty());
}

TEST(StartLabels, ThePoolsLabelsDoNotDependOnTheThreads) {
  const ScenarioPool pool = small_pool(7);
  std::vector<std::size_t> seen;
  const StartLabels one =
      label_start_states(pool, reference_config(), 1, [&](std::size_t done, std::size_t total) {
        EXPECT_EQ(total, 3U);
        seen.push_back(done);
      });
  const StartLabels two = label_start_states(pool, reference_config(), 2);
  EXPECT_EQ(seen, (std::vector<std::size_t>{1, 2, 3}));
  ASSERT_EQ(one.labels.size(), 3U);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(one.labels[i].scenario_id, pool.scenarios[i].id);
    EXPECT_EQ(one.labels[i].outcomes, two.labels[i].outcomes) << i;
    EXPECT_EQ(one.labels[i].rewards, two.labels[i].rewards) << i;
  }
  EXPECT_EQ(one.pool.at("digest"), pool.digest);
  const nlohmann::json summary = summarize(one);
  EXPECT_EQ(summary.at("scenarios"), 3U);
  std::size_t counted = 0;
  for (const auto& [letter, count] : summary.at("outcomes").items())
    counted += count.get<std::size_t>();
  EXPECT_EQ(counted, 3 * one.actions);
}

TEST(StartLabels, AFileIsReadBackOnlyForItsPoolAndItsDecisionProcess) {
  const ScenarioPool pool = small_pool(7);
  const TrainingConfig config = reference_config();
  const StartLabels labels = label_start_states(pool, config);
  const std::string path = temp_file("start-labels");
  write_start_labels(path, labels);

  const StartLabels back = read_start_labels(path, pool, config);
  ASSERT_EQ(back.labels.size(), labels.labels.size());
  for (std::size_t i = 0; i < labels.labels.size(); ++i) {
    EXPECT_EQ(back.labels[i].outcomes, labels.labels[i].outcomes);
    EXPECT_EQ(back.labels[i].rewards, labels.labels[i].rewards);
  }

  const auto error_of = [&](const ScenarioPool& p, const TrainingConfig& c) -> std::string {
    try {
      read_start_labels(path, p, c);
    } catch (const StartLabelsError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of(small_pool(8), config).find("digest"), std::string::npos);
  TrainingConfig longer = config;
  longer.environment.period_s = 90.0;
  EXPECT_NE(error_of(pool, longer).find("another decision process"), std::string::npos);
  TrainingConfig other_learner = config;
  other_learner.learner.gamma = 0.5;
  EXPECT_EQ(error_of(pool, other_learner), "") << "the learner's settings do not change labels";
  std::filesystem::remove(path);
}

TEST(StartLabels, ABrokenFileIsRefusedNamingItsLine) {
  const ScenarioPool pool = small_pool(7);
  const TrainingConfig config = reference_config();
  const std::string path = temp_file("start-labels-broken");
  write_start_labels(path, label_start_states(pool, config));
  std::vector<std::string> lines;
  {
    std::ifstream in(path);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  ASSERT_EQ(lines.size(), 4U);
  const auto with_line_3 = [&](const std::string& third) -> std::string {
    std::ofstream out(path, std::ios::trunc);
    for (std::size_t i = 0; i < lines.size(); ++i) out << (i == 2 ? third : lines[i]) << '\n';
    out.close();
    try {
      read_start_labels(path, pool, config);
    } catch (const StartLabelsError& e) {
      return e.what();
    }
    return "";
  };
  const std::string not_json = with_line_3("{\"id\": ");
  EXPECT_NE(not_json.find(path + ":3:"), std::string::npos) << not_json;
  std::string letter = lines[2];
  letter.replace(letter.find(R"("outcomes":")") + 12, 1, "x");
  const std::string bad_letter = with_line_3(letter);
  EXPECT_NE(bad_letter.find("outcome 'x'"), std::string::npos) << bad_letter;
  const std::string missing = with_line_3(lines[3]);  // the third scenario where the second was
  EXPECT_NE(missing.find("where the pool has " + pool.scenarios[1].id), std::string::npos)
      << missing;
  std::filesystem::remove(path);
  EXPECT_NE(std::string([&] {
              try {
                read_start_labels(path, pool, config);
              } catch (const StartLabelsError& e) {
                return std::string(e.what());
              }
              return std::string();
            }())
                .find("cannot be read"),
            std::string::npos);
}

}  // namespace
}  // namespace atc::trainer
