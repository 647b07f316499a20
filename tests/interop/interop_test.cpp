// Fast DDS (our layer and the real programs, local-udp profile) <-> Cyclone DDS 0.10
// (atm_cyclone_peer) over UDP loopback.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "atc/dds/bound_check.hpp"
#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "atc/icd/names.hpp"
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

// How many times a story of states went from open (predicted or resolving) to one of `end_marks`.
// A story may begin with its end: a keep-last-1 reader (ICD) that takes the data after a conflict
// both opened and ended reads only the end.
std::size_t ends(const std::vector<std::string>& story, const std::set<std::string>& end_marks) {
  std::size_t n = 0;
  bool open = true;
  for (const std::string& s : story) {
    if (s == "CONFLICT_PREDICTED" || s == "CONFLICT_RESOLVING") {
      open = true;
    } else if (open && end_marks.count(s) != 0) {
      open = false;
      ++n;
    }
  }
  return n;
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

// The main job over UDP (Cyclone cannot use Fast DDS shared memory): atc-sim flies a conflict
// scenario, atc-advisor advises, atc-controller clears. A Cyclone reader cannot apply the
// advisor's disposes (keys over 16 bytes, ICD), so it must see each end in the data: every
// conflict and advisory that the advisor ended (as our reader saw it) reads CONFLICT_ENDED as
// often as it ended; the reasons it reads for
// advisories without a verified resolution are reasons we published. Its health reader reads
// the service's processed_through_ns within the data time flown, and no more unverified conflicts
// than conflicts.
TEST(CycloneInterop, ACycloneReaderSeesTheConflictEnd) {
  const int domain = domain_id(kInteropAdvisorEnd);
  Participant display(local_options(domain, "local-udp"));
  Reader<icd::Conflict> conflicts(display);
  Reader<icd::Advisory> advisories(display);
  const std::vector<std::string> env{"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR};
  const std::string d = std::to_string(domain);
  Child advisor({ATC_ADVISOR_PATH, "--domain", d, "--profile", "local-udp", "--model",
                 ATC_MODEL_PATH, "--log-level", "warn", "--instance", "interop-advisor"},
                env);
  Child controller({ATC_CONTROLLER_PATH, "--domain", d, "--profile", "local-udp", "--delay", "5"},
                   env);
  Child peer({ATC_CYCLONE_PEER_PATH, "--advice", d, "40"},
             {std::string("CYCLONEDDS_URI=") + kCycloneConfig});
  ASSERT_TRUE(conflicts.wait_for_writers(1, 20s)) << "atc-advisor did not come up";
  std::string line;
  ASSERT_TRUE(peer.read_line(line, 20s)) << peer.stderr_text();
  ASSERT_EQ(line, "ready");
  Child sim({ATC_SIM_PATH, "run", "--generate", "1", "--seed", "5", "--rate", "40", "--domain", d,
             "--profile", "local-udp"},
            env);

  // The states of each "conflict ID" and "advisory ID" in the order read: ours with DISPOSED for
  // the dispose of an instance seen with data (keep-last-1 may replace the ENDED data by it),
  // Cyclone's as the peer printed them.
  std::map<std::string, std::vector<std::string>> ours;
  std::map<std::string, std::vector<std::string>> cyclone;
  std::int64_t cyclone_processed_through_ns = 0;
  std::set<std::string> our_reasons, cyclone_reasons;
  std::size_t health_read = 0, health_unverified_over_conflicts = 0;
  const auto record = [&ours](const std::string& key, const auto& r) {
    if (r.meta.valid_data) {
      ours[key].emplace_back(icd::idl_name(r.data.state));
    } else if (r.known && r.meta.state == InstanceState::kDisposed) {
      ours[key].emplace_back("DISPOSED");
    }
  };
  const auto read_all = [&] {
    for (const auto& r : conflicts.take(10ms)) {
      record("conflict " + r.data.conflict_id, r);
    }
    for (const auto& r : advisories.take(0ms)) {
      record("advisory " + r.data.conflict_id, r);
      if (r.meta.valid_data) our_reasons.insert(std::string(icd::idl_name(r.data.unverified)));
    }
    while (peer.read_line(line, 1ms)) {
      const std::vector<std::string> w = words(line);
      const std::size_t expected = w.empty()            ? 0
                                   : w[0] == "health"   ? 5
                                   : w[0] == "advisory" ? 4
                                                        : 3;
      if (w.size() != expected) {
        ADD_FAILURE() << "unexpected line from the peer: '" << line << "'";
        continue;
      }
      if (w[0] == "health") {
        if (w[1] == "interop-advisor") {
          cyclone_processed_through_ns =
              std::max<std::int64_t>(cyclone_processed_through_ns, std::stoll(w[2]));
          ++health_read;
          if (std::stoul(w[4]) > std::stoul(w[3])) ++health_unverified_over_conflicts;
        }
        continue;
      }
      if (w[0] == "advisory" && w[3] != "-") cyclone_reasons.insert(w[3]);
      cyclone[w[0] + " " + w[1]].push_back(w[2]);
    }
  };
  const auto deadline = std::chrono::steady_clock::now() + 35s;
  while (!sim.poll() && std::chrono::steady_clock::now() < deadline) {
    read_all();
  }
  EXPECT_EQ(sim.wait(1s), 0) << sim.stderr_text();
  advisor.signal(SIGTERM);
  controller.signal(SIGTERM);
  EXPECT_EQ(advisor.wait(5s), 0) << advisor.stderr_text();
  EXPECT_EQ(controller.wait(5s), 0) << controller.stderr_text();
  // The peer exits once the advisor's writers are gone, after printing all it read.
  while (!peer.poll() && std::chrono::steady_clock::now() < deadline + 5s) {
    read_all();
  }
  read_all();
  EXPECT_EQ(peer.wait(1s), 0) << peer.stderr_text();

  const std::set<std::string> ours_end{"CONFLICT_ENDED", "DISPOSED"};
  const std::set<std::string> cyclone_end{"CONFLICT_ENDED"};
  std::size_t conflicts_ended = 0;
  for (const auto& [key, story] : ours) {
    if (key.rfind("conflict ", 0) == 0) conflicts_ended += ends(story, ours_end);
    const auto theirs = cyclone.find(key);
    ASSERT_NE(theirs, cyclone.end()) << "Cyclone did not read " << key;
    EXPECT_EQ(ends(theirs->second, cyclone_end), ends(story, ours_end))
        << key << ": ours " << testing::PrintToString(story) << ", Cyclone's "
        << testing::PrintToString(theirs->second);
  }
  EXPECT_GT(conflicts_ended, 0U) << "the advisor ended no conflict";
  // Generated scenarios start at 2018-06-01T08:00:00Z and fly 600 s.
  constexpr std::int64_t kStartNs = 1'527'840'000'000'000'000;
  EXPECT_GT(health_read, 0U);
  EXPECT_EQ(health_unverified_over_conflicts, 0U);
  EXPECT_EQ(cyclone_reasons.count("UNVERIFIED_NONE"), 1U) << "no verified advisory read";
  for (const std::string& reason : cyclone_reasons)
    EXPECT_EQ(our_reasons.count(reason), 1U) << "Cyclone read " << reason << ", we did not";
  EXPECT_GT(cyclone_processed_through_ns, kStartNs);
  EXPECT_LE(cyclone_processed_through_ns, kStartNs + 600'000'000'000);
  for (const auto& [key, story] : cyclone) {
    EXPECT_EQ(ours.count(key), 1U) << "Cyclone read " << key << ", we did not";
  }
}

// atc-gateway's tracks (Croatia Control's CAT062 capture, local-udp) read by a Cyclone DDS reader
// with the ICD's QoS: the capture's two aircraft at their golden values.
TEST(CycloneInterop, ACycloneReaderReadsTheGatewaysTracks) {
  const std::string capture =
      std::string(ATC_SHARED_DIR) + "/realdata/asterix_croatiacontrol/cat_062_065.pcap";
  if (!std::filesystem::exists(capture)) GTEST_SKIP() << "no " << capture;
  const int domain = domain_id(kInteropGateway);
  const std::string d = std::to_string(domain);
  Child peer({ATC_CYCLONE_PEER_PATH, "--gateway", d, "40"},
             {std::string("CYCLONEDDS_URI=") + kCycloneConfig});
  Child gateway({ATC_GATEWAY_PATH, "--domain", d, "--profile", "local-udp", "--fast",
                 "--wait-readers", "1", "pcap:" + capture},
                {"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR});
  std::map<std::string, std::vector<std::string>> tracks;
  std::string line;
  bool ready = false;
  const auto deadline = std::chrono::steady_clock::now() + 40s;
  while (!peer.poll() && std::chrono::steady_clock::now() < deadline) {
    while (peer.read_line(line, 10ms)) {
      const std::vector<std::string> w = words(line);
      if (w.size() == 1 && w[0] == "ready") {
        ready = true;
      } else if (w.size() == 8 && w[0] == "track") {
        tracks[w[1]] = w;
      } else {
        ADD_FAILURE() << "unexpected line from the peer: '" << line << "'";
      }
    }
  }
  EXPECT_EQ(gateway.wait(10s), 0) << gateway.stderr_text();
  EXPECT_EQ(peer.wait(5s), 0) << peer.stderr_text();
  EXPECT_TRUE(ready);
  ASSERT_EQ(tracks.size(), 2U);
  // 2014-02-25 45827.3984375 s UTC; RYR174C FL390, ISS2007 FL380 (docs/ICD.md, the golden
  // values of the capture).
  const std::vector<std::string>& ryr = tracks.at("4CA7A8");
  EXPECT_EQ(ryr[2], "1393332227398437500");
  EXPECT_EQ(ryr[3], "41.1671233");
  EXPECT_EQ(ryr[4], "15.7088667");
  EXPECT_EQ(ryr[5], "11887.2000");
  EXPECT_EQ(ryr[6], "SOURCE_RADAR");
  EXPECT_EQ(ryr[7], "RYR174C");
  const std::vector<std::string>& iss = tracks.at("4CAC7F");
  EXPECT_EQ(iss[5], "11582.4000");
  EXPECT_EQ(iss[7], "ISS2007");
}

}  // namespace
}  // namespace atc::dds::test
