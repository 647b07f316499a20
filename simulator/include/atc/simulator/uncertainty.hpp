// The ICD's uncertainty options: surveillance error (--noise) and performance error (--perturb).
#pragma once

#include "atc/simulator/flight_intent.hpp"
#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/random.hpp"

namespace atc::simulator {

/// --perturb: the flown aircraft's error against the predictor's model, drawn uniformly: mass
/// +-10 %, climb and descent rates +-20 %, speed +-2 %.
PerformanceScaling draw_performance_perturbation(Rng& rng);

/// The bounds of that error: the slowest aircraft it allows (mass +10 %, rates -20 %, speed
/// -2 %) and the fastest (mass -10 %, rates +20 %, speed +2 %).
inline constexpr PerformanceScaling kSlowestPerformance{1.1, 0.8, 0.8, 0.98};
inline constexpr PerformanceScaling kFastestPerformance{0.9, 1.2, 1.2, 1.02};

/// What surveillance reports of an aircraft.
struct SurveilledState {
  LatLon position;
  double alt_m = 0.0;
  double gs_mps = 0.0;
  double track_deg = 0.0;
};

/// --noise: ADS-B-like error added to a true report: position sigma 40 m (east and north
/// independently), altitude rounded to 25 ft steps, ground speed sigma 1 m/s, track sigma 0.5 deg.
SurveilledState add_surveillance_error(const SurveilledState& truth, Rng& rng);

}  // namespace atc::simulator
