// An ASTERIX source into ICD track samples: times of day joined across midnight, radar plots
// placed by their radar and system tracks by their SDPS's reference point, ids by address else
// SAC/SIC/number with the old instance ended when a track acquires an address or ends, and the
// real captures (Croatia CAT062 and the dual-LAN CAT048) through it: each record once, ages
// measured, the stale one dropped.
#include "atc/surveillance/asterix_feed.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "atc/common/input_error.hpp"
#include "atc/surveillance/asterix_encoder.hpp"
#include "atc/surveillance/pcap_reader.hpp"

namespace atc::surveillance {
namespace {

constexpr std::int64_t kS = 1'000'000'000;
constexpr std::int64_t kDay = 86'400 * kS;
const std::string kRealData = std::string(ATC_SHARED_DIR) + "/realdata";

TEST(AsterixTime, ATimeOfDayIsJoinedToTheNearestDayOfItsReception) {
  const std::int64_t midnight = 19'000 * kDay;  // 2022-01-08 00:00 UTC
  EXPECT_EQ(join_time_of_day(3600.5, midnight + 3601 * kS), midnight + 3600 * kS + kS / 2);
  // Received just after midnight, reported just before it: the day before.
  EXPECT_EQ(join_time_of_day(86'399.0, midnight + 2 * kS), midnight - kS);
  // Received just before midnight, reported just after it (a clock ahead): the next day.
  EXPECT_EQ(join_time_of_day(1.0, midnight - kS), midnight + kS);
}

TEST(AsterixPosition, APlotIsPlacedByItsRangeAzimuthAndAltitude) {
  const SensorPosition radar{45.0, 15.0, 500.0};
  // Due north, and due east: the latitude grows and the longitude stays, then the reverse.
  const auto north = polar_to_wgs84(radar, 100'000.0, 0.0, 10'000.0);
  ASSERT_TRUE(north);
  EXPECT_NEAR(north->second, 15.0, 1e-9);
  // Slant range 100 km to 10 km up from 0.5 km: about 99.5 km over the ground, 0.895 degrees.
  EXPECT_NEAR(north->first - 45.0, 0.895, 0.003);
  const auto east = polar_to_wgs84(radar, 100'000.0, 90.0, 10'000.0);
  ASSERT_TRUE(east);
  EXPECT_NEAR(east->first, 45.0, 0.01);
  EXPECT_NEAR((east->second - 15.0) * std::cos(45.0 * std::numbers::pi / 180.0), 0.895, 0.003);
  // Overhead, at the altitude's own distance: the radar's position.
  const auto overhead = polar_to_wgs84(radar, 9'500.0, 0.0, 10'000.0);
  ASSERT_TRUE(overhead);
  EXPECT_NEAR(overhead->first, 45.0, 1e-5);  // 1 m
  // A range shorter than the height difference names no point.
  EXPECT_FALSE(polar_to_wgs84(radar, 1'000.0, 0.0, 10'000.0));
}

TEST(AsterixFeed, AnEditionNotKnownIsAnInputErrorNamingIt) {
  AsterixFeedSettings s;
  s.editions[62] = "1.16";
  EXPECT_THROW(AsterixFeed(s, nullptr), common::InputError);
  s.editions.clear();
  s.editions[1] = "1.2";
  EXPECT_THROW(AsterixFeed(s, nullptr), common::InputError);
  try {
    s.editions.clear();
    s.editions[21] = "0.26";
    AsterixFeed feed(s, nullptr);
    ADD_FAILURE() << "no error";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("CAT021.edition: edition 0.26 is not known (known: 2.1"),
              std::string::npos)
        << e.what();
  }
}

// A CAT062 record by hand: 010, 070, 105, 185, 040, 080, 136, optionally 380 ADR and 220 (level).
std::vector<std::uint8_t> cat062_block(std::uint16_t number, std::optional<std::uint32_t> address,
                                       double tod_s, bool track_end, bool with_rate = false) {
  std::vector<std::uint8_t> r;
  // FSPEC: FRN 1 (010), 4 (070), 5 (105), 7 (185) | FX; FRN 11 (380) if any, 12 (040),
  // 13 (080) | FX; FRN 17 (136).
  r.push_back(0b1001'1011);
  r.push_back(static_cast<std::uint8_t>((address ? 0b0001'0000 : 0) | 0b0000'1100 | 1));
  r.push_back(with_rate ? 0b0010'0100 : 0b0010'0000);
  r.insert(r.end(), {25, 100});
  const auto tod = static_cast<std::uint32_t>(std::lround(tod_s * 128));
  r.insert(r.end(), {static_cast<std::uint8_t>(tod >> 16), static_cast<std::uint8_t>(tod >> 8),
                     static_cast<std::uint8_t>(tod)});
  const auto lat = static_cast<std::int32_t>(std::lround(45.5 / (180.0 / 33554432.0)));
  const auto lon = static_cast<std::int32_t>(std::lround(16.25 / (180.0 / 33554432.0)));
  for (const std::int32_t v : {lat, lon})
    for (int shift = 24; shift >= 0; shift -= 8)
      r.push_back(static_cast<std::uint8_t>(static_cast<std::uint32_t>(v) >> shift));
  r.insert(r.end(), {0x03, 0x20, 0x00, 0x00});  // Vx 200 m/s, Vy 0
  if (address) {
    r.push_back(0x80);  // ADR only
    r.insert(r.end(),
             {static_cast<std::uint8_t>(*address >> 16), static_cast<std::uint8_t>(*address >> 8),
              static_cast<std::uint8_t>(*address)});
  }
  r.insert(r.end(), {static_cast<std::uint8_t>(number >> 8), static_cast<std::uint8_t>(number)});
  r.push_back(0x01);                                   // 080: first part, FX
  r.push_back(track_end ? 0b0100'0000 : 0b0000'0000);  // TSE
  r.insert(r.end(), {0x05, 0xDC});                     // 136: FL 375
  if (with_rate) r.insert(r.end(), {0x00, 0x00});
  std::vector<std::uint8_t> block(3 + r.size());
  block[0] = 62;
  block[1] = static_cast<std::uint8_t>(block.size() >> 8);
  block[2] = static_cast<std::uint8_t>(block.size());
  std::copy(r.begin(), r.end(), block.begin() + 3);
  return block;
}

TEST(AsterixFeed, ATrackThatAcquiresAnAddressOrEndsLeavesNoInstanceBehind) {
  AsterixFeed feed({}, nullptr);
  AsterixOutput out;
  const std::int64_t midnight = 19'000 * kDay;
  feed.on_datagram(cat062_block(4713, std::nullopt, 100.0, false, true), midnight + 101 * kS, out);
  ASSERT_EQ(out.samples.size(), 1U) << drop_name(Drop::kMalformed) << " "
                                    << feed.counts().drops.total() << " " << feed.last_error();
  EXPECT_EQ(out.samples[0].track_id, "25/100/4713");
  EXPECT_EQ(out.samples[0].icao24, 0U);
  EXPECT_EQ(out.samples[0].time_ns, midnight + 100 * kS);
  EXPECT_NEAR(out.samples[0].lat_deg, 45.5, 3e-6);  // half the LSB, 180/2^25
  EXPECT_NEAR(out.samples[0].lon_deg, 16.25, 3e-6);
  EXPECT_DOUBLE_EQ(out.samples[0].alt_m, 37'500 * 0.3048);
  EXPECT_DOUBLE_EQ(out.samples[0].alt_quantum_m, 7.62) << "CAT062: the source's setting";
  EXPECT_DOUBLE_EQ(out.samples[0].gs_mps, 200.0);
  EXPECT_DOUBLE_EQ(out.samples[0].track_deg, 90.0);
  EXPECT_EQ(out.samples[0].source, icd::TrackSource::kRadar);
  EXPECT_TRUE(out.ended.empty());
  // The vertical rate: I062/220 above; none in the next records, so from the previous altitude.
  out.clear();
  feed.on_datagram(cat062_block(4713, 0x4CA7A8, 104.0, false), midnight + 105 * kS, out);
  ASSERT_EQ(out.samples.size(), 1U);
  EXPECT_EQ(out.samples[0].track_id, "4CA7A8");
  EXPECT_EQ(out.samples[0].icao24, 0x4CA7A8U);
  EXPECT_EQ(out.ended, std::vector<std::string>{"25/100/4713"}) << "acquired an address";
  // Its last report goes out, then it ends.
  out.clear();
  feed.on_datagram(cat062_block(4713, 0x4CA7A8, 108.0, true), midnight + 109 * kS, out);
  ASSERT_EQ(out.samples.size(), 1U);
  EXPECT_EQ(out.ended, std::vector<std::string>{"4CA7A8"});
  // The number reused for another aircraft starts afresh.
  out.clear();
  feed.on_datagram(cat062_block(4713, 0x3C660C, 112.0, false), midnight + 113 * kS, out);
  EXPECT_TRUE(out.ended.empty());
  EXPECT_EQ(feed.counts().ended, 2U);
  // A report going back in time, and a stale one, are dropped.
  out.clear();
  feed.on_datagram(cat062_block(4713, 0x3C660C, 111.0, false), midnight + 113 * kS, out);
  EXPECT_TRUE(out.samples.empty());
  EXPECT_EQ(feed.counts().drops[Drop::kTimeBackwards], 1U);
  feed.on_datagram(cat062_block(4713, 0x3C660C, 120.0, false), midnight + 131 * kS, out);
  EXPECT_TRUE(out.samples.empty());
  EXPECT_EQ(feed.counts().drops[Drop::kStale], 1U);
  // A truncated block, and a block of a category not read: counted.
  auto cut = cat062_block(1, std::nullopt, 130.0, false);
  cut.resize(cut.size() - 3);
  feed.on_datagram(cut, midnight + 131 * kS, out);
  EXPECT_EQ(feed.counts().drops[Drop::kMalformed], 1U) << feed.last_error();
  const std::vector<std::uint8_t> cat001{1, 0, 4, 0x00};
  feed.on_datagram(cat001, midnight + 131 * kS, out);
  EXPECT_EQ(feed.counts().drops[Drop::kUnknownCategory], 1U);
}

// A system track that gives only I062/100: placed from its SDPS's reference point when one is
// configured for its SAC/SIC (jASTERIX's record's track, stereographic_test), else no_position;
// with I062/105 as well, I062/105 places it.
TEST(AsterixFeed, ASystemTrackWithOnlyItsCartesianPositionIsPlacedFromItsReferencePoint) {
  const auto edition = *asterix::find_edition(62, "1.19");
  const auto block = [&](bool with_wgs84, double tod_s = 33502.5) {
    asterix::RecordWriter w(edition);
    w.set(asterix::Field::kSac, 25);
    w.set(asterix::Field::kSic, 4);
    w.set(asterix::Field::kTimeOfDayS, tod_s);
    w.set(asterix::Field::kXM, 260'661.0);
    w.set(asterix::Field::kYM, -220'711.5);
    if (with_wgs84) {
      w.set(asterix::Field::kLatDeg, 45.0);
      w.set(asterix::Field::kLonDeg, 17.0);
    }
    w.set(asterix::Field::kVxMps, 207.5);
    w.set(asterix::Field::kVyMps, -120.5);
    w.set(asterix::Field::kTrackNumber, 5086);
    w.set(asterix::Field::kAddress, 0x663CA6);
    w.set(asterix::Field::kFlightLevel, 349.75);
    w.set(asterix::Field::kBaroRateFpm, 0.0);
    return asterix::data_block(62, {w.bytes()});
  };
  const std::int64_t received = 19'000 * kDay + 33'503 * kS;
  AsterixFeedSettings s;
  s.systems[25 * 256 + 4] = {47.5, 14.0};
  AsterixFeed placed(s, nullptr);
  AsterixOutput out;
  placed.on_datagram(block(false), received, out);
  ASSERT_EQ(out.samples.size(), 1U) << placed.last_error();
  EXPECT_NEAR(out.samples[0].lat_deg, 45.46522378921508789063, 1e-5);
  EXPECT_NEAR(out.samples[0].lon_deg, 17.33249902725219726563, 1e-5);
  out.clear();
  placed.on_datagram(block(true, 33503.5), received + kS, out);
  ASSERT_EQ(out.samples.size(), 1U);
  EXPECT_NEAR(out.samples[0].lat_deg, 45.0, 3e-6) << "I062/105 first";
  EXPECT_NEAR(out.samples[0].lon_deg, 17.0, 3e-6);

  s.systems.clear();
  s.systems[25 * 256 + 5] = {47.5, 14.0};  // another SDPS's
  AsterixFeed unplaced(s, nullptr);
  out.clear();
  unplaced.on_datagram(block(false), received, out);
  EXPECT_TRUE(out.samples.empty());
  EXPECT_EQ(unplaced.counts().drops[Drop::kNoPosition], 1U);

  s.systems[25 * 256 + 4] = {90.0, 14.0};
  EXPECT_THROW(AsterixFeed(s, nullptr), common::InputError) << "a reference point at a pole";
}

TEST(AsterixFeedRealData, CroatiaCat062TracksComeOutAtTheirTimeAndPlace) {
  const std::string path = kRealData + "/asterix_croatiacontrol/cat_062_065.pcap";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  std::ifstream file(path, std::ios::binary);
  PcapReader capture(file, path);
  AsterixFeed feed({}, std::make_shared<DuplicateFilter>(2.0));
  AsterixOutput out;
  while (const auto d = capture.next()) feed.on_datagram(d->payload, d->time_ns, out);
  ASSERT_EQ(out.samples.size(), 2U) << feed.last_error();
  EXPECT_EQ(out.samples[0].track_id, "4CA7A8");
  EXPECT_EQ(out.samples[0].callsign, "RYR174C");
  EXPECT_EQ(out.samples[1].track_id, "4CAC7F");
  EXPECT_EQ(out.samples[1].callsign, "ISS2007");
  // 2014-02-25 (the capture's date) 45827.3984375 s.
  EXPECT_EQ(out.samples[0].time_ns, 1'393'286'400 * kS + 45'827'398'437'500LL);
  EXPECT_EQ(feed.counts().service_blocks, 1U);
  const std::vector<double> ages = feed.take_data_ages();
  ASSERT_EQ(ages.size(), 2U);
  EXPECT_NEAR(ages[0], 45827.401501 - 45827.3984375, 1e-6);
}

TEST(AsterixFeedRealData, CroatiaDualLanCat048ComesOnceEachWithItsAges) {
  const std::string path = kRealData + "/asterix_croatiacontrol/cat_034_048.pcap";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  std::ifstream file(path, std::ios::binary);
  PcapReader capture(file, path);
  AsterixFeedSettings settings;
  // No radar positions are published with the capture: one stands in for all seven, so that
  // the plots are placed (where exactly does not matter here).
  for (const int sic : {11, 12, 13, 14, 201, 204, 205})
    settings.sensors[static_cast<std::uint16_t>(25 * 256 + sic)] = {45.5, 16.0, 300.0};
  AsterixFeed feed(settings, std::make_shared<DuplicateFilter>(2.0));
  AsterixOutput out;
  while (const auto d = capture.next()) feed.on_datagram(d->payload, d->time_ns, out);
  const AsterixCounts& c = feed.counts();
  EXPECT_EQ(c.records, 128U);
  EXPECT_EQ(c.drops[Drop::kDuplicate], 64U) << "every record came on both LANs";
  EXPECT_EQ(c.reports, 64U);
  EXPECT_EQ(c.drops[Drop::kMalformed], 0U);
  EXPECT_EQ(c.service_blocks, 34U);
  EXPECT_EQ(c.drops[Drop::kStale], 1U) << "the one report 20 s old";
  // The capture lasts 0.4 s, less than a scan: no track has a plot before its first, so none
  // has a vertical rate (CAT048 carries none), and none is published with a made-up zero.
  EXPECT_TRUE(out.samples.empty());
  EXPECT_EQ(c.drops[Drop::kNoVelocity], 63U);
  // Every timed report's age: 0.5 to 2 s, and the stale one 20 s.
  std::vector<double> ages = feed.take_data_ages();
  ASSERT_EQ(ages.size(), 64U);
  std::sort(ages.begin(), ages.end());
  EXPECT_GE(ages.front(), 0.3);
  EXPECT_LE(ages[62], 2.5);
  EXPECT_GT(ages[63], 15.0);
  EXPECT_LT(ages[63], 25.0);
  // A plot from a radar not configured has no position.
  AsterixFeed unplaced({}, std::make_shared<DuplicateFilter>(2.0));
  std::ifstream again(path, std::ios::binary);
  PcapReader capture2(again, path);
  AsterixOutput none;
  while (const auto d = capture2.next()) unplaced.on_datagram(d->payload, d->time_ns, none);
  EXPECT_TRUE(none.samples.empty());
  EXPECT_GT(unplaced.counts().drops[Drop::kNoPosition], 0U);
}

}  // namespace
}  // namespace atc::surveillance
