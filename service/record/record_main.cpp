// atc-record: every ICD topic (or those named) into an SQLite recording (thin main).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "atc/common/domain.hpp"
#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"
#include "atc/common/program.hpp"
#include "atc/common/stop_signal.hpp"
#include "atc/common/wall_clock.hpp"
#include "atc/dds/participant.hpp"
#include "atc/git_revision.hpp"
#include "atc/icd/limits.hpp"
#include "atc/recording/recording_writer.hpp"
#include "record_run.hpp"
#include "topic_list.hpp"

namespace {

// A recording's name from the wall clock: atc-YYYYMMDDTHHMMSSZ.db.
std::string recording_name() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char name[32];
  std::strftime(name, sizeof name, "atc-%Y%m%dT%H%M%SZ.db", &utc);
  return name;
}

constexpr std::string_view kAbout =
    "Records ICD topics into a new SQLite file (docs/ICD.md \"Recording\"): one table per topic, "
    "one row per sample received (columns named as the IDL fields, a nested struct or sequence "
    "as JSON text, with received_ns and disposed), and a run table. Every topic is read with "
    "its ICD QoS. Rows are committed at least twice a second (WAL mode): a recording cut off by "
    "a crash holds everything up to its last commit. Ends after --duration wall seconds or on "
    "SIGINT/SIGTERM; --json prints per topic the samples received and the rows written.";

int program(CLI::App& app, int argc, char** argv) {
  const std::atomic<bool>& stop = atc::common::stop_on_signals();
  std::string out;
  std::string topics = atc::dds::known_topic_names();
  std::optional<std::int64_t> domain;
  std::string profile = atc::dds::kDefaultProfile;
  atc::service::record::RecordOptions o;
  bool json = false;
  std::string out_dir;
  CLI::Option* out_option = app.add_option("--out", out, "the recording to write (a new file)");
  app.add_option("--out-dir", out_dir,
                 "write a new recording in this directory, named by its UTC start time "
                 "(atc-20180801T050000Z.db: a service's each start)")
      ->excludes(out_option);
  app.add_option("--topics", topics, "comma-separated topics to record (default: every one)");
  app.add_option("--duration", o.duration_s, "stop after S wall seconds (0: at SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--domain", domain, "DDS domain id 0..232 (default: $ATC_DOMAIN, else 0)");
  app.add_option("--profile", profile,
                 "Fast DDS XML participant profile (deploy/dds/NAME.xml; $ATC_DDS_PROFILES "
                 "names their directory)")
      ->capture_default_str();
  app.add_option("--instance", o.instance,
                 "its atm/health instance (at most 64 characters): processed_through_ns is the "
                 "newest data time recorded, for --paced-by")
      ->capture_default_str();
  app.add_option("--progress-interval", o.progress_interval_s,
                 "seconds between its progress reports within a data second (a feed paced by "
                 "it with times between whole seconds waits up to this long per step)")
      ->check(CLI::Range(0.0001, 1.0))
      ->capture_default_str();
  app.add_flag("--json", json, "a summary, one JSON object on the last stdout line");
  app.parse(argc, argv);
  if (out.empty() && out_dir.empty())
    throw atc::common::UsageError("--out or --out-dir is required");
  if (!out_dir.empty()) out = (std::filesystem::path(out_dir) / recording_name()).string();
  if (o.instance.empty() || o.instance.size() > atc::icd::kInstanceChars)
    throw atc::common::UsageError("--instance: 1 to 64 characters");
  topics.erase(std::remove(topics.begin(), topics.end(), ' '), topics.end());
  o.topics = atc::service::record::parse_topic_list(topics);
  const int domain_id = atc::common::resolve_domain(domain);

  atc::recording::RunInfo run{.program = "atc-record",
                              .version = ATC_VERSION,
                              .revision = ATC_GIT_REVISION,
                              .configuration = {},
                              .topics = {},
                              .start_ns = atc::common::wall_clock_ns()};
  for (const atc::dds::Topic t : o.topics) run.topics.emplace_back(atc::dds::topic_name(t));
  run.configuration = nlohmann::ordered_json{
      {"topics", run.topics},
      {"duration_s", o.duration_s},
      {"domain", domain_id},
      {"profile", profile},
      {"instance",
       o.instance}}.dump();
  const atc::dds::Participant participant(
      atc::dds::ParticipantOptions{.domain_id = domain_id, .profile = profile, .profile_file = {}});
  nlohmann::ordered_json summary;
  {
    atc::recording::RecordingWriter writer(out, run);
    atc::common::log_info("recording {} into {}", topics, out);
    summary = atc::service::record::run_record(participant, writer, o, stop);
  }
  summary["file_bytes"] = std::filesystem::file_size(out);
  if (json) std::cout << summary.dump() << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return atc::common::run_program("atc-record", kAbout, {ATC_VERSION, ATC_GIT_REVISION},
                                  [&](CLI::App& app) { return program(app, argc, argv); });
}
