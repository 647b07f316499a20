// Geodesy against known distances and round trips.
#include "atc/simulator/geodesy.hpp"

#include <gtest/gtest.h>

#include "atc/simulator/units.hpp"

namespace atc::simulator {
namespace {

TEST(Geodesy, VincentyKnownDistance) {
  // Flinders Peak to Buninyong (Vincenty 1975 / Geoscience Australia reference): 54,972.271 m,
  // initial azimuth 306°52'05.37".
  const LatLon flinders{-(37 + 57.0 / 60 + 3.72030 / 3600), 144 + 25.0 / 60 + 29.52440 / 3600};
  const LatLon buninyong{-(37 + 39.0 / 60 + 10.15610 / 3600), 143 + 55.0 / 60 + 35.38390 / 3600};
  EXPECT_NEAR(distance_m(flinders, buninyong), 54972.271, 0.001);
  EXPECT_NEAR(bearing_deg(flinders, buninyong), 306 + 52.0 / 60 + 5.37 / 3600, 1e-5);
}

TEST(Geodesy, OneDegreeOfLatitudeAtEquatorAndPole) {
  // Meridian arc lengths on WGS-84: 110,574.4 m for 0-1 degrees, 111,693.9 m for 89-90 degrees.
  EXPECT_NEAR(distance_m({0, 0}, {1, 0}), 110574.4, 0.1);
  EXPECT_NEAR(distance_m({89, 0}, {90, 0}), 111693.9, 0.1);
  // One degree of longitude on the equator: a * pi / 180.
  EXPECT_NEAR(distance_m({0, 0}, {0, 1}), kWgs84A * kDegToRad, 0.01);
}

TEST(Geodesy, DestinationInvertsDistanceAndBearing) {
  const LatLon start{31.2, 121.4};
  for (double brg : {0.0, 45.0, 137.0, 270.0, 359.0}) {
    const LatLon end = destination(start, brg, 123456.7);
    EXPECT_NEAR(distance_m(start, end), 123456.7, 1e-3) << brg;
    EXPECT_NEAR(wrap_180(bearing_deg(start, end) - brg), 0.0, 1e-7) << brg;
  }
}

TEST(Geodesy, CrossAndAlongTrack) {
  const LatLon a{30.0, 110.0};
  const LatLon b = destination(a, 90.0, 200000.0);
  const LatLon mid = destination(a, 90.0, 100000.0);
  const LatLon right = destination(mid, 180.0, 5000.0);  // south of an eastbound track: right
  EXPECT_NEAR(cross_track_m(a, b, right), 5000.0, 25.0);
  EXPECT_NEAR(along_track_m(a, b, right), 100000.0, 500.0);
  const LatLon behind = destination(a, 270.0, 10000.0);
  EXPECT_LT(along_track_m(a, b, behind), -9000.0);
}

TEST(Geodesy, LocalFrameRoundTrip) {
  const LocalFrame frame({30.0, 114.0});
  const LatLon p{30.5, 114.7};
  double h = 0.0;
  const Enu enu = frame.to_enu(p, 9000.0);
  const LatLon back = frame.to_geodetic(enu, &h);
  EXPECT_NEAR(back.lat_deg, p.lat_deg, 1e-9);
  EXPECT_NEAR(back.lon_deg, p.lon_deg, 1e-9);
  EXPECT_NEAR(h, 9000.0, 1e-6);
  EXPECT_GT(enu[0], 60000.0);  // east
  EXPECT_GT(enu[1], 50000.0);  // north
}

}  // namespace
}  // namespace atc::simulator
