// A receiver's local time to UTC: fixed offsets, day boundaries, both daylight-saving changes,
// and an unknown zone refused.
#include "atc/surveillance/receiver_clock.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "atc/common/input_error.hpp"

namespace atc::surveillance {
namespace {

constexpr std::int64_t kS = 1'000'000'000;

CivilTime civil(int y, unsigned mo, unsigned d, int h, int mi, double s) {
  CivilTime t;
  t.days =
      std::chrono::sys_days{std::chrono::year{y} / std::chrono::month{mo} / std::chrono::day{d}}
          .time_since_epoch()
          .count();
  t.ns_of_day = ((h * 60LL + mi) * 60LL) * kS + static_cast<std::int64_t>(s * 1e9);
  return t;
}

std::int64_t utc(int y, unsigned mo, unsigned d, int h, int mi, double s) {
  const CivilTime t = civil(y, mo, d, h, mi, s);
  return t.days * 86'400 * kS + t.ns_of_day;
}

TEST(ReceiverClock, TokyoIsNineHoursAheadAcrossTheDayBoundary) {
  ReceiverClock clock("Asia/Tokyo");
  // The Kansai capture's first line: 2022-01-08 22:42:15.384 in Japan.
  EXPECT_EQ(clock.utc_ns(civil(2022, 1, 8, 22, 42, 15.384)), utc(2022, 1, 8, 13, 42, 15.384));
  // After local midnight the date field moves on; UTC is still the day before.
  EXPECT_EQ(clock.utc_ns(civil(2022, 1, 9, 0, 41, 42.0)), utc(2022, 1, 8, 15, 41, 42.0));
  EXPECT_EQ(clock.utc_ns(civil(2022, 1, 9, 9, 0, 0.0)), utc(2022, 1, 9, 0, 0, 0.0));
}

TEST(ReceiverClock, UtcIsUnchanged) {
  ReceiverClock clock;
  EXPECT_EQ(clock.zone_name(), "UTC");
  EXPECT_EQ(clock.utc_ns(civil(2018, 8, 1, 8, 0, 0.5)), utc(2018, 8, 1, 8, 0, 0.5));
  EXPECT_EQ(clock.utc_ns(civil(1970, 1, 1, 0, 0, 0.0)), 0);
}

TEST(ReceiverClock, ZurichGoesForwardInMarch) {
  // 2018-03-25: 02:00 CET became 03:00 CEST; 02:30 was never shown.
  ReceiverClock clock("Europe/Zurich");
  EXPECT_EQ(clock.utc_ns(civil(2018, 3, 25, 1, 59, 59.0)), utc(2018, 3, 25, 0, 59, 59.0));
  EXPECT_EQ(clock.utc_ns(civil(2018, 3, 25, 2, 30, 0.0)), std::nullopt);
  EXPECT_EQ(clock.utc_ns(civil(2018, 3, 25, 3, 0, 0.0)), utc(2018, 3, 25, 1, 0, 0.0));
  EXPECT_EQ(clock.utc_ns(civil(2018, 8, 1, 10, 0, 0.0)), utc(2018, 8, 1, 8, 0, 0.0));
}

TEST(ReceiverClock, ZurichsRepeatedHourInOctoberFollowsTheFeed) {
  // 2018-10-28: 03:00 CEST became 02:00 CET; 02:00-03:00 was shown twice.
  ReceiverClock clock("Europe/Zurich");
  EXPECT_EQ(clock.utc_ns(civil(2018, 10, 28, 1, 59, 0.0)), utc(2018, 10, 27, 23, 59, 0.0));
  EXPECT_EQ(clock.utc_ns(civil(2018, 10, 28, 2, 30, 0.0)), utc(2018, 10, 28, 0, 30, 0.0));  // CEST
  EXPECT_EQ(clock.utc_ns(civil(2018, 10, 28, 2, 59, 0.0)), utc(2018, 10, 28, 0, 59, 0.0));
  // The clock went back: 02:10 again comes after 02:59, so it is the second one (CET).
  EXPECT_EQ(clock.utc_ns(civil(2018, 10, 28, 2, 10, 0.0)), utc(2018, 10, 28, 1, 10, 0.0));
  EXPECT_EQ(clock.utc_ns(civil(2018, 10, 28, 3, 0, 0.0)), utc(2018, 10, 28, 2, 0, 0.0));
  // A clock that starts in the repeated hour takes its first showing.
  ReceiverClock fresh("Europe/Zurich");
  EXPECT_EQ(fresh.utc_ns(civil(2018, 10, 28, 2, 10, 0.0)), utc(2018, 10, 28, 0, 10, 0.0));
}

TEST(ReceiverClock, AnUnknownZoneIsAnInputErrorNamingIt) {
  try {
    ReceiverClock clock("Mars/Olympus_Mons");
    FAIL() << "accepted";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Mars/Olympus_Mons"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().key, "sbs_timezone");
  }
}

}  // namespace
}  // namespace atc::surveillance
