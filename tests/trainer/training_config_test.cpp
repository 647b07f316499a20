// The training configuration: the reference profile, overlays, errors naming line and key, hash.
#include "atc/trainer/training_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "atc/simulator/units.hpp"

namespace atc::trainer {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_training_config(text, "t.toml", reference_config());
  } catch (const TrainingConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TrainingConfig, TheReferenceProfileIsTheStableBaselines2ReadingOfTable3) {
  const TrainingConfig c = reference_config();
  EXPECT_EQ(c.learner.steps, 30000);
  EXPECT_DOUBLE_EQ(c.learner.learning_rate, 5e-4);
  EXPECT_DOUBLE_EQ(c.learner.adam.learning_rate, 5e-4);
  EXPECT_EQ(c.learner.buffer_size, 50000);
  EXPECT_EQ(c.learner.batch_size, 16);
  EXPECT_DOUBLE_EQ(c.learner.gamma, 0.99);
  EXPECT_EQ(c.learner.learning_starts, 1000);
  EXPECT_EQ(c.learner.target_update_interval, 500);
  EXPECT_DOUBLE_EQ(c.learner.exploration_fraction, 0.1);
  EXPECT_DOUBLE_EQ(c.learner.exploration_final_eps, 0.02);
  EXPECT_DOUBLE_EQ(c.learner.grad_norm_clipping, 10.0);
  EXPECT_TRUE(c.learner.double_q);
  EXPECT_FALSE(c.learner.prioritized_replay.enabled);
  EXPECT_EQ(c.learner.n_step, 1);
  EXPECT_FALSE(c.dueling);
  EXPECT_EQ(c.hidden1, 64);
  EXPECT_EQ(c.environment.max_periods, 5);
  EXPECT_DOUBLE_EQ(c.environment.period_s, 60.0);
  EXPECT_DOUBLE_EQ(c.environment.reward.p_fail, -100.0);
  EXPECT_NEAR(c.environment.reward.v_max_mps, simulator::kt_to_mps(30.0), 1e-12);
  EXPECT_EQ(c.encoder, policy::EncoderKind::kGrid);
  const policy::QFunction net = network_of(c);
  ASSERT_NE(net.grid(), nullptr);
  EXPECT_EQ(net.grid()->shape().inputs, 64000u);
  EXPECT_EQ(net.outputs(), 40u);
}

TEST(TrainingConfig, TheRelativeEncoderTakesItsElementLayersFromSetHidden) {
  const TrainingConfig c = parse_training_config(
      "[network]\nencoder = \"relative\"\nset_hidden = [32, 16]\nhidden = [48, 24]\n", "t.toml",
      reference_config());
  EXPECT_EQ(c.encoder, policy::EncoderKind::kRelative);
  const policy::QFunction net = network_of(c);
  ASSERT_NE(net.relative(), nullptr);
  const policy::SetQNetworkShape& s = net.relative()->shape();
  EXPECT_EQ(s.set_hidden1, 32u);
  EXPECT_EQ(s.set_hidden2, 16u);
  EXPECT_EQ(s.hidden1, 48u);
  EXPECT_EQ(s.hidden2, 24u);
  EXPECT_EQ(s.outputs, 40u);
  EXPECT_NE(config_hash(c), config_hash(reference_config()));
  EXPECT_EQ(to_json(c).at("network").at("encoder"), "relative");
}

TEST(TrainingConfig, AFileChangesOnlyTheKeysItSets) {
  const TrainingConfig c = parse_training_config(
      "[learner]\nlearning_rate = 1e-3\n[reward]\np_fail = -50\n", "t.toml", reference_config());
  EXPECT_DOUBLE_EQ(c.learner.learning_rate, 1e-3);
  EXPECT_DOUBLE_EQ(c.learner.adam.learning_rate, 1e-3);
  EXPECT_DOUBLE_EQ(c.environment.reward.p_fail, -50.0);  // an integer is a number
  EXPECT_EQ(c.learner.batch_size, 16);
  EXPECT_NE(config_hash(c), config_hash(reference_config()));
  EXPECT_EQ(config_hash(reference_config()), config_hash(reference_config()));
  EXPECT_EQ(config_hash(reference_config()).size(), 64u);
}

TEST(TrainingConfig, ErrorsNameTheLineAndTheKey) {
  EXPECT_EQ(error_of("[learner]\nlearning_rat = 1e-3\n"),
            "t.toml:2: learner.learning_rat = 0.001: unknown key");
  EXPECT_EQ(error_of("[learnr]\nsteps = 1\n"), "t.toml:1: learnr: unknown table");
  EXPECT_EQ(error_of("\n[learner]\nsteps = \"many\"\n"),
            "t.toml:3: learner.steps = \"many\": expected an integer");
  EXPECT_EQ(error_of("[learner]\ngamma = 1.5\n"), "t.toml:2: learner.gamma = 1.5: must be 0 to 1");
  EXPECT_EQ(error_of("[learner]\ndouble_q = 1\n"),
            "t.toml:2: learner.double_q = 1: expected true or false");
  EXPECT_EQ(error_of("[network]\nhidden = [64]\n"),
            "t.toml:2: network.hidden = [64]: must hold 2 integers");
  EXPECT_EQ(error_of("[learner]\ncheckpoints = [5, 3]\n"),
            "t.toml:2: learner.checkpoints must be increasing");
  EXPECT_EQ(error_of("[environment]\naction_table = \"mine\"\n"),
            "t.toml:2: environment.action_table: unknown table \"mine\" (known: paper)");
  EXPECT_NE(error_of("[learner\nsteps = 1\n").find("t.toml:1: "), std::string::npos);
  EXPECT_EQ(error_of("[reward]\ncommand_reward = \"always\"\n"),
            "t.toml:2: reward.command_reward = \"always\": must be one of final_period, "
            "every_period");
  EXPECT_EQ(error_of("[learner.prioritized_replay]\nalpha = -1\n"),
            "t.toml:2: learner.prioritized_replay.alpha = -1: must be 0 to 1");
  EXPECT_EQ(error_of("[reward]\nv_min_kt = 40\n"),
            "t.toml:2: reward.v_min_kt = 40 must be below reward.v_max_kt = 30");
  EXPECT_EQ(error_of("[network]\nencoder = \"egocentric\"\n"),
            "t.toml:2: network.encoder = \"egocentric\": must be one of grid, relative");
  EXPECT_EQ(error_of("[network]\nencoder = \"relative\"\ndueling = true\n"),
            "t.toml:3: network.dueling is for the grid encoder only");
  EXPECT_EQ(error_of("[learner]\nn_step = 3\n[learner.prioritized_replay]\nenabled = true\n"),
            "t.toml:2: learner.n_step > 1 with prioritised replay is not supported: choose one");
}

TEST(TrainingConfig, TheReferenceProfileFileIsTheKeyTablesDefaultFile) {
  // trainer/profiles/reference.toml: the profile as researchers read it, every key commented.
  std::ifstream in(std::string(ATC_PROFILES_DIR) + "/reference.toml");
  ASSERT_TRUE(in) << "trainer/profiles/reference.toml";
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(file, default_training_file());
  const TrainingConfig read = parse_training_config(file, "reference.toml", TrainingConfig{});
  EXPECT_EQ(config_hash(read), config_hash(reference_config()));
}

TEST(TrainingConfig, AMissingFileIsNamed) {
  try {
    read_training_config("/nonexistent/x.toml");
    FAIL();
  } catch (const TrainingConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/x.toml: cannot open the configuration file");
  }
}

TEST(TrainingConfig, TheJsonFormHasTheTomlFilesKeys) {
  const nlohmann::json j = to_json(reference_config());
  EXPECT_EQ(j.at("learner").at("steps"), 30000);
  EXPECT_EQ(j.at("network").at("hidden"), nlohmann::json::array({64, 64}));
  EXPECT_EQ(j.at("environment").at("action_table"), "paper");
}

TEST(TrainingConfig, EverySensitivityProfileChangesOneThingOfTheReference) {
  // trainer/profiles/sensitivity/*.toml, the runs of the paper's figures 5 and 6 (reproduce.sh).
  const nlohmann::json reference = to_json(reference_config());
  int profiles = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(ATC_PROFILES_DIR) + "/sensitivity")) {
    if (entry.path().extension() != ".toml") continue;
    ++profiles;
    const nlohmann::json c = to_json(read_training_config(entry.path().string()));
    const nlohmann::json diff = nlohmann::json::diff(reference, c);
    EXPECT_EQ(diff.size(), 1u) << entry.path() << ": " << diff.dump();
  }
  EXPECT_EQ(profiles, 6);
}

}  // namespace
}  // namespace atc::trainer
