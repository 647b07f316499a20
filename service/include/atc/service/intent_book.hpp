// What each aircraft is to fly, as the service knows it: its flight plan (in the picture), the
// clearance in force, and the level it filed, which a resume returns to.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "atc/icd/types.hpp"
#include "atc/service/conflict_book.hpp"
#include "atc/service/service_clock.hpp"
#include "atc/service/track_picture.hpp"
#include "atc/simulator/atc_command.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::service {

/// Not thread-safe. `picture` and `clock` must outlive it.
class IntentBook {
 public:
  /// `band` and `horizon_s` shape the intent assumed for an aircraft without a plan.
  IntentBook(const TrackPicture& picture, ServiceClock& clock, simulator::LevelBand band = {},
             double horizon_s = simulator::kPredictionHorizonS)
      : picture_(picture), clock_(clock), band_(band), horizon_s_(horizon_s) {}

  /// A plan the picture took: with no clearance in force its level is the filed one.
  void on_flight_plan(const icd::FlightPlan& plan);
  void on_flight_plan_ended(const std::string& callsign) { filed_.erase(callsign); }
  /// A clearance given at `issued_time_ns` (data time).
  void on_clearance(const ClearanceInForce& clearance, std::int64_t issued_time_ns);
  void on_clearance_ended(const std::string& callsign) { clearances_.erase(callsign); }

  /// The clearance in force for `callsign`, or nullptr.
  const ClearanceInForce* clearance_of(const std::string& callsign) const;
  /// The level of the aircraft's plan as last seen with no clearance in force, if known.
  std::optional<double> filed_alt_of(const std::string& callsign) const;
  /// Whether `plan` (of the aircraft with `clearance` in force) flies it already (plan_holds).
  bool plan_holds_clearance(const icd::FlightPlan& plan, const ClearanceInForce& clearance) const;
  /// Whether `command`, leading to `target` (0: not known or none), is the clearance in force
  /// for `callsign` (it is in the aircraft's plan): same_instruction. A second climb of the same
  /// size to the next level is not the first.
  bool in_force(const std::string& callsign, const simulator::AtcCommand& command,
                double target = 0.0) const;
  /// The aircraft of `track` with its intent (intent_aircraft: its plan, the clearance in force
  /// on top unless the plan holds it, the filed level); nullopt without a plan, or when the
  /// clearance cannot be applied.
  std::optional<simulator::TrafficAircraft> aircraft_of(const TrackState& track) const;
  /// The aircraft as the what-if world flies commands on it: aircraft_of() with a plan; without
  /// one, the intent assumed from its state (assumed_intent_aircraft: a route straight ahead, the
  /// level held when level), and *assumed (if given) says which. nullopt as aircraft_of().
  std::optional<simulator::TrafficAircraft> flown_aircraft_of(const TrackState& track,
                                                              bool* assumed = nullptr) const;

 private:
  /// The level of each plan as last seen with no clearance in force: what a resume returns to.
  struct FiledLevel {
    double alt_m = 0.0;
    std::int64_t since_ns = 0;     ///< the time of the first plan that showed it
    std::optional<double> before;  ///< the level it replaced
  };
  const TrackPicture& picture_;
  ServiceClock& clock_;
  simulator::LevelBand band_;
  double horizon_s_;
  std::map<std::string, ClearanceInForce> clearances_;  ///< in force, by call sign
  std::map<std::string, FiledLevel> filed_;             ///< by call sign
};

}  // namespace atc::service
