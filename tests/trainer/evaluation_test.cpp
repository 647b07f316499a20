// The evaluation report: its statistics, its consistency, re-flights, and atc-eval's refusal to
// test a model on its training pool.
#include "atc/trainer/evaluation.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "atc/simulator/encounter.hpp"
#include "atc/simulator/scenario_generator.hpp"
#include "atc/trainer/scenario_pool.hpp"
#include "atc/trainer/training_config.hpp"
#include "tiny_policy.hpp"

namespace atc::trainer {
namespace {

policy::ActionTable reference_table() { return action_table_of(reference_config()); }

// Generated scenarios 0..2 of seed 7, and the designed head-on encounter.
const std::vector<simulator::Scenario>& scenarios() {
  static const std::vector<simulator::Scenario> out = [] {
    simulator::ScenarioGenerator generator(7);
    std::vector<simulator::Scenario> v;
    for (std::size_t i = 0; i < 3; ++i) v.push_back(generator.generate(i));
    v.push_back(simulator::make_encounter({}));
    return v;
  }();
  return out;
}

using test::tiny_policy;

TEST(Evaluation, WilsonIntervalMatchesTheHandComputedValue) {
  // 8 of 10, z = 1.96: centre (0.8 + z^2/20) / (1 + z^2/10) = 0.716740, half width
  // z sqrt(0.016 + z^2/400) / (1 + z^2/10) = 0.226578.
  const auto [lo, hi] = wilson_interval(8, 10);
  EXPECT_NEAR(lo, 0.490162, 1e-6);
  EXPECT_NEAR(hi, 0.943318, 1e-6);
  // 0 of n: [0, z^2 / (n + z^2)].
  const auto [lo0, hi0] = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(lo0, 0.0);
  const double z2 = 1.959963984540054 * 1.959963984540054;
  EXPECT_NEAR(hi0, z2 / (10.0 + z2), 1e-12);
  EXPECT_EQ(wilson_interval(0, 0), std::make_pair(0.0, 1.0));
}

TEST(Evaluation, TheReportsCountsAreConsistent) {
  RulesDecider rules(reference_table());
  const EvaluationReport r = evaluate(scenarios(), rules, {});
  const nlohmann::json j = to_json(r);
  ASSERT_EQ(j["scenarios"], scenarios().size());
  EXPECT_GE(r.solved, 1u);  // the head-on encounter at least
  EXPECT_DOUBLE_EQ(j["success_rate"].get<double>(),
                   static_cast<double>(r.solved) / static_cast<double>(r.scenarios));
  ASSERT_TRUE(j["success_ci95"].is_array());
  ASSERT_EQ(j["success_ci95"].size(), 2u);
  EXPECT_LE(j["success_ci95"][0].get<double>(), j["success_rate"].get<double>());
  EXPECT_GE(j["success_ci95"][1].get<double>(), j["success_rate"].get<double>());

  std::size_t by_category = 0, solved_by_category = 0;
  for (const auto& [name, c] : j["by_category"].items()) {
    by_category += c["count"].get<std::size_t>();
    solved_by_category += c["solved"].get<std::size_t>();
  }
  EXPECT_EQ(by_category, r.scenarios);
  EXPECT_EQ(solved_by_category, r.solved);
  EXPECT_EQ(j["by_category"]["reciprocal"]["count"].get<std::size_t>() >= 1, true);  // head-on

  const nlohmann::json& a = j["actions"];
  EXPECT_EQ(a["altitude"].get<std::size_t>() + a["speed"].get<std::size_t>() +
                a["heading"].get<std::size_t>() + a["none"].get<std::size_t>(),
            r.solved);
  EXPECT_EQ(a["offset"].get<std::size_t>() + a["direct"].get<std::size_t>(),
            a["heading"].get<std::size_t>());
  std::size_t levels = 0;
  for (const auto& [value, count] : a["altitude_m"].items()) levels += count.get<std::size_t>();
  EXPECT_EQ(levels, a["altitude"].get<std::size_t>());

  std::size_t periods = 0;
  for (const auto& [k, count] : j["periods_used"].items()) periods += count.get<std::size_t>();
  EXPECT_EQ(periods, r.scenarios);

  double reward = 0.0;
  for (const EvaluatedEpisode& e : r.episodes) reward += e.reward;
  EXPECT_NEAR(j["mean_reward"].get<double>(), reward / static_cast<double>(r.scenarios), 1e-12);
  // Solved episodes keep separation: their closest approach respects the minima.
  EXPECT_LE(j["min_sep"]["min_v_m"]["count"].get<std::size_t>(), r.solved);
  if (!r.min_h_m.empty()) {
    EXPECT_GE(j["min_sep"]["min_h_m"]["min"].get<double>(), 10000.0);
  }
  if (!r.min_v_m.empty()) {
    EXPECT_GE(j["min_sep"]["min_v_m"]["min"].get<double>(), 300.0 - 1e-6);
  }

  EXPECT_EQ(j["policy"], "rules");
  EXPECT_TRUE(j["model_id"].is_null());
  EXPECT_TRUE(j["decision_p50_us"].is_null());
  EXPECT_TRUE(j["decision_p99_us"].is_null());
  EXPECT_TRUE(j["solvable"].is_null());
  EXPECT_TRUE(j["search_budget_hits"].is_null());
  EXPECT_TRUE(j["reflown"].is_null());
  EXPECT_TRUE(j["neighbour_losses"].is_number_unsigned());
  EXPECT_FALSE(j.contains("episodes"));
  EXPECT_EQ(to_json(r, true)["episodes"].size(), r.scenarios);
}

TEST(Evaluation, NoCommandSolvesNothingAndCausesNoNeighbourLoss) {
  NoopDecider noop(reference_table());
  const EvaluationReport r = evaluate(scenarios(), noop, {});
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(r.solved, 0u);
  EXPECT_EQ(j["success_rate"].get<double>(), 0.0);
  EXPECT_EQ(j["neighbour_losses"].get<std::size_t>(), 0u);
  EXPECT_EQ(j["min_sep"]["min_h_m"]["count"].get<std::size_t>(), 0u);
  EXPECT_TRUE(j["min_sep"]["min_h_m"]["min"].is_null());
  EXPECT_EQ(j["periods_used"]["5"].get<std::size_t>(), r.scenarios);
  EXPECT_DOUBLE_EQ(r.mean_reward, -1.0);
}

TEST(Evaluation, ReflownRunsFlyEverySolvedEpisodeAgain) {
  RulesDecider rules(reference_table());
  EvaluationOptions options;
  options.perturb = true;
  options.uncertainty_seed = 3;
  const EvaluationReport r = evaluate(scenarios(), rules, options);
  const nlohmann::json j = to_json(r);
  ASSERT_TRUE(j["reflown"].is_number_unsigned());
  EXPECT_EQ(j["reflown"].get<std::size_t>(), r.solved);
  EXPECT_LE(j["reflown_losses"].get<std::size_t>(), r.solved);
  EXPECT_TRUE(j["perturb"].get<bool>());
  std::size_t marked = 0;
  for (const EvaluatedEpisode& e : r.episodes) {
    EXPECT_EQ(e.reflown_loss.has_value(), e.solved) << e.id;
    if (e.reflown_loss && *e.reflown_loss) ++marked;
  }
  EXPECT_EQ(marked, j["reflown_losses"].get<std::size_t>());
}

TEST(Evaluation, TheSearchReportsWhatItSolvesAsSolvable) {
  SearchDecider search(reference_table());
  const std::vector<simulator::Scenario> two(scenarios().begin() + 2, scenarios().end());
  const nlohmann::json j = to_json(evaluate(two, search, {}));
  EXPECT_EQ(j["policy"], "search");
  EXPECT_EQ(j["solvable"], j["solved"]);
  EXPECT_TRUE(j["search_budget_hits"].is_number_unsigned());

  RulesDecider rules(reference_table());
  EvaluationOptions options;
  options.solvable = true;
  const nlohmann::json k = to_json(evaluate(two, rules, options));
  EXPECT_EQ(k["solvable"], j["solved"]);
  EXPECT_TRUE(k["search_budget_hits"].is_null());
}

TEST(Evaluation, AModelReportsItsDecisionTimes) {
  const policy::Policy policy = tiny_policy(nlohmann::json::object());
  ModelDecider model(policy);
  const std::vector<simulator::Scenario> one{scenarios().back()};
  int progress_calls = 0;
  EvaluationOptions options;
  options.progress = [&](const EvaluationProgress& p) {
    ++progress_calls;
    EXPECT_EQ(p.total, 1u);
  };
  const EvaluationReport r = evaluate(one, model, options);
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j["policy"], "model");
  ASSERT_TRUE(j["decision_p50_us"].is_number());
  EXPECT_GT(j["decision_p50_us"].get<double>(), 0.0);
  EXPECT_GE(j["decision_p99_us"].get<double>(), j["decision_p50_us"].get<double>());
  EXPECT_EQ(j["decisions"].get<int>(), r.episodes.front().periods);
  EXPECT_EQ(progress_calls, 1);
}

// atc-eval itself: a model trained on a generated pool refuses that pool and takes another.
int run_eval(const std::string& arguments, const std::filesystem::path& dir, std::string& err) {
  const std::string command = std::string(ATC_EVAL_PATH) + " " + arguments + " > " +
                              (dir / "out").string() + " 2> " + (dir / "err").string();
  const int status = std::system(command.c_str());
  std::ifstream in(dir / "err");
  std::stringstream text;
  text << in.rdbuf();
  err = text.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Evaluation, AtcEvalRefusesTheModelsTrainingPool) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("atc_eval_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
       std::to_string(std::rand()));
  std::filesystem::create_directories(dir);
  const std::string trained = (dir / "trained.bin").string();
  const std::string unknown = (dir / "unknown.bin").string();
  tiny_policy({{"pool", {{"source", "generate"}, {"seed", 5}, {"count", 3}, {"digest", "x"}}}})
      .save(trained);
  tiny_policy({{"seed", 1}}).save(unknown);

  std::string err;
  EXPECT_EQ(run_eval("--model " + trained + " --generate 2 --seed 5 --json", dir, err), 2) << err;
  EXPECT_NE(err.find("training pool"), std::string::npos) << err;
  EXPECT_NE(err.find("g5_000000"), std::string::npos) << err;
  EXPECT_EQ(run_eval("--model " + trained + " --generate 1 --seed 6 --json", dir, err), 0) << err;
  EXPECT_EQ(run_eval("--model " + unknown + " --generate 1 --seed 5 --json", dir, err), 0) << err;
  EXPECT_NE(err.find("no training pool"), std::string::npos) << err;
  std::ifstream out(dir / "out");
  std::string line, last;
  while (std::getline(out, line)) last = line;
  const nlohmann::json j = nlohmann::json::parse(last);
  EXPECT_EQ(j["policy"], "model");
  EXPECT_TRUE(j["model_id"].is_string());
  EXPECT_EQ(j["model_id"].get<std::string>(), policy::model_id_of_file(unknown));
  EXPECT_EQ(j["encoder"], "grid-20x20x20-v1");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace atc::trainer
