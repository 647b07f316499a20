// The relative encoder: each pair aircraft's own features and intent, the others in its track
// frame, the range of the set, and the intent read from a flight plan.
#include "atc/policy/relative_encoder.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "atc/simulator/performance.hpp"

namespace atc::policy {
namespace {

using simulator::destination;
using simulator::LatLon;

constexpr LatLon kOrigin{30.0, 114.0};

Observation at(double east_m, double north_m, double alt_m, double track, double gs = 230.0,
               double vs = 0.0, const char* type = "A320") {
  LatLon p = destination(kOrigin, east_m >= 0 ? 90.0 : 270.0, std::abs(east_m));
  p = destination(p, north_m >= 0 ? 0.0 : 180.0, std::abs(north_m));
  return {p, alt_m, gs, track, vs, type};
}

// Element `i` of a view, feature `f`.
float element(const RelativeView& v, std::size_t i, std::size_t f) {
  return v.elements.at(i * RelativeEncoder::kElementFeatures + f);
}

TEST(RelativeEncoder, AHeadOnPairSeesItsPartnerAheadClosingOnTheSameLevel) {
  // A northbound at the origin, B 20 km north southbound, both at 9000 m and 230 m/s.
  const std::vector<Observation> traffic{at(0, 0, 9000.0, 0.0), at(0, 20000, 9000.0, 180.0)};
  const RelativeState s = RelativeEncoder().encode(traffic, {});
  for (const RelativeView& v : s.views) {
    ASSERT_EQ(v.count(), 1U);
    EXPECT_EQ(element(v, 0, 0), 1.0F);                       // the partner
    EXPECT_NEAR(element(v, 0, 1), 0.0, 1e-6);                // same level
    EXPECT_NEAR(element(v, 0, 2), 20000.0 / 50000.0, 1e-3);  // ahead
    EXPECT_NEAR(element(v, 0, 3), 0.0, 1e-3);                // on the track
    EXPECT_NEAR(element(v, 0, 4), -460.0 / 250.0, 1e-3);     // closing at 460 m/s
    EXPECT_NEAR(element(v, 0, 5), 0.0, 1e-3);
    EXPECT_NEAR(element(v, 0, 7), 0.0, 1e-6);   // sin 180
    EXPECT_NEAR(element(v, 0, 8), -1.0, 1e-6);  // cos 180
    EXPECT_NEAR(element(v, 0, 9), 20000.0 / 460.0 / 600.0, 1e-4);
    EXPECT_NEAR(element(v, 0, 10), 0.0, 1e-3);                // a collision course
    EXPECT_NEAR(element(v, 0, 12), 20000.0 / 50000.0, 1e-3);  // now 20 km apart
  }
}

TEST(RelativeEncoder, NeighboursAreInTheReferencesTrackFrameAndWithinRange) {
  // A eastbound; a neighbour 10 km south of A (to A's right) 300 m above, climbing at 5 m/s; one
  // 200 km away and one 3500 m above, both out of the set; B 30 km east, westbound (160 km away,
  // out of range, it would still be A's partner).
  const std::vector<Observation> traffic{at(0, 0, 9000.0, 90.0), at(30000, 0, 9000.0, 270.0),
                                         at(0, -10000, 9300.0, 90.0, 230.0, 5.0),
                                         at(200000, 0, 9000.0, 90.0), at(5000, 0, 12500.0, 90.0)};
  const RelativeState s = RelativeEncoder().encode(traffic, {});
  const RelativeView& a = s.views[0];
  ASSERT_EQ(a.count(), 2U);  // B, the neighbour to the right
  EXPECT_EQ(element(a, 1, 0), 0.0F);
  EXPECT_NEAR(element(a, 1, 1), 300.0 / 600.0, 1e-6);
  EXPECT_NEAR(element(a, 1, 2), 0.0, 1e-3);
  EXPECT_NEAR(element(a, 1, 3), 10000.0 / 50000.0, 1e-3);  // + right of track
  EXPECT_NEAR(element(a, 1, 4), 0.0, 1e-6);                // parallel, same speed
  EXPECT_NEAR(element(a, 1, 6), 5.0 / 20.0, 1e-6);
  EXPECT_NEAR(element(a, 1, 9), 0.0, 1e-6);  // not closing: the closest approach is now
  EXPECT_NEAR(element(a, 1, 11), 300.0 / 600.0, 1e-6);
  // From B (westbound, 30 km east of A) the same neighbour is 30 km ahead and 10 km to its left.
  const RelativeView& b = s.views[1];
  ASSERT_EQ(b.count(), 2U);  // A, the neighbour
  EXPECT_NEAR(element(b, 1, 2), 30000.0 / 50000.0, 2e-3);
  EXPECT_NEAR(element(b, 1, 3), -10000.0 / 50000.0, 2e-3);

  const std::vector<Observation> far_pair{at(0, 0, 9000.0, 90.0), at(160000, 0, 9000.0, 270.0)};
  EXPECT_EQ(RelativeEncoder().encode(far_pair, {}).views[0].count(), 1U);  // the partner stays
}

TEST(RelativeEncoder, OwnFeaturesCarryTheReferencesStateIntentAndType) {
  const std::vector<Observation> traffic{at(0, 0, 9600.0, 0.0, 243.0, -8.0, "B738"),
                                         at(0, 20000, 9000.0, 180.0, 230.0, 0.0, "ZZZZ")};
  const RelativeState s =
      RelativeEncoder().encode(traffic, {ReferenceIntent{8700.0, 50000.0, 30.0}, {}});
  const std::vector<float>& own = s.views[0].own;
  ASSERT_EQ(own.size(), RelativeEncoder::kOwnFeatures);
  EXPECT_NEAR(own[0], (9600.0 - 9000.0) / 3000.0, 1e-6);
  EXPECT_NEAR(own[1], (243.0 - 210.0) / 110.0, 1e-6);
  EXPECT_NEAR(own[2], -8.0 / 20.0, 1e-6);
  EXPECT_NEAR(own[3], (8700.0 - 9600.0) / 1500.0, 1e-6);
  EXPECT_NEAR(own[4], 0.5, 1e-6);
  EXPECT_NEAR(own[5], 0.5, 1e-6);                 // sin 30
  EXPECT_NEAR(own[6], std::sqrt(3.0) / 2, 1e-6);  // cos 30
  const simulator::PerformanceTable& table = simulator::PerformanceTable::builtin();
  EXPECT_NEAR(own[7],
              static_cast<double>(table.index_of("B738") + 1) /
                  static_cast<double>(table.types().size() + 1),
              1e-6);
  EXPECT_NEAR(s.views[1].own[7], 1.0, 1e-6) << "an unknown type is 1";
}

TEST(RelativeEncoder, TheIntentIsReadFromThePlanAndTheCommandsInForce) {
  simulator::TrafficAircraft a;
  a.state.position = kOrigin;
  a.intent.route = {{"P0", kOrigin},
                    {"P1", destination(kOrigin, 0.0, 40000.0)},
                    {"P2", destination(destination(kOrigin, 0.0, 40000.0), 90.0, 50000.0)}};
  a.intent.active_waypoint = 1;
  a.intent.cleared_alt_m = 9300.0;
  ReferenceIntent i = intent_of(a);
  EXPECT_DOUBLE_EQ(i.cleared_alt_m, 9300.0);
  EXPECT_NEAR(i.to_waypoint_m, 40000.0, 1.0);
  EXPECT_NEAR(i.turn_deg, 90.0, 0.5);  // north, then east: a right turn
  a.intent.active_waypoint = 2;
  i = intent_of(a);
  EXPECT_DOUBLE_EQ(i.turn_deg, 0.0) << "no turn at the last waypoint";
}

}  // namespace
}  // namespace atc::policy
