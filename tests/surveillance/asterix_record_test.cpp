// ASTERIX blocks and records read by their UAP's length rules: each rule on hand-made bytes,
// each way a block or record can be wrong (counted, never read past the end), and the real
// records (jASTERIX's CAT021 2.1 and CAT062 1.12, Croatia Control's CAT062 block) to their
// documented values.
#include "atc/surveillance/asterix_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <vector>

#include "atc/surveillance/asterix_report.hpp"
#include "atc/surveillance/pcap_reader.hpp"

namespace atc::surveillance::asterix {
namespace {

using surveillance::PcapReader;

const std::string kRealData = std::string(ATC_SHARED_DIR) + "/realdata";

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Edition edition(std::uint8_t category, const char* name) {
  const auto e = find_edition(category, name);
  EXPECT_TRUE(e) << int{category} << " " << name;
  return *e;
}

// The records of one block, read with `e`; the error that stopped them, if any.
std::vector<Record> records_of(const Edition& e, std::span<const std::uint8_t> block_records,
                               Malformed* error = nullptr) {
  std::vector<Record> out;
  std::size_t at = 0;
  while (at < block_records.size()) {
    Record r;
    const Malformed m = read_record(e, block_records, at, r);
    if (m != Malformed::kNone) {
      if (error != nullptr) *error = m;
      return out;
    }
    out.push_back(r);
  }
  if (error != nullptr) *error = Malformed::kNone;
  return out;
}

TEST(AsterixLength, EachRuleDelimitsItsItem) {
  std::size_t length = 0;
  const std::vector<std::uint8_t> bytes{0x03, 0x02, 0x00, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE};
  EXPECT_EQ(item_length({LengthRule::kFixed, 3, {}}, bytes, 0, length), Malformed::kNone);
  EXPECT_EQ(length, 3U);
  // Extended: 0x03 and 0x02... FX of 0x03 is set, of 0x02 clear.
  EXPECT_EQ(item_length({LengthRule::kExtended, 1, {}}, bytes, 0, length), Malformed::kNone);
  EXPECT_EQ(length, 2U);
  // Repetitive: 3 elements of 2 bytes after the count.
  EXPECT_EQ(item_length({LengthRule::kRepetitive, 2, {}}, bytes, 0, length), Malformed::kNone);
  EXPECT_EQ(length, 7U);
  // Explicit: the first byte is the length, itself included.
  EXPECT_EQ(item_length({LengthRule::kExplicit, 0, {}}, bytes, 0, length), Malformed::kNone);
  EXPECT_EQ(length, 3U);
  // Compound: primary 0b1010'0000 (subfields 1 and 3), then 1 and 2 bytes.
  const std::array subfields{ItemFormat{LengthRule::kFixed, 1, {}},
                             ItemFormat{LengthRule::kFixed, 4, {}},
                             ItemFormat{LengthRule::kFixed, 2, {}}};
  const std::vector<std::uint8_t> compound{0xA0, 0x11, 0x22, 0x33, 0xFF};
  EXPECT_EQ(item_length({LengthRule::kCompound, 0, subfields}, compound, 0, length),
            Malformed::kNone);
  EXPECT_EQ(length, 4U);
}

TEST(AsterixLength, AnItemPastTheEndIsMalformedNeverRead) {
  std::size_t length = 0;
  const std::vector<std::uint8_t> bytes{0x05, 0x01, 0x01};
  EXPECT_EQ(item_length({LengthRule::kFixed, 4, {}}, bytes, 0, length), Malformed::kItemPastEnd);
  EXPECT_EQ(item_length({LengthRule::kExtended, 1, {}}, bytes, 1, length), Malformed::kItemPastEnd)
      << "FX set on the last byte";
  EXPECT_EQ(item_length({LengthRule::kRepetitive, 1, {}}, bytes, 0, length),
            Malformed::kItemPastEnd);
  EXPECT_EQ(item_length({LengthRule::kExplicit, 0, {}}, bytes, 0, length), Malformed::kItemPastEnd);
  const std::vector<std::uint8_t> zero{0x00, 0x01};
  EXPECT_EQ(item_length({LengthRule::kExplicit, 0, {}}, zero, 0, length), Malformed::kExplicitZero);
  EXPECT_EQ(item_length({LengthRule::kFixed, 1, {}}, bytes, 3, length), Malformed::kItemPastEnd);
  // A compound item announcing a subfield it does not have.
  const std::array one{ItemFormat{LengthRule::kFixed, 1, {}}};
  const std::vector<std::uint8_t> compound{0x40, 0x11};
  EXPECT_EQ(item_length({LengthRule::kCompound, 0, one}, compound, 0, length),
            Malformed::kSpareItem);
}

TEST(AsterixBlock, ABlockLengthPastTheDatagramEndsIt) {
  // A CAT048 block of 5 bytes, then a block whose LEN says 40 with 4 bytes left.
  const std::vector<std::uint8_t> datagram{48, 0, 5, 0x80, 0x00, 62, 0, 40, 0x00};
  BlockReader reader(datagram);
  const auto first = reader.next();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->category, 48);
  EXPECT_EQ(first->records.size(), 2U);
  EXPECT_FALSE(reader.next());
  EXPECT_EQ(reader.error(), Malformed::kBlockPastEnd);

  const std::vector<std::uint8_t> short_len{21, 0, 2};
  BlockReader short_reader(short_len);
  EXPECT_FALSE(short_reader.next());
  EXPECT_EQ(short_reader.error(), Malformed::kShortBlock);

  const std::vector<std::uint8_t> stub{21, 0};
  BlockReader stub_reader(stub);
  EXPECT_FALSE(stub_reader.next());
  EXPECT_EQ(stub_reader.error(), Malformed::kShortBlock);

  const std::vector<std::uint8_t> empty;
  BlockReader empty_reader(empty);
  EXPECT_FALSE(empty_reader.next());
  EXPECT_EQ(empty_reader.error(), Malformed::kNone);
}

TEST(AsterixRecord, AnFspecThatRunsOnOrNamesASpareFrnIsMalformed) {
  const Edition e = edition(62, "1.19");
  // FX set in every byte: runs past the UAP's 35 FRNs (5 bytes).
  const std::vector<std::uint8_t> runs_on{0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x00};
  std::size_t at = 0;
  Record r;
  EXPECT_EQ(read_record(e, runs_on, at, r), Malformed::kFspecRunsOn);
  EXPECT_EQ(at, 0U);
  // FRN 2 of CAT062 is spare.
  const std::vector<std::uint8_t> spare{0x40, 0x00};
  EXPECT_EQ(read_record(e, spare, at, r), Malformed::kSpareItem);
  // FRN 1 (I062/010, 2 bytes) announced with 1 byte left.
  const std::vector<std::uint8_t> cut{0x80, 0x19};
  EXPECT_EQ(read_record(e, cut, at, r), Malformed::kItemPastEnd);
}

TEST(AsterixEditions, TheListedEditionsAreKnown) {
  EXPECT_EQ(known_editions(21),
            (std::vector<std::string>{"2.1", "2.2", "2.3", "2.4", "2.5", "2.6"}));
  EXPECT_EQ(known_editions(62), (std::vector<std::string>{"1.12", "1.17", "1.18", "1.19"}));
  EXPECT_EQ(known_editions(48), (std::vector<std::string>{"1.27", "1.28", "1.29", "1.30", "1.31"}));
  EXPECT_TRUE(known_editions(1).empty());
  EXPECT_EQ(default_edition(62), "1.19");
  EXPECT_FALSE(find_edition(62, "1.16"));
  EXPECT_TRUE(is_service_category(34));
  EXPECT_TRUE(is_service_category(65));
  EXPECT_FALSE(is_service_category(48));
  // The UAPs' sizes: 49 FRNs (CAT021), 35 (CAT062), 28 (CAT048).
  EXPECT_EQ(edition(21, "2.4").uap.size(), 49U);
  EXPECT_EQ(edition(62, "1.12").uap.size(), 35U);
  EXPECT_EQ(edition(48, "1.31").uap.size(), 28U);
}

TEST(AsterixRealData, JasterixCat021Edition21ReadsToItsDocumentedValues) {
  const std::string path = kRealData + "/asterix/cat021ed2.1.bin";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  const std::vector<std::uint8_t> bytes = file_bytes(path);
  BlockReader reader(bytes);
  const auto block = reader.next();
  ASSERT_TRUE(block);
  EXPECT_EQ(block->category, 21);
  Malformed error = Malformed::kNone;
  const std::vector<Record> records = records_of(edition(21, "2.1"), block->records, &error);
  EXPECT_EQ(error, Malformed::kNone);
  ASSERT_EQ(records.size(), 1U);
  EXPECT_FALSE(reader.next());
  EXPECT_EQ(reader.error(), Malformed::kNone);
  const Record& r = records[0];
  EXPECT_EQ(r.number(Field::kSac), 0.0);
  EXPECT_EQ(r.number(Field::kSic), 3.0);
  EXPECT_EQ(r.number(Field::kTrackNumber), 1375.0);
  EXPECT_NEAR(*r.number(Field::kLatDeg), 46.84420108795166015625, 1e-9);
  EXPECT_NEAR(*r.number(Field::kLonDeg), 12.29852914810180664063, 1e-9);
  EXPECT_EQ(r.number(Field::kAddress), 1723237.0);  // 1A4B65
  EXPECT_DOUBLE_EQ(*r.number(Field::kTimeOfReceptionS), 33502.8828125);
  EXPECT_EQ(r.number(Field::kGeometricHeightFt), 34750.0);
  EXPECT_EQ(r.number(Field::kMode3A), 07106);
  EXPECT_EQ(r.number(Field::kFlightLevel), 350.0);
  EXPECT_EQ(r.text(Field::kTargetId), "EZS14ZH");

  const auto report = target_report(r);
  ASSERT_TRUE(report);
  EXPECT_EQ(report->address, 0x1A4B65U);
  EXPECT_EQ(report->identification, "EZS14ZH");
  EXPECT_DOUBLE_EQ(*report->time_of_day_s, 33502.8828125) << "I021/073 before I021/071";
  EXPECT_DOUBLE_EQ(*report->alt_m, 35000 * 0.3048) << "the flight level, not the height";
  EXPECT_DOUBLE_EQ(*report->alt_quantum_m, 25 * 0.3048);
  EXPECT_EQ(report->mode3a, 07106);
  EXPECT_FALSE(report->on_ground);
}

TEST(AsterixRealData, JasterixCat062Edition112ReadsToItsDocumentedValues) {
  const std::string path = kRealData + "/asterix/cat062ed1.12.bin";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  const std::vector<std::uint8_t> bytes = file_bytes(path);
  BlockReader reader(bytes);
  const auto block = reader.next();
  ASSERT_TRUE(block);
  EXPECT_EQ(block->category, 62);
  Malformed error = Malformed::kNone;
  const std::vector<Record> records = records_of(edition(62, "1.12"), block->records, &error);
  EXPECT_EQ(error, Malformed::kNone) << malformed_name(error);
  ASSERT_EQ(records.size(), 1U) << "the record ends where the block does (its 380, 390, 500, 340)";
  const Record& r = records[0];
  EXPECT_EQ(r.number(Field::kSic), 4.0);
  EXPECT_DOUBLE_EQ(*r.number(Field::kTimeOfDayS), 33502.5);
  EXPECT_NEAR(*r.number(Field::kLatDeg), 45.46522378921508789063, 1e-9);
  EXPECT_NEAR(*r.number(Field::kLonDeg), 17.33249902725219726563, 1e-9);
  EXPECT_EQ(r.number(Field::kXM), 260661.0);
  EXPECT_EQ(r.number(Field::kYM), -220711.5);
  EXPECT_EQ(r.number(Field::kVxMps), 207.5);
  EXPECT_EQ(r.number(Field::kVyMps), -120.5);
  EXPECT_EQ(r.number(Field::kMode3A), 07621);
  EXPECT_EQ(r.number(Field::kAddress), 6700198.0);  // 663CA6
  EXPECT_EQ(r.text(Field::kTargetId), "DLH9CK");
  EXPECT_EQ(r.number(Field::kTrackNumber), 5086.0);
  EXPECT_EQ(r.number(Field::kSimulated), 0.0);
  EXPECT_EQ(r.number(Field::kTrackEnd), 0.0);
  EXPECT_EQ(r.number(Field::kCoasting), 0.0);
  EXPECT_EQ(r.number(Field::kFlightLevel), 349.75);
  EXPECT_EQ(r.number(Field::kCalculatedFlightLevel), 349.75);
  EXPECT_EQ(r.number(Field::kFlightLevelQnh), 0.0);
  EXPECT_EQ(r.number(Field::kBaroRateFpm), 0.0);
  EXPECT_EQ(r.text(Field::kCallsign), "DLH9CK");

  const auto report = target_report(r);
  ASSERT_TRUE(report);
  EXPECT_EQ(report->track_number, 5086U);
  EXPECT_EQ(report->address, 0x663CA6U);
  EXPECT_DOUBLE_EQ(*report->alt_m, 34975 * 0.3048);
  EXPECT_NEAR(*report->gs_mps, std::hypot(207.5, -120.5), 1e-9);
  EXPECT_NEAR(*report->track_deg, 180.0 / std::numbers::pi * std::atan2(207.5, -120.5), 1e-9);
  EXPECT_FALSE(report->alt_quantum_m) << "CAT062 does not say; the source's setting does";
}

// Croatia Control's datagram: two CAT062 tracks, then a CAT065 end of batch, against the golden
// JSON decode beside it (compared field by field).
TEST(AsterixRealData, CroatiaCat062BlockReadsToItsGoldenDecode) {
  const std::string path = kRealData + "/asterix_croatiacontrol/cat_062_065.pcap";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  std::ifstream file(path, std::ios::binary);
  PcapReader capture(file, path);
  const auto datagram = capture.next();
  ASSERT_TRUE(datagram);
  EXPECT_EQ(datagram->destination_port, 10001);
  const std::vector<std::uint8_t> bytes(datagram->payload.begin(), datagram->payload.end());
  EXPECT_FALSE(capture.next());
  EXPECT_EQ(capture.counts().packets, 1U);
  BlockReader reader(bytes);
  std::vector<Record> tracks;
  int service_blocks = 0;
  while (const auto block = reader.next()) {
    if (is_service_category(block->category)) {
      ++service_blocks;
      continue;
    }
    ASSERT_EQ(block->category, 62);
    for (const Record& r : records_of(edition(62, "1.19"), block->records)) tracks.push_back(r);
  }
  EXPECT_EQ(reader.error(), Malformed::kNone);
  EXPECT_EQ(service_blocks, 1);
  ASSERT_EQ(tracks.size(), 2U);
  struct Golden {
    std::uint32_t number, address;
    const char* id;
    double lat, lon, fl, vx, vy, x, y;
    int squawk;
  };
  const std::array<Golden, 2> golden{Golden{4713, 0x4CA7A8, "RYR174C", 41.1671233, 15.7088667, 390,
                                            228.75, -47.25, -29514.5, -507088.0, 01275},
                                     Golden{6831, 0x4CAC7F, "ISS2007", 41.4169389, 19.3891364, 380,
                                            -208.75, -3.75, 278685.5, -473776.5, 04175}};
  for (std::size_t i = 0; i < 2; ++i) {
    const Record& r = tracks[i];
    const Golden& g = golden[i];
    const auto report = target_report(r);
    ASSERT_TRUE(report);
    EXPECT_EQ(report->sac, 25);
    EXPECT_EQ(report->sic, 100);
    EXPECT_EQ(report->track_number, g.number);
    EXPECT_EQ(report->address, g.address);
    EXPECT_EQ(report->identification, g.id);
    EXPECT_DOUBLE_EQ(*report->time_of_day_s, 45827.3984375);
    EXPECT_NEAR(*report->lat_deg, g.lat, 1e-7);
    EXPECT_NEAR(*report->lon_deg, g.lon, 1e-7);
    EXPECT_DOUBLE_EQ(*report->alt_m, g.fl * 100 * 0.3048) << "I062/136, not I062/130";
    EXPECT_EQ(r.number(Field::kVxMps), g.vx);
    EXPECT_EQ(r.number(Field::kVyMps), g.vy);
    EXPECT_EQ(report->x_m, g.x);
    EXPECT_EQ(report->y_m, g.y);
    EXPECT_EQ(report->mode3a, g.squawk);
    EXPECT_EQ(r.number(Field::kGeometricHeightFt).has_value(), true);
  }
}

}  // namespace
}  // namespace atc::surveillance::asterix
