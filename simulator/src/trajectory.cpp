// Construction of trajectory samples.
#include "atc/simulator/trajectory.hpp"

namespace atc::simulator {

TrajectorySample make_sample(double t_s, LatLon position, double alt_m, double gs_mps,
                             double track_deg, double vs_mps) {
  return {t_s, position, alt_m, to_ecef(position, 0.0), gs_mps, track_deg, vs_mps};
}

}  // namespace atc::simulator
