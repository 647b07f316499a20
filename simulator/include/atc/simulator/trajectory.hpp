// A predicted (or recorded) 4-D trajectory: one aircraft's positions on a regular time grid.
#pragma once

#include <string>
#include <vector>

#include "atc/simulator/geodesy.hpp"

namespace atc::simulator {

/// One point of a trajectory. `surface` is the ECEF position of the point on the ellipsoid
/// directly below the aircraft (height 0): horizontal distances are chords between surface points
/// (differing from the geodesic by < 1 mm at 10 km), so detection works anywhere on earth.
struct TrajectorySample {
  double t_s = 0.0;        ///< data time relative to the prediction's epoch, s
  LatLon position;         ///< degrees
  double alt_m = 0.0;      ///< pressure altitude, m
  Ecef surface{};          ///< ECEF of `position` at height 0, m
  double gs_mps = 0.0;     ///< ground speed (no wind: TAS x cos(flight path angle)), m/s
  double track_deg = 0.0;  ///< true track, degrees [0, 360)
  double vs_mps = 0.0;     ///< vertical speed, m/s, + up
};

/// Samples of one aircraft at t0_s + k * dt_s, k = 0..n-1, with linear motion assumed between
/// samples (for surface position and altitude) when looking for the closest point between them.
struct Trajectory {
  std::string id;              ///< track id or call sign
  double alt_quantum_m = 0.0;  ///< reporting resolution of its altitudes (0 = exact)
  double t0_s = 0.0;
  double dt_s = 5.0;
  std::vector<TrajectorySample> samples;

  double t_end_s() const {
    return samples.empty() ? t0_s : t0_s + dt_s * static_cast<double>(samples.size() - 1);
  }
};

/// Builds a sample from a position, altitude and velocity (fills `surface`).
TrajectorySample make_sample(double t_s, LatLon position, double alt_m, double gs_mps,
                             double track_deg, double vs_mps);

}  // namespace atc::simulator
