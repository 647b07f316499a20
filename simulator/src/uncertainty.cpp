// Surveillance and performance error as the ICD defines --noise and --perturb.
#include "atc/simulator/uncertainty.hpp"

#include <cmath>

#include "atc/simulator/units.hpp"

namespace atc::simulator {

PerformanceScaling draw_performance_perturbation(Rng& rng) {
  PerformanceScaling s;
  s.mass = uniform(rng, kFastestPerformance.mass, kSlowestPerformance.mass);
  s.climb_rate = uniform(rng, kSlowestPerformance.climb_rate, kFastestPerformance.climb_rate);
  s.descent_rate = uniform(rng, kSlowestPerformance.descent_rate, kFastestPerformance.descent_rate);
  s.speed = uniform(rng, kSlowestPerformance.speed, kFastestPerformance.speed);
  return s;
}

SurveilledState add_surveillance_error(const SurveilledState& truth, Rng& rng) {
  SurveilledState r = truth;
  const double east_m = normal(rng, 0.0, 40.0), north_m = normal(rng, 0.0, 40.0);
  r.position = destination(truth.position, rad_to_deg(std::atan2(east_m, north_m)),
                           std::hypot(east_m, north_m));
  r.alt_m = std::round(truth.alt_m / ft_to_m(25.0)) * ft_to_m(25.0);
  r.gs_mps = truth.gs_mps + normal(rng, 0.0, 1.0);
  r.track_deg = wrap_360(truth.track_deg + normal(rng, 0.0, 0.5));
  return r;
}

}  // namespace atc::simulator
