// atc-loop: the whole system in its loop on scenarios, its losses of separation classed (thin
// main: options, run, report).

#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>
#include <optional>
#include <string_view>

#include "atc/common/child_process.hpp"
#include "atc/common/input_error.hpp"
#include "atc/common/program.hpp"
#include "atc/common/stop_signal.hpp"
#include "atc/dds/private_domain.hpp"
#include "atc/git_revision.hpp"
#include "atc/simulator/scenario_generator.hpp"
#include "loop_run.hpp"

namespace {

constexpr std::string_view kAbout =
    "atc-loop: flies each scenario with the real programs on a private loopback DDS domain "
    "(atc-sim flying and obeying clearances after --reaction-delay, atc-advisor advising, "
    "atc-controller clearing the first verified resolution after --delay), paced by the "
    "service (atc-sim never more than 1 data second ahead of what atc-advisor and "
    "atc-controller have done; the service's wall time counts one for one), and flies the "
    "same scenario without advice in this process as its baseline. A scenario flies until "
    "its last conflict has ended and 300 s past its last clearance's window (its loss + "
    "300 s), and past its baseline's losses. Losses of separation (10 km, 300 m, on the true "
    "states at every data second) are classed: present (a baseline loss of the pair began "
    "within --min-warning of the start), unresolved (it overlaps a later baseline loss of the "
    "pair), induced (otherwise); overlap within 30 s. --json prints the figures (docs/ICD.md); "
    "--out DIR keeps conflicts.csv (a row per pair advised or in loss), the topics heard as "
    "JSON Lines, the scenarios and the programs' logs.";

// Declares the options, parses them, runs.
int program(CLI::App& app, int argc, char** argv) {
  // SIGINT and SIGTERM stop the run, and the programs it started with it. A broken pipe to a
  // child that died is reported by its exit, not by this signal.
  const std::atomic<bool>& stop = atc::common::stop_on_signals();
  std::signal(SIGPIPE, SIG_IGN);
  atc::service::loop::LoopOptions o;
  bool json = false;
  std::optional<std::int64_t> domain;
  CLI::Option* scenarios = app.add_option("--scenarios", o.scenarios_file, "scenario file (ICD)");
  CLI::Option* generate = app.add_option("--generate", o.generate, "N generated scenarios");
  app.add_option("--seed", o.seed,
                 "seed of the generated scenarios, the surveillance noise and the performance "
                 "perturbation (as atc-sim's)");
  scenarios->excludes(generate);
  app.add_flag("--plausible", o.plausible, atc::simulator::kPlausibleHelp)->needs(generate);
  app.add_option("--config", o.config_file, "atc-advisor's configuration file");
  CLI::Option* model = app.add_option("--model", o.model_file, "atc-advisor's model file");
  app.add_flag("--no-model", o.no_model, "atc-advisor searches only")->excludes(model);
  app.add_option("--delay", o.delay_s, "atc-controller's data seconds to a clearance (default 5)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--reaction-delay", o.reaction_delay_s,
                 "the pilot's data seconds from a clearance to the manoeuvre (default 5)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--act-delay", o.act_delay_s,
                 "the time to act atc-advisor verifies for, data seconds (default --delay + "
                 "--reaction-delay; larger: a quicker controller and pilot than it assumes)")
      ->check(CLI::Range(0.0, 120.0));
  app.add_flag("--noise", o.noise,
               "surveillance error on the tracks (atc-sim run --noise); losses stay on the true "
               "states");
  app.add_flag("--perturb", o.perturb,
               "performance error of the flown aircraft (atc-sim run --perturb), the baseline "
               "flown with the same aircraft");
  app.add_option("--min-warning", o.min_warning_s,
                 "data seconds from the start within which a baseline loss is present, not "
                 "resolvable (default 120)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--max-duration", o.max_duration_s,
                 "data seconds a scenario flies at most (default 1500)")
      ->check(CLI::Range(60.0, 86400.0));
  app.add_option("--domain", domain,
                 "the private DDS domain, 0..231 (default the first free of 221..231 from 221 + "
                 "process id mod 11; atc-advisor's participant ids do not fit the ports of domain "
                 "232)")
      ->check(CLI::Range(0, 231));
  app.add_option("--profile", o.profile,
                 "Fast DDS profile: local, local-udp or local-shm (default local)")
      ->check(CLI::IsMember({"local", "local-udp", "local-shm"}));
  app.add_option("--out", o.out_dir, "directory for conflicts.csv, the topics and the logs");
  app.add_flag("--json", json, "the figures as one JSON object, the last line on stdout");
  app.parse(argc, argv);
  if (o.scenarios_file.empty() && !o.generate)
    throw atc::common::UsageError("give --scenarios FILE or --generate N --seed S");
  // Leased for the run: another atc-loop or atc-shadow run on this machine holds its own.
  const atc::dds::PrivateDomain leased = atc::dds::PrivateDomain::lease(
      domain ? std::optional<int>(static_cast<int>(*domain)) : std::nullopt);
  o.domain = leased.id();
  o.bin_dir = atc::common::executable_dir();  // atc-sim, atc-advisor, atc-controller beside it
  const nlohmann::ordered_json report = atc::service::loop::run_loop(o, stop);
  if (json) std::cout << report.dump() << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return atc::common::run_program("atc-loop", kAbout, {ATC_VERSION, ATC_GIT_REVISION},
                                  [&](CLI::App& app) { return program(app, argc, argv); });
}
