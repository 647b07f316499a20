// The ground truth's losses of separation (atc-loop's flights, the shadow evaluation's tracks)
// at the exact minima, on the grid, across gaps, and a pair's closest approach.
#include "atc/shadow/ground_truth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/separation_minima.hpp"
#include "flown_tracks.hpp"

namespace atc::shadow {
namespace {

using simulator::destination;
using simulator::LatLon;
using simulator::SeparationMinima;
using simulator::operator-;  // Vec3 arithmetic, not found by argument-dependent lookup

constexpr LatLon kOrigin{50.0, 8.0};
constexpr double kLevelM = 9000.0;
constexpr double kMetre = 1.0;
constexpr double kCentimetre = 0.01;
constexpr double kExactM = 1e-6;

using test::at_chord;
using test::chord_m;
using test::flown;

/// An aircraft holding position p at alt_m (the geometry of an instant), sampled 0..10 s.
FlownTrack holding(const std::string& id, LatLon p, double alt_m, double quantum_m = 0.0) {
  return flown(
      id, 0.0, 10.0, 1.0, [p](double) { return p; }, [alt_m](double) { return alt_m; }, quantum_m);
}

std::vector<Loss> losses_at(LatLon b, double dh_m, double quantum_m = 0.0,
                            double tolerance_m = 0.0) {
  return losses_of(
      {holding("A", kOrigin, kLevelM, quantum_m), holding("B", b, kLevelM + dh_m, quantum_m)},
      SeparationMinima{.altimetry_tolerance_m = tolerance_m});
}

TEST(LossesOf, ExactlyTenKilometresIsSeparatedJustInsideIsALoss) {
  const LatLon at_minimum = at_chord(kOrigin, 63.0, 10000.0);
  ASSERT_NEAR(chord_m(kOrigin, at_minimum), 10000.0, 1e-8);
  EXPECT_TRUE(losses_at(at_minimum, 0.0).empty());

  const LatLon inside = at_chord(kOrigin, 63.0, 9999.0);
  const std::vector<Loss> in = losses_at(inside, 0.0);
  ASSERT_EQ(in.size(), 1U);
  EXPECT_EQ(in[0].pair, "A~B");
  EXPECT_DOUBLE_EQ(in[0].begin_s, 0.0);
  EXPECT_DOUBLE_EQ(in[0].end_s, 10.0);
  EXPECT_NEAR(in[0].min_h_m, 9999.0, kExactM);
  EXPECT_NEAR(in[0].min_v_m, 0.0, kExactM);
  // The rounding margin is far below a millimetre.
  EXPECT_EQ(losses_at(at_chord(kOrigin, 63.0, 9999.999), 0.0).size(), 1U);
}

TEST(LossesOf, ExactlyThreeHundredMetresIsSeparated299IsALossEitherSign) {
  const LatLon near = at_chord(kOrigin, 200.0, 5000.0);
  EXPECT_TRUE(losses_at(near, 300.0).empty());
  EXPECT_TRUE(losses_at(near, -300.0).empty());
  const std::vector<Loss> above = losses_at(near, 299.0);
  ASSERT_EQ(above.size(), 1U);
  EXPECT_NEAR(above[0].min_v_m, 299.0, kExactM);
  EXPECT_NEAR(above[0].min_h_m, 5000.0, kExactM);
  EXPECT_EQ(losses_at(near, -299.0).size(), 1U);
}

TEST(LossesOf, ModeSQuantaShrinkTheVerticalThresholdTo292_38) {
  const LatLon near = at_chord(kOrigin, 10.0, 5000.0);
  EXPECT_TRUE(losses_at(near, 292.4, 7.62).empty());
  EXPECT_EQ(losses_at(near, 292.3, 7.62).size(), 1U);
  // Without the quanta 292.4 m is a loss: the quanta made the difference.
  EXPECT_EQ(losses_at(near, 292.4, 0.0).size(), 1U);
}

TEST(LossesOf, AltimetryToleranceShrinksTheVerticalThreshold) {
  const LatLon near = at_chord(kOrigin, 10.0, 5000.0);
  EXPECT_TRUE(losses_at(near, 290.0, 0.0, 10.0).empty());
  EXPECT_EQ(losses_at(near, 289.9, 0.0, 10.0).size(), 1U);
  EXPECT_EQ(losses_at(near, 290.0, 0.0, 0.0).size(), 1U);
  // With Mode S quanta as well: 300 - 7.62 - 10 = 282.38 m.
  EXPECT_TRUE(losses_at(near, 282.4, 7.62, 10.0).empty());
  EXPECT_EQ(losses_at(near, 282.3, 7.62, 10.0).size(), 1U);
}

TEST(LossesOf, TwoLossesOfOnePairAreTwoMaximalIntervals) {
  // A flies north at 200 m/s; B abeam to its east at a distance closing to 9,000 m at t = 120 s
  // (under 10 km for t in 100..140) and to 9,500 m at t = 305 s (under for t in 300..310).
  const auto a_at = [](double t) { return destination(kOrigin, 0.0, 200.0 * t); };
  const auto abeam_m = [](double t) {
    return std::min(9000.0 + 49.0 * std::abs(t - 120.0), 9500.0 + 99.0 * std::abs(t - 305.0));
  };
  const FlownTrack a = flown("A", 0.0, 400.0, 1.0, a_at, [](double) { return kLevelM; });
  const FlownTrack b = flown(
      "B", 0.0, 400.0, 1.0, [&](double t) { return destination(a_at(t), 90.0, abeam_m(t)); },
      [](double) { return kLevelM + 100.0; });
  const std::vector<Loss> losses = losses_of({b, a}, SeparationMinima{});
  ASSERT_EQ(losses.size(), 2U);
  EXPECT_EQ(losses[0].pair, "A~B");
  EXPECT_DOUBLE_EQ(losses[0].begin_s, 100.0);
  EXPECT_DOUBLE_EQ(losses[0].end_s, 140.0);
  EXPECT_NEAR(losses[0].min_h_m, 9000.0, kCentimetre);  // chord ~1 mm short of the geodesic
  EXPECT_NEAR(losses[0].min_v_m, 100.0, kExactM);
  EXPECT_DOUBLE_EQ(losses[1].begin_s, 300.0);
  EXPECT_DOUBLE_EQ(losses[1].end_s, 310.0);
  EXPECT_NEAR(losses[1].min_h_m, 9500.0, kCentimetre);
}

TEST(LossesOf, FiveSecondSamplesGiveTheLossOfOneSecondSamplesInStraightFlight) {
  // Head-on on one geodesic at 250 m/s each, 100.1 km apart at t = 0: under 10 km for
  // t in (180.2, 220.2), so at the instants 181..220, closest (100 m) at t = 200.
  const auto a_at = [](double t) { return destination(kOrigin, 90.0, 250.0 * t); };
  const auto b_at = [](double t) { return destination(kOrigin, 90.0, 100100.0 - 250.0 * t); };
  const auto level = [](double) { return kLevelM; };
  const auto losses_sampled_every = [&](double dt_s) {
    return losses_of({flown("A", 0.0, 400.0, dt_s, a_at, level),
                      flown("B", 0.0, 400.0, dt_s, b_at, [](double t) { return 8900.0 + t; })},
                     SeparationMinima{});
  };
  const std::vector<Loss> fine = losses_sampled_every(1.0);
  const std::vector<Loss> coarse = losses_sampled_every(5.0);
  ASSERT_EQ(fine.size(), 1U);
  ASSERT_EQ(coarse.size(), 1U);
  EXPECT_DOUBLE_EQ(fine[0].begin_s, 181.0);
  EXPECT_DOUBLE_EQ(fine[0].end_s, 220.0);
  EXPECT_NEAR(coarse[0].begin_s, fine[0].begin_s, 1.0);
  EXPECT_NEAR(coarse[0].end_s, fine[0].end_s, 1.0);
  EXPECT_NEAR(fine[0].min_h_m, 100.0, kMetre);
  EXPECT_NEAR(coarse[0].min_h_m, fine[0].min_h_m, kMetre);
  // B climbs 1 m/s through A's level, level with it at t = 100 (before the loss): the smallest
  // |dh| within the loss is at its first instant, interpolated between samples as well.
  EXPECT_NEAR(fine[0].min_v_m, 81.0, kExactM);
  EXPECT_NEAR(coarse[0].min_v_m, 81.0, 1e-6);
}

TEST(LossesOf, AcrossTheAntimeridianTheLossIsOneInterval) {
  // East along the equator from 179.9 E at 250 m/s, samples 10 s apart: A crosses 180 near
  // t = 45 s; B flies 5 km north of it. Interpolating longitudes naively would split the loss.
  const auto a_at = [](double t) { return destination({0.0, 179.9}, 90.0, 250.0 * t); };
  const auto level = [](double) { return kLevelM; };
  const FlownTrack a = flown("A", 0.0, 100.0, 10.0, a_at, level);
  const FlownTrack b = flown(
      "B", 0.0, 100.0, 10.0, [&](double t) { return destination(a_at(t), 0.0, 5000.0); }, level);
  ASSERT_GT(a.samples.front().position.lon_deg, 179.0);
  ASSERT_LT(a.samples.back().position.lon_deg, -179.0);  // it did cross
  const std::vector<Loss> losses = losses_of({a, b}, SeparationMinima{});
  ASSERT_EQ(losses.size(), 1U);
  EXPECT_DOUBLE_EQ(losses[0].begin_s, 0.0);
  EXPECT_DOUBLE_EQ(losses[0].end_s, 100.0);
  EXPECT_NEAR(losses[0].min_h_m, 5000.0, kMetre);
}

TEST(LossesOf, NoExtrapolationBeyondEitherAircraftsSamples) {
  // In loss throughout (5 km apart, one level), but A is sampled only over [0, 50] and C only
  // over [30.5, 200.5]; B over [0, 200].
  const LatLon near = at_chord(kOrigin, 120.0, 5000.0);
  const auto level = [](double) { return kLevelM; };
  const FlownTrack a = flown(
      "A", 0.0, 50.0, 10.0, [](double) { return kOrigin; }, level);
  const FlownTrack b = flown(
      "B", 0.0, 200.0, 1.0, [&](double) { return near; }, level);
  const FlownTrack c = flown(
      "C", 30.5, 200.5, 10.0, [](double) { return kOrigin; }, level);
  const std::vector<Loss> losses = losses_of({a, b, c}, SeparationMinima{});
  ASSERT_EQ(losses.size(), 3U);
  EXPECT_EQ(losses[0].pair, "A~B");  // already in loss at t = 0
  EXPECT_DOUBLE_EQ(losses[0].begin_s, 0.0);
  EXPECT_DOUBLE_EQ(losses[0].end_s, 50.0);
  EXPECT_EQ(losses[1].pair, "A~C");  // both sampled over [30.5, 50]
  EXPECT_DOUBLE_EQ(losses[1].begin_s, 31.0);
  EXPECT_DOUBLE_EQ(losses[1].end_s, 50.0);
  EXPECT_EQ(losses[2].pair, "B~C");
  EXPECT_DOUBLE_EQ(losses[2].begin_s, 31.0);
  EXPECT_DOUBLE_EQ(losses[2].end_s, 200.0);
}

TEST(LossesOf, EmptyTracksAndSingleSamplesAndBadSamples) {
  const LatLon near = at_chord(kOrigin, 300.0, 5000.0);
  const FlownTrack b = holding("B", near, kLevelM);
  EXPECT_TRUE(losses_of({FlownTrack{"A", 0.0, {}}, b}, SeparationMinima{}).empty());
  // One sample on the grid is one instant; one between grid instants is none.
  const std::vector<Loss> one =
      losses_of({FlownTrack{"A", 0.0, {{4.0, kOrigin, kLevelM}}}, b}, SeparationMinima{});
  ASSERT_EQ(one.size(), 1U);
  EXPECT_DOUBLE_EQ(one[0].begin_s, 4.0);
  EXPECT_DOUBLE_EQ(one[0].end_s, 4.0);
  EXPECT_TRUE(
      losses_of({FlownTrack{"A", 0.0, {{4.5, kOrigin, kLevelM}}}, b}, SeparationMinima{}).empty());
  // A sample not later than the one before it, and a NaN, are skipped.
  const FlownTrack a{"A",
                     0.0,
                     {{2.0, kOrigin, kLevelM},
                      {2.0, kOrigin, kLevelM + 5000.0},
                      {1.0, kOrigin, kLevelM},
                      {3.0, kOrigin, std::nan("")},
                      {4.0, kOrigin, kLevelM}}};
  const std::vector<Loss> kept = losses_of({a, b}, SeparationMinima{});
  ASSERT_EQ(kept.size(), 1U);
  EXPECT_DOUBLE_EQ(kept[0].begin_s, 2.0);
  EXPECT_DOUBLE_EQ(kept[0].end_s, 4.0);
  EXPECT_NEAR(kept[0].min_v_m, 0.0, kExactM);
  EXPECT_TRUE(losses_of({a, b}, SeparationMinima{}, 0.0).empty());  // no grid
}

TEST(LossesOf, SortedByBeginThenPairWithSortedIds) {
  const LatLon near = at_chord(kOrigin, 0.0, 3000.0);
  const LatLon far = at_chord(kOrigin, 0.0, 6000.0);
  const auto level = [](double) { return kLevelM; };
  // ZED and ALF are in loss from t = 0; MID joins at t = 20 between them, in loss with both.
  const std::vector<Loss> losses =
      losses_of({flown(
                     "ZED", 0.0, 60.0, 1.0, [&](double) { return far; }, level),
                 flown(
                     "MID", 20.0, 60.0, 1.0, [&](double) { return near; }, level),
                 flown(
                     "ALF", 0.0, 60.0, 1.0, [](double) { return kOrigin; }, level)},
                SeparationMinima{});
  ASSERT_EQ(losses.size(), 3U);
  EXPECT_EQ(losses[0].pair, "ALF~ZED");
  EXPECT_DOUBLE_EQ(losses[0].begin_s, 0.0);
  EXPECT_EQ(losses[1].pair, "ALF~MID");
  EXPECT_DOUBLE_EQ(losses[1].begin_s, 20.0);
  EXPECT_EQ(losses[2].pair, "MID~ZED");
  EXPECT_DOUBLE_EQ(losses[2].begin_s, 20.0);
  EXPECT_NEAR(losses[2].min_h_m, 3000.0, kCentimetre);
}

// A track lost for longer than max_gap_s is nowhere in between: a pair that would meet only while
// one of them is unseen has no loss, a pair seen on both sides of a short gap does.
TEST(LossesOf, AGapLongerThanTheMaximumIsNotBridged) {
  const LatLon near = at_chord(kOrigin, 0.0, 3000.0);
  // A holds, sampled every second to 10 s and again at 40 s (a 30 s gap); B, 3 km away, passes
  // A's level only between its two samples 40 s apart: within 300 m from t = 17 to 23 s.
  FlownTrack a = holding("A", kOrigin, kLevelM);
  a.samples.push_back({40.0, kOrigin, kLevelM});
  const FlownTrack b{"B", 0.0, {{0.0, near, kLevelM + 2000.0}, {40.0, near, kLevelM - 2000.0}}};
  const std::vector<Loss> bridged = losses_of({a, b}, SeparationMinima{});
  ASSERT_EQ(bridged.size(), 1U);
  EXPECT_DOUBLE_EQ(bridged[0].begin_s, 18.0);
  EXPECT_TRUE(losses_of({a, b}, SeparationMinima{}, 1.0, 30.0).empty());
  EXPECT_EQ(losses_of({a, b}, SeparationMinima{}, 1.0, 40.0).size(), 1U) << "40 s is not over 40";
  EXPECT_FALSE(closest_approach(a, b, SeparationMinima{}, 1.0, 30.0).min_h_m.has_value());
}

// Two aircraft level 900 ft apart, 3 km apart: one level pair, its smallest |dh|; an aircraft
// climbing past them is never level, one 20 km away is not near.
TEST(AdjacentLevelPairs, LevelAircraftNearEachOtherOnAdjacentLevelsAreOnePairEach) {
  constexpr double kFt = 0.3048;
  const SeparationMinima europe{9260.0, 1000 * kFt};
  const auto level = [](double alt_m) { return [alt_m](double) { return alt_m; }; };
  const auto at = [](LatLon p) { return [p](double) { return p; }; };
  const LatLon near = at_chord(kOrigin, 0.0, 3000.0);
  const LatLon far = at_chord(kOrigin, 0.0, 20000.0);
  const std::vector<FlownTrack> tracks{
      flown("LOW", 0.0, 120.0, 4.0, at(kOrigin), level(38'000 * kFt), 7.62),
      flown("HIGH", 0.0, 120.0, 4.0, at(near), level(38'900 * kFt), 7.62),
      flown(
          "CLIMB", 0.0, 120.0, 4.0, at(near), [](double t) { return 37'000 * kFt + 5.0 * t; },
          7.62),
      flown("FAR", 0.0, 120.0, 4.0, at(far), level(39'000 * kFt), 7.62)};
  const std::vector<LevelPair> pairs = adjacent_level_pairs(tracks, europe, 2 * 9260.0);
  ASSERT_EQ(pairs.size(), 1U);
  EXPECT_EQ(pairs[0].pair, "HIGH~LOW");
  EXPECT_NEAR(pairs[0].dh_m, 900 * kFt, 1e-6);
  EXPECT_NEAR(pairs[0].h_m, 3000.0, 1.0);
  EXPECT_DOUBLE_EQ(pairs[0].at_s, 60.0) << "level for the 60 s before";
  // Within 40 km FAR pairs with LOW (1000 ft apart); with HIGH it is 100 ft apart: not adjacent.
  const std::vector<LevelPair> wider = adjacent_level_pairs(tracks, europe, 40'000.0);
  ASSERT_EQ(wider.size(), 2U);
  EXPECT_EQ(wider[0].pair, "FAR~LOW");
  EXPECT_NEAR(wider[0].dh_m, 1000 * kFt, 1e-6);
}

}  // namespace
}  // namespace atc::shadow
