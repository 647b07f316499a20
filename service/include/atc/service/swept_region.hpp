// The region a prediction sweeps over a time window, grown by a margin: the coarse test of
// whether two aircraft may come within the minima (the conflict monitor's spatial hash, a
// search's neighbours).
#pragma once

#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/trajectory.hpp"

namespace atc::service {

/// An ECEF box of surface points (m) and an altitude range (m).
struct SweptRegion {
  simulator::Ecef min{}, max{};
  double alt_min_m = 0.0, alt_max_m = 0.0;
  bool empty = true;

  /// The samples of `t` over [t_from_s, t_to_s] (and the two bracketing it: motion between
  /// samples is linear), grown by `grow_h_m` on every side of the box and `grow_v_m` (plus the
  /// trajectory's altitude quantum) below and above. Empty if no sample is in the window.
  static SweptRegion of(const simulator::Trajectory& t, double t_from_s, double t_to_s,
                        double grow_h_m, double grow_v_m);
  bool overlaps(const SweptRegion& o) const;
};

}  // namespace atc::service
