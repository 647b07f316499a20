// atc-echo: prints the samples of one ICD topic as JSON lines (thin main).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include "atc/common/domain.hpp"
#include "atc/common/input_error.hpp"
#include "atc/common/program.hpp"
#include "atc/common/stop_signal.hpp"
#include "atc/dds/participant.hpp"
#include "atc/dds/topics.hpp"
#include "atc/git_revision.hpp"
#include "echo_json.hpp"

namespace {

constexpr std::string_view kAbout =
    "Prints the samples of one ICD topic as JSON lines (one object per sample, field names as in "
    "atm.idl, enums by their IDL names, 64-bit integers as integers), reading the topic with its "
    "ICD QoS. Ends after --count samples, after --duration wall seconds, or on SIGINT/SIGTERM.";

// Declares the options, parses them, runs.
int program(CLI::App& app, int argc, char** argv) {
  const std::atomic<bool>& stop = atc::common::stop_on_signals();
  std::string topic_arg;
  std::optional<std::int64_t> domain;
  std::string profile = atc::dds::kDefaultProfile;
  std::uint64_t count = 0;
  double duration_s = 0.0;
  app.add_option("TOPIC", topic_arg, "topic: " + atc::dds::known_topic_names())->required();
  app.add_option("--domain", domain, "DDS domain id 0..232 (default: $ATC_DOMAIN, else 0)");
  app.add_option("--profile", profile,
                 "Fast DDS XML participant profile (deploy/dds/NAME.xml; $ATC_DDS_PROFILES "
                 "names their directory)")
      ->capture_default_str();
  app.add_option("--count", count, "stop after K samples (0: no limit)")->capture_default_str();
  app.add_option("--duration", duration_s, "stop after S wall seconds (0: no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.parse(argc, argv);
  const std::optional<atc::dds::Topic> topic = atc::dds::topic_from_name(topic_arg);
  if (!topic) {
    throw atc::common::UsageError("unknown topic '" + topic_arg +
                                  "' (known: " + atc::dds::known_topic_names() + ")");
  }
  const atc::dds::Participant participant(atc::dds::ParticipantOptions{
      .domain_id = atc::common::resolve_domain(domain), .profile = profile, .profile_file = {}});
  atc::service::echo::run_echo(participant, *topic, {.count = count, .duration_s = duration_s},
                               stop, std::cout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return atc::common::run_program("atc-echo", kAbout, {ATC_VERSION, ATC_GIT_REVISION},
                                  [&](CLI::App& app) { return program(app, argc, argv); });
}
