// atc-replay: a recording republished on its data clock (thin main).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include "atc/common/domain.hpp"
#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"
#include "atc/common/program.hpp"
#include "atc/common/stop_signal.hpp"
#include "atc/dds/participant.hpp"
#include "atc/git_revision.hpp"
#include "atc/icd/utc_time.hpp"
#include "atc/recording/recording_reader.hpp"
#include "replay_run.hpp"
#include "topic_list.hpp"

namespace {

constexpr std::string_view kAbout =
    "Republishes an SQLite recording (atc-record's, docs/ICD.md \"Recording\") on its data "
    "clock: the rows of the topics named (tracks and flight plans by default) in data time "
    "order, the first at once and each later one when its data time is due at --rate times "
    "real time (or --fast: at once), each topic with its ICD QoS; a row recorded as a dispose "
    "disposes its instance. --from and --to keep a window of data time. Ends after the last "
    "row or on SIGINT/SIGTERM; --json prints per topic the samples written.";

// An ISO 8601 UTC time option. @throws common::UsageError.
std::optional<std::int64_t> time_option(const std::string& flag, const std::string& text) {
  if (text.empty()) return std::nullopt;
  const std::optional<std::int64_t> t = atc::icd::parse_utc(text);
  if (!t) {
    throw atc::common::UsageError(flag + " \"" + text +
                                  "\": not an ISO 8601 UTC time (2018-08-01T08:00:00Z)");
  }
  return t;
}

int program(CLI::App& app, int argc, char** argv) {
  const std::atomic<bool>& stop = atc::common::stop_on_signals();
  std::string file;
  std::string topics = "atm/tracks,atm/flight_plans";
  std::string from;
  std::string to;
  std::optional<std::int64_t> domain;
  std::string profile = atc::dds::kDefaultProfile;
  atc::service::record::ReplayOptions o;
  bool json = false;
  app.add_option("FILE", file, "the recording")->required();
  CLI::Option* rate = app.add_option("--rate", o.rate, "R times real time")
                          ->check(CLI::PositiveNumber)
                          ->capture_default_str();
  app.add_flag("--fast", o.fast,
               "as fast as the rows are read, or as the --paced-by programs allow")
      ->excludes(rate);
  app.add_option("--paced-by", o.paced_by,
                 "an atm/health instance whose processed_through_ns paces the replay "
                 "(repeatable): a row goes only when it is at most --pace-margin ahead of it, or "
                 "when it has processed every row written");
  app.add_option("--pace-margin", o.pace_margin_s, "data seconds a row may be ahead")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--from", from, "first data time, ISO 8601 UTC (2018-08-01T08:00:00Z)");
  app.add_option("--to", to, "last data time, ISO 8601 UTC");
  app.add_option("--topics", topics,
                 "comma-separated topics to replay (" + atc::dds::known_topic_names() + ")")
      ->capture_default_str();
  app.add_option("--wait-readers", o.wait_readers,
                 "start once each topic replayed has N readers (at most 10 s in all)")
      ->capture_default_str();
  app.add_option("--domain", domain, "DDS domain id 0..232 (default: $ATC_DOMAIN, else 0)");
  app.add_option("--profile", profile,
                 "Fast DDS XML participant profile (deploy/dds/NAME.xml; $ATC_DDS_PROFILES "
                 "names their directory)")
      ->capture_default_str();
  app.add_flag("--json", json, "a summary, one JSON object on the last stdout line");
  app.parse(argc, argv);
  topics.erase(std::remove(topics.begin(), topics.end(), ' '), topics.end());
  o.topics = atc::service::record::parse_topic_list(topics);
  o.window = {time_option("--from", from), time_option("--to", to)};
  if (o.window.from_ns && o.window.to_ns && *o.window.from_ns > *o.window.to_ns)
    throw atc::common::UsageError("--from " + from + " is after --to " + to);

  const atc::recording::RecordingReader recording(file);
  for (const atc::dds::Topic t : o.topics) {
    const std::string_view name = atc::dds::topic_name(t);
    const auto& recorded = recording.run().topics;
    if (std::find(recorded.begin(), recorded.end(), name) == recorded.end())
      atc::common::log_warn("{}: {} was not recorded", file, name);
  }
  const atc::dds::Participant participant(atc::dds::ParticipantOptions{
      .domain_id = atc::common::resolve_domain(domain), .profile = profile, .profile_file = {}});
  const nlohmann::ordered_json summary =
      atc::service::record::run_replay(participant, recording, o, stop);
  if (json) std::cout << summary.dump() << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return atc::common::run_program("atc-replay", kAbout, {ATC_VERSION, ATC_GIT_REVISION},
                                  [&](CLI::App& app) { return program(app, argc, argv); });
}
