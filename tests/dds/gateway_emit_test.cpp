// atc-gateway --emit over loopback: tracks written on one domain go out as ASTERIX (CAT062, and
// CAT021 for ADS-B tracks), a second gateway reads them back onto another domain as the same
// aircraft (within each item's resolution), a track's end comes through as its end; and
// atc-sim's traffic sent as a system's CAT062 stream is advised on: atc-advisor, reading only
// what the second gateway made of it, detects the conflict the scenario plants.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using namespace std::chrono_literals;

const std::vector<std::string> kEnv{"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR};

std::string free_udp_port() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof a;
  EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), size), 0);
  EXPECT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &size), 0);
  ::close(fd);
  return std::to_string(ntohs(a.sin_port));
}

icd::Track track(const std::string& id, const std::string& callsign, std::uint32_t icao24,
                 icd::TrackSource source, std::int64_t time_ns, double lat) {
  icd::Track t;
  t.track_id = id;
  t.callsign = callsign;
  t.icao24 = icao24;
  t.time_ns = time_ns;
  t.lat_deg = lat;
  t.lon_deg = 16.25;
  t.alt_m = 11'277.6;  // FL370
  t.alt_quantum_m = 7.62;
  t.gs_mps = 230.0;
  t.track_deg = 135.0;
  t.vs_mps = -5.08;  // -1000 ft/min
  t.source = source;
  return t;
}

TEST(AtcGatewayEmit, TracksSentAsAsterixComeBackAsTheSameAircraft) {
  const std::string port = free_udp_port();
  const int in_domain = domain_id(kEmitIn);
  const int out_domain = domain_id(kEmitOut);
  Participant in(local_options(in_domain));
  Writer<icd::Track> writer(in);
  Participant out(local_options(out_domain));
  Reader<icd::Track> reader(out);
  Child receiver({ATC_GATEWAY_PATH, "--domain", std::to_string(out_domain), "--profile", "local",
                  "--date", "2026-12-24", "--json", "asterix+udp://127.0.0.1:" + port},
                 kEnv);
  Child emitter({ATC_GATEWAY_PATH, "--domain", std::to_string(in_domain), "--profile", "local",
                 "--emit", "asterix+udp://127.0.0.1:" + port, "--emit-sac-sic", "25/100", "--json"},
                kEnv);
  ASSERT_TRUE(writer.wait_for_readers(1, 20s)) << emitter.stderr_text();
  std::this_thread::sleep_for(500ms);  // the emitter's reader matches a moment after
  const std::int64_t midnight = 1'798'070'400LL * 1'000'000'000LL;  // 2026-12-24 UTC
  std::map<std::string, icd::Track> heard;
  std::map<std::string, int> ended;
  for (int second = 0; second < 20 && heard.size() < 2; ++second) {
    const std::int64_t t = midnight + (36'000LL + second) * 1'000'000'000LL;
    ASSERT_TRUE(
        writer.write(track("4CA7A8", "RYR174C", 0x4CA7A8, icd::TrackSource::kAdsb, t, 45.5)));
    ASSERT_TRUE(
        writer.write(track("CSN3121", "CSN3121", 0, icd::TrackSource::kSimulated, t, 45.75)));
    const auto until = std::chrono::steady_clock::now() + 300ms;
    while (std::chrono::steady_clock::now() < until)
      for (const Received<icd::Track>& r : reader.take(10ms))
        if (r.meta.valid_data) heard[r.data.track_id] = r.data;
  }
  ASSERT_EQ(heard.size(), 2U) << receiver.stderr_text();
  // The ADS-B track by its address; the simulated one (no address) by the emitter's SAC/SIC and
  // the number it gave it.
  const icd::Track& adsb = heard.at("4CA7A8");
  EXPECT_EQ(adsb.icao24, 0x4CA7A8U);
  EXPECT_EQ(adsb.callsign, "RYR174C");
  EXPECT_EQ((adsb.time_ns - midnight) % 1'000'000'000LL, 0) << "whole seconds, as written";
  EXPECT_GE(adsb.time_ns, midnight + 36'000LL * 1'000'000'000LL) << "10:00 UTC or after";
  EXPECT_LT(adsb.time_ns, midnight + 36'020LL * 1'000'000'000LL);
  EXPECT_NEAR(adsb.lat_deg, 45.5, 180.0 / 33554432.0);
  EXPECT_NEAR(adsb.lon_deg, 16.25, 180.0 / 33554432.0);
  EXPECT_NEAR(adsb.alt_m, 11'277.6, 3.81) << "FL to a quarter of a hundred feet";
  EXPECT_NEAR(adsb.gs_mps, 230.0, 0.25);
  EXPECT_NEAR(adsb.track_deg, 135.0, 0.1);
  EXPECT_NEAR(adsb.vs_mps, -5.08, 0.02);
  std::string simulated_id;
  for (const auto& [id, t] : heard)
    if (id != "4CA7A8") simulated_id = id;
  EXPECT_EQ(simulated_id.rfind("25/100/", 0), 0U) << simulated_id;
  EXPECT_EQ(heard.at(simulated_id).callsign, "CSN3121");
  EXPECT_EQ(heard.at(simulated_id).icao24, 0U);
  // The simulated track ends: the emitter sends its last report marked so (I062/080 TSE), and
  // the receiver ends its instance.
  icd::Track key;
  key.track_id = "CSN3121";
  ASSERT_TRUE(writer.dispose_instance(key));
  EXPECT_TRUE(eventually(
      [&] {
        for (const Received<icd::Track>& r : reader.take(10ms))
          if (!r.meta.valid_data && r.data.track_id == simulated_id) return true;
        return false;
      },
      10s))
      << receiver.stderr_text();
  emitter.signal(SIGTERM);
  receiver.signal(SIGTERM);
  ASSERT_EQ(emitter.wait(10s), 0) << emitter.stderr_text();
  ASSERT_EQ(receiver.wait(10s), 0) << receiver.stderr_text();
  std::string line, last;
  while (emitter.read_line(line, 100ms)) last = line;
  const nlohmann::json sent = nlohmann::json::parse(last);
  EXPECT_GE(sent.at("cat021_records").get<int>(), 1) << "the ADS-B track as CAT021 too";
  EXPECT_EQ(sent.at("ended"), 1);
  EXPECT_EQ(sent.at("failed_datagrams"), 0);
}

TEST(AtcGatewayEmit, AConflictPlantedInACat062StreamIsDetected) {
  const std::string port = free_udp_port();
  const std::string sim_domain = std::to_string(domain_id(kEmitSim));
  const std::string advised_domain = std::to_string(domain_id(kEmitAdvised));
  Participant display(local_options(domain_id(kEmitAdvised)));
  Reader<icd::Conflict> conflicts(display);
  // atc-sim's generated scenario (seed 5) plants CHH3124 against CDG7331, first loss at 282 s,
  // on 2018-06-01 from 08:00 UTC: the receiver joins the times of day to that day.
  Child receiver({ATC_GATEWAY_PATH, "--domain", advised_domain, "--profile", "local", "--date",
                  "2018-06-01", "asterix+udp://127.0.0.1:" + port},
                 kEnv);
  Child advisor({ATC_ADVISOR_PATH, "--domain", advised_domain, "--profile", "local", "--model",
                 ATC_MODEL_PATH, "--log-level", "warn"},
                kEnv);
  Child emitter({ATC_GATEWAY_PATH, "--domain", sim_domain, "--profile", "local", "--emit",
                 "asterix+udp://127.0.0.1:" + port},
                kEnv);
  ASSERT_TRUE(conflicts.wait_for_writers(1, 20s)) << "atc-advisor did not come up";
  std::this_thread::sleep_for(1s);  // the emitter's reader, before the sim writes
  Child sim({ATC_SIM_PATH, "run", "--generate", "1", "--seed", "5", "--rate", "10", "--domain",
             sim_domain, "--profile", "local"},
            kEnv);
  std::optional<icd::Conflict> planted;
  EXPECT_TRUE(eventually(
      [&] {
        for (const Received<icd::Conflict>& r : conflicts.take(20ms)) {
          if (!r.meta.valid_data) continue;
          const icd::Conflict& c = r.data;
          const bool pair = (c.callsign_a == "CHH3124" && c.callsign_b == "CDG7331") ||
                            (c.callsign_a == "CDG7331" && c.callsign_b == "CHH3124");
          if (pair) planted = c;
        }
        return planted.has_value();
      },
      40s))
      << advisor.stderr_text() << receiver.stderr_text();
  if (planted) {
    EXPECT_EQ(planted->track_a.rfind("0/1/", 0), 0U) << "a CAT062 track: " << planted->track_a;
    EXPECT_EQ(planted->track_b.rfind("0/1/", 0), 0U) << planted->track_b;
    EXPECT_EQ(planted->method, icd::Method::kState) << "no flight plan came through ASTERIX";
  }
  sim.signal(SIGTERM);
  emitter.signal(SIGTERM);
  receiver.signal(SIGTERM);
  advisor.signal(SIGTERM);
  EXPECT_EQ(sim.wait(10s), 0);
  EXPECT_EQ(emitter.wait(10s), 0) << emitter.stderr_text();
  EXPECT_EQ(receiver.wait(10s), 0) << receiver.stderr_text();
  EXPECT_EQ(advisor.wait(10s), 0) << advisor.stderr_text();
}

}  // namespace
}  // namespace atc::dds::test
