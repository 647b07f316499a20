// atc-eval's run: the decider, the scenarios, the evaluation and the report.
#include "eval_run.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"
#include "atc/policy/model_file.hpp"
#include "atc/policy/policy.hpp"
#include "atc/trainer/evaluation.hpp"
#include "atc/trainer/scenario_pool.hpp"
#include "atc/trainer/training_config.hpp"

namespace atc::trainer::app {

namespace {

// The shipped model next to the build or the installation.
std::string default_model() {
  std::vector<std::filesystem::path> candidates;
  std::error_code ec;
  const auto exe = std::filesystem::canonical("/proc/self/exe", ec);
  if (!ec)
    candidates.push_back(
        (exe.parent_path() / "../../deploy/models/atc-dqn.bin").lexically_normal());
  candidates.emplace_back("/usr/share/atc/models/atc-dqn.bin");
  std::string looked;
  for (const auto& c : candidates) {
    if (std::filesystem::is_regular_file(c, ec)) return c.string();
    looked += (looked.empty() ? "" : " and ") + c.string();
  }
  throw atc::common::InputError("no --model or --policy given and no model at " + looked);
}

void print_progress(const EvaluationProgress& p) {
  if (p.done % 50 != 0 && p.done != p.total) return;
  if (p.total < 50 && p.done != p.total) return;
  const double rate = p.done == 0 ? 0.0 : p.elapsed_s / static_cast<double>(p.done);
  const double eta_s = rate * static_cast<double>(p.total - p.done);
  atc::common::log_info(
      "{} {} / {} scenarios, {} solved ({:.1f} %), ETA {:.0f} s", p.phase, p.done, p.total,
      p.solved,
      p.done == 0 ? 0.0 : 100.0 * static_cast<double>(p.solved) / static_cast<double>(p.done),
      eta_s);
}

std::string figure(const nlohmann::json& v, int decimals) {
  if (v.is_null()) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v.get<double>());
  return buf;
}

void print_summary(const nlohmann::json& j) {
  const auto line = [](const std::string& name, const std::string& value) {
    std::printf("  %-20s %s\n", name.c_str(), value.c_str());
  };
  const std::string model =
      j["model_id"].is_null() ? "" : " (model " + j["model_id"].get<std::string>() + ")";
  std::printf("atc-eval: policy %s%s on %s scenarios\n", j["policy"].get<std::string>().c_str(),
              model.c_str(), j["scenarios"].dump().c_str());
  line("success", j["solved"].dump() + " / " + j["scenarios"].dump() + " (" +
                      figure(100.0 * j["success_rate"].get<double>(), 1) + " %), 95 % CI " +
                      figure(100.0 * j["success_ci95"][0].get<double>(), 1) + " .. " +
                      figure(100.0 * j["success_ci95"][1].get<double>(), 1) + " %");
  line("solvable (search)", j["solvable"].is_null() ? "-" : j["solvable"].dump());
  line("mean reward", figure(j["mean_reward"], 3));
  std::string categories;
  for (const auto& [name, c] : j["by_category"].items())
    categories += name + " " + c["solved"].dump() + "/" + c["count"].dump() + "  ";
  line("by category", categories);
  const nlohmann::json& a = j["actions"];
  line("first command", "altitude " + a["altitude"].dump() + ", speed " + a["speed"].dump() +
                            ", heading " + a["heading"].dump() + " (offset " + a["offset"].dump() +
                            ", direct " + a["direct"].dump() + "), none " + a["none"].dump());
  std::string levels, speeds;
  for (const auto& [value, count] : a["altitude_m"].items())
    levels += value + ": " + count.dump() + "  ";
  for (const auto& [value, count] : a["speed_kt"].items())
    speeds += value + ": " + count.dump() + "  ";
  line("level changes, m", levels.empty() ? "-" : levels);
  line("speed changes, kt", speeds.empty() ? "-" : speeds);
  for (const char* key : {"min_h_m", "min_v_m"}) {
    const nlohmann::json& d = j["min_sep"][key];
    line(std::string("closest ") + key,
         "min " + figure(d["min"], 0) + ", p5 " + figure(d["p5"], 0) + ", median " +
             figure(d["median"], 0) + " (" + d["count"].dump() + " episodes)");
  }
  line("neighbour losses", j["neighbour_losses"].dump() + " caused by the commands (in " +
                               j["neighbour_loss_scenarios"].dump() + " episodes)");
  line("decision time", "p50 " + figure(j["decision_p50_us"], 1) + " us, p99 " +
                            figure(j["decision_p99_us"], 1) + " us");
  std::string periods;
  for (const auto& [k, count] : j["periods_used"].items())
    periods += k + ": " + count.dump() + "  ";
  line("periods used", periods);
  if (!j["search_budget_hits"].is_null())
    line("search budget hits", j["search_budget_hits"].dump());
  if (!j["verify_top"].is_null())
    line("verified", "top " + j["verify_top"].dump() +
                         (j["verify_bounds"].get<bool>() ? " at the performance bounds" : "") +
                         "; of the decisions " + j["verified_first_ranked"].dump() +
                         " with the first-ranked command, " + j["verified_beyond_top"].dump() +
                         " found beyond the top, " + j["verified_nominal_only"].dump() +
                         " verified on the nominal model only, " + j["verified_by_search"].dump() +
                         " found by the search, " + j["none_verified"].dump() +
                         " with nothing found (no command); a check p50 " +
                         figure(j["verification_p50_us"], 0) + " us, p99 " +
                         figure(j["verification_p99_us"], 0) + " us");
  if (!j["reflown"].is_null())
    line("re-flown", j["reflown"].dump() + " solved episodes, " + j["reflown_losses"].dump() +
                         " with a loss of separation, " + j["reflown_solved"].dump() +
                         " solved again");
  line("wall time, s", figure(j["wall_s"], 1));
}

}  // namespace

int run_eval(const EvalOptions& o) {
  const TrainingConfig reference = reference_config();
  std::unique_ptr<Decider> decider;
  std::optional<atc::policy::Policy> policy;
  std::optional<std::string> model_id;
  const ModelDecider* verified = nullptr;  // the model's decider, for its verification figures
  if (!o.policy.empty()) {
    const atc::policy::ActionTable table = action_table_of(reference);
    if (o.policy == "noop") decider = std::make_unique<NoopDecider>(table);
    if (o.policy == "random") decider = std::make_unique<RandomDecider>(table, o.policy_seed);
    if (o.policy == "rules") decider = std::make_unique<RulesDecider>(table);
    if (o.policy == "search")
      decider = std::make_unique<SearchDecider>(table, o.search_checks_per_s);
    if (!decider) throw atc::common::UsageError("--policy: unknown policy '" + o.policy + "'");
  } else {
    const std::string path = o.model.empty() ? default_model() : o.model;
    policy = atc::policy::Policy::load(path);
    model_id = atc::policy::model_id_of_file(path);
    auto model_decider = std::make_unique<ModelDecider>(
        *policy, o.verify_top,
        o.verify_bounds ? Verification::kPerformanceBounds : Verification::kNominal,
        o.search_checks_per_s);
    verified = model_decider.get();
    decider = std::move(model_decider);
  }

  std::ofstream out;
  if (!o.out.empty()) {
    out.open(o.out);
    if (!out) throw atc::common::InputError("--out " + o.out + ": cannot be written");
  }

  const ScenarioPool pool = load_pool(o.pool);
  if (policy) {
    const nlohmann::json& training = policy->training();
    if (!training.is_object() || !training.contains("pool")) {
      atc::common::log_warn(
          "the model header records no training pool: cannot check that the test scenarios "
          "were held out");
    } else {
      std::vector<std::string> held;
      try {
        held = overlap(training.at("pool"), pool.scenarios);
      } catch (const nlohmann::json::exception& e) {
        throw atc::common::InputError("the model's training.pool cannot be read: " +
                                      std::string(e.what()));
      }
      if (!held.empty())
        throw atc::common::InputError(
            std::to_string(held.size()) + " of the " + std::to_string(pool.scenarios.size()) +
            " test scenarios were in the model's training pool (first: " + held.front() +
            "); test on scenarios it was not trained on");
    }
  }

  EvaluationOptions options;
  options.settings = reference.environment;
  options.noise = o.noise;
  options.perturb = o.perturb;
  options.uncertainty_seed = o.seed_uncertainty;
  options.solvable = o.solvable;
  options.search_checks_per_s = o.search_checks_per_s;
  options.progress = print_progress;
  EvaluationReport report = evaluate(pool.scenarios, *decider, options);
  report.model_id = model_id;
  if (policy) report.encoder = policy->encoder().name();
  if (verified != nullptr && o.verify_top > 0) {
    report.verify_top = o.verify_top;
    report.verify_bounds = o.verify_bounds;
    report.verified_first_ranked = verified->first_ranked();
    report.verified_beyond_top = verified->beyond_top();
    report.verified_nominal_only = verified->nominal_only();
    report.verified_by_search = verified->found_by_search();
    report.none_verified = verified->none_verified();
    report.verification_us = verified->verification_us();
  }

  const nlohmann::json j = to_json(report);
  if (out.is_open()) {
    out << to_json(report, true).dump(2) << '\n';
    if (!out.flush()) throw std::runtime_error("--out " + o.out + ": write failed");
  }
  if (o.json) {
    std::printf("%s\n", j.dump().c_str());
  } else {
    print_summary(j);
  }
  std::fflush(stdout);
  return 0;
}

}  // namespace atc::trainer::app
