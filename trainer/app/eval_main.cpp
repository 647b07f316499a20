// atc-eval: evaluates a trained policy or a baseline on conflict scenarios (ICD, Programs); the
// run is eval_run.cpp's.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <string_view>

#include "atc/common/program.hpp"
#include "atc/git_revision.hpp"
#include "eval_run.hpp"

namespace {

constexpr const char* kProgram = "atc-eval";

constexpr std::string_view kAbout =
    "atc-eval: evaluates a trained policy (model file) or a baseline on conflict scenarios and "
    "reports the figures of PAPER_NOTES: success and its 95 % interval, mean reward, the "
    "command mix, the pair's closest approach, neighbour losses the commands cause, decision "
    "time";

// Declares the options, parses them, runs.
int program(CLI::App& app, int argc, char** argv) {
  atc::trainer::app::EvalOptions o;
  CLI::Option* model =
      app.add_option("--model", o.model,
                     "model file (default: deploy/models/atc-dqn.bin beside the build, else "
                     "/usr/share/atc/models/atc-dqn.bin)");
  CLI::Option* policy =
      app.add_option("--policy", o.policy,
                     "a baseline instead of a model: noop, random, rules or search")
          ->check(CLI::IsMember({"noop", "random", "rules", "search"}));
  model->excludes(policy);
  atc::trainer::app::add_pool_options(app, o.pool);
  app.add_flag("--json", o.json, "one JSON object on the last stdout line");
  app.add_flag("--noise", o.noise,
               "re-fly each solved episode with surveillance error: position sigma 40 m, altitude "
               "in 25 ft steps, ground speed sigma 1 m/s, track sigma 0.5 deg");
  app.add_flag("--perturb", o.perturb,
               "re-fly each solved episode with performance error of the flown aircraft: mass "
               "+-10 %, climb/descent rates +-20 %, speed +-2 %");
  app.add_option("--seed-uncertainty", o.seed_uncertainty,
                 "seed of the --noise / --perturb draws (default 0)");
  app.add_flag("--solvable", o.solvable,
               "also run the search baseline to count the scenarios it solves");
  app.add_option("--search-checks-per-s", o.search_checks_per_s,
                 "the search's budget (the search baseline's, and the verified model's when no "
                 "single command verifies): episodes flown per data second before the first "
                 "loss, at least one per command (default 2)")
      ->check(CLI::PositiveNumber);
  app.add_option("--policy-seed", o.policy_seed, "seed of the random baseline (default 1)");
  CLI::Option* verify_top =
      app.add_option("--verify-top", o.verify_top,
                     "with a model: the service's procedure, the K best commands by Q checked with "
                     "the separation check, then the rest in Q order; the first that keeps "
                     "separation is given; if none does, the first command of the search's plan, "
                     "and if it finds none, no command (default 0: the network's best, "
                     "unchecked)")
          ->check(CLI::Range(std::size_t{1}, std::size_t{1000}))
          ->excludes(policy);
  app.add_flag("--verify-bounds", o.verify_bounds,
               "with --verify-top: a command is verified only if it also keeps separation when "
               "the pair flies at the bounds of --perturb's performance error (rates +-20 %, "
               "speed +-2 %)")
      ->needs(verify_top);
  app.add_option("--out", o.out, "also write the report with every episode (JSON) to this file");

  app.parse(argc, argv);
  return atc::trainer::app::run_eval(o);
}

}  // namespace

int main(int argc, char** argv) {
  return atc::common::run_program(kProgram, kAbout, {ATC_VERSION, ATC_GIT_REVISION},
                                  [&](CLI::App& app) { return program(app, argc, argv); });
}
