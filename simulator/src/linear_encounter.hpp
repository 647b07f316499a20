// Closed-form separation geometry of two aircraft in linear relative motion over one time span.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "atc/simulator/vector3.hpp"

namespace atc::simulator::detail {

/// Relative motion below this over a span (m) counts as none: the distance is then taken as
/// constant, which keeps the quadratic well conditioned (formation flight).
inline constexpr double kStillM = 1e-6;

/// An open interval (lo, hi) of time from the span's start, s; empty unless lo < hi.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};
inline constexpr Interval kNever{0.0, 0.0};
inline constexpr Interval kAlways{-std::numeric_limits<double>::infinity(),
                                  std::numeric_limits<double>::infinity()};

/// Aircraft a relative to aircraft b, linear in tau (s from the span's start): horizontal
/// position dp0 + dv tau (ECEF of the ground points, m and m/s), altitude dh0 + dw tau (m, m/s).
struct RelativeMotion {
  Vec3 dp0_m{};
  Vec3 dv_mps{};
  double dh0_m = 0.0;
  double dw_mps = 0.0;
};

inline bool is_still(const RelativeMotion& m, double span_s) noexcept {
  return dot(m.dv_mps, m.dv_mps) * span_s * span_s <= kStillM * kStillM;
}

/// Horizontal distance at tau, m.
inline double h_at(const RelativeMotion& m, double tau_s) noexcept {
  const Vec3 p = m.dp0_m + m.dv_mps * tau_s;
  return std::sqrt(dot(p, p));
}
/// Signed vertical distance (a above b) at tau, m.
inline double dh_at(const RelativeMotion& m, double tau_s) noexcept {
  return m.dh0_m + m.dw_mps * tau_s;
}

/// Where |dp(tau)| < h_m. The roots are taken about the unclamped time of closest approach,
/// tau* +- sqrt(h^2 - d*^2) / |dv| with d* evaluated as a vector, so tangency (d* = h) gives no
/// interval and near-tangency loses no digits.
inline Interval horizontal_within(const RelativeMotion& m, double h_m, double span_s) noexcept {
  if (!(h_m > 0.0)) return kNever;
  const double h2 = h_m * h_m;
  if (is_still(m, span_s)) return dot(m.dp0_m, m.dp0_m) < h2 ? kAlways : kNever;
  const double a = dot(m.dv_mps, m.dv_mps);
  const double tau_star = -dot(m.dp0_m, m.dv_mps) / a;
  const Vec3 p_star = m.dp0_m + m.dv_mps * tau_star;
  const double d2 = dot(p_star, p_star);
  if (!(d2 < h2)) return kNever;
  const double half = std::sqrt((h2 - d2) / a);
  return {tau_star - half, tau_star + half};
}

/// Where |dh(tau)| < v_m.
inline Interval vertical_within(const RelativeMotion& m, double v_m, double span_s) noexcept {
  if (!(v_m > 0.0)) return kNever;
  if (std::abs(m.dw_mps) * span_s <= kStillM) return std::abs(m.dh0_m) < v_m ? kAlways : kNever;
  const double t1 = (-v_m - m.dh0_m) / m.dw_mps;
  const double t2 = (v_m - m.dh0_m) / m.dw_mps;
  return {std::min(t1, t2), std::max(t1, t2)};
}

/// Whether the open interval meets the closed range [lo, hi] (lo <= hi; lo == hi is an instant).
inline bool meets(const Interval& i, double lo, double hi) noexcept {
  return i.lo < i.hi && i.lo < hi && i.hi > lo;
}

/// The time of minimum horizontal distance in [lo, hi]; lo when the distance is constant.
inline double tau_min_h(const RelativeMotion& m, double lo, double hi, double span_s) noexcept {
  if (is_still(m, span_s)) return lo;
  const double tau_star = -dot(m.dp0_m, m.dv_mps) / dot(m.dv_mps, m.dv_mps);
  return std::clamp(tau_star, lo, hi);
}

/// The minimum |dh| over [lo, hi], m.
inline double min_abs_dh(const RelativeMotion& m, double lo, double hi) noexcept {
  const double d_lo = dh_at(m, lo), d_hi = dh_at(m, hi);
  if ((d_lo <= 0.0) != (d_hi <= 0.0)) return 0.0;
  return std::min(std::abs(d_lo), std::abs(d_hi));
}

/// The separation figures of one span, restricted to [tau_lo, tau_hi].
struct SpanAnalysis {
  bool loss = false;       ///< some instant of the range is in loss
  double loss_lo_s = 0.0;  ///< the part in loss: from (infimum) ...
  double loss_hi_s = 0.0;  ///< ... to (supremum), s from the span's start
  double cpa_s = 0.0;      ///< earliest minimum of the horizontal distance in that part
  double cpa_h_m = 0.0;    ///< horizontal distance there, m
  double cpa_v_m = 0.0;    ///< vertical distance there, m
  bool v_within = false;   ///< some instant is vertically within the threshold
  double min_h_m = 0.0;    ///< minimum horizontal distance over those instants, m
  bool h_within = false;   ///< some instant is horizontally within the minimum
  double min_v_m = 0.0;    ///< minimum vertical distance over those instants, m
};

/// Analyses one span of linear relative motion (length span_s) over [tau_lo, tau_hi] against the
/// horizontal minimum h_m and the vertical threshold v_m.
inline SpanAnalysis analyze_span(const RelativeMotion& m, double h_m, double v_m, double span_s,
                                 double tau_lo, double tau_hi) noexcept {
  SpanAnalysis r;
  const Interval ih = horizontal_within(m, h_m, span_s);
  const Interval iv = vertical_within(m, v_m, span_s);
  if (meets(iv, tau_lo, tau_hi)) {
    const double lo = std::max(iv.lo, tau_lo), hi = std::min(iv.hi, tau_hi);
    r.v_within = true;
    r.min_h_m = h_at(m, tau_min_h(m, lo, hi, span_s));
  }
  if (meets(ih, tau_lo, tau_hi)) {
    const double lo = std::max(ih.lo, tau_lo), hi = std::min(ih.hi, tau_hi);
    r.h_within = true;
    r.min_v_m = min_abs_dh(m, lo, hi);
  }
  const Interval il{std::max(ih.lo, iv.lo), std::min(ih.hi, iv.hi)};
  if (meets(il, tau_lo, tau_hi)) {
    r.loss = true;
    r.loss_lo_s = std::max(il.lo, tau_lo);
    r.loss_hi_s = std::min(il.hi, tau_hi);
    r.cpa_s = tau_min_h(m, r.loss_lo_s, r.loss_hi_s, span_s);
    r.cpa_h_m = h_at(m, r.cpa_s);
    r.cpa_v_m = std::abs(dh_at(m, r.cpa_s));
  }
  return r;
}

/// Whether any instant of [tau_lo, tau_hi] is in loss (vertical test first: it is the cheaper).
inline bool span_in_loss(const RelativeMotion& m, double h_m, double v_m, double span_s,
                         double tau_lo, double tau_hi) noexcept {
  const Interval iv = vertical_within(m, v_m, span_s);
  if (!meets(iv, tau_lo, tau_hi)) return false;
  const Interval ih = horizontal_within(m, h_m, span_s);
  return meets({std::max(ih.lo, iv.lo), std::min(ih.hi, iv.hi)}, tau_lo, tau_hi);
}

/// An orthonormal pair of horizontal axes (x, y) of the plane perpendicular to the direction of
/// `centre` (ECEF). Projecting onto it never lengthens a distance, which makes it a conservative
/// frame for a 2-D spatial index of ECEF positions.
struct PlaneAxes {
  Vec3 x{0.0, 1.0, 0.0};
  Vec3 y{0.0, 0.0, 1.0};
};
inline PlaneAxes plane_axes(const Vec3& centre) noexcept {
  const double norm = std::sqrt(dot(centre, centre));
  const Vec3 up = norm > 1.0 ? centre * (1.0 / norm) : Vec3{1.0, 0.0, 0.0};
  Vec3 east = cross({0.0, 0.0, 1.0}, up);
  const double east_norm = std::sqrt(dot(east, east));
  east = east_norm > 1e-9 ? east * (1.0 / east_norm) : Vec3{0.0, 1.0, 0.0};
  return {east, cross(up, east)};
}

}  // namespace atc::simulator::detail
