// Aircraft performance table: the figures of each type the total-energy model flies with.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "atc/simulator/isa.hpp"

namespace atc::simulator {

/// One type's figures (SI). Rates are magnitudes (WRAP means); masses in kg; thrust in N.
struct AircraftPerformance {
  std::string icao_type;
  double mtow_kg, oew_kg, typical_mass_kg;
  double wing_area_m2, cd0, k;  ///< clean drag polar CD = cd0 + k CL^2
  int engine_count;
  double max_thrust_per_engine_n;                        ///< sea-level static, per engine
  double thrust_climb_ratio_sl, thrust_lapse_exp_sigma;  ///< T_climb = n T_SLS c sigma^x
  double cruise_mach, ceiling_m;
  double climb_cas_mps, climb_mach, climb_rate_cas_mps, climb_rate_mach_mps;
  double descent_mach, descent_cas_mps, descent_rate_mach_mps, descent_rate_cas_mps;
  double v_min_cas_mps, v_mo_cas_mps, m_mo;
  double ff_c1, ff_c2, ff_c3, ff_scale;  ///< OpenAP fuel-flow curve
  /// Factor on the maximum climb thrust so that the model climbs at the WRAP constant-Mach mean at
  /// FL330 (typical mass, climb Mach, ISA); 1 where the open figures already allow it.
  double climb_thrust_calibration = 1.0;

  /// Maximum climb thrust at pressure altitude h, all engines, calibrated, N.
  double max_climb_thrust_n(double h_m) const { return max_climb_thrust_n(isa(h_m)); }
  double max_climb_thrust_n(const Atmosphere& atm) const;
  /// Fuel flow for total thrust T at this type's engines (OpenAP curve), kg/s.
  double fuel_flow_kgps(double thrust_n) const;
  /// Clean drag at TAS V, altitude h, mass m, flight path angle gamma, bank phi, N.
  double drag_n(double tas_mps, double h_m, double mass_kg, double gamma_rad,
                double bank_rad) const {
    return drag_n(tas_mps, isa(h_m), mass_kg, gamma_rad, bank_rad);
  }
  double drag_n(double tas_mps, const Atmosphere& atm, double mass_kg, double gamma_rad,
                double bank_rad) const;
};

/// The performance table with its fallback type for unknown or empty designators.
class PerformanceTable {
 public:
  /// Parses a CSV in the format of simulator/data/aircraft_performance.csv; throws
  /// std::runtime_error naming the source, line and column on a malformed row.
  static PerformanceTable parse(std::string_view csv, std::string_view source_name);
  /// The table compiled into the library (simulator/data/aircraft_performance.csv).
  static const PerformanceTable& builtin();

  /// The type, or nullptr when it is not in the table.
  const AircraftPerformance* find(std::string_view icao_type) const;
  /// The type, or the fallback type (A320, the commonest airliner of the region) when unknown.
  const AircraftPerformance& find_or_fallback(std::string_view icao_type) const;
  const AircraftPerformance& fallback() const;
  bool contains(std::string_view icao_type) const { return find(icao_type) != nullptr; }
  const std::vector<AircraftPerformance>& types() const { return types_; }
  /// Index of a type in the table (for encoders), or types().size() when unknown.
  std::size_t index_of(std::string_view icao_type) const;

  static constexpr std::string_view kFallbackType = "A320";

 private:
  std::vector<AircraftPerformance> types_;
  std::size_t fallback_index_ = 0;
};

}  // namespace atc::simulator
