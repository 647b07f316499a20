// FMS guidance: route following with fly-by turns and offsets, level changes, speed holds.
#pragma once

#include "atc/simulator/flight_intent.hpp"
#include "atc/simulator/isa.hpp"
#include "atc/simulator/performance.hpp"
#include "atc/simulator/units.hpp"
#include "atc/simulator/vector3.hpp"

namespace atc::simulator {

/// Guidance constants (documented in docs/flight_model.md).
struct GuidanceLimits {
  double bank_max_rad = deg_to_rad(25.0);       ///< nominal en-route bank (30 deg hard cap)
  double intercept_max_rad = deg_to_rad(30.0);  ///< offset joins / route rejoins
  double heading_time_constant_s = 5.0;
  double track_lookahead_m = 4000.0;  ///< cross-track error -> intercept angle
  double speed_time_constant_s = 20.0;
  double accel_max_mps2 = 0.5;
  double level_hold_time_constant_s = 10.0;
};
inline constexpr GuidanceLimits kGuidanceLimits{};

/// The great-circle leg being flown, precomputed as unit vectors on the sphere.
struct LegGeometry {
  Vec3 to{};                         ///< unit vector of the TO point
  Vec3 normal{};                     ///< unit normal of the leg's great circle (left of travel)
  double turn_anticipation_m = 0.0;  ///< fly-by: switch legs this far before the TO point
  bool has_next_leg = false;
};

enum class VerticalMode { kLevel, kClimb, kDescend };

/// The control inputs of the point-mass model at one instant.
struct Controls {
  double bank_rad = 0.0;
  double vs_mps = 0.0;
  double accel_mps2 = 0.0;  ///< dTAS/dt
  SpeedHold speed_hold = SpeedHold::kCas;
};

/// Builds the active leg of `intent` for an aircraft at `state` (turn anticipation from its TAS).
LegGeometry make_leg(const FlightIntent& intent, const AircraftState& state,
                     const GuidanceLimits& limits = kGuidanceLimits);

/// Signed cross-track (+ right) and along-track distance still to go to the TO point, metres.
struct LegPosition {
  double cross_track_m;
  double to_go_m;
  double course_rad;  ///< the leg's true course at the aircraft's abeam point
};
LegPosition leg_position(const LegGeometry& leg, double lat_rad, double lon_rad);
/// LegPosition::to_go_m alone (the waypoint-passage root function), cheaper.
double leg_to_go_m(const LegGeometry& leg, double lat_rad, double lon_rad);

/// The vertical mode that brings the aircraft from alt_m to its cleared level.
VerticalMode vertical_mode_for(double alt_m, double cleared_alt_m);

/// The speed the aircraft holds: a cleared CAS, or its schedule (climb CAS below the crossover
/// altitude, cruise Mach above), scaled by the performance error of a perturbed aircraft.
struct SpeedSchedule {
  double cleared_cas_mps = 0.0;  ///< > 0: this CAS is held at every altitude
  double cas_mps = 0.0;
  double mach = 0.0;
  double crossover_alt_m = 0.0;
};
SpeedSchedule make_speed_schedule(const FlightIntent& intent, const AircraftPerformance& perf,
                                  const PerformanceScaling& scaling);

/// Target TAS at altitude h, its derivative with altitude (computed only when asked: climbs and
/// descents) and which speed is held.
struct SpeedTarget {
  double tas_mps;
  double dtas_dh_per_s;  ///< d(TAS)/dh, 1/s; 0 when not asked for
  SpeedHold hold;
};
SpeedTarget speed_target(const SpeedSchedule& schedule, double alt_m, const Atmosphere& atm,
                         bool with_derivative);
/// Convenience: the intent's target TAS at an altitude.
double target_tas_mps(const FlightIntent& intent, const AircraftPerformance& perf, double alt_m,
                      const PerformanceScaling& scaling = {});

/// Everything guidance needs that changes only with the intent or at events, computed once.
struct GuidancePlan {
  LegGeometry leg;
  VerticalMode mode = VerticalMode::kLevel;
  SpeedSchedule speed;
  double cleared_alt_m = 0.0;
  double offset_m = 0.0;
};
GuidancePlan make_guidance_plan(const FlightIntent& intent, const AircraftState& state,
                                const AircraftPerformance& perf, const PerformanceScaling& scaling,
                                const GuidanceLimits& limits = kGuidanceLimits);

/// Closed-loop guidance: the controls for an aircraft at (lat, lon, h, V, psi, m) flying `plan`.
Controls guidance_controls(double lat_rad, double lon_rad, double alt_m, double tas_mps,
                           double heading_rad, double mass_kg, const GuidancePlan& plan,
                           const AircraftPerformance& perf, const PerformanceScaling& scaling,
                           const GuidanceLimits& limits = kGuidanceLimits);

}  // namespace atc::simulator
