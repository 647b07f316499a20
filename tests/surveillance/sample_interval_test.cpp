// At most one sample per track per interval, never one going back, and silent tracks forgotten.
#include "atc/surveillance/sample_interval.hpp"

#include <gtest/gtest.h>

#include <string>

namespace atc::surveillance {
namespace {

constexpr std::int64_t kS = 1'000'000'000;

icd::Track at(const std::string& id, std::int64_t time_ns) {
  icd::Track t;
  t.track_id = id;
  t.time_ns = time_ns;
  return t;
}

TEST(SampleInterval, OneSamplePerTrackPerInterval) {
  SampleInterval interval(1.0);
  EXPECT_TRUE(interval.admit(at("A", 0)));
  EXPECT_FALSE(interval.admit(at("A", kS / 2)));
  EXPECT_TRUE(interval.admit(at("B", kS / 2)));  // each track its own
  EXPECT_TRUE(interval.admit(at("A", kS)));
  EXPECT_FALSE(interval.admit(at("A", kS / 4)));  // older than the last that went out
  EXPECT_TRUE(interval.admit(at("A", 5 * kS / 2)));
}

TEST(SampleInterval, ZeroLetsEveryNewerSampleThrough) {
  SampleInterval interval(0.0);
  EXPECT_TRUE(interval.admit(at("A", 0)));
  EXPECT_TRUE(interval.admit(at("A", 1)));
  EXPECT_FALSE(interval.admit(at("A", 1)));  // the same time again
  EXPECT_FALSE(interval.admit(at("A", 0)));
}

TEST(SampleInterval, ATrackSilentForTenMinutesIsForgotten) {
  SampleInterval interval(1.0);
  EXPECT_TRUE(interval.admit(at("OLD", 0)));
  for (int i = 0; i < 8192; ++i) interval.admit(at("NOW", static_cast<std::int64_t>(i) * kS / 8));
  EXPECT_EQ(interval.tracks(), 1U);           // at 8,192 samples, 1,024 s on: OLD is gone
  EXPECT_TRUE(interval.admit(at("OLD", 0)));  // and its next sample goes out again
}

}  // namespace
}  // namespace atc::surveillance
