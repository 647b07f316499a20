// atc-shadow: the service judged on real traffic (thin main; the evaluation is atm_shadow, the
// run's stages shadow_run.cpp).

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include "atc/common/child_process.hpp"
#include "atc/common/input_error.hpp"
#include "atc/common/program.hpp"
#include "atc/common/stop_signal.hpp"
#include "atc/dds/private_domain.hpp"
#include "atc/git_revision.hpp"
#include "atc/icd/utc_time.hpp"
#include "atc/recording/recording_reader.hpp"
#include "atc/service/advisor_config.hpp"
#include "atc/shadow/report_files.hpp"
#include "atc/shadow/shadow_report.hpp"
#include "atc/shadow/time_shift.hpp"
#include "shadow_run.hpp"

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::string_view kAbout =
    "Judges atc-advisor on real traffic (docs/ICD.md \"atc-shadow\" and \"Shadow report\"). "
    "run SOURCE... --out DIR: on a private loopback domain, atc-gateway's tracks of the sources "
    "are recorded (DIR/surveillance.db), --time-shift N adds N copies of real flights moved in "
    "time to meet others in a crossing, and the recording is replayed into a real atc-advisor "
    "(--config: its configuration; nothing is cleared) while atc-record writes every topic to "
    "DIR/recording.db, which is then evaluated. evaluate RECORDING --out DIR: the evaluation "
    "alone, of any recording: its tracks are the ground truth (interpolated to 1 s, gaps over 30 "
    "s not bridged), its actual losses of separation counted by the minima of --config "
    "(separation.horizontal_m, vertical_m, altimetry_tolerance_m; default 10 km and 300 m), each "
    "of the service's alerts judged hit, valid, relevant or nuisance, with the manoeuvres seen "
    "after it and whether its first advice agrees with the first of them. DIR/report.json holds "
    "the figures and the minima, DIR/alerts.csv one row per alert. --json prints report.json on "
    "stdout too.";

// The advisor's configuration: its minima and altimetry judge the losses.
atc::service::AdvisorConfig advisor_config(const std::string& path) {
  return path.empty() ? atc::service::AdvisorConfig{} : atc::service::read_advisor_config(path);
}

// An ISO 8601 UTC time option, checked here so that a bad one is named before anything runs.
void check_time(const std::string& flag, const std::optional<std::string>& text) {
  if (text && !atc::icd::parse_utc(*text))
    throw atc::common::UsageError(flag + " \"" + *text +
                                  "\": not an ISO 8601 UTC time (2018-08-01T08:00:00Z)");
}

// Evaluates `recording_path` into out_dir; prints the summary or report.json.
void evaluate_into(const std::string& recording_path, const std::string& out_dir,
                   const atc::service::AdvisorConfig& config, bool json,
                   Clock::time_point started) {
  atc::shadow::ReportSettings settings;
  settings.minima = config.minima();
  settings.vertical_rate_dead_band_mps = config.vertical_rate_dead_band_mps;
  const atc::recording::RecordingReader recording(recording_path);
  const auto shifted = atc::shadow::read_shifted_copies(recording_path);
  const atc::shadow::RecordedTraffic traffic =
      atc::shadow::read_traffic(recording, {}, atc::shadow::copy_ids_of(shifted));
  const atc::shadow::ShadowReport report =
      atc::shadow::evaluate(recording, traffic, settings, shifted);
  const atc::shadow::ReportProvenance provenance{
      recording_path, ATC_GIT_REVISION,
      std::chrono::duration<double>(Clock::now() - started).count()};
  atc::shadow::write_report_files(out_dir, report, traffic, settings, provenance);
  if (json) {
    std::cout << atc::shadow::report_json(report, settings, provenance).dump() << '\n';
  } else {
    std::cout << "atc-shadow: " << report.flights << " flights, " << report.actual_losses.size()
              << " actual losses, " << report.alerts.size() << " alerts ("
              << report.count(atc::shadow::AlertOutcome::kHit) << " hit, "
              << report.count(atc::shadow::AlertOutcome::kNuisance) << " nuisance), "
              << report.missed_losses << " missed: " << out_dir << "/report.json\n";
  }
}

int program(CLI::App& app, int argc, char** argv) {
  const std::atomic<bool>& stop = atc::common::stop_on_signals();
  std::string out_dir, config_path;
  bool json = false;

  CLI::App* evaluate = app.add_subcommand("evaluate", "the evaluation of one recording");
  std::string recording_path;
  evaluate->add_option("RECORDING", recording_path, "a recording (atc-record's SQLite file)")
      ->required();
  evaluate->add_option("--out", out_dir, "the directory of report.json and alerts.csv")->required();
  evaluate->add_option("--config", config_path,
                       "the advisor's configuration: its minima and altimetry judge the losses");
  evaluate->add_flag("--json", json, "print report.json on stdout");

  CLI::App* run = app.add_subcommand("run", "atc-advisor on a feed, recorded, then evaluated");
  atc::shadow::ShadowRunOptions o;
  std::optional<double> rate;
  bool fast = false, no_model = false;
  std::optional<std::string> model;
  std::optional<std::int64_t> domain;
  run->add_option("SOURCE", o.sources, "the sources, as atc-gateway takes them")->required();
  run->add_option("--out", out_dir, "a new directory: the recordings, the logs and the report")
      ->required();
  run->add_option("--config", config_path,
                  "atc-advisor's configuration (its minima judge the losses too)");
  run->add_option("--model", model, "atc-advisor --model FILE");
  run->add_flag("--no-model", no_model, "atc-advisor --no-model (search-only advice)")
      ->excludes("--model");
  run->add_option("--from", o.from, "the first data time replayed, ISO 8601 UTC");
  run->add_option("--to", o.to, "the last data time replayed, ISO 8601 UTC");
  CLI::Option* rate_option =
      run->add_option("--rate", rate, "the advisor's feed at R times real time (paced by it too)")
          ->check(CLI::PositiveNumber);
  run->add_flag("--fast", fast, "the advisor's feed as fast as it keeps up (the default)")
      ->excludes(rate_option);
  run->add_option("--time-shift", o.time_shift,
                  "N copies of real flights, each shifted in time to meet another at its level "
                  "in a crossing (reserved track ids; reported apart)");
  run->add_option("--shift-seed", o.shift_seed, "the copies' random stream")->capture_default_str();
  run->add_option("--gateway-config", o.gateway_config, "atc-gateway --config FILE");
  run->add_option("--sbs-timezone", o.sbs_timezone,
                  "atc-gateway --sbs-timezone: the SBS-1 receiver's time zone (Asia/Tokyo)");
  run->add_option("--domain", domain,
                  "the private DDS domain, 0..231 (default the first free of 221..231 from 221 + "
                  "process id mod 11, as atc-loop)")
      ->check(CLI::Range(0, 231));
  run->add_option("--profile", o.profile, "a loopback profile: local, local-udp or local-shm")
      ->check(CLI::IsMember({"local", "local-udp", "local-shm"}))
      ->capture_default_str();
  run->add_flag("--json", json, "print report.json on stdout");
  app.parse(argc, argv);
  if (!*evaluate && !*run)
    throw atc::common::UsageError(
        "a command is required: run SOURCE... --out DIR, or evaluate RECORDING --out DIR");

  const Clock::time_point started = Clock::now();
  const atc::service::AdvisorConfig config = advisor_config(config_path);
  if (*evaluate) {
    evaluate_into(recording_path, out_dir, config, json, started);
    return 0;
  }
  if (o.time_shift > atc::shadow::kMaxShiftedCopies)
    throw atc::common::UsageError("--time-shift " + std::to_string(o.time_shift) + ": at most " +
                                  std::to_string(atc::shadow::kMaxShiftedCopies) + " copies");
  check_time("--from", o.from);
  check_time("--to", o.to);
  o.out_dir = out_dir;
  o.advisor_config = config_path;
  if (no_model) o.model = "";
  if (model) o.model = *model;
  o.rate = rate;
  o.minima = config.minima();
  // Leased for the run: another atc-loop or atc-shadow run on this machine holds its own.
  const atc::dds::PrivateDomain leased = atc::dds::PrivateDomain::lease(
      domain ? std::optional<int>(static_cast<int>(*domain)) : std::nullopt);
  o.domain = leased.id();
  o.bin_dir = atc::common::executable_dir();
  const nlohmann::ordered_json summary = atc::shadow::run_shadow(o, stop);
  std::ofstream(std::filesystem::path(out_dir) / "run.json") << summary.dump(2) << '\n';
  evaluate_into(out_dir + "/recording.db", out_dir, config, json, started);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return atc::common::run_program("atc-shadow", kAbout, {ATC_VERSION, ATC_GIT_REVISION},
                                  [&](CLI::App& app) { return program(app, argc, argv); });
}
