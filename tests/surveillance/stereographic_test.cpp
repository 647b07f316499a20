// The oblique stereographic projection (EPSG 9809): IOGP's worked example both ways, round trips
// over a control area on WGS-84, scale 1 at the origin, and a real SDPS's plane: the jASTERIX
// CAT062 record gives one track both ways (I062/105 and I062/100), and the reference point that
// maps one onto the other is 47 deg 30' N, 14 deg 00' E to a metre.
#include "atc/surveillance/stereographic.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace atc::surveillance {
namespace {

// IOGP Guidance Note 7-2, the example of method 9809: Amersfoort / RD New (Bessel 1841).
TEST(ObliqueStereographic, ItGivesIogpsWorkedExampleBothWays) {
  const Ellipsoid bessel{6377397.155, 299.15281};
  const PlaneOrigin rd{52.0 + 9.0 / 60.0 + 22.178 / 3600.0, 5.0 + 23.0 / 60.0 + 15.5 / 3600.0,
                       0.9999079, 155'000.0, 463'000.0};
  const ObliqueStereographic plane(rd, bessel);
  const PlanePoint p = plane.to_plane(53.0, 6.0);
  EXPECT_NEAR(p.east_m, 196'105.283, 0.001);
  EXPECT_NEAR(p.north_m, 557'057.739, 0.001);
  const auto [lat, lon] = plane.to_geodetic({196'105.283, 557'057.739});
  EXPECT_NEAR(lat, 53.0, 1e-8);  // about a millimetre
  EXPECT_NEAR(lon, 6.0, 1e-8);
}

TEST(ObliqueStereographic, PointsOfAControlAreaComeBackWhereTheyWere) {
  const ObliqueStereographic plane({45.5, 16.0});
  const PlanePoint origin = plane.to_plane(45.5, 16.0);
  EXPECT_NEAR(origin.east_m, 0.0, 1e-6);
  EXPECT_NEAR(origin.north_m, 0.0, 1e-6);
  // Scale 1 at the origin: 1 km north is 1 km of meridian arc (the radius of curvature there).
  constexpr double kE2 = 0.00669437999014;  // WGS-84's eccentricity squared
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;
  const double meridian_m =
      6378137.0 * (1.0 - kE2) / std::pow(1.0 - kE2 * std::pow(std::sin(45.5 * kRadPerDeg), 2), 1.5);
  const auto [lat_n, lon_n] = plane.to_geodetic({0.0, 1000.0});
  EXPECT_NEAR((lat_n - 45.5) * kRadPerDeg * meridian_m, 1000.0, 0.01);
  EXPECT_NEAR(lon_n, 16.0, 1e-12);
  for (double dlat = -4.5; dlat <= 4.5; dlat += 1.5)
    for (double dlon = -6.0; dlon <= 6.0; dlon += 2.0) {
      const PlanePoint p = plane.to_plane(45.5 + dlat, 16.0 + dlon);
      const auto [lat, lon] = plane.to_geodetic(p);
      EXPECT_NEAR(lat, 45.5 + dlat, 1e-10) << dlat << " " << dlon;
      EXPECT_NEAR(lon, 16.0 + dlon, 1e-10) << dlat << " " << dlon;
    }
}

TEST(ObliqueStereographic, AnSdpsPlaneOfRealDataIsThisProjection) {
  // jASTERIX's CAT062 1.12 record (asterix_record_test reads it): I062/105 45.465223789 N,
  // 17.332499027 E; I062/100 X 260,661 m, Y -220,711.5 m (LSB 0.5 m).
  const ObliqueStereographic plane({47.5, 14.0});
  const auto [lat, lon] = plane.to_geodetic({260'661.0, -220'711.5});
  EXPECT_NEAR(lat, 45.46522378921508789063, 1e-5);  // 1e-5 degrees: about a metre
  EXPECT_NEAR(lon, 17.33249902725219726563, 1e-5);
  const PlanePoint p = plane.to_plane(45.46522378921508789063, 17.33249902725219726563);
  EXPECT_NEAR(p.east_m, 260'661.0, 1.0);
  EXPECT_NEAR(p.north_m, -220'711.5, 1.0);
}

TEST(ObliqueStereographic, AnOriginAtAPoleOrNotANumberIsRefused) {
  EXPECT_THROW(ObliqueStereographic({90.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(ObliqueStereographic({std::nan(""), 0.0}), std::invalid_argument);
  EXPECT_THROW(ObliqueStereographic({45.0, 0.0, 0.0}), std::invalid_argument) << "scale 0";
}

}  // namespace
}  // namespace atc::surveillance
