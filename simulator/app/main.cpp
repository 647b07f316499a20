// atc-sim: generate, fly, probe and benchmark conflict scenarios.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "atc/common/program.hpp"
#include "atc/git_revision.hpp"
#include "atc/simulator/scenario_generator.hpp"
#include "sim_commands.hpp"

namespace {

std::string default_shared_dir(const char* argv0) {
  if (const char* env = std::getenv("ATC_SHARED_DIR")) return env;
  std::error_code ec;
  const auto exe = std::filesystem::canonical("/proc/self/exe", ec);
  if (!ec) return (exe.parent_path() / "../../../shared").lexically_normal().string();
  return std::filesystem::path(argv0).parent_path().string() + "/../../../shared";
}

void add_source(CLI::App* cmd, atc::simulator::app::ScenarioSource& source, bool allow_file) {
  if (allow_file) cmd->add_option("--scenarios", source.file, "scenario file (JSON Lines, ICD)");
  cmd->add_option("--generate", source.generate, "generate N conflict scenarios");
  cmd->add_option("--seed", source.seed, "seed of the generated scenarios (ids g<seed>_<index>)");
  cmd->add_option(
      "--airways", source.airways_file,
      "build scenarios on real airways (earth_awy.dat format) instead of the synthetic network");
  cmd->add_option("--region", source.region,
                  "box of the real airways: lat_min,lat_max,lon_min,lon_max");
  cmd->add_flag("--plausible", source.generator.plausible, atc::simulator::kPlausibleHelp);
}

constexpr std::string_view kAbout =
    "atc-sim: the point-mass flight model (CVODE), conflict scenarios, the pseudo-pilot";

// Declares the options, parses them, runs.
int program(CLI::App& app, int argc, char** argv) {
  using namespace atc::simulator::app;
  app.require_subcommand(1);

  ScenariosOptions scen;
  scen.shared_dir = default_shared_dir(argv[0]);
  CLI::App* scenarios = app.add_subcommand("scenarios", "generate conflict scenarios (JSON Lines)");
  add_source(scenarios, scen.source, false);
  scenarios->add_option("--out", scen.out,
                        "scenario file to write (default: stdout unless --json)");
  scenarios->add_flag("--stats", scen.stats, "report the set's statistics");
  scenarios->add_flag("--json", scen.json, "statistics as one JSON object on the last stdout line");
  // A differently configured generator, for evaluation sets (each absent option: the default).
  GeneratorOptions& gen = scen.source.generator;
  scenarios->add_option("--mix", gen.mix,
                        "same:A,reciprocal:B,crossing:C: exactly A, B and C pairs of each category "
                        "in an interleaved order (A+B+C scenarios; --generate, if given, must "
                        "equal the sum); default: drawn with shares 0.30/0.35/0.35");
  scenarios->add_option("--aircraft", gen.aircraft,
                        "MIN-MAX aircraft in the 200 km box at the conflict time, pair included, "
                        "2 <= MIN <= MAX <= 60 (default 10-30; 25-30 for a dense set)");
  scenarios->add_option("--blocked-share", gen.blocked_share,
                        "share 0..1 of scenarios given a neighbour 300 m above or below a pair "
                        "aircraft that blocks a +-300 m level change (retried until it does); "
                        "others may be blocked by chance. 1 for a blocked set. Default: 0.35 "
                        "given such a neighbour, not retried");
  scenarios->add_flag("--block-both-levels", gen.block_both_levels,
                      "a blocked scenario has a neighbour 300 m above and one 300 m below the "
                      "blocked pair aircraft (with --blocked-share or --plausible: retried until "
                      "both its +-300 m changes are blocked)");
  scenarios->add_option("--level-change-share", gen.level_change_share,
                        "share 0..1 of pairs with one aircraft changing level (default 0.35)");
  scenarios->add_option("--shared-dir", scen.shared_dir,
                        "folder with realdata/ for the real-airway figures");

  DetectOptions det;
  CLI::App* detect =
      app.add_subcommand("detect", "conflict probe over each scenario (no commands)");
  detect->add_option("--scenarios", det.scenarios, "scenario file")->required();
  detect->add_option("--method", det.method,
                     "intent (fly the flight plans) or state (straight lines)");
  detect->add_option("--horizon", det.horizon_s, "look-ahead, s (default 600)");

  BenchOptions bench;
  CLI::App* bench_cmd = app.add_subcommand("bench", "measure the flight model on one core");
  bench_cmd->add_flag("--json", bench.json, "one JSON object on the last stdout line");
  bench_cmd->add_option("--repeats", bench.repeats, "repeats per figure (median)")
      ->check(CLI::Range(1, 1000));

  RunOptions run;
  CLI::App* run_cmd = app.add_subcommand(
      "run", "fly scenarios, publish atm/tracks and atm/flight_plans, obey atm/clearances");
  add_source(run_cmd, run.source, true);
  run_cmd->add_option("--rate", run.rate, "R times real time (default 1)")
      ->check(CLI::PositiveNumber);
  run_cmd->add_flag("--fast", run.fast, "as fast as possible");
  run_cmd->add_option("--duration", run.duration_s, "data seconds per scenario (default 600)")
      ->check(CLI::PositiveNumber);
  run_cmd->add_flag(
      "--noise", run.noise,
      "surveillance error: position sigma 40 m, altitude in 25 ft steps, ground speed sigma "
      "1 m/s, track sigma 0.5 deg");
  run_cmd->add_flag("--perturb", run.perturb,
                    "performance error of the flown aircraft: mass +-10 %, climb/descent rates "
                    "+-20 %, speed +-2 %");
  run_cmd->add_option("--domain", run.domain, "DDS domain (else ATC_DOMAIN, else 0)");
  run_cmd->add_option("--profile", run.profile, "Fast DDS XML profile (local, local-udp, ...)");
  run_cmd
      ->add_option("--reaction-delay", run.reaction_delay_s,
                   "pilot reaction to a clearance, s from its issued time (default 5)")
      ->check(CLI::NonNegativeNumber);
  CLI::Option* paced = run_cmd->add_option(
      "--paced-by", run.paced_by,
      "atm/health instance (repeatable) that paces the run: a sample is published only when it "
      "is at most --pace-margin ahead of the data time every one of them has processed through "
      "(processed_through_ns); as fast as they allow, never ahead");
  paced->excludes(run_cmd->get_option("--rate"))->excludes(run_cmd->get_option("--fast"));
  run_cmd
      ->add_option("--pace-margin", run.pace_margin_s,
                   "with --paced-by: data seconds a sample may be ahead (default 1)")
      ->check(CLI::NonNegativeNumber);
  run_cmd->add_flag("--controlled", run.controlled,
                    "for atc-loop: \"end ID\" lines on stdin end scenario ID at its next data "
                    "second (end of input stops the run); stdout gets \"start ID T_NS\", one "
                    "\"state CALLSIGN T_NS LAT LON ALT_M\" per sample (the true state) and "
                    "\"end ID T_NS\"");

  app.parse(argc, argv);
  if (*scenarios) return run_scenarios(scen);
  if (*detect) return run_detect(det);
  if (*bench_cmd) return run_bench(bench);
  return run_run(run);  // require_subcommand(1): it is this one
}

}  // namespace

int main(int argc, char** argv) {
  return atc::common::run_program("atc-sim", kAbout, {ATC_VERSION, ATC_GIT_REVISION},
                                  [&](CLI::App& app) { return program(app, argc, argv); });
}
