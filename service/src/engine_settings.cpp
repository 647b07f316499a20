// The engine's settings from a resolved configuration.
#include "atc/service/engine_settings.hpp"

#include "atc/service/aircraft_type_table.hpp"

namespace atc::service {

EngineSettings EngineSettings::from(const AdvisorConfig& c) {
  EngineSettings s;
  s.picture.max_ahead_s = c.max_ahead_s;
  s.picture.max_wall_ahead_s = c.max_wall_ahead_s;
  s.picture.track_timeout_s = c.track_timeout_s;
  s.picture.vertical_rate_dead_band_mps = c.vertical_rate_dead_band_mps;
  s.picture.filter_max_gap_s = c.filter_max_gap_s;
  s.picture.fallback_type = c.fallback_type;
  s.picture.fallback_ceiling_m = c.fallback_ceiling_m;
  if (!c.types_path.empty()) s.picture.types_by_address = read_aircraft_type_table(c.types_path);
  s.monitor.detect_horizon_s = c.detect_horizon_s;
  s.monitor.minima = c.minima();
  s.advice.k = static_cast<std::size_t>(c.k);
  s.advice.top_verified = static_cast<std::size_t>(c.top_verified);
  s.advice.urgent_below_s = c.urgent_below_s;
  s.advice.search_checks_per_s = c.search_checks_per_s;
  s.advice.act_delay_s = c.act_delay_s;
  s.advice.level_system = c.level_system;
  s.advice.band = {c.level_band_min_m, c.level_band_max_m};
  s.advice.minima = {c.separation_h_m + c.separation_buffer_h_m, c.separation_v_m,
                     c.separation_tolerance_m};
  s.advice.detection_minima = s.monitor.minima;
  s.predict_horizon_s = c.predict_horizon_s;
  s.advise_before_s = c.advise_before_s;
  s.settle_s = c.settle_s;
  s.end_hold_s = c.end_hold_s;
  s.pilot_reaction_s = c.pilot_reaction_s;
  s.reask_interval_s = c.reask_interval_s;
  s.state_velocity = c.state_velocity;
  s.conformance_h_m = c.conformance_h_m;
  s.conformance_v_m = c.conformance_v_m;
  s.input_timeout_s = c.input_timeout_s;
  s.hysteresis_q = c.hysteresis_q;
  return s;
}

}  // namespace atc::service
