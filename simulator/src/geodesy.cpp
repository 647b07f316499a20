// WGS-84 geodesy: Vincenty inverse/direct, spherical cross-track, ECEF and ENU conversions.
#include "atc/simulator/geodesy.hpp"

#include <algorithm>
#include <cmath>

#include "atc/simulator/units.hpp"

namespace atc::simulator {
namespace {

struct Inverse {
  double distance_m;
  double bearing_rad;
  bool converged;
};

double haversine_rad(LatLon a, LatLon b) {
  const double lat1 = deg_to_rad(a.lat_deg), lat2 = deg_to_rad(b.lat_deg);
  const double dlat = lat2 - lat1, dlon = deg_to_rad(b.lon_deg - a.lon_deg);
  const double h = std::sin(dlat / 2) * std::sin(dlat / 2) +
                   std::cos(lat1) * std::cos(lat2) * std::sin(dlon / 2) * std::sin(dlon / 2);
  return 2.0 * std::asin(std::min(1.0, std::sqrt(h)));
}

double spherical_bearing_rad(LatLon a, LatLon b) {
  const double lat1 = deg_to_rad(a.lat_deg), lat2 = deg_to_rad(b.lat_deg);
  const double dlon = deg_to_rad(b.lon_deg - a.lon_deg);
  return std::atan2(
      std::sin(dlon) * std::cos(lat2),
      std::cos(lat1) * std::sin(lat2) - std::sin(lat1) * std::cos(lat2) * std::cos(dlon));
}

Inverse vincenty_inverse(LatLon p1, LatLon p2) {
  const double f = kWgs84F, a = kWgs84A, b = kWgs84B;
  const double u1 = std::atan((1 - f) * std::tan(deg_to_rad(p1.lat_deg)));
  const double u2 = std::atan((1 - f) * std::tan(deg_to_rad(p2.lat_deg)));
  const double l = deg_to_rad(wrap_180(p2.lon_deg - p1.lon_deg));
  const double sin_u1 = std::sin(u1), cos_u1 = std::cos(u1);
  const double sin_u2 = std::sin(u2), cos_u2 = std::cos(u2);
  double lambda = l;
  double sin_sigma = 0, cos_sigma = 1, sigma = 0, cos2_alpha = 1, cos_2sigma_m = 0;
  double sin_lambda = 0, cos_lambda = 1;
  bool converged = false;
  for (int i = 0; i < 200; ++i) {
    sin_lambda = std::sin(lambda);
    cos_lambda = std::cos(lambda);
    const double t1 = cos_u2 * sin_lambda;
    const double t2 = cos_u1 * sin_u2 - sin_u1 * cos_u2 * cos_lambda;
    sin_sigma = std::sqrt(t1 * t1 + t2 * t2);
    if (sin_sigma == 0.0) return {0.0, 0.0, true};  // coincident points
    cos_sigma = sin_u1 * sin_u2 + cos_u1 * cos_u2 * cos_lambda;
    sigma = std::atan2(sin_sigma, cos_sigma);
    const double sin_alpha = cos_u1 * cos_u2 * sin_lambda / sin_sigma;
    cos2_alpha = 1 - sin_alpha * sin_alpha;
    cos_2sigma_m = cos2_alpha != 0.0 ? cos_sigma - 2 * sin_u1 * sin_u2 / cos2_alpha : 0.0;
    const double c = f / 16 * cos2_alpha * (4 + f * (4 - 3 * cos2_alpha));
    const double previous = lambda;
    lambda = l + (1 - c) * f * sin_alpha *
                     (sigma +
                      c * sin_sigma *
                          (cos_2sigma_m + c * cos_sigma * (-1 + 2 * cos_2sigma_m * cos_2sigma_m)));
    if (std::abs(lambda - previous) < 1e-12) {
      converged = true;
      break;
    }
  }
  const double u_sq = cos2_alpha * (a * a - b * b) / (b * b);
  const double big_a = 1 + u_sq / 16384 * (4096 + u_sq * (-768 + u_sq * (320 - 175 * u_sq)));
  const double big_b = u_sq / 1024 * (256 + u_sq * (-128 + u_sq * (74 - 47 * u_sq)));
  const double delta_sigma =
      big_b * sin_sigma *
      (cos_2sigma_m + big_b / 4 *
                          (cos_sigma * (-1 + 2 * cos_2sigma_m * cos_2sigma_m) -
                           big_b / 6 * cos_2sigma_m * (-3 + 4 * sin_sigma * sin_sigma) *
                               (-3 + 4 * cos_2sigma_m * cos_2sigma_m)));
  const double s = b * big_a * (sigma - delta_sigma);
  const double alpha1 =
      std::atan2(cos_u2 * sin_lambda, cos_u1 * sin_u2 - sin_u1 * cos_u2 * cos_lambda);
  return {s, alpha1, converged};
}

}  // namespace

double distance_m(LatLon from, LatLon to) {
  const Inverse inv = vincenty_inverse(from, to);
  if (inv.converged) return inv.distance_m;
  return haversine_rad(from, to) * kMeanEarthRadius;
}

double bearing_deg(LatLon from, LatLon to) {
  const Inverse inv = vincenty_inverse(from, to);
  const double rad = inv.converged ? inv.bearing_rad : spherical_bearing_rad(from, to);
  return wrap_360(rad_to_deg(rad));
}

LatLon destination(LatLon from, double bearing, double distance) {
  const double f = kWgs84F, a = kWgs84A, b = kWgs84B;
  const double alpha1 = deg_to_rad(bearing);
  const double sin_alpha1 = std::sin(alpha1), cos_alpha1 = std::cos(alpha1);
  const double tan_u1 = (1 - f) * std::tan(deg_to_rad(from.lat_deg));
  const double cos_u1 = 1 / std::sqrt(1 + tan_u1 * tan_u1), sin_u1 = tan_u1 * cos_u1;
  const double sigma1 = std::atan2(tan_u1, cos_alpha1);
  const double sin_alpha = cos_u1 * sin_alpha1;
  const double cos2_alpha = 1 - sin_alpha * sin_alpha;
  const double u_sq = cos2_alpha * (a * a - b * b) / (b * b);
  const double big_a = 1 + u_sq / 16384 * (4096 + u_sq * (-768 + u_sq * (320 - 175 * u_sq)));
  const double big_b = u_sq / 1024 * (256 + u_sq * (-128 + u_sq * (74 - 47 * u_sq)));
  double sigma = distance / (b * big_a);
  double sin_sigma = 0, cos_sigma = 1, cos_2sigma_m = 0;
  for (int i = 0; i < 200; ++i) {
    cos_2sigma_m = std::cos(2 * sigma1 + sigma);
    sin_sigma = std::sin(sigma);
    cos_sigma = std::cos(sigma);
    const double delta_sigma =
        big_b * sin_sigma *
        (cos_2sigma_m + big_b / 4 *
                            (cos_sigma * (-1 + 2 * cos_2sigma_m * cos_2sigma_m) -
                             big_b / 6 * cos_2sigma_m * (-3 + 4 * sin_sigma * sin_sigma) *
                                 (-3 + 4 * cos_2sigma_m * cos_2sigma_m)));
    const double previous = sigma;
    sigma = distance / (b * big_a) + delta_sigma;
    if (std::abs(sigma - previous) < 1e-12) break;
  }
  sin_sigma = std::sin(sigma);
  cos_sigma = std::cos(sigma);
  cos_2sigma_m = std::cos(2 * sigma1 + sigma);
  const double x = sin_u1 * sin_sigma - cos_u1 * cos_sigma * cos_alpha1;
  const double lat2 = std::atan2(sin_u1 * cos_sigma + cos_u1 * sin_sigma * cos_alpha1,
                                 (1 - f) * std::sqrt(sin_alpha * sin_alpha + x * x));
  const double lambda =
      std::atan2(sin_sigma * sin_alpha1, cos_u1 * cos_sigma - sin_u1 * sin_sigma * cos_alpha1);
  const double c = f / 16 * cos2_alpha * (4 + f * (4 - 3 * cos2_alpha));
  const double l =
      lambda -
      (1 - c) * f * sin_alpha *
          (sigma +
           c * sin_sigma * (cos_2sigma_m + c * cos_sigma * (-1 + 2 * cos_2sigma_m * cos_2sigma_m)));
  return {rad_to_deg(lat2), wrap_180(from.lon_deg + rad_to_deg(l))};
}

double cross_track_m(LatLon start, LatLon end, LatLon p) {
  const double d13 = haversine_rad(start, p);
  const double theta13 = spherical_bearing_rad(start, p);
  const double theta12 = spherical_bearing_rad(start, end);
  return std::asin(std::sin(d13) * std::sin(theta13 - theta12)) * kMeanEarthRadius;
}

double along_track_m(LatLon start, LatLon end, LatLon p) {
  const double d13 = haversine_rad(start, p);
  const double theta13 = spherical_bearing_rad(start, p);
  const double theta12 = spherical_bearing_rad(start, end);
  const double dxt = std::asin(std::sin(d13) * std::sin(theta13 - theta12));
  const double cos_dxt = std::cos(dxt);
  const double dat =
      std::acos(std::clamp(std::cos(d13) / (cos_dxt == 0.0 ? 1.0 : cos_dxt), -1.0, 1.0));
  return (std::cos(theta13 - theta12) < 0.0 ? -dat : dat) * kMeanEarthRadius;
}

Vec3 unit_vector(LatLon p) {
  const double lat = deg_to_rad(p.lat_deg), lon = deg_to_rad(p.lon_deg);
  return {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
}

LatLon from_unit_vector(const Vec3& v) {
  return {rad_to_deg(std::atan2(v[2], std::hypot(v[0], v[1]))), rad_to_deg(std::atan2(v[1], v[0]))};
}

Ecef to_ecef(LatLon p, double h_m) {
  const double lat = deg_to_rad(p.lat_deg), lon = deg_to_rad(p.lon_deg);
  const double sin_lat = std::sin(lat), cos_lat = std::cos(lat);
  const double n = kWgs84A / std::sqrt(1 - kWgs84E2 * sin_lat * sin_lat);
  return {(n + h_m) * cos_lat * std::cos(lon), (n + h_m) * cos_lat * std::sin(lon),
          (n * (1 - kWgs84E2) + h_m) * sin_lat};
}

LatLon to_geodetic(const Ecef& e, double* h_m) {
  const double lon = std::atan2(e[1], e[0]);
  const double p = std::hypot(e[0], e[1]);
  double lat = std::atan2(e[2], p * (1 - kWgs84E2));
  double h = 0.0;
  for (int i = 0; i < 10; ++i) {
    const double sin_lat = std::sin(lat);
    const double n = kWgs84A / std::sqrt(1 - kWgs84E2 * sin_lat * sin_lat);
    h = p / std::cos(lat) - n;
    const double next = std::atan2(e[2], p * (1 - kWgs84E2 * n / (n + h)));
    if (std::abs(next - lat) < 1e-14) {
      lat = next;
      break;
    }
    lat = next;
  }
  if (h_m != nullptr) *h_m = h;
  return {rad_to_deg(lat), rad_to_deg(lon)};
}

LocalFrame::LocalFrame(LatLon origin, double origin_h_m)
    : origin_(origin),
      origin_ecef_(to_ecef(origin, origin_h_m)),
      sin_lat_(std::sin(deg_to_rad(origin.lat_deg))),
      cos_lat_(std::cos(deg_to_rad(origin.lat_deg))),
      sin_lon_(std::sin(deg_to_rad(origin.lon_deg))),
      cos_lon_(std::cos(deg_to_rad(origin.lon_deg))) {}

Enu LocalFrame::to_enu(LatLon p, double h_m) const {
  const Ecef e = to_ecef(p, h_m);
  const double dx = e[0] - origin_ecef_[0], dy = e[1] - origin_ecef_[1],
               dz = e[2] - origin_ecef_[2];
  return {-sin_lon_ * dx + cos_lon_ * dy,
          -sin_lat_ * cos_lon_ * dx - sin_lat_ * sin_lon_ * dy + cos_lat_ * dz,
          cos_lat_ * cos_lon_ * dx + cos_lat_ * sin_lon_ * dy + sin_lat_ * dz};
}

LatLon LocalFrame::to_geodetic(const Enu& enu, double* h_m) const {
  const double e = enu[0], n = enu[1], u = enu[2];
  const Ecef ecef{
      origin_ecef_[0] - sin_lon_ * e - sin_lat_ * cos_lon_ * n + cos_lat_ * cos_lon_ * u,
      origin_ecef_[1] + cos_lon_ * e - sin_lat_ * sin_lon_ * n + cos_lat_ * sin_lon_ * u,
      origin_ecef_[2] + cos_lat_ * n + sin_lat_ * u};
  return atc::simulator::to_geodetic(ecef, h_m);
}

}  // namespace atc::simulator
