// WGS-84 geodesy: distances, bearings, destination points, cross-track, ECEF and a local ENU frame.
#pragma once

#include "atc/simulator/vector3.hpp"

namespace atc::simulator {

/// WGS-84 ellipsoid.
inline constexpr double kWgs84A = 6378137.0;                   ///< semi-major axis, m
inline constexpr double kWgs84F = 1.0 / 298.257223563;         ///< flattening
inline constexpr double kWgs84B = kWgs84A * (1.0 - kWgs84F);   ///< semi-minor axis, m
inline constexpr double kWgs84E2 = kWgs84F * (2.0 - kWgs84F);  ///< first eccentricity squared
/// Mean earth radius (IUGG R1), m: used by the spherical formulas (cross-track).
inline constexpr double kMeanEarthRadius = 6371008.8;

/// A geodetic position on the WGS-84 ellipsoid, degrees.
struct LatLon {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

/// Earth-centred, earth-fixed Cartesian coordinates, metres.
using Ecef = Vec3;
/// Local east-north-up coordinates, metres.
using Enu = Vec3;

/// Ellipsoidal (Vincenty inverse) distance between two points, metres; accurate to < 1 mm.
/// Falls back to the spherical distance scaled to the ellipsoid for nearly antipodal points.
double distance_m(LatLon from, LatLon to);
/// Initial true bearing of the geodesic from -> to, degrees in [0, 360).
double bearing_deg(LatLon from, LatLon to);
/// The point reached from `from` along the geodesic with initial bearing `bearing_deg`
/// after `distance_m` metres (Vincenty direct).
LatLon destination(LatLon from, double bearing_deg, double distance_m);
/// Signed cross-track distance of `p` from the great circle start -> end, metres, positive right
/// of the direction of travel (spherical, mean earth radius; error < 0.5 % of the distance).
double cross_track_m(LatLon start, LatLon end, LatLon p);
/// Along-track distance of the foot of `p` on the great circle start -> end from `start`, metres
/// (spherical), negative behind `start`.
double along_track_m(LatLon start, LatLon end, LatLon p);

/// The position as a unit vector of the sphere (x towards 0N 0E, z towards the north pole).
Vec3 unit_vector(LatLon p);
/// Inverse of unit_vector (the vector need not be normalised).
LatLon from_unit_vector(const Vec3& v);

/// Geodetic position and height above the ellipsoid to ECEF.
Ecef to_ecef(LatLon p, double h_m);

/// A local east-north-up tangent frame at an origin; to_enu/to_geodetic are exact inverses
/// (ECEF-based), the frame is flat so horizontal distances in it lose accuracy far from the origin.
class LocalFrame {
 public:
  explicit LocalFrame(LatLon origin, double origin_h_m = 0.0);
  Enu to_enu(LatLon p, double h_m) const;
  /// Inverse of to_enu: returns the position and writes the height above the ellipsoid.
  LatLon to_geodetic(const Enu& enu, double* h_m) const;
  LatLon origin() const { return origin_; }

 private:
  LatLon origin_;
  Ecef origin_ecef_;
  double sin_lat_, cos_lat_, sin_lon_, cos_lon_;
};

/// ECEF to geodetic (iterative, converges to < 1e-9 m at aircraft heights); writes h if given.
LatLon to_geodetic(const Ecef& ecef, double* h_m);

}  // namespace atc::simulator
