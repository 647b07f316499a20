// The region a prediction sweeps, and the overlap of two.
#include "atc/service/swept_region.hpp"

#include <algorithm>
#include <cstddef>

namespace atc::service {

SweptRegion SweptRegion::of(const simulator::Trajectory& t, double t_from_s, double t_to_s,
                            double grow_h_m, double grow_v_m) {
  SweptRegion r;
  for (std::size_t k = 0; k < t.samples.size(); ++k) {
    const double ts = t.t0_s + t.dt_s * static_cast<double>(k);
    if (ts < t_from_s - t.dt_s || ts > t_to_s + t.dt_s) continue;
    const simulator::TrajectorySample& s = t.samples[k];
    if (r.empty) {
      r.min = r.max = s.surface;
      r.alt_min_m = r.alt_max_m = s.alt_m;
      r.empty = false;
      continue;
    }
    for (std::size_t i = 0; i < 3; ++i) {
      r.min[i] = std::min(r.min[i], s.surface[i]);
      r.max[i] = std::max(r.max[i], s.surface[i]);
    }
    r.alt_min_m = std::min(r.alt_min_m, s.alt_m);
    r.alt_max_m = std::max(r.alt_max_m, s.alt_m);
  }
  if (r.empty) return r;
  const double v = grow_v_m + t.alt_quantum_m;
  for (std::size_t i = 0; i < 3; ++i) {
    r.min[i] -= grow_h_m;
    r.max[i] += grow_h_m;
  }
  r.alt_min_m -= v;
  r.alt_max_m += v;
  return r;
}

bool SweptRegion::overlaps(const SweptRegion& o) const {
  if (empty || o.empty) return false;
  for (std::size_t k = 0; k < 3; ++k)
    if (max[k] < o.min[k] || o.max[k] < min[k]) return false;
  return alt_max_m >= o.alt_min_m && o.alt_max_m >= alt_min_m;
}

}  // namespace atc::service
