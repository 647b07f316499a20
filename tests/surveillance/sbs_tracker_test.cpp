// SBS-1 messages into track samples: a position goes out with a fresh velocity and in SI units;
// without one, on the ground, without a time or going back in time it is dropped and counted;
// and the real captures (Kansai, a dump1090 replay, LAX) read as their READMEs describe them.
#include "atc/surveillance/sbs_tracker.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "atc/simulator/units.hpp"
#include "atc/surveillance/receiver_clock.hpp"

namespace atc::surveillance {
namespace {

constexpr std::int64_t kS = 1'000'000'000;
const std::string kRealData = std::string(ATC_SHARED_DIR) + "/realdata";

SbsMessage message(const std::string& line) {
  SbsMessage m;
  const SbsLine r = parse_sbs_line(line, m);
  EXPECT_EQ(r.kind, SbsLineKind::kMessage) << line;
  return m;
}

const char* kVelocity = "MSG,4,,,789252,,,,,,,,387,248,,,-64,,,,,0";
const char* kPosition = "MSG,3,,,789252,,,,,,,28000,,,34.43697,136.04449,,,,,,0";

TEST(SbsTracker, APositionGoesOutWithTheLatestVelocityInSiUnits) {
  SbsTracker tracker;
  DropCounts drops;
  EXPECT_FALSE(tracker.on_message(message("MSG,1,,,789252,,,,,,JAL123  ,,,,,,,,,,,0"), 0, drops));
  EXPECT_FALSE(tracker.on_message(message(kVelocity), 1 * kS, drops));
  const std::optional<icd::Track> t = tracker.on_message(message(kPosition), 2 * kS, drops);
  ASSERT_TRUE(t);
  EXPECT_EQ(drops.total(), 0U);
  EXPECT_EQ(t->track_id, "789252");
  EXPECT_EQ(t->icao24, 0x789252U);
  EXPECT_EQ(t->callsign, "JAL123");
  EXPECT_EQ(t->time_ns, 2 * kS);
  EXPECT_EQ(t->lat_deg, 34.43697);
  EXPECT_EQ(t->lon_deg, 136.04449);
  EXPECT_DOUBLE_EQ(t->alt_m, 28000 * 0.3048);
  EXPECT_DOUBLE_EQ(t->alt_quantum_m, 7.62);
  EXPECT_DOUBLE_EQ(t->gs_mps, 387 * 1852.0 / 3600.0);
  EXPECT_DOUBLE_EQ(t->track_deg, 248.0);
  EXPECT_DOUBLE_EQ(t->vs_mps, -64 * 0.3048 / 60.0);
  EXPECT_EQ(t->source, icd::TrackSource::kAdsb);
  EXPECT_TRUE(t->aircraft_type.empty());
}

TEST(SbsTracker, APositionWithoutAFreshVelocityIsDroppedNeverGivenAZero) {
  SbsTrackerSettings settings;
  settings.max_velocity_age_s = 5.0;
  SbsTracker tracker(settings);
  DropCounts drops;
  EXPECT_FALSE(tracker.on_message(message(kPosition), 0, drops));
  EXPECT_EQ(drops[Drop::kNoVelocity], 1U);
  EXPECT_FALSE(tracker.on_message(message(kVelocity), 1 * kS, drops));
  EXPECT_TRUE(tracker.on_message(message(kPosition), 6 * kS, drops));       // 5 s: still fresh
  EXPECT_FALSE(tracker.on_message(message(kPosition), 6 * kS + 1, drops));  // 5 s and 1 ns
  EXPECT_EQ(drops[Drop::kNoVelocity], 2U);
}

TEST(SbsTracker, GroundTimelessBackwardAndAltitudelessPositionsAreCounted) {
  SbsTracker tracker;
  DropCounts drops;
  tracker.on_message(message(kVelocity), 10 * kS, drops);
  EXPECT_FALSE(
      tracker.on_message(message("MSG,3,,,789252,,,,,,,0,,,34.4,136.0,,,,,,-1"), 10 * kS, drops));
  EXPECT_FALSE(
      tracker.on_message(message("MSG,2,,,789252,,,,,,,,12,90,34.4,136.0,,,,,,"), 10 * kS, drops));
  EXPECT_EQ(drops[Drop::kOnGround], 2U);
  EXPECT_FALSE(tracker.on_message(message(kPosition), std::nullopt, drops));
  EXPECT_EQ(drops[Drop::kNoTime], 1U);
  EXPECT_FALSE(
      tracker.on_message(message("MSG,3,,,789252,,,,,,,,,,34.4,136.0,,,,,,0"), 11 * kS, drops));
  EXPECT_EQ(drops[Drop::kNoAltitude], 1U);
  EXPECT_TRUE(tracker.on_message(message(kPosition), 12 * kS, drops));
  EXPECT_FALSE(tracker.on_message(message(kPosition), 12 * kS, drops));  // the same line again
  EXPECT_FALSE(tracker.on_message(message(kPosition), 11 * kS, drops));
  EXPECT_EQ(drops[Drop::kTimeBackwards], 1U);
  EXPECT_EQ(drops.total(), 5U);
}

TEST(SbsTracker, ANonIcaoAddressIsATrackOfItsOwn) {
  SbsTracker tracker;
  DropCounts drops;
  tracker.on_message(message("MSG,4,,,~789252,,,,,,,,387,248,,,0,,,,,0"), 0, drops);
  tracker.on_message(message(kVelocity), 0, drops);
  const std::optional<icd::Track> anonymous =
      tracker.on_message(message("MSG,3,,,~789252,,,,,,,28000,,,34.4,136.0,,,,,,0"), 1 * kS, drops);
  const std::optional<icd::Track> icao = tracker.on_message(message(kPosition), 1 * kS, drops);
  ASSERT_TRUE(anonymous && icao);
  EXPECT_EQ(anonymous->track_id, "nonicao/789252");
  EXPECT_EQ(anonymous->icao24, 0U);
  EXPECT_EQ(icao->track_id, "789252");
  EXPECT_EQ(tracker.aircraft(), 2U);
  EXPECT_EQ(sbs_track_id(0x4CA7A8, false), "4CA7A8");
  EXPECT_EQ(sbs_track_id(0x00000A, false), "00000A");
}

TEST(SbsTracker, AnAircraftSilentForTenMinutesIsForgotten) {
  SbsTracker tracker;
  DropCounts drops;
  tracker.on_message(message("MSG,8,,,ABCDEF,,,,,,,,,,,,,,,,,0"), 0, drops);
  // Another aircraft heard eight times a second for 1,100 s (the silent are looked for every
  // 4,096 messages): ABCDEF is forgotten, it is not.
  for (int i = 0; i < 1100 * 8; ++i)
    tracker.on_message(message("MSG,8,,,789252,,,,,,,,,,,,,,,,,0"), i * kS / 8, drops);
  EXPECT_EQ(tracker.aircraft(), 1U);
  EXPECT_EQ(drops.total(), 0U);
}

// A file read line by line as a feed would be: its lines by kind, the samples made.
struct FileRead {
  std::size_t lines = 0, messages = 0, other = 0, dropped_lines = 0;
  DropCounts drops;
  std::vector<icd::Track> tracks;
  std::set<std::string> heard, positioned;
  std::vector<int> types;
};

FileRead read_file(const std::string& path, ReceiverClock& clock) {
  FileRead out;
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  SbsTracker tracker;
  SbsMessage m;
  std::string line;
  while (std::getline(in, line)) {
    ++out.lines;
    const SbsLine r = parse_sbs_line(line, m);
    if (r.kind == SbsLineKind::kDropped) {
      ++out.dropped_lines;
      out.drops.add(r.drop);
      continue;
    }
    if (r.kind != SbsLineKind::kMessage) {
      out.other += r.kind == SbsLineKind::kOther;
      continue;
    }
    ++out.messages;
    out.heard.insert(sbs_track_id(m.address, m.non_icao));
    if (m.lat_deg) out.positioned.insert(sbs_track_id(m.address, m.non_icao));
    std::optional<std::int64_t> t;
    if (m.time) {
      t = clock.utc_ns(*m.time);
      if (!t) out.drops.add(Drop::kBadTime);
    }
    if (std::optional<icd::Track> s = tracker.on_message(m, t, out.drops))
      out.tracks.push_back(std::move(*s));
  }
  return out;
}

TEST(SbsRealData, TheKansaiCaptureGivesItsAircraftInUtc) {
  const std::string path = kRealData + "/sbs1/adsb202201082242_kansai_japan.csv";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path << ": cannot read it";
  ReceiverClock tokyo("Asia/Tokyo");
  const FileRead r = read_file(path, tokyo);
  EXPECT_EQ(r.lines, 30'796U);
  EXPECT_EQ(r.messages, 30'796U);
  EXPECT_EQ(r.dropped_lines, 0U);
  EXPECT_EQ(r.heard.size(), 22U);
  EXPECT_EQ(r.positioned.size(), 15U);
  // Of the 15, 76CD14 reports one position and never a velocity: counted, never published.
  std::set<std::string> published;
  for (const icd::Track& t : r.tracks) published.insert(t.track_id);
  EXPECT_EQ(published.size(), 14U);
  EXPECT_EQ(published.count("76CD14"), 0U);
  EXPECT_GE(r.drops[Drop::kNoVelocity], 1U);
  ASSERT_FALSE(r.tracks.empty());
  // The first sample is the second line (the first is 789252's velocity): 22:42:15.605 in
  // Japan, 13:42:15.605 UTC on 2022-01-08, at the line's own position.
  const icd::Track& first = r.tracks.front();
  EXPECT_EQ(first.track_id, "789252");
  EXPECT_EQ(first.time_ns, 1'641'649'335'605'000'000LL);
  EXPECT_EQ(first.lat_deg, 34.43697);
  EXPECT_EQ(first.lon_deg, 136.04449);
  EXPECT_DOUBLE_EQ(first.alt_m, simulator::ft_to_m(28000));
  // Every sample in the capture's span, 2022-01-08 13:42:15 to 15:41:42 UTC, inside its box
  // (the README's 33.3-35.1N 133.4-137.2E is rounded: the file reaches 133.378E and 137.236E).
  for (const icd::Track& t : r.tracks) {
    EXPECT_GE(t.time_ns, 1'641'649'335'000'000'000LL);
    EXPECT_LE(t.time_ns, 1'641'656'503'000'000'000LL);
    EXPECT_TRUE(t.lat_deg >= 33.3 && t.lat_deg <= 35.1 && t.lon_deg >= 133.3 && t.lon_deg <= 137.3)
        << t.track_id << " " << t.lat_deg << " " << t.lon_deg;
  }
  std::cout << "Kansai: " << r.tracks.size() << " samples of " << published.size()
            << " aircraft; dropped:";
  for (std::size_t i = 0; i < kDropKinds; ++i)
    if (r.drops.by_reason.at(i) != 0)
      std::cout << " " << drop_name(static_cast<Drop>(i)) << " " << r.drops.by_reason.at(i);
  std::cout << "\n";
}

TEST(SbsRealData, TheDump1090ReplayIsOneAircraftDescending) {
  const std::string path = kRealData + "/dump1090/modes1.sbs";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path << ": cannot read it";
  ReceiverClock utc;
  const FileRead r = read_file(path, utc);
  EXPECT_EQ(r.lines, 319U);
  EXPECT_EQ(r.messages, 319U);  // CRLF line ends, all MSG
  EXPECT_EQ(r.heard, std::set<std::string>{"4D2023"});
  ASSERT_FALSE(r.tracks.empty());
  // Its call sign comes with its first MSG 1: empty before (not yet identified), then AMC421.
  EXPECT_TRUE(r.tracks.front().callsign.empty());
  EXPECT_EQ(r.tracks.back().callsign, "AMC421");
  bool identified = false;
  for (const icd::Track& t : r.tracks) {
    identified = identified || !t.callsign.empty();
    EXPECT_EQ(t.callsign, identified ? "AMC421" : "");
    EXPECT_LE(t.alt_m, simulator::ft_to_m(24275) + 1e-6);
    EXPECT_GE(t.alt_m, simulator::ft_to_m(20025) - 1e-6);
    EXPECT_LT(t.vs_mps, 0.0);
  }
}

TEST(SbsRealData, TheLaxCapturesPositionsHaveNoTime) {
  const std::string path = kRealData + "/sbs1/node-sbs1_msgs_lax_2013.txt";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path << ": cannot read it";
  ReceiverClock utc;
  const FileRead r = read_file(path, utc);
  EXPECT_EQ(r.lines, 4'184U);
  EXPECT_EQ(r.dropped_lines, 0U);
  EXPECT_EQ(r.heard.size(), 24U);
  EXPECT_TRUE(r.tracks.empty());  // its date and time fields are empty: nothing to time them by
  EXPECT_GT(r.drops[Drop::kNoTime], 0U);
}

}  // namespace
}  // namespace atc::surveillance
