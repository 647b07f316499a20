// The point-mass total-energy model: state derivatives from the state and the controls.
#pragma once

#include "atc/simulator/guidance.hpp"
#include "atc/simulator/performance.hpp"

namespace atc::simulator {

/// Forces of the total-energy balance (T - D) V = m g0 dh/dt + m V dV/dt at one instant.
struct EnergyBalance {
  double thrust_n;  ///< net thrust the balance requires; below idle it stands for speed-brake drag
  double drag_n;
  double fuel_flow_kgps;
  double gamma_rad;
};

/// Thrust, drag and fuel flow for flying `controls` at this state.
EnergyBalance energy_balance(double alt_m, double tas_mps, double mass_kg, const Controls& controls,
                             const AircraftPerformance& perf);

/// d/dt of (lat_rad, lon_rad, h_m, tas_mps, heading_rad, mass_kg) on the WGS-84 ellipsoid, no wind.
struct StateRates {
  double lat_rad_s, lon_rad_s, h_mps, tas_mps2, heading_rad_s, mass_kgps;
};
StateRates point_mass_rates(double lat_rad, double alt_m, double tas_mps, double heading_rad,
                            double mass_kg, const Controls& controls,
                            const AircraftPerformance& perf);

}  // namespace atc::simulator
