// EPSG method 9809, as IOGP's Guidance Note 7-2 (2019), section 3.2.2.2, gives it.
#include "atc/surveillance/stereographic.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace atc::surveillance {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadPerDeg = kPi / 180.0;
constexpr int kMaxIterations = 20;
constexpr double kConverged = 1e-14;  ///< radians of latitude between iterations

// The conformal latitude factor w of geodetic latitude phi (the note's w before c).
double conformal_w(double phi, double e, double n) {
  const double s = std::sin(phi);
  const double sa = (1.0 + s) / (1.0 - s);
  const double sb = (1.0 - e * s) / (1.0 + e * s);
  return std::pow(sa * std::pow(sb, e), n);
}

}  // namespace

ObliqueStereographic::ObliqueStereographic(const PlaneOrigin& origin, const Ellipsoid& ellipsoid)
    : origin_(origin) {
  if (!(std::abs(origin.lat_deg) < 90.0) || !(std::abs(origin.lon_deg) <= 180.0) ||
      !(origin.scale > 0.0) || !(ellipsoid.semi_major_m > 0.0) ||
      !(ellipsoid.inverse_flattening > 1.0))
    throw std::invalid_argument("oblique stereographic: an origin or ellipsoid out of range");
  const double f = 1.0 / ellipsoid.inverse_flattening;
  e2_ = f * (2.0 - f);
  e_ = std::sqrt(e2_);
  const double phi0 = origin.lat_deg * kRadPerDeg;
  const double s0 = std::sin(phi0);
  const double c0 = std::cos(phi0);
  const double w = 1.0 - e2_ * s0 * s0;
  const double rho0 = ellipsoid.semi_major_m * (1.0 - e2_) / std::pow(w, 1.5);
  const double nu0 = ellipsoid.semi_major_m / std::sqrt(w);
  radius_ = std::sqrt(rho0 * nu0) * origin.scale;
  n_ = std::sqrt(1.0 + e2_ * std::pow(c0, 4) / (1.0 - e2_));
  const double w1 = conformal_w(phi0, e_, n_);
  const double sin_chi00 = (w1 - 1.0) / (w1 + 1.0);
  c_ = (n_ + s0) * (1.0 - sin_chi00) / ((n_ - s0) * (1.0 + sin_chi00));
  const double w2 = c_ * w1;
  chi0_ = std::asin((w2 - 1.0) / (w2 + 1.0));
  lambda0_ = origin.lon_deg * kRadPerDeg;
}

PlanePoint ObliqueStereographic::to_plane(double lat_deg, double lon_deg) const {
  const double phi = lat_deg * kRadPerDeg;
  const double dlambda = n_ * (lon_deg * kRadPerDeg - lambda0_);
  const double w = c_ * conformal_w(phi, e_, n_);
  const double chi = std::asin((w - 1.0) / (w + 1.0));
  const double b =
      1.0 + std::sin(chi) * std::sin(chi0_) + std::cos(chi) * std::cos(chi0_) * std::cos(dlambda);
  return {origin_.false_easting_m + 2.0 * radius_ * std::cos(chi) * std::sin(dlambda) / b,
          origin_.false_northing_m + 2.0 * radius_ *
                                         (std::sin(chi) * std::cos(chi0_) -
                                          std::cos(chi) * std::sin(chi0_) * std::cos(dlambda)) /
                                         b};
}

std::pair<double, double> ObliqueStereographic::to_geodetic(const PlanePoint& p) const {
  const double x = p.east_m - origin_.false_easting_m;
  const double y = p.north_m - origin_.false_northing_m;
  const double g = 2.0 * radius_ * std::tan(kPi / 4.0 - chi0_ / 2.0);
  const double h = 4.0 * radius_ * std::tan(chi0_) + g;
  const double i = std::atan(x / (h + y));
  const double j = std::atan(x / (g - y)) - i;
  const double chi = chi0_ + 2.0 * std::atan((y - x * std::tan(j / 2.0)) / (2.0 * radius_));
  const double dlambda = j + 2.0 * i;
  const double psi = 0.5 * std::log((1.0 + std::sin(chi)) / (c_ * (1.0 - std::sin(chi)))) / n_;
  double phi = 2.0 * std::atan(std::exp(psi)) - kPi / 2.0;
  for (int k = 0; k < kMaxIterations; ++k) {
    const double s = std::sin(phi);
    const double psi_i = std::log(std::tan(phi / 2.0 + kPi / 4.0) *
                                  std::pow((1.0 - e_ * s) / (1.0 + e_ * s), e_ / 2.0));
    const double next = phi - (psi_i - psi) * std::cos(phi) * (1.0 - e2_ * s * s) / (1.0 - e2_);
    const bool done = std::abs(next - phi) < kConverged;
    phi = next;
    if (done) break;
  }
  double lon_deg = (dlambda / n_ + lambda0_) / kRadPerDeg;
  if (lon_deg >= 180.0) lon_deg -= 360.0;
  if (lon_deg < -180.0) lon_deg += 360.0;
  return {phi / kRadPerDeg, lon_deg};
}

}  // namespace atc::surveillance
