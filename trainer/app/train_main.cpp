// atc-train: trains the paper's DQN on a scenario pool, writing the model, the log and the plots.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string_view>

#include "atc/common/program.hpp"
#include "atc/git_revision.hpp"
#include "atc/trainer/training_config.hpp"
#include "train_run.hpp"

namespace {

using atc::trainer::app::run_training;
using atc::trainer::app::TrainOptions;

constexpr std::string_view kAbout =
    "atc-train: trains the paper's DQN conflict-resolution policy (CPU)";

// Declares the options, parses them, runs.
int program(CLI::App& app, int argc, char** argv) {
  TrainOptions o;
  app.add_option("--config", o.config,
                 "TOML file overlaying the reference profile (trainer/profiles/reference.toml)")
      ->check(CLI::ExistingFile);
  auto* scenarios = app.add_option("--scenarios", o.scenarios, "training pool: a scenario file");
  auto* generate = app.add_option(
      "--generate", o.generate,
      "training pool: N generated scenarios, the same as atc-sim scenarios --generate N --seed S "
      "(default without --scenarios: 16,865)");
  scenarios->excludes(generate);
  app.add_option("--seed", o.seed,
                 "the run's one seed: the generated pool's, and by name (derive_seed) the "
                 "network-init, exploration, replay and scenario-order streams")
      ->required();
  auto* steps =
      app.add_option("--steps", o.steps, "training steps (default: the configuration's, 30,000)")
          ->check(CLI::PositiveNumber);
  auto* labels = app.add_option(
      "--start-labels", o.start_labels,
      "supervised instead of DQN: the network regressed at each scenario's start on atc-label's "
      "labels of the pool (a resolving or failing action's exact return, an open one's "
      "--open-target)");
  labels->excludes(steps);
  app.add_option("--warm-start", o.warm_start,
                 "DQN from this model file's network (e.g. one atc-train --start-labels made) "
                 "instead of a fresh one; its shape and action table must be the configuration's")
      ->check(CLI::ExistingFile)
      ->excludes(labels);
  app.add_option("--label-targets", o.label_targets,
                 "DQN with label targets: at each scenario's start every action that atc-label's "
                 "labels of the pool say resolves or fails is also regressed on its exact return, "
                 "beside the TD target of the action taken")
      ->check(CLI::ExistingFile)
      ->excludes(labels);
  app.add_option("--epochs", o.epochs, "with --start-labels: passes over the pool (default 30)")
      ->check(CLI::PositiveNumber)
      ->needs(labels);
  app.add_option("--open-target", o.open_target,
                 "with --start-labels: the target of an action that neither resolves nor fails "
                 "in period 0 (default 0)")
      ->needs(labels);
  app.add_option("--out", o.out,
                 "directory for model.bin, train.csv, run.json, checkpoints/, curves and plots")
      ->required();
  app.add_option("--checkpoints", o.checkpoints,
                 "steps at which checkpoints/model-<step>.bin is written (default: the "
                 "configuration's)")
      ->delimiter(',');
  app.add_flag("--no-plots", o.no_plots,
               "do not run gnuplot (curves.csv and curves.gp are still written)");
  app.add_flag_callback(
         "--default-config",
         [] {
           std::printf("%s", atc::trainer::default_training_file().c_str());
           throw CLI::Success();
         },
         "print the reference profile as its commented TOML file (every key, its range and "
         "meaning) and exit")
      ->trigger_on_parse();
  app.parse(argc, argv);
  return o.start_labels.empty() ? run_training(o) : run_supervised(o);
}

}  // namespace

int main(int argc, char** argv) {
  return atc::common::run_program("atc-train", kAbout, {ATC_VERSION, ATC_GIT_REVISION},
                                  [&](CLI::App& app) { return program(app, argc, argv); });
}
