// The point-mass total-energy model (shared/data/README_aircraft.md) as state derivatives.
#include "atc/simulator/point_mass_model.hpp"

#include <algorithm>
#include <cmath>

#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/units.hpp"

namespace atc::simulator {

EnergyBalance energy_balance(double alt_m, double tas_mps, double mass_kg, const Controls& controls,
                             const AircraftPerformance& perf) {
  const double gamma = std::asin(std::clamp(controls.vs_mps / tas_mps, -1.0, 1.0));
  const double drag = perf.drag_n(tas_mps, alt_m, mass_kg, gamma, controls.bank_rad);
  // (T - D) V = m g0 dh/dt + m V dV/dt, with dh/dt = V sin(gamma).
  const double thrust = drag + mass_kg * kG0 * std::sin(gamma) + mass_kg * controls.accel_mps2;
  return {thrust, drag, perf.fuel_flow_kgps(std::max(0.0, thrust)), gamma};
}

StateRates point_mass_rates(double lat_rad, double alt_m, double tas_mps, double heading_rad,
                            double mass_kg, const Controls& controls,
                            const AircraftPerformance& perf) {
  const EnergyBalance e = energy_balance(alt_m, tas_mps, mass_kg, controls, perf);
  const double sin_lat = std::sin(lat_rad), cos_lat = std::cos(lat_rad);
  const double w = std::sqrt(1.0 - kWgs84E2 * sin_lat * sin_lat);
  const double meridian_radius = kWgs84A * (1.0 - kWgs84E2) / (w * w * w);
  const double normal_radius = kWgs84A / w;
  const double ground_speed = tas_mps * std::cos(e.gamma_rad);
  return {ground_speed * std::cos(heading_rad) / (meridian_radius + alt_m),
          ground_speed * std::sin(heading_rad) / ((normal_radius + alt_m) * cos_lat),
          tas_mps * std::sin(e.gamma_rad), controls.accel_mps2,
          // Turn rate plus the transport rate that keeps wings-level flight on a great circle.
          kG0 * std::tan(controls.bank_rad) / tas_mps +
              ground_speed * std::sin(heading_rad) * sin_lat / ((normal_radius + alt_m) * cos_lat),
          -e.fuel_flow_kgps};
}

}  // namespace atc::simulator
