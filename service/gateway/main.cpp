// atc-gateway: surveillance feeds in, ICD tracks out on atm/tracks (thin main).
#include <CLI/CLI.hpp>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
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
#include "atc/surveillance/asterix_uap.hpp"
#include "gateway_bench.hpp"
#include "gateway_config.hpp"
#include "gateway_emit.hpp"
#include "gateway_run.hpp"

namespace {

constexpr std::string_view kAbout =
    "Surveillance in: reads SBS-1 (BaseStation) feeds, a recorded file (sbs:FILE) or a live "
    "receiver such as dump1090's port 30003 (sbs+tcp://HOST:PORT, reconnecting), and ASTERIX "
    "(CAT021 ADS-B, CAT062 system tracks, CAT048 radar plots), a capture (pcap:FILE) or a live "
    "UDP feed, unicast or multicast (asterix+udp://ADDR:PORT), and publishes ICD track samples "
    "on atm/tracks, at most one per aircraft per --min-interval. SBS-1: a sample for each new "
    "airborne position that has a velocity no older than --max-velocity-age; dates and times "
    "are the receiver's local time (--sbs-timezone). ASTERIX: each category's edition is "
    "--edition's (default the newest known), radar plots are placed from --sensor's positions "
    "and system tracks without WGS-84 positions from --system's reference points, "
    "a record received twice (dual LAN) is dropped, so is a report older than --max-data-age; "
    "times of day join the capture's date, else the wall clock's (or --date). Track ids are "
    "Mode S addresses, else SAC/SIC/track number (docs/ICD.md). Bad input is counted and logged "
    "(at most once a minute per source and reason), never fatal. File sources play at --rate "
    "times their own timing (or --fast) and the gateway ends with them; with a live source it "
    "runs until SIGINT or SIGTERM. Its atm/health (--instance) goes out once a second, "
    "degraded while a live source is silent for --feed-timeout. --json prints a summary at the "
    "end. With --emit asterix+udp://ADDR:PORT (and no SOURCE) it runs the other way: the tracks "
    "of atm/tracks go out as ASTERIX CAT062 system tracks (and CAT021 reports for ADS-B ones), "
    "until SIGINT or SIGTERM. A configuration file (--config) names sources too, as [[source]] "
    "tables with settings of their own (--default-config prints it commented). An OpenSky file "
    "(opensky:FILE: JSON or CSV state vectors, gzip or not) is read whole and played in data "
    "time order.";

// "021=2.1": a category and its edition. @throws common::UsageError.
std::pair<std::uint8_t, std::string> edition_of(const std::string& text) {
  const std::size_t eq = text.find('=');
  unsigned category = 0;
  const char* end = text.data() + (eq == std::string::npos ? text.size() : eq);
  if (eq == std::string::npos || std::from_chars(text.data(), end, category).ptr != end ||
      category > 255)
    throw atc::common::UsageError("--edition \"" + text + "\": not CAT=EDITION (062=1.18)");
  const std::string edition = text.substr(eq + 1);
  const auto c = static_cast<std::uint8_t>(category);
  if (!atc::surveillance::asterix::find_edition(c, edition)) {
    std::string known;
    for (const std::string& e : atc::surveillance::asterix::known_editions(c))
      known += (known.empty() ? "" : ", ") + e;
    throw atc::common::UsageError("--edition \"" + text + "\": " +
                                  (known.empty() ? "a category not read (021, 048, 062 are)"
                                                 : "an edition not known (known: " + known + ")"));
  }
  return {c, edition};
}

// "25/12=45.5,16.0,300": a radar's SAC/SIC and its position (degrees, degrees, metres).
// @throws common::UsageError.
std::pair<std::uint16_t, atc::surveillance::SensorPosition> sensor_of(const std::string& text) {
  unsigned sac = 0, sic = 0;
  atc::surveillance::SensorPosition p;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%u/%u=%lf,%lf,%lf%c", &sac, &sic, &p.lat_deg, &p.lon_deg,
                  &p.height_m, &tail) != 5 ||
      sac > 255 || sic > 255 || !(std::abs(p.lat_deg) <= 90.0) || !(std::abs(p.lon_deg) <= 180.0) ||
      !(std::abs(p.height_m) <= 10000.0))
    throw atc::common::UsageError("--sensor \"" + text +
                                  "\": not SAC/SIC=LAT,LON,HEIGHT (25/12=45.5,16.0,300: degrees, "
                                  "degrees, metres above sea level)");
  return {static_cast<std::uint16_t>(sac * 256 + sic), p};
}

// "25/4=47.5,14.0": an SDPS's SAC/SIC and its system reference point (degrees).
// @throws common::UsageError.
std::pair<std::uint16_t, atc::surveillance::SystemReference> system_of(const std::string& text) {
  unsigned sac = 0, sic = 0;
  atc::surveillance::SystemReference p;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%u/%u=%lf,%lf%c", &sac, &sic, &p.lat_deg, &p.lon_deg, &tail) !=
          4 ||
      sac > 255 || sic > 255 || !(std::abs(p.lat_deg) < 90.0) || !(std::abs(p.lon_deg) <= 180.0))
    throw atc::common::UsageError("--system \"" + text +
                                  "\": not SAC/SIC=LAT,LON (25/4=47.5,14.0: degrees, latitude "
                                  "within (-90, 90))");
  return {static_cast<std::uint16_t>(sac * 256 + sic), p};
}

// "2016-05-05": its midnight, UTC ns. @throws common::UsageError.
std::int64_t date_of(const std::string& text) {
  int y = 0;
  unsigned m = 0, d = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%4d-%2u-%2u%c", &y, &m, &d, &tail) != 3 || text.size() != 10)
    throw atc::common::UsageError("--date \"" + text + "\": not YYYY-MM-DD");
  const std::chrono::year_month_day day{std::chrono::year{y}, std::chrono::month{m},
                                        std::chrono::day{d}};
  if (!day.ok() || y < 1970 || y > 2199)
    throw atc::common::UsageError("--date \"" + text + "\": not a date from 1970 to 2199");
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::sys_days{day}.time_since_epoch())
      .count();
}

// Declares the options, parses them, runs.
int program(CLI::App& app, int argc, char** argv) {
  const std::atomic<bool>& stop = atc::common::stop_on_signals();
  atc::gateway::GatewayOptions cli;       // the command line's values of the gateway's own keys
  atc::gateway::SourceSettings settings;  // the settings of the sources it names
  std::vector<std::string> sources;
  std::optional<std::int64_t> domain;
  std::string config_path;
  bool default_config = false;
  bool json = false;
  cli.profile = atc::dds::kDefaultProfile;
  app.add_option("SOURCE", sources,
                 "sbs:FILE, sbs+tcp://HOST:PORT, pcap:FILE, asterix+udp://ADDR:PORT or "
                 "opensky:FILE (one or more; or [[source]] tables in --config)");
  std::vector<std::string> editions, sensors, systems;
  std::string date, emit, emit_sac_sic = "0/1";
  int repeats = 5;
  bool bench_json = false;
  CLI::App* bench = app.add_subcommand("bench", "measure decoding on one core (medians)");
  bench->add_option("--repeats", repeats, "repeats per figure")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  bench->add_flag("--json", bench_json, "one JSON object on the last stdout line");
  app.add_option("--config", config_path,
                 "configuration file (TOML, deploy/config/gateway.toml): the gateway's keys and "
                 "its [[source]] tables, each with its own settings; the options below override "
                 "the keys they name, and the sources named here take the options' settings");
  app.add_flag("--default-config", default_config,
               "print the commented default configuration and exit");
  app.add_option("--domain", domain,
                 "DDS domain id 0..232 (default: $ATC_DOMAIN, else the configuration's, else 0)");
  app.add_option("--profile", cli.profile,
                 "Fast DDS XML participant profile (deploy/dds/NAME.xml; $ATC_DDS_PROFILES "
                 "names their directory)")
      ->capture_default_str();
  CLI::Option* rate = app.add_option("--rate", cli.rate, "file sources: R times their own timing")
                          ->check(CLI::PositiveNumber)
                          ->capture_default_str();
  app.add_flag("--fast", cli.fast,
               "file sources: as fast as they are read, or as the --paced-by programs allow")
      ->excludes(rate);
  app.add_option("--paced-by", cli.paced_by,
                 "file sources: an atm/health instance whose processed_through_ns paces them "
                 "(repeatable): a sample goes only when it is at most --pace-margin ahead of it, "
                 "or when it has processed every sample published");
  app.add_option("--pace-margin", cli.pace_margin_s, "data seconds a sample may be ahead")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--sbs-timezone", settings.sbs_timezone,
                 "the SBS-1 receiver's time zone, an IANA name (Asia/Tokyo)")
      ->capture_default_str();
  app.add_option("--min-interval", cli.min_interval_s,
                 "data seconds between two published samples of one aircraft (0: every one)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--fusion-window", cli.fusion_window_s,
                 "data seconds a source counts as reporting a track: samples of one Mode S "
                 "address from several sources are one track, FUSED while more than one reports "
                 "it, led by the most accurate (ADS-B, then CAT062, then CAT048)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--max-velocity-age", settings.max_velocity_age_s,
                 "seconds a velocity may be older (or newer) than the position it goes out with")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--alt-quantum", settings.alt_quantum_m,
                 "the altitudes' reporting resolution, m (7.62: 25 ft, as ADS-B reports)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--wait-readers", cli.wait_readers,
                 "file sources start once this many atm/tracks readers matched (at most 10 s) and "
                 "half a second more")
      ->capture_default_str();
  app.add_option("--instance", cli.instance, "its atm/health instance (at most 64 characters)")
      ->capture_default_str();
  app.add_option("--feed-timeout", cli.feed_timeout_s,
                 "seconds a live source may be silent before the health is degraded, naming it")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--edition", editions,
                 "ASTERIX: a category's edition, CAT=EDITION (021=2.1, 048=1.31, 062=1.18); "
                 "default the newest known; repeat for each category")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--sensor", sensors,
                 "ASTERIX: a radar's position, SAC/SIC=LAT,LON,HEIGHT (degrees, metres above sea "
                 "level), to place its CAT048 plots; repeat for each radar")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--system", systems,
                 "ASTERIX: an SDPS's system reference point, SAC/SIC=LAT,LON (degrees), to place "
                 "its CAT062 tracks that give only I062/100 (oblique stereographic, EPSG 9809); "
                 "repeat for each SDPS")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--max-data-age", settings.max_data_age_s,
                 "ASTERIX: seconds a report may be old when received before it is stale")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--pcap-port", settings.pcap_port,
                 "pcap sources: only the datagrams to this UDP port (0: every one)")
      ->capture_default_str();
  app.add_option("--multicast-if", settings.multicast_interface,
                 "asterix+udp sources (and --emit): the IPv4 address of the interface a group is "
                 "joined on (sent from)")
      ->capture_default_str();
  app.add_option("--date", date,
                 "asterix+udp sources: the UTC day YYYY-MM-DD times of day belong to (a recording "
                 "replayed live; their age is then not judged); default the wall clock's");
  CLI::Option* emit_option =
      app.add_option("--emit", emit,
                     "send the tracks of atm/tracks as ASTERIX to asterix+udp://ADDR:PORT "
                     "(CAT062, and CAT021 for ADS-B tracks; editions by --edition) instead of "
                     "reading sources");
  app.add_option("--emit-sac-sic", emit_sac_sic, "--emit: the SAC/SIC its records carry")
      ->capture_default_str();
  app.add_flag("--json", json, "a summary, one JSON object on the last stdout line");
  app.parse(argc, argv);
  if (default_config) {
    std::cout << atc::gateway::default_gateway_config();
    return 0;
  }
  if (*bench) {
    const std::string figures = atc::gateway::run_bench(repeats);
    std::cout << (bench_json ? figures : "atc-gateway bench: " + figures) << '\n';
    return 0;
  }
  for (const std::string& e : editions) settings.editions.insert(edition_of(e));
  for (const std::string& e : sensors) settings.sensors.insert(sensor_of(e));
  for (const std::string& e : systems) settings.systems.insert(system_of(e));

  // The configuration's, then what the command line names over it.
  atc::gateway::GatewayConfig config;
  config.options.profile = atc::dds::kDefaultProfile;
  if (!config_path.empty()) config = atc::gateway::read_gateway_config(config_path);
  atc::gateway::GatewayOptions o = config.options;
  const auto given = [&app](const char* flag) { return app.count(flag) > 0; };
  if (given("--profile")) o.profile = cli.profile;
  if (given("--min-interval")) o.min_interval_s = cli.min_interval_s;
  if (given("--fusion-window")) o.fusion_window_s = cli.fusion_window_s;
  if (given("--wait-readers")) o.wait_readers = cli.wait_readers;
  if (given("--instance")) o.instance = cli.instance;
  if (given("--feed-timeout")) o.feed_timeout_s = cli.feed_timeout_s;
  o.rate = cli.rate;
  o.fast = cli.fast;
  o.paced_by = cli.paced_by;
  o.pace_margin_s = cli.pace_margin_s;
  if (!date.empty()) o.date_ns = date_of(date);
  o.domain = atc::common::resolve_domain(domain, config.domain);
  if (o.instance.empty() || o.instance.size() > atc::icd::kInstanceChars)
    throw atc::common::UsageError("--instance: \"" + o.instance + "\" is not 1 to 64 characters");
  if (*emit_option && !(sources.empty() && o.sources.empty()))
    throw atc::common::UsageError("--emit reads atm/tracks: it takes no SOURCE (nor [[source]])");
  for (const std::string& s : sources) {
    atc::gateway::SourceSpec spec = atc::gateway::parse_source(s);
    spec.settings = settings;
    o.sources.push_back(std::move(spec));
  }
  if (!*emit_option && o.sources.empty())
    throw atc::common::UsageError(
        "SOURCE is required (or [[source]] in --config, or --emit, or the bench command)");
  if (*emit_option) {
    atc::gateway::EmitOptions e = atc::gateway::parse_emit_target(emit);
    unsigned sac = 0, sic = 0;
    char tail = 0;
    if (std::sscanf(emit_sac_sic.c_str(), "%u/%u%c", &sac, &sic, &tail) != 2 || sac > 255 ||
        sic > 255)
      throw atc::common::UsageError("--emit-sac-sic \"" + emit_sac_sic + "\": not SAC/SIC (0/1)");
    e.sac = static_cast<std::uint8_t>(sac);
    e.sic = static_cast<std::uint8_t>(sic);
    e.multicast_interface = settings.multicast_interface;
    if (const auto at = settings.editions.find(62); at != settings.editions.end())
      e.cat062_edition = at->second;
    if (const auto at = settings.editions.find(21); at != settings.editions.end())
      e.cat021_edition = at->second;
    const std::string summary = atc::gateway::run_emit(o, e, stop);
    if (json) std::cout << summary << '\n';
    return 0;
  }
  const std::string summary = atc::gateway::run_gateway(o, stop);
  if (json) std::cout << summary << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return atc::common::run_program("atc-gateway", kAbout, {ATC_VERSION, ATC_GIT_REVISION},
                                  [&](CLI::App& app) { return program(app, argc, argv); });
}
