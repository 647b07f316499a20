// FMS guidance laws: lateral path following, vertical level changes and speed holds.
#include "atc/simulator/guidance.hpp"

#include <algorithm>
#include <cmath>

#include "atc/simulator/units.hpp"

namespace atc::simulator {
namespace {

// Course (rad) of the great circle with unit normal `normal` at unit point `p`.
double course_at(const Vec3& normal, const Vec3& p) {
  const Vec3 t = cross(normal, p);
  const double sin_lat = p[2], cos_lat = std::hypot(p[0], p[1]);
  const double cos_lon = cos_lat > 0 ? p[0] / cos_lat : 1.0,
               sin_lon = cos_lat > 0 ? p[1] / cos_lat : 0.0;
  const double east = -sin_lon * t[0] + cos_lon * t[1];
  const double north = -sin_lat * cos_lon * t[0] - sin_lat * sin_lon * t[1] + cos_lat * t[2];
  return std::atan2(east, north);
}

}  // namespace

LegGeometry make_leg(const FlightIntent& intent, const AircraftState& state,
                     const GuidanceLimits& limits) {
  const std::size_t to = std::min(intent.active_waypoint, intent.route.size() - 1);
  const LatLon from = intent.direct_from ? *intent.direct_from
                      : to > 0           ? intent.route[to - 1].position
                                         : state.position;
  LegGeometry leg;
  leg.to = unit_vector(intent.route[to].position);
  Vec3 normal = cross(unit_vector(from), leg.to);
  if (dot(normal, normal) < 1e-18) {
    // Degenerate leg (from == to): fly the current heading's great circle through the TO point.
    const double h = deg_to_rad(state.heading_deg);
    const Vec3 p = leg.to;
    const double cos_lat = std::hypot(p[0], p[1]);
    const Vec3 east{-p[1] / cos_lat, p[0] / cos_lat, 0.0};
    const Vec3 north{-p[2] * p[0] / cos_lat, -p[2] * p[1] / cos_lat, cos_lat};
    const Vec3 dir{std::sin(h) * east[0] + std::cos(h) * north[0],
                   std::sin(h) * east[1] + std::cos(h) * north[1],
                   std::sin(h) * east[2] + std::cos(h) * north[2]};
    normal = cross(p, dir);
  }
  leg.normal = normalized(normal);
  leg.has_next_leg = to + 1 < intent.route.size();
  if (leg.has_next_leg) {
    const Vec3 next_normal = normalized(cross(leg.to, unit_vector(intent.route[to + 1].position)));
    const double turn =
        std::abs(wrap_pi(course_at(next_normal, leg.to) - course_at(leg.normal, leg.to)));
    const double radius = state.tas_mps * state.tas_mps / (kG0 * std::tan(limits.bank_max_rad));
    leg.turn_anticipation_m = radius * std::tan(std::min(turn, deg_to_rad(120.0)) / 2.0);
  }
  return leg;
}

namespace {
Vec3 unit_vector_rad(double lat_rad, double lon_rad) {
  const double cos_lat = std::cos(lat_rad);
  return {cos_lat * std::cos(lon_rad), cos_lat * std::sin(lon_rad), std::sin(lat_rad)};
}
// Along-track distance from unit point p to the leg's TO point, m (negative once past it).
double to_go_m(const LegGeometry& leg, const Vec3& p) {
  return std::atan2(dot(cross(p, leg.to), leg.normal), dot(p, leg.to)) * kMeanEarthRadius;
}
}  // namespace

LegPosition leg_position(const LegGeometry& leg, double lat_rad, double lon_rad) {
  const Vec3 p = unit_vector_rad(lat_rad, lon_rad);
  const double off_plane = std::clamp(dot(p, leg.normal), -1.0, 1.0);
  return {-std::asin(off_plane) * kMeanEarthRadius, to_go_m(leg, p), course_at(leg.normal, p)};
}

double leg_to_go_m(const LegGeometry& leg, double lat_rad, double lon_rad) {
  return to_go_m(leg, unit_vector_rad(lat_rad, lon_rad));
}

VerticalMode vertical_mode_for(double alt_m, double cleared_alt_m) {
  constexpr double kLevelBand_m = 1.0;
  if (cleared_alt_m > alt_m + kLevelBand_m) return VerticalMode::kClimb;
  if (cleared_alt_m < alt_m - kLevelBand_m) return VerticalMode::kDescend;
  return VerticalMode::kLevel;
}

SpeedSchedule make_speed_schedule(const FlightIntent& intent, const AircraftPerformance& perf,
                                  const PerformanceScaling& scaling) {
  SpeedSchedule s;
  s.cleared_cas_mps = intent.cleared_cas_mps;
  s.cas_mps = perf.climb_cas_mps * scaling.speed;
  s.mach = perf.cruise_mach * scaling.speed;
  s.crossover_alt_m = crossover_altitude_m(s.cas_mps, s.mach);
  return s;
}

namespace {
double held_tas(const SpeedSchedule& s, double h, const Atmosphere& atm, SpeedHold* hold) {
  if (s.cleared_cas_mps > 0.0) {
    *hold = SpeedHold::kCas;
    return cas_to_tas(s.cleared_cas_mps, atm);
  }
  if (h >= s.crossover_alt_m) {
    *hold = SpeedHold::kMach;
    return s.mach * atm.speed_of_sound_mps;
  }
  *hold = SpeedHold::kCas;
  return cas_to_tas(s.cas_mps, atm);
}
}  // namespace

SpeedTarget speed_target(const SpeedSchedule& schedule, double alt_m, const Atmosphere& atm,
                         bool with_derivative) {
  SpeedTarget t{0.0, 0.0, SpeedHold::kCas};
  t.tas_mps = held_tas(schedule, alt_m, atm, &t.hold);
  if (with_derivative) {
    constexpr double kDh = 1.0;
    SpeedHold ignored = SpeedHold::kCas;
    const double up = held_tas(schedule, alt_m + kDh, isa(alt_m + kDh), &ignored);
    const double down = held_tas(schedule, alt_m - kDh, isa(alt_m - kDh), &ignored);
    t.dtas_dh_per_s = (up - down) / (2.0 * kDh);
  }
  return t;
}

double target_tas_mps(const FlightIntent& intent, const AircraftPerformance& perf, double alt_m,
                      const PerformanceScaling& scaling) {
  return speed_target(make_speed_schedule(intent, perf, scaling), alt_m, isa(alt_m), false).tas_mps;
}

GuidancePlan make_guidance_plan(const FlightIntent& intent, const AircraftState& state,
                                const AircraftPerformance& perf, const PerformanceScaling& scaling,
                                const GuidanceLimits& limits) {
  GuidancePlan plan;
  plan.leg = make_leg(intent, state, limits);
  plan.mode = vertical_mode_for(state.alt_m, intent.cleared_alt_m);
  plan.speed = make_speed_schedule(intent, perf, scaling);
  plan.cleared_alt_m = intent.cleared_alt_m;
  plan.offset_m = intent.offset_m;
  return plan;
}

Controls guidance_controls(double lat_rad, double lon_rad, double h, double v, double heading_rad,
                           double m, const GuidancePlan& plan, const AircraftPerformance& perf,
                           const PerformanceScaling& scaling, const GuidanceLimits& limits) {
  Controls c;
  const Atmosphere atm = isa(h);

  // Lateral: steer onto the (offset) leg with at most the intercept angle, bank-limited.
  const LegPosition pos = leg_position(plan.leg, lat_rad, lon_rad);
  const double error_m = pos.cross_track_m - plan.offset_m;
  const double intercept = std::clamp(std::atan(error_m / limits.track_lookahead_m),
                                      -limits.intercept_max_rad, limits.intercept_max_rad);
  const double heading_error = wrap_pi(pos.course_rad - intercept - heading_rad);
  const double gain = v / (kG0 * limits.heading_time_constant_s);
  c.bank_rad =
      std::clamp(std::atan(gain * heading_error), -limits.bank_max_rad, limits.bank_max_rad);

  // Speed target first: the held speed decides which WRAP rate applies and the energy share.
  const SpeedTarget target = speed_target(plan.speed, h, atm, plan.mode != VerticalMode::kLevel);
  c.speed_hold = target.hold;

  // Vertical: the type's mean rate, capped by the excess thrust of the total-energy model.
  double thrust_max = -1.0;  // evaluated only where needed
  if (plan.mode == VerticalMode::kLevel) {
    c.vs_mps = std::clamp((plan.cleared_alt_m - h) / limits.level_hold_time_constant_s, -1.0, 1.0);
  } else if (plan.mode == VerticalMode::kClimb) {
    const double rate =
        (target.hold == SpeedHold::kMach ? perf.climb_rate_mach_mps : perf.climb_rate_cas_mps) *
        scaling.climb_rate;
    thrust_max = perf.max_climb_thrust_n(atm);
    const double f = 1.0 / (1.0 + v / kG0 * target.dtas_dh_per_s);
    const double tem_max =
        (thrust_max - perf.drag_n(v, atm, m, 0.0, c.bank_rad)) * v / (m * kG0) * f;
    c.vs_mps = std::max(0.0, std::min(rate, tem_max));
  } else {
    const double rate =
        (target.hold == SpeedHold::kMach ? perf.descent_rate_mach_mps : perf.descent_rate_cas_mps) *
        scaling.descent_rate;
    c.vs_mps = -rate;
  }

  // Speed: follow the held speed's change with altitude, close the error, within thrust.
  const double wanted =
      target.dtas_dh_per_s * c.vs_mps + (target.tas_mps - v) / limits.speed_time_constant_s;
  double upper = limits.accel_max_mps2;
  if (wanted > 0.0) {
    if (thrust_max < 0.0) thrust_max = perf.max_climb_thrust_n(atm);
    const double gamma = std::asin(std::clamp(c.vs_mps / v, -1.0, 1.0));
    const double thrust_accel_max =
        (thrust_max - perf.drag_n(v, atm, m, gamma, c.bank_rad)) / m - kG0 * c.vs_mps / v;
    upper = std::max(0.0, std::min(upper, thrust_accel_max));
  }
  c.accel_mps2 = std::clamp(wanted, -limits.accel_max_mps2, upper);
  return c;
}

}  // namespace atc::simulator
