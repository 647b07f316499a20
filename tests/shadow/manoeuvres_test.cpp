// Manoeuvres seen in a track: a level change from a level (timed when it left the level), a turn,
// a speed change; small steps of real feeds are none; after a change, nothing until steady again.
#include "atc/shadow/manoeuvres.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace atc::shadow {
namespace {

using simulator::StateVector;

// Samples every 4 s over [0, 600] s of `at(t)`.
template <class F>
std::vector<StateVector> sampled(F at) {
  std::vector<StateVector> out;
  for (int t = 0; t <= 600; t += 4) out.push_back(at(static_cast<double>(t)));
  return out;
}

StateVector cruising(double t) { return {t, {47.0, 8.0}, 11'000.0, 7.62, 230.0, 90.0, 0.0}; }

TEST(Manoeuvres, ADescentFromALevelIsTimedWhenItLeftTheLevel) {
  const auto descending = sampled([](double t) {
    StateVector s = cruising(t);
    if (t > 200.0) s.alt_m -= 10.0 * (t - 200.0);  // 10 m/s down from 200 s
    return s;
  });
  const std::vector<Manoeuvre> m = manoeuvres_of(descending);
  ASSERT_EQ(m.size(), 1U);
  EXPECT_EQ(m[0].kind, ManoeuvreKind::kLevelChange);
  EXPECT_DOUBLE_EQ(m[0].begin_s, 200.0) << "the last sample at the level";
  EXPECT_DOUBLE_EQ(m[0].seen_s, 216.0) << "the first sample more than 150 m below";
  EXPECT_DOUBLE_EQ(m[0].change, -160.0);
  EXPECT_EQ(to_string(m[0].kind), "level_change");
}

TEST(Manoeuvres, ATurnAndASpeedChangeAcrossNorth) {
  const auto turning = sampled([](double t) {
    StateVector s = cruising(t);
    s.track_deg = t > 300.0 ? 355.0 - 3.0 * (t - 300.0) / 4.0 : 355.0;  // left from 355 degrees
    if (s.track_deg < 0.0) s.track_deg += 360.0;
    if (t > 100.0) s.gs_mps = 230.0 + 0.5 * (t - 100.0);  // faster from 100 s
    return s;
  });
  const std::vector<Manoeuvre> m = manoeuvres_of(turning);
  ASSERT_EQ(m.size(), 2U);
  EXPECT_EQ(m[0].kind, ManoeuvreKind::kSpeedChange);
  EXPECT_DOUBLE_EQ(m[0].begin_s, 100.0);
  EXPECT_EQ(m[1].kind, ManoeuvreKind::kTurn);
  EXPECT_DOUBLE_EQ(m[1].begin_s, 300.0);
  EXPECT_DOUBLE_EQ(m[1].seen_s, 316.0) << "12 degrees left";
  EXPECT_DOUBLE_EQ(m[1].change, -12.0);
}

TEST(Manoeuvres, TheFeedsSmallStepsAreNoneAndAClimbCountsOnceUntilLevelAgain) {
  // +-25 ft of altitude and +-64 ft/min, +-1 degree, +-1 kt: noise, not manoeuvres.
  const auto noisy = sampled([](double t) {
    StateVector s = cruising(t);
    const bool odd = static_cast<int>(t / 4.0) % 2 == 1;
    s.alt_m += odd ? 7.62 : 0.0;
    s.vs_mps = odd ? 0.325 : -0.325;
    s.track_deg += odd ? 1.0 : -1.0;
    s.gs_mps += odd ? 0.5 : -0.5;
    return s;
  });
  EXPECT_TRUE(manoeuvres_of(noisy).empty());
  // A climb from 100 s to 400 s (1,500 m), level again, then a second climb from 520 s.
  const auto stepped = sampled([](double t) {
    StateVector s = cruising(t);
    if (t > 100.0) s.alt_m += 5.0 * (std::min(t, 400.0) - 100.0);
    if (t > 520.0) s.alt_m += 5.0 * (t - 520.0);
    return s;
  });
  const std::vector<Manoeuvre> m = manoeuvres_of(stepped);
  ASSERT_EQ(m.size(), 2U);
  EXPECT_DOUBLE_EQ(m[0].begin_s, 100.0);
  EXPECT_DOUBLE_EQ(m[1].begin_s, 520.0) << "level again for 60 s first (400 to 520)";
}

}  // namespace
}  // namespace atc::shadow
