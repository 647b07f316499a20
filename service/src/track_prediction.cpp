// Intent and straight-line predictions of a track, and the conformance test.
#include "atc/service/track_prediction.hpp"

#include <algorithm>
#include <cmath>

#include "atc/simulator/atc_command.hpp"
#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/isa.hpp"
#include "atc/simulator/plan_route.hpp"

namespace atc::service {

double seconds_since(std::int64_t epoch_ns, std::int64_t time_ns) {
  return static_cast<double>(time_ns - epoch_ns) * 1e-9;
}

std::optional<simulator::TrafficAircraft> intent_aircraft(
    const TrackSample& s, const icd::FlightPlan& plan, const ClearanceInForce* clearance,
    bool plan_holds_clearance, const simulator::AircraftPerformance& performance,
    std::string* refusal, std::optional<double> filed_alt_m) {
  simulator::TrafficAircraft a;
  a.id = s.track_id;
  a.perf = &performance;
  a.alt_quantum_m = s.alt_quantum_m;
  a.state = {{s.lat_deg, s.lon_deg},
             s.alt_m,
             std::hypot(s.gs_mps, s.vs_mps),
             s.track_deg,
             performance.typical_mass_kg};
  simulator::PlanRoute route;
  for (const icd::Waypoint& w : plan.route) route.route.push_back({w.name, {w.lat_deg, w.lon_deg}});
  route.active_waypoint = plan.active_waypoint;
  simulator::set_route_from_plan(a.intent, std::move(route));  // a direct-to's turn point
  a.intent.filed_alt_m = plan.cleared_alt_m;
  a.intent.cleared_alt_m = plan.cleared_alt_m;
  a.intent.cleared_cas_mps = plan.cleared_cas_mps;
  a.intent.offset_m = plan.offset_m;
  if (clearance == nullptr) return a;
  if (plan_holds_clearance) {
    if (filed_alt_m)
      a.intent.filed_alt_m = *filed_alt_m;
    else if (clearance->kind == simulator::CommandKind::kClimb ||
             clearance->kind == simulator::CommandKind::kDescend)
      a.intent.filed_alt_m = plan.cleared_alt_m - clearance->change;
    return a;
  }
  if (filed_alt_m) a.intent.filed_alt_m = *filed_alt_m;
  const simulator::CommandOutcome applied = simulator::apply_command(
      {clearance->kind, clearance->change}, a.intent, a.state, performance);
  if (!applied.accepted()) {
    if (refusal != nullptr) *refusal = applied.refusal;
    return std::nullopt;
  }
  a.intent = *applied.intent;
  return a;
}

bool plan_holds(const icd::FlightPlan& plan, double plan_t_s, const ClearanceInForce& clearance,
                std::optional<double> filed_alt_m) {
  using simulator::CommandKind;
  if (plan_t_s < clearance.issued_t_s) return false;
  // The target a resolution states and the pilot's may differ by the speed schedule's CAS at
  // two moments (a climb, a crossover): well under the 5 kt (2.6 m/s) between speed commands.
  constexpr double kLevelM = 0.5, kCasMps = 1.0, kOffsetM = 0.5;
  const std::size_t to = plan.active_waypoint;
  const bool direct_leg =
      to >= 1 && to < plan.route.size() && plan.route[to - 1].name == simulator::kTurnPointName;
  switch (clearance.kind) {
    case CommandKind::kClimb:
    case CommandKind::kDescend:
      return clearance.target == 0.0 || std::abs(plan.cleared_alt_m - clearance.target) < kLevelM;
    case CommandKind::kSpeedUp:
    case CommandKind::kSlowDown:
      return clearance.target == 0.0 || std::abs(plan.cleared_cas_mps - clearance.target) < kCasMps;
    case CommandKind::kOffsetLeft:
    case CommandKind::kOffsetRight:
      return std::abs(plan.offset_m - clearance.change) < kOffsetM;
    case CommandKind::kDirectTo:
      return direct_leg &&
             (clearance.waypoint.empty() || plan.route[to].name == clearance.waypoint);
    case CommandKind::kResume:
      return !direct_leg && std::abs(plan.offset_m) < kOffsetM && plan.cleared_cas_mps == 0.0 &&
             (!filed_alt_m || std::abs(plan.cleared_alt_m - *filed_alt_m) < kLevelM);
    case CommandKind::kNone:
      return true;
  }
  return true;
}

std::optional<simulator::Trajectory> cleared_flight(
    simulator::TrajectoryPredictor& predictor, const TrackSample& sample,
    const icd::FlightPlan& plan, const ClearanceInForce& clearance,
    const simulator::AircraftPerformance& performance, std::optional<double> filed_alt_m,
    double t_s, double act_s, const simulator::PredictionSettings& settings,
    simulator::LevelBand band, std::string* refusal) {
  std::optional<simulator::TrafficAircraft> a =
      intent_aircraft(sample, plan, nullptr, false, performance);
  if (!a) return std::nullopt;
  if (filed_alt_m) a->intent.filed_alt_m = *filed_alt_m;
  return predictor.what_if_at(*a, {clearance.kind, clearance.change}, t_s, act_s, settings, refusal,
                              band);
}

std::optional<double> state_level_limit(double alt_m, double vs_mps, simulator::LevelBand band) {
  if (vs_mps > 0.0 && alt_m < band.max_m) return band.max_m;
  if (vs_mps < 0.0 && alt_m > band.min_m) return band.min_m;
  return std::nullopt;
}

simulator::Trajectory straight_line(const TrackState& track, double t_s, double horizon_s,
                                    double dt_s, simulator::LevelBand band,
                                    StateVelocity velocity) {
  simulator::Trajectory t;
  t.id = track.sample.track_id;
  t.alt_quantum_m = track.sample.alt_quantum_m;
  t.dt_s = dt_s;
  t.t0_s = std::ceil(t_s / dt_s - 1e-6 / dt_s) * dt_s;
  const AlphaBetaFilter& f = track.filter;
  // The reported vertical rate (a level one within the picture's dead band is 0), not the
  // filter's: differentiated from altitudes in 25 ft steps every 10 s, the filter's rate of a
  // level aircraft is tenths of a metre per second, 100 m in 5 minutes, and put aircraft level
  // 1000 ft apart into predicted losses (on the Swiss day, with the Europe example).
  // The horizontal velocity as configured: on the OpenSky 10 s grid a position can be seconds
  // older than its time, and the filter's velocity from the positions is tens of m/s off.
  const bool reported = velocity == StateVelocity::kReported;
  const double gs = reported ? track.sample.gs_mps : f.gs_mps();
  const double course = reported ? track.sample.track_deg : f.track_deg();
  const double vs = track.sample.vs_mps;
  const std::optional<double> limit_m = state_level_limit(f.alt_m(), vs, band);
  const auto n = static_cast<std::size_t>(
      std::floor(std::max(0.0, t_s + horizon_s - t.t0_s) / dt_s + 1e-9) + 1.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double ts = t.t0_s + dt_s * static_cast<double>(k);
    const double ahead_s = ts - t_s;
    double alt_m = f.alt_m() + vs * ahead_s, vs_now = vs;
    const double floor_m = limit_m.value_or(0.0);
    if (vs > 0.0 ? limit_m && alt_m >= *limit_m : vs < 0.0 && alt_m <= floor_m) {
      alt_m = vs > 0.0 ? *limit_m : floor_m;
      vs_now = 0.0;
    }
    t.samples.push_back(simulator::make_sample(
        ts, simulator::destination(f.position(), course, gs * ahead_s), alt_m, gs, course, vs_now));
  }
  return t;
}

simulator::TrafficAircraft assumed_intent_aircraft(
    const TrackSample& s, const simulator::AircraftPerformance& performance,
    simulator::LevelBand band, double horizon_s) {
  // The route's end lies beyond where the aircraft can fly within the horizon (and an offset's
  // resume after it), at the highest speed it could be flying.
  constexpr double kRouteBeyondS = 1800.0;
  constexpr double kRouteSpeedMps = 400.0;  // the picture's highest ground speed
  simulator::TrafficAircraft a;
  a.id = s.track_id;
  a.perf = &performance;
  a.alt_quantum_m = s.alt_quantum_m;
  const double tas_mps = std::hypot(s.gs_mps, s.vs_mps);
  a.state = {{s.lat_deg, s.lon_deg}, s.alt_m, tas_mps, s.track_deg, performance.typical_mass_kg};
  const simulator::LatLon here{s.lat_deg, s.lon_deg};
  a.intent.route = {
      {"HERE", here},
      {"AHEAD",
       simulator::destination(here, s.track_deg, kRouteSpeedMps * (horizon_s + kRouteBeyondS))}};
  a.intent.active_waypoint = 1;
  double level_m = s.alt_m;
  if (std::abs(s.vs_mps) >= kLevelRateMps)
    level_m = state_level_limit(s.alt_m, s.vs_mps, band)
                  .value_or(std::max(0.0, s.alt_m + s.vs_mps * horizon_s));
  a.intent.filed_alt_m = level_m;
  a.intent.cleared_alt_m = level_m;
  a.intent.cleared_cas_mps = simulator::tas_to_cas(tas_mps, s.alt_m);
  return a;
}

bool conforms(const simulator::Trajectory& prediction, const TrackState& track, double t_s,
              double h_m, double v_m) {
  if (prediction.samples.empty() || t_s < prediction.t0_s || t_s > prediction.t_end_s())
    return false;
  const double k = (t_s - prediction.t0_s) / prediction.dt_s;
  const auto i = static_cast<std::size_t>(std::floor(k));
  const simulator::TrajectorySample& a = prediction.samples[i];
  const simulator::TrajectorySample& b =
      prediction.samples[std::min(i + 1, prediction.samples.size() - 1)];
  const double w = k - static_cast<double>(i);
  const double alt_m = a.alt_m + w * (b.alt_m - a.alt_m);
  // Between two samples 5 s apart the great-circle interpolation and the chord differ by
  // millimetres: interpolate along the segment from a's position.
  const double seg_m = simulator::distance_m(a.position, b.position);
  const simulator::LatLon at =
      seg_m > 0.0 ? simulator::destination(
                        a.position, simulator::bearing_deg(a.position, b.position), w * seg_m)
                  : a.position;
  return simulator::distance_m(at, track.filter.position()) <= h_m &&
         std::abs(track.filter.alt_m() - alt_m) <= v_m;
}

}  // namespace atc::service
