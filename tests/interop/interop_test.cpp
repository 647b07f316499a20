// Fast DDS (our layer, local-udp profile) <-> Cyclone DDS 0.10 (atm_cyclone_peer) over UDP
// loopback.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <string>
#include <vector>

#include "atc/dds/bound_check.hpp"
#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "atm.h"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using namespace std::chrono_literals;

// Cyclone restricted to the loopback interface; multicast only for discovery, on lo.
constexpr const char* kCycloneConfig =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces>"
    "<NetworkInterface address=\"127.0.0.1\" multicast=\"true\"/></Interfaces>"
    "<AllowMulticast>spdp</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex><Peers><Peer address=\"127.0.0.1\"/>"
    "</Peers></Discovery></Domain></CycloneDDS>";

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) {
    out.push_back(w);
  }
  return out;
}

TEST(CycloneInterop, TracksAndFlightPlansFlowBothWays) {
  const int domain = domain_id(kInterop);
  Participant ours(local_options(domain, "local-udp"));
  Writer<atm::Track> track_writer(ours);
  Writer<atm::FlightPlan> plan_writer(ours);
  Reader<atm::Track> track_reader(ours);

  BoundCheck check;
  atm::Track track;
  check.set(track.track_id(), "FASTDDS1", "Track.track_id");
  check.set(track.callsign(), "FDS001", "Track.callsign");
  check.set(track.aircraft_type(), "A359", "Track.aircraft_type");
  track.icao24(0x4CA7A8);
  track.time_ns(1'527'840'000'123'456'789);
  track.lat_deg(30.123456);
  track.lon_deg(114.654321);
  track.alt_m(8900.5);
  track.vs_mps(-2.25);
  track.source(atm::SOURCE_RADAR);
  atm::FlightPlan plan;
  check.set(plan.callsign(), "FDS001", "FlightPlan.callsign");
  check.set(plan.aircraft_type(), "A359", "FlightPlan.aircraft_type");
  for (int i = 0; i < 3; ++i) {
    atm::Waypoint w;
    check.set(w.name(), "WPT" + std::to_string(i), "FlightPlan.route.name");
    w.lat_deg(30.0 + 0.5 * i);
    w.lon_deg(114.0 + i);
    plan.route().push_back(w);
  }
  plan.active_waypoint(2);
  plan.cleared_alt_m(9800.0);
  plan.time_ns(1'527'840'000'000'000'042);
  ASSERT_TRUE(check.ok()) << check.message();
  ASSERT_TRUE(plan_writer.write(plan, check).ok());  // transient local: written before the peer

  Child peer({ATC_CYCLONE_PEER_PATH, std::to_string(domain), "20"},
             {std::string("CYCLONEDDS_URI=") + kCycloneConfig});

  std::string track_line;
  std::string plan_line;
  bool cyclone_track_seen = false;
  atm::Track from_cyclone;
  const auto deadline = std::chrono::steady_clock::now() + 25s;
  while (std::chrono::steady_clock::now() < deadline) {
    ASSERT_TRUE(track_writer.write(track, check).ok());
    for (const Received<atm::Track>& r : track_reader.take(20ms)) {
      if (r.meta.valid_data && r.data.track_id() == "CYCLONE1") {
        cyclone_track_seen = true;
        from_cyclone = r.data;
      }
    }
    std::string line;
    while (peer.read_line(line, 1ms)) {
      (line.rfind("track ", 0) == 0 ? track_line : plan_line) = line;
    }
    if (!track_line.empty() && !plan_line.empty() && cyclone_track_seen) {
      break;
    }
  }
  EXPECT_EQ(peer.wait(10s), 0) << peer.stderr_text();

  // (a) Cyclone received our track and flight plan, field by field.
  const std::vector<std::string> t = words(track_line);
  ASSERT_EQ(t.size(), 11U) << "Cyclone did not print our track: '" << track_line << "'";
  EXPECT_EQ(t[1], "FASTDDS1");
  EXPECT_EQ(t[2], "FDS001");
  EXPECT_EQ(t[3], "A359");
  EXPECT_EQ(t[4], std::to_string(0x4CA7A8));
  EXPECT_EQ(t[5], "1527840000123456789");
  EXPECT_EQ(t[6], "30.123456");
  EXPECT_EQ(t[7], "114.654321");
  EXPECT_EQ(t[8], "8900.500");
  EXPECT_EQ(t[9], "-2.250");
  EXPECT_EQ(t[10], "SOURCE_RADAR");
  const std::vector<std::string> p = words(plan_line);
  ASSERT_EQ(p.size(), 9U) << "Cyclone did not print our flight plan: '" << plan_line << "'";
  EXPECT_EQ(p[1], "FDS001");
  EXPECT_EQ(p[2], "A359");
  EXPECT_EQ(p[3], "3");
  EXPECT_EQ(p[4], "WPT1");
  EXPECT_EQ(p[5], "30.500000");
  EXPECT_EQ(p[6], "2");
  EXPECT_EQ(p[7], "9800.0");
  EXPECT_EQ(p[8], "1527840000000000042");

  // (b) We received Cyclone's track, field by field.
  ASSERT_TRUE(cyclone_track_seen);
  EXPECT_STREQ(from_cyclone.callsign().c_str(), "CYC123");
  EXPECT_STREQ(from_cyclone.aircraft_type().c_str(), "B77W");
  EXPECT_EQ(from_cyclone.icao24(), 0x780ABCU);
  EXPECT_GT(from_cyclone.time_ns(), 1'527'840'000'987'654'321);
  EXPECT_DOUBLE_EQ(from_cyclone.lat_deg(), 31.25);
  EXPECT_DOUBLE_EQ(from_cyclone.alt_quantum_m(), 30.48);
  EXPECT_DOUBLE_EQ(from_cyclone.vs_mps(), 1.5);
  EXPECT_EQ(from_cyclone.source(), atm::SOURCE_ADSB);
}

}  // namespace
}  // namespace atc::dds::test
