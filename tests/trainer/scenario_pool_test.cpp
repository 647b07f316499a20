// Scenario pools: generated as atc-sim generates them (also on two threads), read, described,
// and the overlap a model's training pool has with a test set.
#include "atc/trainer/scenario_pool.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "atc/simulator/scenario_file.hpp"
#include "atc/simulator/scenario_generator.hpp"

namespace atc::trainer {
namespace {

TEST(ScenarioPool, AGeneratedPoolIsTheGeneratorsScenariosInOrderWhateverTheThreads) {
  const ScenarioPool pool = generate_pool(128, 7);  // two threads on a 2-core machine
  ASSERT_EQ(pool.scenarios.size(), 128u);
  simulator::ScenarioGenerator generator(7);
  for (const std::size_t i : {0u, 1u, 2u, 63u, 64u, 127u})
    EXPECT_EQ(simulator::to_json_line(pool.scenarios[i]),
              simulator::to_json_line(generator.generate(i)));
  EXPECT_EQ(pool.digest, pool_digest(pool.scenarios));
  EXPECT_EQ(pool.digest.size(), 64u);
  const nlohmann::json d = describe(pool);
  EXPECT_EQ(d.at("source"), "generate");
  EXPECT_EQ(d.at("seed"), 7);
  EXPECT_EQ(d.at("count"), 128);
  EXPECT_FALSE(d.contains("ids"));
}

TEST(ScenarioPool, TheDigestSeesEveryChange) {
  ScenarioPool pool = generate_pool(3, 9);
  const std::string digest = pool.digest;
  pool.scenarios[1].aircraft[0].alt_m += 1.0;
  EXPECT_NE(pool_digest(pool.scenarios), digest);
  pool = generate_pool(3, 9);
  pool.scenarios[2].id = "other";
  EXPECT_NE(pool_digest(pool.scenarios), digest);
}

TEST(ScenarioPool, OverlapFindsTheTrainingScenariosOfATestSet) {
  const ScenarioPool training = generate_pool(4, 5);
  const ScenarioPool other_seed = generate_pool(2, 6);
  const ScenarioPool larger = generate_pool(6, 5);  // its first 4 are the training pool
  EXPECT_TRUE(overlap(describe(training), other_seed.scenarios).empty());
  EXPECT_EQ(overlap(describe(training), larger.scenarios),
            (std::vector<std::string>{"g5_000000", "g5_000001", "g5_000002", "g5_000003"}));

  const std::string path = testing::TempDir() + "/pool.jsonl";
  simulator::write_scenarios(path, training.scenarios);
  const ScenarioPool from_file = read_pool(path);
  EXPECT_EQ(from_file.digest, training.digest);
  const nlohmann::json d = describe(from_file);
  EXPECT_EQ(d.at("source"), "file");
  EXPECT_EQ(d.at("ids").size(), 4u);
  EXPECT_EQ(overlap(d, larger.scenarios).size(), 4u);
  EXPECT_TRUE(overlap(d, other_seed.scenarios).empty());
  std::remove(path.c_str());
}

TEST(ScenarioPool, BadFilesAreRefusedByName) {
  const std::string path = testing::TempDir() + "/empty.jsonl";
  { std::ofstream(path) << "\n"; }
  try {
    read_pool(path);
    FAIL();
  } catch (const ScenarioPoolError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_pool("/nonexistent/pool.jsonl"), ScenarioPoolError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace atc::trainer
