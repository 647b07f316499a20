// State-based conflict detection: straight lines in ECEF, closed form, time-sliced spatial index.
#include "atc/simulator/state_detection.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "atc/simulator/category.hpp"
#include "atc/simulator/spatial_index.hpp"
#include "atc/simulator/units.hpp"
#include "linear_encounter.hpp"

namespace atc::simulator {
namespace {

using detail::RelativeMotion;

/// One aircraft's straight line at t_from: ECEF position and velocity, altitude and rate.
struct Kinematics {
  Vec3 p_m{};
  Vec3 v_mps{};
  double alt_m = 0.0;
  double vs_mps = 0.0;
  double alt_quantum_m = 0.0;
  double track_deg = 0.0;
};

Kinematics kinematics(const StateVector& s, double t_from_s) noexcept {
  const double lat = deg_to_rad(s.position.lat_deg), lon = deg_to_rad(s.position.lon_deg);
  const double trk = deg_to_rad(s.track_deg);
  const double sin_lat = std::sin(lat), cos_lat = std::cos(lat);
  const double sin_lon = std::sin(lon), cos_lon = std::cos(lon);
  const Vec3 east{-sin_lon, cos_lon, 0.0};
  const Vec3 north{-sin_lat * cos_lon, -sin_lat * sin_lon, cos_lat};
  const double dt = t_from_s - s.t_s;
  Kinematics k;
  k.v_mps = east * (s.gs_mps * std::sin(trk)) + north * (s.gs_mps * std::cos(trk));
  k.p_m = to_ecef(s.position, 0.0) + k.v_mps * dt;
  k.alt_m = s.alt_m + s.vs_mps * dt;
  k.vs_mps = s.vs_mps;
  k.alt_quantum_m = s.alt_quantum_m;
  k.track_deg = s.track_deg;
  return k;
}

PairSeparation analyze(const Kinematics& a, const Kinematics& b, double t_from_s, double horizon_s,
                       const SeparationMinima& minima) noexcept {
  PairSeparation out;
  const double span_s = std::max(0.0, horizon_s);
  const RelativeMotion m{a.p_m - b.p_m, a.v_mps - b.v_mps, a.alt_m - b.alt_m, a.vs_mps - b.vs_mps};
  const detail::SpanAnalysis r = detail::analyze_span(
      m, minima.horizontal_m, vertical_threshold_m(minima, a.alt_quantum_m, b.alt_quantum_m),
      span_s, 0.0, span_s);
  if (r.v_within) out.min_h_m = r.min_h_m;
  if (r.h_within) out.min_v_m = r.min_v_m;
  if (!r.loss) return out;
  LossOfSeparation los;
  los.los_t_s = t_from_s + r.loss_lo_s;
  los.los_end_t_s = t_from_s + r.loss_hi_s;
  los.cpa_t_s = t_from_s + r.cpa_s;
  los.cpa_h_m = r.cpa_h_m;
  los.cpa_v_m = r.cpa_v_m;
  const Vec3 mid = (a.p_m + b.p_m + (a.v_mps + b.v_mps) * r.loss_lo_s) * 0.5;
  los.los_position = to_geodetic(mid, nullptr);
  los.los_alt_m = 0.5 * (a.alt_m + b.alt_m + (a.vs_mps + b.vs_mps) * r.loss_lo_s);
  los.category = categorize(a.track_deg, b.track_deg);
  out.loss = los;
  return out;
}

}  // namespace

PairSeparation analyze_state_pair(const StateVector& a, const StateVector& b, double t_from_s,
                                  double horizon_s, const SeparationMinima& minima) noexcept {
  return analyze(kinematics(a, t_from_s), kinematics(b, t_from_s), t_from_s, horizon_s, minima);
}

std::vector<PairConflict> detect_state_conflicts(std::span<const StateVector> states,
                                                 double t_from_s, double horizon_s,
                                                 const SeparationMinima& minima) {
  std::vector<PairConflict> out;
  const std::size_t n = states.size();
  if (n < 2) return out;
  std::vector<Kinematics> lines(n);
  Vec3 centre{};
  double max_speed_mps = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    lines[i] = kinematics(states[i], t_from_s);
    centre = centre + lines[i].p_m;
    max_speed_mps = std::max(max_speed_mps, std::sqrt(dot(lines[i].v_mps, lines[i].v_mps)));
  }
  const double span_s = std::max(0.0, horizon_s);
  // Slices in which the fastest aircraft moves about one horizontal minimum.
  const double sweep_s = minima.horizontal_m / std::max(max_speed_mps, 1.0);
  const auto n_slices = static_cast<std::size_t>(
      std::clamp(std::ceil(span_s / std::max(sweep_s, 1e-3)), 1.0, 1000.0));
  const double slice_s = span_s / static_cast<double>(n_slices);

  const detail::PlaneAxes axes = detail::plane_axes(centre);
  std::vector<SweptBox> boxes(n_slices * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Kinematics& k = lines[i];
    const double x0 = dot(axes.x, k.p_m), vx = dot(axes.x, k.v_mps);
    const double y0 = dot(axes.y, k.p_m), vy = dot(axes.y, k.v_mps);
    for (std::size_t s = 0; s < n_slices; ++s) {
      SweptBox& b = boxes[s * n + i];
      for (const double t :
           {slice_s * static_cast<double>(s), slice_s * static_cast<double>(s + 1)}) {
        b.include(x0 + vx * t, y0 + vy * t, k.alt_m + k.vs_mps * t);
      }
      b.inflate(0.5 * minima.horizontal_m, 0.5 * minima.vertical_m);
    }
  }

  for (const IndexPair& p : overlapping_pairs(boxes, n)) {
    const PairSeparation r = analyze(lines[p.a], lines[p.b], t_from_s, span_s, minima);
    if (r.loss) out.push_back({p.a, p.b, *r.loss, *r.min_h_m, *r.min_v_m});
  }
  return out;
}

}  // namespace atc::simulator
