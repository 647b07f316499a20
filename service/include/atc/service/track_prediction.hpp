// What the service predicts for a track: the flight plan's intent flown from the track's state
// (with a clearance newer than the plan applied), or a straight line where no plan is known; and
// whether a new sample still conforms to the prediction it has.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "atc/service/conflict_book.hpp"
#include "atc/service/track_picture.hpp"
#include "atc/simulator/atc_command.hpp"
#include "atc/simulator/trajectory.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::service {

/// Data time on the service's clock: seconds since `epoch_ns` (a multiple of the prediction
/// step, so that the predictions' grid falls on whole multiples of it in data time too).
double seconds_since(std::int64_t epoch_ns, std::int64_t time_ns);

/// The aircraft as the predictor flies it: the state of a track's newest sample (position,
/// altitude, TAS from ground and vertical speed, as there is no wind; heading = track; the
/// type's typical mass) and the plan's route, active waypoint, cleared level, CAS and offset.
/// `clearance` is the clearance in force for it, if any: applied on top when the plan does not
/// hold it yet; when `plan_holds_clearance` (the plan is newer), only the filed level is taken
/// from it, the plan's level before a level change, which a resume returns to (the ICD's plan
/// carries the cleared level only). `filed_alt_m`, when known (the plan's level as first seen with
/// no clearance in force), is the filed level whatever the clearance in force: a later clearance
/// of another kind replaces a level change without the plan saying which level was filed. nullopt
/// with the reason in *refusal when the clearance cannot be applied to this aircraft.
std::optional<simulator::TrafficAircraft> intent_aircraft(
    const TrackSample& sample, const icd::FlightPlan& plan, const ClearanceInForce* clearance,
    bool plan_holds_clearance, const simulator::AircraftPerformance& performance,
    std::string* refusal = nullptr, std::optional<double> filed_alt_m = std::nullopt);

/// Whether `plan` flies `clearance` already. atc-sim publishes a plan when the pilot acts on a
/// clearance, a reaction delay after it was issued, and when a leg ends: a plan newer than the
/// clearance need not hold it. So the plan must be no older than the clearance and show it: the
/// cleared level or CAS at the clearance's target, the offset, the direct leg to its fix, or a
/// resume's own navigation (no offset, own speed, no direct leg, at `filed_alt_m` when known). A
/// level or speed clearance without its target (0) is taken as held by the first plan after it.
bool plan_holds(const icd::FlightPlan& plan, double plan_t_s, const ClearanceInForce& clearance,
                std::optional<double> filed_alt_m);

/// The flight of an aircraft whose plan does not show its clearance yet: the plan's intent
/// (with `filed_alt_m`, when known, for a resume) flown from the sample at data time t_s, and the
/// clearance from act_s on, when the pilot acts on it (at once if act_s <= t_s). nullopt, the
/// reason in *refusal, when the aircraft could not fly it then.
std::optional<simulator::Trajectory> cleared_flight(
    simulator::TrajectoryPredictor& predictor, const TrackSample& sample,
    const icd::FlightPlan& plan, const ClearanceInForce& clearance,
    const simulator::AircraftPerformance& performance, std::optional<double> filed_alt_m,
    double t_s, double act_s, const simulator::PredictionSettings& settings,
    simulator::LevelBand band = {}, std::string* refusal = nullptr);

/// Below this vertical rate (500 ft/min) an aircraft without a plan is taken as level, or as
/// levelling off, at its altitude: a climb or descent is flown faster, and a level aircraft's
/// reported rate stays well inside it (+-64 ft/min steps on the Swiss day).
inline constexpr double kLevelRateMps = 2.54;

/// The level at which an aircraft climbing or descending at vs_mps from alt_m is predicted to
/// level off without a plan: a climb stops at the band's top (if it starts below it), a descent
/// at its bottom (if it starts above it); nullopt when the band sets no limit (level, a climb
/// above the band, a descent below it).
std::optional<double> state_level_limit(double alt_m, double vs_mps, simulator::LevelBand band);

/// Which ground velocity a track without a plan is predicted with (input.state_velocity).
enum class StateVelocity {
  kReported,  ///< its newest sample's ground speed and track (ADS-B's own, a system tracker's)
  kFilter,    ///< its alpha-beta filter's, from the positions
};

/// The straight-line prediction of a track without a plan: from the track's smoothed position
/// and altitude (its alpha-beta filter) at data time t_s, along its ground track at its ground
/// speed (`velocity`: the filter's, or the newest sample's), a climb or descent at its newest
/// sample's vertical rate (the picture took one within its dead band as level) until
/// state_level_limit (then level; a descent below the band at 0 m at the lowest), sampled on the
/// grid of dt_s from the first multiple at or after t_s to t_s + horizon_s.
simulator::Trajectory straight_line(const TrackState& track, double t_s, double horizon_s,
                                    double dt_s, simulator::LevelBand band = {},
                                    StateVelocity velocity = StateVelocity::kReported);

/// The aircraft without a plan as the what-if world flies it (docs/ICD.md, "Intent assumed"):
/// the state of its newest sample and a provisional intent from it: a route straight ahead along
/// its track (from its position to a point far beyond the horizon, so that an offset can be
/// flown and resumed and no direct-to can), its CAS (from its ground speed: no wind) held, and
/// as the cleared level its altitude when level (|vs| < kLevelRateMps), else the level its
/// straight line levels at (state_level_limit), or where its rate takes it at horizon_s.
simulator::TrafficAircraft assumed_intent_aircraft(
    const TrackSample& sample, const simulator::AircraftPerformance& performance,
    simulator::LevelBand band, double horizon_s);

/// Whether the track's smoothed position at data time t_s lies within h_m horizontally and v_m
/// vertically of `prediction` at t_s (linear between its samples); false outside its span.
bool conforms(const simulator::Trajectory& prediction, const TrackState& track, double t_s,
              double h_m, double v_m);

}  // namespace atc::service
