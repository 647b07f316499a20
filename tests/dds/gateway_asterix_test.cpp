// atc-gateway's ASTERIX sources as a child process on a loopback domain: Croatia Control's
// CAT062 capture played --fast reaches a reader of atm/tracks at its golden positions and its
// capture's date (also on the shared-memory-only profile), the dual-LAN CAT048 capture is read
// once with its ages, a configured SDPS reference point places Cartesian system tracks, and the
// same CAT062 datagram sent over UDP (the test as the SDPS) is read live.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atc/dds/reader.hpp"
#include "atc/surveillance/asterix_encoder.hpp"
#include "atc/surveillance/pcap_reader.hpp"
#include "pcap_file.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using namespace std::chrono_literals;

const std::string kCroatia = std::string(ATC_SHARED_DIR) + "/realdata/asterix_croatiacontrol";
const std::vector<std::string> kEnv{"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR};
// 2014-02-25 (the capture's date) 45827.3984375 s, UTC.
constexpr std::int64_t kTrackTimeNs = 1'393'286'400'000'000'000LL + 45'827'398'437'500LL;

// The tracks heard until `done` holds or `wall` passes.
std::map<std::string, icd::Track> heard_until(Reader<icd::Track>& reader,
                                              const std::function<bool()>& done,
                                              std::chrono::seconds wall) {
  std::map<std::string, icd::Track> heard;
  const auto take = [&](std::chrono::milliseconds wait) {
    const std::vector<Received<icd::Track>> got = reader.take(wait);
    for (const Received<icd::Track>& r : got)
      if (r.meta.valid_data) heard[r.data.track_id] = r.data;
    return !got.empty();
  };
  const auto deadline = std::chrono::steady_clock::now() + wall;
  while (!done() && std::chrono::steady_clock::now() < deadline) take(10ms);
  // What was on its way when the writer's program ended (a gateway at --fast is done in a few
  // milliseconds: its last sample could reach the reader after the exit was seen).
  while (take(300ms)) {
  }
  return heard;
}

// The two tracks of the CAT062 capture, at its time (`resent`: a whole number of seconds after).
void expect_golden_tracks(const std::map<std::string, icd::Track>& heard, bool resent = false) {
  ASSERT_EQ(heard.size(), 2U);
  const icd::Track& ryr = heard.at("4CA7A8");
  EXPECT_EQ(ryr.callsign, "RYR174C");
  EXPECT_EQ(ryr.icao24, 0x4CA7A8U);
  EXPECT_NEAR(ryr.lat_deg, 41.1671233, 1e-7);
  EXPECT_NEAR(ryr.lon_deg, 15.7088667, 1e-7);
  EXPECT_DOUBLE_EQ(ryr.alt_m, 39'000 * 0.3048);
  EXPECT_EQ((ryr.time_ns - kTrackTimeNs) % 1'000'000'000LL, 0);
  EXPECT_GE(ryr.time_ns, kTrackTimeNs);
  if (!resent) {
    EXPECT_EQ(ryr.time_ns, kTrackTimeNs);
  }
  EXPECT_EQ(ryr.source, icd::TrackSource::kRadar);
  const icd::Track& iss = heard.at("4CAC7F");
  EXPECT_EQ(iss.callsign, "ISS2007");
  EXPECT_DOUBLE_EQ(iss.alt_m, 38'000 * 0.3048);
}

nlohmann::json summary_of(Child& gateway) {
  std::string last, line;
  while (gateway.read_line(line, 100ms)) last = line;
  return nlohmann::json::parse(last);
}

TEST(AtcGatewayAsterix, CroatiaCapturesPlayedFastArriveAtTheirGoldenValues) {
  const std::string cat062 = kCroatia + "/cat_062_065.pcap";
  const std::string cat048 = kCroatia + "/cat_034_048.pcap";
  if (!std::filesystem::exists(cat062) || !std::filesystem::exists(cat048))
    GTEST_SKIP() << "no Croatia Control captures in " << kCroatia;
  const int domain = domain_id(kGatewayPcap);
  Participant p(local_options(domain));
  Reader<icd::Track> reader(p);
  // No radar positions come with the CAT048 capture: one stands in for the seven radars.
  std::vector<std::string> argv{ATC_GATEWAY_PATH, "--domain", std::to_string(domain),
                                "--profile",      "local",    "--fast",
                                "--wait-readers", "1",        "--json"};
  for (const char* sic : {"11", "12", "13", "14", "201", "204", "205"}) {
    argv.emplace_back("--sensor");
    argv.emplace_back(std::string("25/") + sic + "=45.5,16.0,300");
  }
  argv.push_back("pcap:" + cat062);
  argv.push_back("pcap:" + cat048);
  Child gateway(argv, kEnv);
  const auto heard = heard_until(
      reader, [&] { return gateway.poll().has_value(); }, std::chrono::seconds(30));
  ASSERT_EQ(gateway.wait(10s), 0) << gateway.stderr_text();
  expect_golden_tracks(heard);
  const nlohmann::json summary = summary_of(gateway);
  const nlohmann::json& s062 = summary.at("sources").at(0);
  EXPECT_EQ(s062.at("records"), 2);
  EXPECT_EQ(s062.at("service_blocks"), 1) << "CAT065 recognised and skipped";
  EXPECT_EQ(s062.at("published"), 2);
  const nlohmann::json& s048 = summary.at("sources").at(1);
  EXPECT_EQ(s048.at("records"), 128);
  EXPECT_EQ(s048.at("reports"), 64);
  EXPECT_EQ(s048.at("rejected").at("duplicate"), 64) << "each record on both LANs";
  EXPECT_EQ(s048.at("rejected").at("stale"), 1);
  EXPECT_EQ(s048.at("rejected").at("no_velocity"), 63) << "0.4 s: no plot has one before it";
  EXPECT_EQ(s048.at("service_blocks"), 34);
  EXPECT_GT(s048.at("data_age_s_p50").get<double>(), 0.5);
  EXPECT_LT(s048.at("data_age_s_p50").get<double>(), 2.0);
  EXPECT_GT(s048.at("data_age_s_p99").get<double>(), 19.0) << "the one report 20 s old";
}

// The shared-memory-only profile: the tracks reach a reader of that profile, and a participant
// of the `local` profile on the same domain hears nothing (the profiles share no transport for
// discovery: docs/ICD.md).
TEST(AtcGatewayAsterix, OnTheSharedMemoryProfileTracksReachOnlyItsOwnParticipants) {
  const std::string cat062 = kCroatia + "/cat_062_065.pcap";
  if (!std::filesystem::exists(cat062))
    GTEST_SKIP() << "no Croatia Control capture in " << kCroatia;
  const int domain = domain_id(kGatewayShm);
  Participant shm(local_options(domain, "local-shm"));
  Reader<icd::Track> reader(shm);
  Participant other(local_options(domain, "local"));
  Reader<icd::Track> outsider(other);
  Child gateway({ATC_GATEWAY_PATH, "--domain", std::to_string(domain), "--profile", "local-shm",
                 "--fast", "--wait-readers", "1", "pcap:" + cat062},
                kEnv);
  const auto heard = heard_until(
      reader, [&] { return gateway.poll().has_value(); }, std::chrono::seconds(30));
  ASSERT_EQ(gateway.wait(10s), 0) << gateway.stderr_text();
  expect_golden_tracks(heard);
  EXPECT_EQ(outsider.matched_writers(), 0U);
  EXPECT_TRUE(outsider.take(100ms).empty());
}

// A configured SDPS's reference point places its tracks that give only I062/100 (jASTERIX's
// record's track, tests/surveillance/stereographic_test); another SDPS's have no position.
TEST(AtcGatewayAsterix, AConfiguredReferencePointPlacesCartesianSystemTracks) {
  namespace asterix = surveillance::asterix;
  const auto edition = *asterix::find_edition(62, "1.19");
  const auto record = [&](int sic, std::uint32_t address) {
    asterix::RecordWriter w(edition);
    w.set(asterix::Field::kSac, 25);
    w.set(asterix::Field::kSic, sic);
    w.set(asterix::Field::kTimeOfDayS, 33502.5);
    w.set(asterix::Field::kXM, 260'661.0);
    w.set(asterix::Field::kYM, -220'711.5);
    w.set(asterix::Field::kVxMps, 207.5);
    w.set(asterix::Field::kVyMps, -120.5);
    w.set(asterix::Field::kTrackNumber, 5086);
    w.set(asterix::Field::kAddress, address);
    w.set(asterix::Field::kFlightLevel, 349.75);
    w.set(asterix::Field::kBaroRateFpm, 0.0);
    return w.bytes();
  };
  const std::string dir =
      std::filesystem::temp_directory_path() / ("atc-gateway-system-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  constexpr std::int64_t kMidnight = 1'577'836'800'000'000'000LL;  // 2020-01-01
  atc::test::write_udp_pcap(dir + "/tracks.pcap",
                            {{kMidnight + 33'503'000'000'000LL,
                              asterix::data_block(62, {record(4, 0x663CA6), record(5, 0x663CA7)})}},
                            8600);
  {
    std::ofstream out(dir + "/gateway.toml");
    out << "[gateway]\nwait_readers = 1\n\n[[source]]\nuri = \"pcap:" << dir
        << "/tracks.pcap\"\n[[source.system]]\nsac = 25\nsic = 4\nlat_deg = 47.5\n"
           "lon_deg = 14.0\n";
  }
  const int domain = domain_id(kGatewaySystem);
  Participant p(local_options(domain));
  Reader<icd::Track> reader(p);
  Child gateway({ATC_GATEWAY_PATH, "--domain", std::to_string(domain), "--profile", "local",
                 "--fast", "--json", "--config", dir + "/gateway.toml"},
                kEnv);
  const auto heard = heard_until(
      reader, [&] { return gateway.poll().has_value(); }, std::chrono::seconds(30));
  ASSERT_EQ(gateway.wait(10s), 0) << gateway.stderr_text();
  ASSERT_EQ(heard.size(), 1U);
  const icd::Track& t = heard.begin()->second;
  EXPECT_EQ(t.track_id, "663CA6");
  EXPECT_NEAR(t.lat_deg, 45.46522378921508789063, 1e-5);
  EXPECT_NEAR(t.lon_deg, 17.33249902725219726563, 1e-5);
  EXPECT_EQ(t.time_ns, kMidnight + 33'502'500'000'000LL);
  const nlohmann::json summary = summary_of(gateway);
  EXPECT_EQ(summary.at("published"), 1);
  EXPECT_EQ(summary.at("rejected").at("no_position"), 1) << "SAC/SIC 25/5: no reference point";
  std::filesystem::remove_all(dir);
}

// The configuration's [[source]] tables, each with its own settings: the CAT048 capture's radars
// on its table alone, and its two copies in one redundancy group, or in groups of their own.
TEST(AtcGatewayAsterix, SourcesOfAConfigurationFileTakeTheirOwnSettings) {
  const std::string cat062 = kCroatia + "/cat_062_065.pcap";
  const std::string cat048 = kCroatia + "/cat_034_048.pcap";
  if (!std::filesystem::exists(cat062) || !std::filesystem::exists(cat048))
    GTEST_SKIP() << "no Croatia Control captures in " << kCroatia;
  const std::string dir =
      std::filesystem::temp_directory_path() / ("atc-gateway-config-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto config = [&](const std::string& name, const std::string& group048) {
    std::ofstream out(dir + "/" + name);
    out << "[gateway]\nwait_readers = 1\n\n[[source]]\nuri = \"pcap:" << cat062
        << "\"\n[source.editions]\ncat062 = \"1.19\"\n";
    for (int copy = 0; copy < 2; ++copy) {
      out << "\n[[source]]\nuri = \"pcap:" << cat048 << "\"\ngroup = \"" << group048 << "\"\n";
      for (const char* sic : {"11", "12", "13", "14", "201", "204", "205"})
        out << "[[source.sensor]]\nsac = 25\nsic = " << sic
            << "\nlat_deg = 45.5\nlon_deg = 16.0\nheight_m = 300\n";
    }
    return dir + "/" + name;
  };
  const int domain = domain_id(kGatewayConfig);
  Participant p(local_options(domain));
  for (const auto& [group, duplicates] :
       {std::pair<std::string, int>{"lan", 192}, std::pair<std::string, int>{"", 128}}) {
    Reader<icd::Track> reader(p);
    Child gateway({ATC_GATEWAY_PATH, "--config", config("gateway.toml", group), "--domain",
                   std::to_string(domain), "--profile", "local", "--fast", "--json"},
                  kEnv);
    const auto heard = heard_until(
        reader, [&] { return gateway.poll().has_value(); }, std::chrono::seconds(30));
    ASSERT_EQ(gateway.wait(10s), 0) << gateway.stderr_text();
    expect_golden_tracks(heard);
    const nlohmann::json summary = summary_of(gateway);
    const nlohmann::json& sources = summary.at("sources");
    ASSERT_EQ(sources.size(), 3U) << summary.dump();
    EXPECT_EQ(sources.at(0).at("published"), 2);
    int seen_twice = 0, reports = 0;
    for (std::size_t i = 1; i <= 2; ++i) {
      EXPECT_EQ(sources.at(i).at("records"), 128);
      seen_twice += sources.at(i).at("rejected").value("duplicate", 0);
      reports += sources.at(i).at("reports").get<int>();
    }
    // Each record is in each copy twice (both LANs): kept once in the group, once per copy in
    // groups of their own.
    EXPECT_EQ(seen_twice, duplicates) << "group \"" << group << "\": " << summary.dump();
    EXPECT_EQ(reports, 256 - duplicates) << summary.dump();
  }
  std::filesystem::remove_all(dir);
}

// A UDP port on the loopback that nothing listens on now.
std::uint16_t free_udp_port() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof a;
  EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), size), 0);
  EXPECT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &size), 0);
  ::close(fd);
  return ntohs(a.sin_port);
}

TEST(AtcGatewayAsterix, ADatagramSentOverUdpIsReadLive) {
  const std::string cat062 = kCroatia + "/cat_062_065.pcap";
  if (!std::filesystem::exists(cat062)) GTEST_SKIP() << "no " << cat062;
  std::ifstream file(cat062, std::ios::binary);
  surveillance::PcapReader capture(file, cat062);
  const auto d = capture.next();
  ASSERT_TRUE(d);
  const std::vector<std::uint8_t> payload(d->payload.begin(), d->payload.end());
  const std::uint16_t port = free_udp_port();
  const int domain = domain_id(kGatewayUdp);
  Participant p(local_options(domain));
  Reader<icd::Track> reader(p);
  // The datagram is a 2014 recording sent now: --date joins its times to its own day.
  Child gateway(
      {ATC_GATEWAY_PATH, "--domain", std::to_string(domain), "--profile", "local", "--date",
       "2014-02-25", "--json", "asterix+udp://127.0.0.1:" + std::to_string(port)},
      kEnv);
  const int sender = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port);
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  // Sent every 200 ms until both tracks are heard (the gateway may not listen yet, and a
  // best-effort reader may match after the first samples), each time one second later: the
  // time of day (I062/070) of each record, 3 bytes at 10 and 89 (block header 3, FSPEC 4,
  // I062/010 2, I062/015 1; the first record is 79 bytes).
  std::vector<std::uint8_t> datagram = payload;
  const auto later = [&datagram](std::size_t at) {
    std::uint32_t tod = (std::uint32_t{datagram[at]} << 16) |
                        (std::uint32_t{datagram[at + 1]} << 8) | datagram[at + 2];
    tod += 128;
    datagram[at] = static_cast<std::uint8_t>(tod >> 16);
    datagram[at + 1] = static_cast<std::uint8_t>(tod >> 8);
    datagram[at + 2] = static_cast<std::uint8_t>(tod);
  };
  int sent = 0;
  auto last_send = std::chrono::steady_clock::now() - 1s;
  std::map<std::string, icd::Track> heard;
  const auto both = [&] {
    if (std::chrono::steady_clock::now() - last_send > 200ms) {
      ::sendto(sender, datagram.data(), datagram.size(), 0, reinterpret_cast<sockaddr*>(&to),
               sizeof to);
      ++sent;
      later(10);
      later(89);
      last_send = std::chrono::steady_clock::now();
    }
    for (const Received<icd::Track>& r : reader.take(10ms))
      if (r.meta.valid_data && !heard.count(r.data.track_id)) heard[r.data.track_id] = r.data;
    return heard.size() == 2;
  };
  (void)heard_until(reader, both, std::chrono::seconds(20));
  ::close(sender);
  expect_golden_tracks(heard, true);
  gateway.signal(SIGTERM);
  ASSERT_EQ(gateway.wait(10s), 0) << gateway.stderr_text();
  const nlohmann::json summary = summary_of(gateway);
  EXPECT_GE(summary.at("sources").at(0).at("datagrams").get<int>(), 1);
  EXPECT_LE(summary.at("sources").at(0).at("datagrams").get<int>(), sent);
  EXPECT_GE(summary.at("published").get<int>(), 2);
  EXPECT_EQ(summary.at("rejected").size(), 0U) << summary.dump();
}

}  // namespace
}  // namespace atc::dds::test
