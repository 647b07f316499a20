// The clearances in force and the filed levels, and the aircraft flown with them.
#include "atc/service/intent_book.hpp"

#include "atc/service/same_instruction.hpp"
#include "atc/service/track_prediction.hpp"

namespace atc::service {

void IntentBook::on_flight_plan(const icd::FlightPlan& plan) {
  if (clearances_.count(plan.callsign) != 0) return;
  const auto known = filed_.find(plan.callsign);
  if (known == filed_.end())
    filed_[plan.callsign] = {plan.cleared_alt_m, plan.time_ns, std::nullopt};
  else if (known->second.alt_m != plan.cleared_alt_m)
    known->second = {plan.cleared_alt_m, plan.time_ns, known->second.alt_m};
}

void IntentBook::on_clearance(const ClearanceInForce& clearance, std::int64_t issued_time_ns) {
  clearances_[clearance.callsign] = clearance;
  // A plan that already flew it may have come first (another topic, another writer): the level
  // it showed is the clearance's, not the filed one.
  if (const auto filed = filed_.find(clearance.callsign);
      filed != filed_.end() && filed->second.before && filed->second.since_ns >= issued_time_ns)
    filed->second = {*filed->second.before, issued_time_ns, std::nullopt};
}

const ClearanceInForce* IntentBook::clearance_of(const std::string& callsign) const {
  const auto c = clearances_.find(callsign);
  return c != clearances_.end() ? &c->second : nullptr;
}

std::optional<double> IntentBook::filed_alt_of(const std::string& callsign) const {
  const auto known = filed_.find(callsign);
  return known != filed_.end() ? std::optional<double>(known->second.alt_m) : std::nullopt;
}

bool IntentBook::plan_holds_clearance(const icd::FlightPlan& plan,
                                      const ClearanceInForce& clearance) const {
  return plan_holds(plan, clock_.at(plan.time_ns), clearance, filed_alt_of(clearance.callsign));
}

bool IntentBook::in_force(const std::string& callsign, const simulator::AtcCommand& command,
                          double target) const {
  const ClearanceInForce* given = clearance_of(callsign);
  return given != nullptr &&
         same_instruction({given->kind, given->change}, given->target, command, target);
}

std::optional<simulator::TrafficAircraft> IntentBook::aircraft_of(const TrackState& track) const {
  const icd::FlightPlan* plan = picture_.flight_plan_of(track);
  if (plan == nullptr) return std::nullopt;
  const ClearanceInForce* clearance = clearance_of(track.sample.callsign);
  const bool held = clearance != nullptr && plan_holds_clearance(*plan, *clearance);
  return intent_aircraft(track.sample, *plan, clearance, held,
                         picture_.performance_of(track).performance, nullptr,
                         filed_alt_of(track.sample.callsign));
}

std::optional<simulator::TrafficAircraft> IntentBook::flown_aircraft_of(const TrackState& track,
                                                                        bool* assumed) const {
  const bool without_plan = picture_.flight_plan_of(track) == nullptr;
  if (assumed != nullptr) *assumed = without_plan;
  if (!without_plan) return aircraft_of(track);
  return assumed_intent_aircraft(track.sample, picture_.performance_of(track).performance, band_,
                                 horizon_s_);
}

}  // namespace atc::service
