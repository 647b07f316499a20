// ISO 8601 UTC times both ways, at the edges of what int64 nanoseconds hold.
#include "atc/icd/utc_time.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace atc::icd {
namespace {

constexpr std::int64_t kS = 1'000'000'000;

TEST(UtcTime, ReadsAndWritesTheIcdForm) {
  EXPECT_EQ(parse_utc("2018-08-01T08:00:00Z"), 1'533'110'400 * kS);
  EXPECT_EQ(parse_utc("1970-01-01T00:00:00.5Z"), kS / 2);
  EXPECT_EQ(parse_utc("2022-01-08T13:42:15.000000001Z"), 1'641'649'335 * kS + 1);
  EXPECT_EQ(format_utc(1'533'110'400 * kS), "2018-08-01T08:00:00Z");
  EXPECT_EQ(format_utc(1'641'649'335 * kS + 1), "2022-01-08T13:42:15.000000001Z");
  EXPECT_EQ(format_utc(-kS / 4), "1969-12-31T23:59:59.75Z");
  for (const std::int64_t t : {std::int64_t{0}, 1'533'110'400 * kS + 123'000, -7 * kS})
    EXPECT_EQ(parse_utc(format_utc(t)), t);
}

TEST(UtcTime, RefusesWhatIsNotTheForm) {
  for (const char* bad :
       {"", "2018-08-01", "2018-08-01T08:00:00", "2018-08-01 08:00:00Z", "2018-02-30T08:00:00Z",
        "2018-08-01T24:00:00Z", "2018-08-01T08:00:00.Z", "2018-08-01T08:00:00.1234567890Z",
        "1677-12-31T23:59:59Z", "2262-01-01T00:00:00Z", "2018-08-01T08:00:00+01:00"}) {
    EXPECT_FALSE(parse_utc(bad)) << bad;
  }
  EXPECT_THROW((void)format_utc(INT64_MIN), std::out_of_range);
}

}  // namespace
}  // namespace atc::icd
