// atc-gateway as a child process on a loopback domain: the Kansai SBS-1 capture played --fast
// reaches a reader of atm/tracks as the file has it (each sample's position is the file's line
// at that time, read here by plain splitting, not by the gateway's decoder), in UTC; Debian's
// dump1090-mutability, replaying a real capture, serves the gateway the aircraft it decodes
// itself; bad sources and zones exit 2 with one clear line.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "atc/dds/reader.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using namespace std::chrono_literals;

const std::string kKansai =
    std::string(ATC_SHARED_DIR) + "/realdata/sbs1/adsb202201082242_kansai_japan.csv";
const std::vector<std::string> kEnv{"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR};

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) f.push_back(field);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

// "2022/01/08" "22:42:15.605" in Japan (UTC+9, no daylight saving) to UTC ms.
std::int64_t utc_ms(const std::string& date, const std::string& time) {
  const std::chrono::year_month_day ymd{
      std::chrono::year{std::stoi(date.substr(0, 4))},
      std::chrono::month{static_cast<unsigned>(std::stoi(date.substr(5, 2)))},
      std::chrono::day{static_cast<unsigned>(std::stoi(date.substr(8, 2)))}};
  const std::int64_t day_s = std::chrono::sys_days{ymd}.time_since_epoch().count() * 86'400LL;
  const std::int64_t tod_ms =
      (std::stoi(time.substr(0, 2)) * 3600LL + std::stoi(time.substr(3, 2)) * 60LL) * 1000LL +
      std::llround(std::stod(time.substr(6)) * 1000.0);
  return (day_s - 9LL * 3600) * 1000 + tod_ms;
}

TEST(AtcGateway, TheOpenSkySwitzerlandDayPlayedFastIsEveryAircraft) {
  const std::string file =
      std::string(ATC_SHARED_DIR) + "/realdata/opensky_switzerland_2018/switzerland.json.gz";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file << ": cannot play it";
  const int domain = domain_id(kGatewayOpenSky);
  Participant p(local_options(domain));
  Reader<icd::Track> reader(p);
  Child gateway({ATC_GATEWAY_PATH, "--domain", std::to_string(domain), "--profile", "local",
                 "--fast", "--wait-readers", "1", "--json", "opensky:" + file},
                kEnv);
  std::set<std::string> heard;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (!gateway.poll() && std::chrono::steady_clock::now() < deadline) {
    for (const Received<icd::Track>& r : reader.take(1ms)) {
      if (!r.meta.valid_data) continue;
      heard.insert(r.data.track_id);
      EXPECT_EQ(r.data.source, icd::TrackSource::kAdsb);
    }
  }
  ASSERT_EQ(gateway.wait(10s), 0) << gateway.stderr_text();
  // What was on its way when the gateway ended.
  for (const auto until = std::chrono::steady_clock::now() + 300ms;
       std::chrono::steady_clock::now() < until;)
    for (const Received<icd::Track>& r : reader.take(10ms))
      if (r.meta.valid_data) heard.insert(r.data.track_id);
  std::string last, line;
  while (gateway.read_line(line, 100ms)) last = line;
  const nlohmann::json summary = nlohmann::json::parse(last);
  EXPECT_EQ(summary.at("records"), 139'098);
  EXPECT_EQ(summary.at("published"), 139'098);  // a sample every 10 s: none thinned
  EXPECT_EQ(summary.at("tracks"), 842);
  EXPECT_EQ(summary.at("sources").at(0).at("format"), "json");
  EXPECT_LT(summary.at("wall_s").get<double>(), 60.0) << "a day at --fast in well under a minute";
  // Best effort on a loaded machine may lose a sample, never every sample of an aircraft.
  EXPECT_EQ(heard.size(), 842U);
}

TEST(AtcGateway, TheKansaiCapturePlayedFastArrivesAsTheFileHasIt) {
  if (!std::filesystem::exists(kKansai)) GTEST_SKIP() << "no " << kKansai << ": cannot play it";
  // The file as plain text: each airborne position by (address, UTC ms), and the aircraft with
  // both positions and velocities.
  std::map<std::pair<std::string, std::int64_t>, std::pair<double, double>> positions;
  std::set<std::string> with_position, with_velocity;
  {
    std::ifstream in(kKansai);
    std::string line;
    while (std::getline(in, line)) {
      const std::vector<std::string> f = fields_of(line);
      ASSERT_EQ(f.size(), 22U) << line;
      if (f[1] == "4" && !f[12].empty()) with_velocity.insert(f[4]);
      if (f[1] != "3" || f[14].empty()) continue;
      with_position.insert(f[4]);
      positions[{f[4], utc_ms(f[6], f[7])}] = {std::stod(f[14]), std::stod(f[15])};
    }
  }
  std::set<std::string> expected;
  for (const std::string& a : with_position)
    if (with_velocity.count(a) != 0) expected.insert(a);
  ASSERT_EQ(with_position.size(), 15U);
  ASSERT_EQ(expected.size(), 14U);  // 76CD14: one position, no velocity ever

  const int domain = domain_id(kGateway);
  Participant p(local_options(domain));
  Reader<icd::Track> reader(p);
  Child gateway(
      {ATC_GATEWAY_PATH, "--domain", std::to_string(domain), "--profile", "local", "--fast",
       "--sbs-timezone", "Asia/Tokyo", "--wait-readers", "1", "--json", "sbs:" + kKansai},
      kEnv);
  std::map<std::string, std::size_t> heard;
  std::size_t mismatched = 0;
  std::int64_t first_ns = 0;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (!gateway.poll() && std::chrono::steady_clock::now() < deadline) {
    for (const Received<icd::Track>& r : reader.take(1ms)) {
      if (!r.meta.valid_data) continue;
      const icd::Track& t = r.data;
      ++heard[t.track_id];
      if (first_ns == 0) first_ns = t.time_ns;
      const auto at = positions.find({t.track_id, t.time_ns / 1'000'000});
      if (at == positions.end() || at->second != std::pair{t.lat_deg, t.lon_deg}) ++mismatched;
      EXPECT_EQ(t.source, icd::TrackSource::kAdsb);
      EXPECT_EQ(t.time_ns % 1'000'000, 0) << "the file's times are in ms";
    }
  }
  ASSERT_EQ(gateway.wait(10s), 0) << gateway.stderr_text();
  std::string last, line;
  while (gateway.read_line(line, 100ms)) last = line;
  const nlohmann::json summary = nlohmann::json::parse(last);
  EXPECT_EQ(summary.at("records"), 30'796);
  EXPECT_EQ(summary.at("tracks"), 14);
  EXPECT_EQ(summary.at("rejected").at("no_velocity"), 248) << last;
  std::set<std::string> heard_ids;
  for (const auto& [id, n] : heard) heard_ids.insert(id);
  EXPECT_EQ(heard_ids, expected);
  EXPECT_EQ(mismatched, 0U);
  // Times are UTC: every sample matched a line at its time less the nine hours of Japan, and
  // none is before the file's first position, 13:42:15.605 UTC (a best-effort reader may miss
  // the very first samples right after matching).
  EXPECT_GE(first_ns, 1'641'649'335'605'000'000LL);
}

// A TCP port on the loopback that nothing listens on now.
int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof a;
  EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), size), 0);
  EXPECT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &size), 0);
  ::close(fd);
  return ntohs(a.sin_port);
}

TEST(AtcGateway, Dump1090ServesTheAircraftItDecodes) {
  const std::string capture = std::string(ATC_SHARED_DIR) + "/realdata/dump1090/modes1_2m4.bin";
  if (!std::filesystem::exists(capture)) GTEST_SKIP() << "no " << capture << ": nothing to replay";
  if (std::system("command -v dump1090-mutability > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "dump1090-mutability is not installed (deploy/install-deps.sh installs it)";
  const std::string port = std::to_string(free_port());
  const int domain = domain_id(kGatewayLive);
  Participant p(local_options(domain));
  Reader<icd::Track> reader(p);
  // The gateway first: it connects once dump1090 listens. dump1090 replays the capture and
  // exits at its end (the sleeps keep its input open while the gateway connects), stamping
  // its lines with its own clock (TZ=UTC, the gateway's default zone).
  Reader<icd::ServiceHealth> health(p);
  Child gateway(
      {ATC_GATEWAY_PATH, "--domain", std::to_string(domain), "--profile", "local", "--min-interval",
       "0", "--instance", "gateway-under-test", "--json", "sbs+tcp://127.0.0.1:" + port},
      kEnv);
  Child dump1090({"/bin/sh", "-c",
                  "(sleep 2; cat '" + capture +
                      "'; sleep 3) | dump1090-mutability --ifile - "
                      "--throttle --net --quiet --net-bind-address 127.0.0.1 --net-sbs-port " +
                      port +
                      " --net-ri-port 0 --net-ro-port 0 --net-bi-port 0 --net-bo-port 0 "
                      "--net-http-port 0 --net-heartbeat 0"},
                 {"TZ=UTC"});
  std::vector<icd::Track> heard;
  std::optional<icd::ServiceHealth> last_health;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (!dump1090.poll() && std::chrono::steady_clock::now() < deadline) {
    for (const Received<icd::Track>& r : reader.take(10ms))
      if (r.meta.valid_data) heard.push_back(r.data);
    for (const Received<icd::ServiceHealth>& r : health.take(0ms))
      if (r.meta.valid_data) last_health = r.data;
  }
  ASSERT_EQ(dump1090.wait(5s), 0) << dump1090.stderr_text();
  for (const Received<icd::Track>& r : reader.take(200ms))
    if (r.meta.valid_data) heard.push_back(r.data);
  gateway.signal(SIGTERM);
  ASSERT_EQ(gateway.wait(10s), 0) << gateway.stderr_text();
  std::string last, line;
  while (gateway.read_line(line, 100ms)) last = line;
  const nlohmann::json summary = nlohmann::json::parse(last);
  EXPECT_EQ(summary.at("records"), 319) << last;  // the 319 lines dump1090 makes of it
  EXPECT_EQ(summary.at("tracks"), 1) << last;
  // The README's aircraft: 4D2023 AMC421, descending from 24,275 to 20,025 ft, track 158,
  // south of Sicily; its velocities (MSG 4 of modes1.sbs, the same lines) are 371 to 389 kt and
  // -1,728 to -1,984 ft/min, in the 64 ft/min steps of ADS-B's vertical rate (the README's
  // "378-389 kt at -1920/-1984 ft/min" leaves out the first ones).
  ASSERT_FALSE(heard.empty()) << gateway.stderr_text();
  bool identified = false;
  for (const icd::Track& t : heard) {
    EXPECT_EQ(t.track_id, "4D2023");
    EXPECT_EQ(t.icao24, 0x4D2023U);
    identified = identified || t.callsign == "AMC421";
    EXPECT_TRUE(t.callsign.empty() || t.callsign == "AMC421") << t.callsign;
    EXPECT_GE(t.alt_m, 20025 * 0.3048 - 1e-6);
    EXPECT_LE(t.alt_m, 24275 * 0.3048 + 1e-6);
    const double vr_fpm = t.vs_mps * 60.0 / 0.3048, gs_kt = t.gs_mps * 3600.0 / 1852.0;
    EXPECT_TRUE(vr_fpm >= -1984 - 1e-6 && vr_fpm <= -1728 + 1e-6) << vr_fpm;
    EXPECT_NEAR(vr_fpm / 64.0, std::round(vr_fpm / 64.0), 1e-6) << vr_fpm;
    EXPECT_TRUE(gs_kt >= 371 - 1e-6 && gs_kt <= 389 + 1e-6) << gs_kt;
    EXPECT_NEAR(t.track_deg, 158.0, 1.0);
    EXPECT_TRUE(t.lat_deg >= 36.95 && t.lat_deg <= 37.11 && t.lon_deg >= 13.78 &&
                t.lon_deg <= 13.86)
        << t.lat_deg << " " << t.lon_deg;
  }
  EXPECT_TRUE(identified);
  // Its health while dump1090 served it: running, the lines counted with their refusals.
  ASSERT_TRUE(last_health);
  EXPECT_EQ(last_health->instance, "gateway-under-test");
  EXPECT_EQ(last_health->state, icd::HealthState::kRunning) << last_health->state_reason;
  EXPECT_GT(last_health->samples_received, 0U);
  EXPECT_GT(last_health->samples_processed, 0U);
  EXPECT_EQ(last_health->tracks, 1U);
}

TEST(AtcGateway, ASilentLiveFeedDegradesItsHealthNamingIt) {
  const std::string port = std::to_string(free_port());  // nothing listens there
  const int domain = domain_id(kGatewayHealth);
  Participant p(local_options(domain));
  Reader<icd::ServiceHealth> health(p);
  Child gateway({ATC_GATEWAY_PATH, "--domain", std::to_string(domain), "--profile", "local",
                 "--feed-timeout", "1", "sbs+tcp://127.0.0.1:" + port},
                kEnv);
  std::optional<icd::ServiceHealth> degraded;
  const auto deadline = std::chrono::steady_clock::now() + 15s;
  while (!degraded && std::chrono::steady_clock::now() < deadline)
    for (const Received<icd::ServiceHealth>& r : health.take(50ms))
      if (r.meta.valid_data && r.data.state == icd::HealthState::kDegraded) degraded = r.data;
  gateway.signal(SIGTERM);
  EXPECT_EQ(gateway.wait(10s), 0) << gateway.stderr_text();
  ASSERT_TRUE(degraded) << gateway.stderr_text();
  EXPECT_EQ(degraded->instance, "atc-gateway");
  EXPECT_EQ(degraded->state_reason, "no input for 1 s from sbs+tcp://127.0.0.1:" + port);
  EXPECT_NE(gateway.stderr_text().find("degraded: no input for 1 s"), std::string::npos);
}

TEST(AtcGateway, BadSourcesAndZonesExit2WithOneLine) {
  const int domain = domain_id(kGateway);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"opensky:/nonexistent/x.csv"}, "/nonexistent/x.csv: cannot open the file"},
      {{"pcap:/nonexistent/file.pcap"}, "cannot open"},
      {{"pcap:" + kKansai}, "not a pcap capture"},
      {{"asterix+udp://somewhere:8600"}, "ADDR must be an IPv4 address"},
      {{"--edition", "062=1.16", "pcap:x"}, "an edition not known (known: 1.12, 1.17, 1.18, 1.19)"},
      {{"--edition", "001=1.2", "pcap:x"}, "a category not read"},
      {{"--sensor", "25/12=95,0,0", "pcap:x"}, "not SAC/SIC=LAT,LON,HEIGHT"},
      {{"--date", "2014-02-30", "pcap:x"}, "not a date"},
      {{"nonsense"}, "not a source"},
      {{"sbs+tcp://localhost:99999"}, "PORT 1 to 65535"},
      {{"sbs:/nonexistent/file.csv"}, "cannot open"},
      {{"--sbs-timezone", "Mars/Olympus", "sbs:" + kKansai}, "unknown time zone \"Mars/Olympus\""}};
  for (const auto& [args, says] : cases) {
    std::vector<std::string> argv{ATC_GATEWAY_PATH, "--domain", std::to_string(domain)};
    argv.insert(argv.end(), args.begin(), args.end());
    Child gateway(argv, kEnv);
    EXPECT_EQ(gateway.wait(10s), 2) << args.back();
    const std::string err = gateway.stderr_text();
    EXPECT_NE(err.find(says), std::string::npos) << err;
  }
}

}  // namespace
}  // namespace atc::dds::test
