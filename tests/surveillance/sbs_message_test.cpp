// The SBS-1 line decoder: every MSG type's fields, the other line types, CRLF, the '~' of a
// non-ICAO address, and each kind of bad line refused with its reason and field.
#include "atc/surveillance/sbs_message.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

namespace atc::surveillance {
namespace {

SbsLine parse(const std::string& line, SbsMessage& m) { return parse_sbs_line(line, m); }

std::int64_t days_of(int y, unsigned m, unsigned d) {
  return std::chrono::sys_days{std::chrono::year{y} / std::chrono::month{m} / std::chrono::day{d}}
      .time_since_epoch()
      .count();
}

TEST(SbsLine, AnAirbornePositionGivesEveryField) {
  SbsMessage m;
  const SbsLine r = parse(
      "MSG,3,111,11111,789252,111111,2022/01/08,22:42:15.605,2022/01/08,22:42:15.566,,28000,,,"
      "34.43697,136.04449,,,,,,0\r\n",
      m);
  ASSERT_EQ(r.kind, SbsLineKind::kMessage);
  EXPECT_EQ(m.type, 3);
  EXPECT_EQ(m.address, 0x789252U);
  EXPECT_FALSE(m.non_icao);
  ASSERT_TRUE(m.time);
  EXPECT_EQ(m.time->days, days_of(2022, 1, 8));
  EXPECT_EQ(m.time->ns_of_day, ((22 * 60 + 42) * 60 + 15) * 1'000'000'000LL + 605'000'000);
  EXPECT_EQ(m.alt_ft, 28000.0);
  EXPECT_EQ(m.lat_deg, 34.43697);
  EXPECT_EQ(m.lon_deg, 136.04449);
  EXPECT_FALSE(m.gs_kt);
  EXPECT_FALSE(m.vr_fpm);
  EXPECT_EQ(m.on_ground, false);
  EXPECT_FALSE(m.alert);
  EXPECT_TRUE(m.callsign.empty());
}

TEST(SbsLine, VelocityIdentificationSquawkAndFlagsAreRead) {
  SbsMessage m;
  ASSERT_EQ(parse("MSG,4,1,1,4D2023,1,2026/12/13,16:07:23.3,2026/12/13,16:07:25.298,,,378,158,,,"
                  "-1920,,,,,0",
                  m)
                .kind,
            SbsLineKind::kMessage);
  EXPECT_EQ(m.gs_kt, 378.0);
  EXPECT_EQ(m.track_deg, 158.0);
  EXPECT_EQ(m.vr_fpm, -1920.0);
  EXPECT_EQ(m.time->ns_of_day % 1'000'000'000, 300'000'000);  // one fraction digit: tenths

  ASSERT_EQ(
      parse(
          "MSG,1,1,1,4D2023,1,2026/12/13,16:07:23.291,2026/12/13,16:07:25.298,AMC421  ,,,,,,,,,,,0",
          m)
          .kind,
      SbsLineKind::kMessage);
  EXPECT_EQ(m.callsign, "AMC421");

  ASSERT_EQ(parse("MSG,6,,,4B1908,,,,,,,2525,,,,,,0112,-1,0,1,-1", m).kind, SbsLineKind::kMessage);
  EXPECT_EQ(m.squawk, "0112");
  EXPECT_EQ(m.alert, true);
  EXPECT_EQ(m.emergency, false);
  EXPECT_EQ(m.spi, true);
  EXPECT_EQ(m.on_ground, true);
  EXPECT_FALSE(m.time);  // no date or time given
}

TEST(SbsLine, EveryTransmissionTypeIsAMessage) {
  SbsMessage m;
  for (int type = 1; type <= 8; ++type) {
    const std::string line = "MSG," + std::to_string(type) + ",,,ABCDEF,,,,,,,,,,,,,,,,,";
    const SbsLine r = parse(line, m);
    EXPECT_EQ(r.kind, SbsLineKind::kMessage) << line;
    EXPECT_EQ(m.type, type);
  }
  EXPECT_EQ(parse("MSG,9,,,ABCDEF,,,,,,,,,,,,,,,,,", m).kind, SbsLineKind::kDropped);
  EXPECT_EQ(parse("MSG,0,,,ABCDEF,,,,,,,,,,,,,,,,,", m).field, 2);
}

TEST(SbsLine, ANonIcaoAddressIsMarked) {
  SbsMessage m;
  ASSERT_EQ(parse("MSG,3,,,~a1b2c3,,,,,,,5000,,,34.0,135.0,,,,,,0", m).kind, SbsLineKind::kMessage);
  EXPECT_TRUE(m.non_icao);
  EXPECT_EQ(m.address, 0xA1B2C3U);
}

TEST(SbsLine, OtherLineTypesAndBlankLinesCarryNothing) {
  SbsMessage m;
  EXPECT_EQ(
      parse("STA,,5,179,400AE7,10103,2008/11/28,14:58:51.153,2008/11/28,14:58:51.153,RM", m).kind,
      SbsLineKind::kOther);
  EXPECT_EQ(
      parse("AIR,,5,179,400AE7,10103,2008/11/28,14:58:51.153,2008/11/28,14:58:51.153", m).kind,
      SbsLineKind::kOther);
  EXPECT_EQ(parse("\r\n", m).kind, SbsLineKind::kBlank);
  EXPECT_EQ(parse("", m).kind, SbsLineKind::kBlank);
}

struct BadLine {
  const char* line;
  Drop drop;
  int field;
};

class SbsBadLine : public testing::TestWithParam<BadLine> {};

TEST_P(SbsBadLine, IsRefusedWithItsReasonAndField) {
  SbsMessage m;
  const SbsLine r = parse_sbs_line(GetParam().line, m);
  EXPECT_EQ(r.kind, SbsLineKind::kDropped) << GetParam().line;
  EXPECT_EQ(r.drop, GetParam().drop) << GetParam().line << ": " << drop_name(r.drop);
  EXPECT_EQ(r.field, GetParam().field) << GetParam().line;
}

INSTANTIATE_TEST_SUITE_P(
    Lines, SbsBadLine,
    testing::Values(
        BadLine{"MSG,3,,,ABCDEF,,,,,,,5000,,,34.0,135.0,,,,,", Drop::kMalformed, 0},  // 21 fields
        BadLine{"MSG,3,,,ABCDEF,,,,,,,5000,,,34.0,135.0,,,,,,0,", Drop::kMalformed, 0},
        BadLine{"garbage", Drop::kMalformed, 0},
        BadLine{"XYZ,3,,,ABCDEF,,,,,,,5000,,,34.0,135.0,,,,,,0", Drop::kMalformed, 1},
        BadLine{"MSG,x,,,ABCDEF,,,,,,,5000,,,34.0,135.0,,,,,,0", Drop::kMalformed, 2},
        BadLine{"MSG,3,,,ABCDEG,,,,,,,5000,,,34.0,135.0,,,,,,0", Drop::kMalformed, 5},
        BadLine{"MSG,3,,,ABCDE,,,,,,,5000,,,34.0,135.0,,,,,,0", Drop::kMalformed, 5},
        BadLine{"MSG,3,,,ABCDEF,,2022/02/30,10:00:00.000,,,,5000,,,34.0,135.0,,,,,,0",
                Drop::kMalformed, 7},
        // The fuzzer's first find: a year whose nanoseconds overflow 64 bits.
        BadLine{"MSG,3,,,ABCDEF,,2297/12/13,10:00:00.000,,,,5000,,,34.0,135.0,,,,,,0",
                Drop::kMalformed, 7},
        BadLine{"MSG,3,,,ABCDEF,,1969/12/31,23:59:59.000,,,,5000,,,34.0,135.0,,,,,,0",
                Drop::kMalformed, 7},
        BadLine{"MSG,3,,,ABCDEF,,2022/01/08,25:00:00.000,,,,5000,,,34.0,135.0,,,,,,0",
                Drop::kMalformed, 7},
        BadLine{"MSG,3,,,ABCDEF,,2022/01/08,,,,,5000,,,34.0,135.0,,,,,,0", Drop::kMalformed, 7},
        BadLine{"MSG,3,,,ABCDEF,,,,2022/01/08,10:00,,5000,,,34.0,135.0,,,,,,0", Drop::kMalformed,
                9},
        BadLine{"MSG,1,,,ABCDEF,,,,,,ABCDEFGHIJ,,,,,,,,,,,0", Drop::kTooLong, 11},
        BadLine{"MSG,3,,,ABCDEF,,,,,,,5e,,,34.0,135.0,,,,,,0", Drop::kMalformed, 12},
        BadLine{"MSG,3,,,ABCDEF,,,,,,,5000,,,34.0.1,135.0,,,,,,0", Drop::kMalformed, 15},
        BadLine{"MSG,3,,,ABCDEF,,,,,,,5000,,,123.0,135.0,,,,,,0", Drop::kLatLon, 15},
        BadLine{"MSG,3,,,ABCDEF,,,,,,,5000,,,34.0,-181,,,,,,0", Drop::kLatLon, 16},
        BadLine{"MSG,3,,,ABCDEF,,,,,,,nan,,,34.0,135.0,,,,,,0", Drop::kNan, 12},
        BadLine{"MSG,3,,,ABCDEF,,,,,,,5000,,,inf,135.0,,,,,,0", Drop::kNan, 15},
        BadLine{"MSG,3,,,ABCDEF,,,,,,,99000,,,34.0,135.0,,,,,,0", Drop::kAltitude, 12},
        BadLine{"MSG,4,,,ABCDEF,,,,,,,,900,90,,,0,,,,,0", Drop::kSpeed, 13},
        BadLine{"MSG,4,,,ABCDEF,,,,,,,,-1,90,,,0,,,,,0", Drop::kSpeed, 13},
        BadLine{"MSG,4,,,ABCDEF,,,,,,,,300,400,,,0,,,,,0", Drop::kSpeed, 14},
        BadLine{"MSG,6,,,ABCDEF,,,,,,,5000,,,,,,0118,,,,0", Drop::kMalformed, 18},
        BadLine{"MSG,3,,,ABCDEF,,,,,,,5000,,,34.0,135.0,,,2,,,0", Drop::kMalformed, 19}));

}  // namespace
}  // namespace atc::surveillance
