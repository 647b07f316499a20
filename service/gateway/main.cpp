// atc-gateway: surveillance feeds in, ICD tracks out on atm/tracks (thin main).
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "atc/common/domain.hpp"
#include "atc/common/input_error.hpp"
#include "atc/common/program.hpp"
#include "atc/common/stop_signal.hpp"
#include "atc/dds/participant.hpp"
#include "atc/git_revision.hpp"
#include "atc/icd/limits.hpp"
#include "gateway_bench.hpp"
#include "gateway_run.hpp"

namespace {

constexpr std::string_view kAbout =
    "Surveillance in: reads SBS-1 (BaseStation) feeds, a recorded file (sbs:FILE) or a live "
    "receiver such as dump1090's port 30003 (sbs+tcp://HOST:PORT, reconnecting), and publishes "
    "a track sample on atm/tracks for each new airborne position that has a velocity no older "
    "than --max-velocity-age, at most one per aircraft per --min-interval. SBS-1 dates and "
    "times are the receiver's local time (--sbs-timezone); a live line without them is timed "
    "by its reception. Track ids are Mode S addresses (docs/ICD.md). Bad lines are counted "
    "and logged (at most once a minute per source and reason), never fatal. File sources "
    "play at --rate times their own timing (or --fast) and the gateway ends with them; with a "
    "live source it runs until SIGINT or SIGTERM. Its atm/health (--instance) goes out once a "
    "second, degraded while a live source is silent for --feed-timeout. --json prints a "
    "summary at the end. "
    "ASTERIX, pcap and OpenSky sources are not read yet.";

// Declares the options, parses them, runs.
int program(CLI::App& app, int argc, char** argv) {
  const std::atomic<bool>& stop = atc::common::stop_on_signals();
  atc::gateway::GatewayOptions o;
  std::vector<std::string> sources;
  std::optional<std::int64_t> domain;
  bool json = false;
  o.profile = atc::dds::kDefaultProfile;
  app.add_option("SOURCE", sources, "sbs:FILE or sbs+tcp://HOST:PORT (one or more)");
  int repeats = 5;
  bool bench_json = false;
  CLI::App* bench = app.add_subcommand("bench", "measure decoding on one core (medians)");
  bench->add_option("--repeats", repeats, "repeats per figure")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  bench->add_flag("--json", bench_json, "one JSON object on the last stdout line");
  app.add_option("--domain", domain, "DDS domain id 0..232 (default: $ATC_DOMAIN, else 0)");
  app.add_option("--profile", o.profile,
                 "Fast DDS XML participant profile (deploy/dds/NAME.xml; $ATC_DDS_PROFILES "
                 "names their directory)")
      ->capture_default_str();
  CLI::Option* rate = app.add_option("--rate", o.rate, "file sources: R times their own timing")
                          ->check(CLI::PositiveNumber)
                          ->capture_default_str();
  app.add_flag("--fast", o.fast, "file sources: as fast as they are read")->excludes(rate);
  app.add_option("--sbs-timezone", o.sbs_timezone,
                 "the SBS-1 receiver's time zone, an IANA name (Asia/Tokyo)")
      ->capture_default_str();
  app.add_option("--min-interval", o.min_interval_s,
                 "data seconds between two published samples of one aircraft (0: every one)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--max-velocity-age", o.max_velocity_age_s,
                 "seconds a velocity may be older (or newer) than the position it goes out with")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--alt-quantum", o.alt_quantum_m,
                 "the altitudes' reporting resolution, m (7.62: 25 ft, as ADS-B reports)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--wait-readers", o.wait_readers,
                 "file sources start once this many atm/tracks readers matched (at most 10 s) and "
                 "half a second more")
      ->capture_default_str();
  app.add_option("--instance", o.instance, "its atm/health instance (at most 64 characters)")
      ->capture_default_str();
  app.add_option("--feed-timeout", o.feed_timeout_s,
                 "seconds a live source may be silent before the health is degraded, naming it")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--json", json, "a summary, one JSON object on the last stdout line");
  app.parse(argc, argv);
  if (*bench) {
    const std::string figures = atc::gateway::run_bench(repeats);
    std::cout << (bench_json ? figures : "atc-gateway bench: " + figures) << '\n';
    return 0;
  }
  if (sources.empty()) throw atc::common::UsageError("SOURCE is required (or the bench command)");
  if (o.instance.empty() || o.instance.size() > atc::icd::kInstanceChars)
    throw atc::common::UsageError("--instance: \"" + o.instance + "\" is not 1 to 64 characters");
  for (const std::string& s : sources) o.sources.push_back(atc::gateway::parse_source(s));
  o.domain = atc::common::resolve_domain(domain);
  const std::string summary = atc::gateway::run_gateway(o, stop);
  if (json) std::cout << summary << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return atc::common::run_program("atc-gateway", kAbout, {ATC_VERSION, ATC_GIT_REVISION},
                                  [&](CLI::App& app) { return program(app, argc, argv); });
}
