// atc-echo: prints the samples of one ICD topic as JSON lines (thin main).
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "atc/dds/domain.hpp"
#include "atc/dds/error.hpp"
#include "atc/dds/participant.hpp"
#include "atc/dds/topics.hpp"
#include "atc/git_revision.hpp"
#include "echo_json.hpp"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int /*signal*/) { g_stop.store(true); }

std::string known_topics() {
  std::string out;
  for (atc::dds::Topic t : atc::dds::kAllTopics) {
    out += (out.empty() ? "" : ", ") + std::string(atc::dds::topic_name(t));
  }
  return out;
}

}  // namespace

namespace {

// The program; main only turns an escaping exception into exit code 1.
int run(int argc, char** argv) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  CLI::App app{
      "Prints the samples of one ICD topic as JSON lines (one object per sample, field "
      "names as in atm.idl, enums by their IDL names, 64-bit integers as integers), "
      "reading the topic with its ICD QoS. Ends after --count samples, after "
      "--duration wall seconds, or on SIGINT/SIGTERM.",
      "atc-echo"};
  std::string topic_arg;
  std::optional<std::int64_t> domain;
  std::string profile = atc::dds::kDefaultProfile;
  std::uint64_t count = 0;
  double duration_s = 0.0;
  app.add_option("TOPIC", topic_arg, "topic: " + known_topics())->required();
  app.add_option("--domain", domain, "DDS domain id 0..232 (default: $ATC_DOMAIN, else 0)");
  app.add_option("--profile", profile,
                 "Fast DDS XML participant profile (deploy/dds/NAME.xml; $ATC_DDS_PROFILES "
                 "names their directory)")
      ->capture_default_str();
  app.add_option("--count", count, "stop after K samples (0: no limit)")->capture_default_str();
  app.add_option("--duration", duration_s, "stop after S wall seconds (0: no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.set_version_flag("--version",
                       std::string("atc-echo ") + ATC_VERSION + " (" + ATC_GIT_REVISION + ")");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "atc-echo: " << e.what() << " (see --help)\n";
    return 2;
  }

  const std::optional<atc::dds::Topic> topic = atc::dds::topic_from_name(topic_arg);
  if (!topic) {
    std::cerr << "atc-echo: unknown topic '" << topic_arg << "' (known: " << known_topics()
              << ")\n";
    return 2;
  }
  try {
    const atc::dds::Participant participant(atc::dds::ParticipantOptions{
        .domain_id = atc::dds::resolve_domain(domain), .profile = profile, .profile_file = {}});
    atc::service::echo::run_echo(participant, *topic, {.count = count, .duration_s = duration_s},
                                 g_stop, std::cout);
  } catch (const atc::dds::ConfigError& e) {
    std::cerr << "atc-echo: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "atc-echo: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "atc-echo: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "atc-echo: unknown error\n");
  }
  return 1;
}
