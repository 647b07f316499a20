// atc-label: labels the start of every scenario of a pool with each action's outcome (the
// environment's own test), into a file that later training runs and diagnoses reuse.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>

#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"
#include "atc/common/program.hpp"
#include "atc/git_revision.hpp"
#include "atc/trainer/start_labels.hpp"
#include "pool_options.hpp"

namespace {

constexpr const char* kProgram = "atc-label";

constexpr std::string_view kAbout =
    "atc-label: flies each of the 40 actions for period 0 from every scenario's start and labels "
    "it by the environment's own test (resolves, loss in the period, still open, masked), nominal "
    "model; the labels file names the pool by its digest and the decision process it was made "
    "under";

struct Options {
  atc::trainer::app::PoolOptions pool;
  std::string config;
  std::string out;
  unsigned threads = 0;
  bool json = false;
};

int run(const Options& o) {
  using atc::trainer::ScenarioPool;
  atc::trainer::app::require_pool(o.pool);  // before --out is worked out from it
  const std::string out =
      !o.out.empty() ? o.out : (o.pool.scenarios.empty() ? "" : o.pool.scenarios + ".labels.jsonl");
  if (out.empty()) throw atc::common::UsageError("a generated pool needs --out FILE");
  const atc::trainer::TrainingConfig config = o.config.empty()
                                                  ? atc::trainer::reference_config()
                                                  : atc::trainer::read_training_config(o.config);
  // Refused before the labelling, not after it.
  if (!std::ofstream(out, std::ios::app))
    throw atc::trainer::StartLabelsError(out + ": cannot be written");
  const ScenarioPool pool = atc::trainer::app::load_pool(o.pool);
  const auto started = std::chrono::steady_clock::now();
  const auto progress = [&](std::size_t done, std::size_t total) {
    if (done % 500 != 0 && done != total) return;
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    atc::common::log_info(
        "{} / {} scenarios labelled, ETA {:.0f} s", done, total,
        elapsed_s / static_cast<double>(done) * static_cast<double>(total - done));
  };
  const atc::trainer::StartLabels labels =
      atc::trainer::label_start_states(pool, config, o.threads, progress);
  atc::trainer::write_start_labels(out, labels);
  nlohmann::json summary = atc::trainer::summarize(labels);
  summary["labels"] = out;
  summary["wall_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (o.json) {
    std::printf("%s\n", summary.dump().c_str());
  } else {
    std::printf(
        "%zu scenarios labelled into %s in %.1f s: %zu (%.1f %%) resolvable at the start, "
        "%.1f resolving actions each on average\n",
        summary["scenarios"].get<std::size_t>(), out.c_str(), summary["wall_s"].get<double>(),
        summary["resolvable"].get<std::size_t>(), 100.0 * summary["resolvable_share"].get<double>(),
        summary["resolving_per_scenario"].get<double>());
  }
  return 0;
}

// Declares the options, parses them, runs.
int program(CLI::App& app, int argc, char** argv) {
  Options o;
  atc::trainer::app::add_pool_options(app, o.pool);
  app.add_option("--config", o.config,
                 "training configuration (TOML) whose decision process labels (default: the "
                 "reference profile)");
  app.add_option("--out", o.out,
                 "the labels file (default: beside the scenario file, FILE.labels.jsonl)");
  app.add_option("--threads", o.threads, "labelling threads (default: one per core)")
      ->check(CLI::Range(1U, 256U));
  app.add_flag("--json", o.json, "one JSON object on the last stdout line");
  app.parse(argc, argv);
  return run(o);
}

}  // namespace

int main(int argc, char** argv) {
  return atc::common::run_program(kProgram, kAbout, {ATC_VERSION, ATC_GIT_REVISION},
                                  [&](CLI::App& app) { return program(app, argc, argv); });
}
