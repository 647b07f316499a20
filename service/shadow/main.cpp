// atc-shadow: the service judged on recorded traffic (thin main; the evaluation is atm_shadow).
#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <string>
#include <string_view>

#include "atc/common/input_error.hpp"
#include "atc/common/program.hpp"
#include "atc/git_revision.hpp"
#include "atc/recording/recording_reader.hpp"
#include "atc/service/advisor_config.hpp"
#include "atc/shadow/report_files.hpp"
#include "atc/shadow/shadow_report.hpp"

namespace {

constexpr std::string_view kAbout =
    "Judges atc-advisor on recorded traffic (docs/ICD.md \"Shadow report\"). evaluate RECORDING "
    "--out DIR: the recording's tracks are the ground truth (interpolated to 1 s, gaps over 30 s "
    "not bridged), its actual losses of separation are counted by the minima of --config (the "
    "advisor's configuration: separation.horizontal_m, vertical_m, altimetry_tolerance_m; "
    "default 10 km and 300 m), each of the service's alerts is judged hit, valid, relevant or "
    "nuisance, with the manoeuvres seen after it and whether its first advice agrees with the "
    "first of them; DIR/report.json holds the figures and the minima, DIR/alerts.csv one row per "
    "alert. --json prints report.json on stdout too.";

int program(CLI::App& app, int argc, char** argv) {
  CLI::App* evaluate = app.add_subcommand("evaluate", "the evaluation of one recording");
  std::string recording_path, out_dir, config_path;
  bool json = false;
  evaluate->add_option("RECORDING", recording_path, "a recording (atc-record's SQLite file)")
      ->required();
  evaluate->add_option("--out", out_dir, "the directory of report.json and alerts.csv")->required();
  evaluate->add_option("--config", config_path,
                       "the advisor's configuration: its minima and altimetry judge the losses");
  evaluate->add_flag("--json", json, "print report.json on stdout");
  app.parse(argc, argv);
  if (!*evaluate)
    throw atc::common::UsageError("a command is required: evaluate RECORDING --out DIR");

  const auto started = std::chrono::steady_clock::now();
  const atc::service::AdvisorConfig config = config_path.empty()
                                                 ? atc::service::AdvisorConfig{}
                                                 : atc::service::read_advisor_config(config_path);
  atc::shadow::ReportSettings settings;
  settings.minima = {config.separation_h_m, config.separation_v_m, config.separation_tolerance_m};
  settings.vertical_rate_dead_band_mps = config.vertical_rate_dead_band_mps;
  const atc::recording::RecordingReader recording(recording_path);
  const atc::shadow::ShadowReport report = atc::shadow::evaluate(recording, settings);
  const atc::shadow::ReportProvenance provenance{
      recording_path, ATC_GIT_REVISION,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()};
  atc::shadow::write_report_files(out_dir, report, settings, provenance);
  if (json) {
    std::cout << atc::shadow::report_json(report, settings, provenance).dump() << '\n';
  } else {
    std::cout << "atc-shadow: " << report.flights << " flights, " << report.actual_losses.size()
              << " actual losses, " << report.alerts.size() << " alerts ("
              << report.count(atc::shadow::AlertOutcome::kHit) << " hit, "
              << report.count(atc::shadow::AlertOutcome::kNuisance) << " nuisance), "
              << report.missed_losses << " missed: " << out_dir << "/report.json\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return atc::common::run_program("atc-shadow", kAbout, {ATC_VERSION, ATC_GIT_REVISION},
                                  [&](CLI::App& app) { return program(app, argc, argv); });
}
