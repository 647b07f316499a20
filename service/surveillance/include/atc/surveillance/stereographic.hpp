// The oblique stereographic projection (EPSG method 9809: the ellipsoid onto Gauss's conformal
// sphere, then the sphere onto the plane tangent at the origin) and its inverse. An SDPS gives
// its system tracks' Cartesian positions (I062/100) on such a plane about its system reference
// point; the inverse reads them back to WGS-84.
#pragma once

#include <utility>

namespace atc::surveillance {

/// An ellipsoid: semi-major axis (m) and inverse flattening.
struct Ellipsoid {
  double semi_major_m = 0.0;
  double inverse_flattening = 0.0;
};
inline constexpr Ellipsoid kWgs84{6378137.0, 298.257223563};

/// A projection's origin (degrees, on the ellipsoid), scale there, and false easting and northing.
struct PlaneOrigin {
  double lat_deg = 0.0, lon_deg = 0.0;
  double scale = 1.0;
  double false_easting_m = 0.0, false_northing_m = 0.0;
};

/// Easting and northing (m) on a plane.
struct PlanePoint {
  double east_m = 0.0, north_m = 0.0;
};

class ObliqueStereographic {
 public:
  /// The origin's latitude must be within (-90, 90) degrees.
  explicit ObliqueStereographic(const PlaneOrigin& origin, const Ellipsoid& ellipsoid = kWgs84);

  /// The point (degrees) on the plane.
  PlanePoint to_plane(double lat_deg, double lon_deg) const;
  /// The point of the plane as (latitude, longitude) in degrees, longitude in [-180, 180).
  std::pair<double, double> to_geodetic(const PlanePoint& p) const;

 private:
  PlaneOrigin origin_;
  double e_ = 0.0;        ///< eccentricity
  double e2_ = 0.0;       ///< its square
  double radius_ = 0.0;   ///< of the conformal sphere, times the scale (R k0)
  double n_ = 0.0;        ///< the sphere's longitude factor
  double c_ = 0.0;        ///< the sphere's latitude constant
  double chi0_ = 0.0;     ///< the origin's conformal latitude (radians)
  double lambda0_ = 0.0;  ///< the origin's longitude (radians)
};

}  // namespace atc::surveillance
