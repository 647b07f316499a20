// Predictions kept while they conform, and made again from the intent or the track.
#include "atc/service/prediction_scheduler.hpp"

#include <utility>

#include "atc/service/track_prediction.hpp"

namespace atc::service {

using simulator::Trajectory;

Renewal PredictionScheduler::renew(const TrackState& track, const Trajectory* current) {
  const double t = clock_.at(track.sample.time_ns);
  double& made_t_s = made_t_s_[track.sample.track_id];
  Renewal r;
  r.for_intent = intent_changed_.erase(track.sample.callsign) > 0;
  if (current != nullptr && !r.for_intent && t - made_t_s < settings_.max_prediction_age_s &&
      conforms(*current, track, t, settings_.conformance_h_m, settings_.conformance_v_m))
    return r;
  // A clearance the pilot has not acted on yet is flown from the pilot's reaction on; one the
  // aircraft could not fly then (or any other) as aircraft_of applies it, at once.
  std::optional<Trajectory> prediction = flight_before_reaction(track, t);
  if (!prediction) {
    if (const std::optional<simulator::TrafficAircraft> a = intents_.aircraft_of(track)) {
      prediction = predictor_.predict(*a, t, settings_.prediction());
    } else {
      r.method = DetectionMethod::kState;
      prediction = straight_line(track, t, settings_.predict_horizon_s, settings_.dt_s,
                                 settings_.advice.band, settings_.state_velocity);
    }
  }
  if (!prediction || prediction->samples.empty()) {
    r.kind = Renewal::Kind::kUnpredictable;
    return r;
  }
  made_t_s = t;
  r.kind = Renewal::Kind::kRenewed;
  r.prediction = std::move(*prediction);
  return r;
}

std::optional<Trajectory> PredictionScheduler::flight_before_reaction(const TrackState& track,
                                                                      double t_s) {
  const icd::FlightPlan* plan = picture_.flight_plan_of(track);
  const ClearanceInForce* clearance = intents_.clearance_of(track.sample.callsign);
  if (plan == nullptr || clearance == nullptr) return std::nullopt;
  const double act_s = clearance->issued_t_s + settings_.pilot_reaction_s;
  if (t_s >= act_s || intents_.plan_holds_clearance(*plan, *clearance)) return std::nullopt;
  return cleared_flight(predictor_, track.sample, *plan, *clearance,
                        picture_.performance_of(track).performance,
                        intents_.filed_alt_of(track.sample.callsign), t_s, act_s,
                        settings_.prediction(), settings_.advice.band);
}

}  // namespace atc::service
