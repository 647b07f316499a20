// Unit conversions and physical constants: the one place where non-SI units appear.
#pragma once

#include <numbers>

namespace atc::simulator {

inline constexpr double kFeetToMetres = 0.3048;
inline constexpr double kKnotsToMps = 1852.0 / 3600.0;  ///< 0.514444 m/s per knot
inline constexpr double kNauticalMileToMetres = 1852.0;
inline constexpr double kFeetPerMinuteToMps = kFeetToMetres / 60.0;
inline constexpr double kG0 = 9.80665;  ///< standard gravity, m/s^2
inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;

constexpr double ft_to_m(double ft) { return ft * kFeetToMetres; }
constexpr double m_to_ft(double m) { return m / kFeetToMetres; }
constexpr double kt_to_mps(double kt) { return kt * kKnotsToMps; }
constexpr double mps_to_kt(double mps) { return mps / kKnotsToMps; }
constexpr double nm_to_m(double nm) { return nm * kNauticalMileToMetres; }
constexpr double m_to_nm(double m) { return m / kNauticalMileToMetres; }
constexpr double fpm_to_mps(double fpm) { return fpm * kFeetPerMinuteToMps; }
constexpr double deg_to_rad(double deg) { return deg * kDegToRad; }
constexpr double rad_to_deg(double rad) { return rad * kRadToDeg; }
/// Flight level (hundreds of feet) to pressure altitude in metres.
constexpr double fl_to_m(double fl) { return ft_to_m(fl * 100.0); }

/// Wraps an angle in degrees to [0, 360).
double wrap_360(double deg);
/// Wraps an angle in degrees to (-180, 180].
double wrap_180(double deg);
/// Wraps an angle in radians to (-pi, pi].
double wrap_pi(double rad);

}  // namespace atc::simulator
