// When each aircraft is predicted again, and with what: at a new intent (a plan, a clearance),
// once its prediction is max_prediction_age_s old, or when a sample leaves it; from its plan's
// intent with the clearance in force (flown from the pilot's reaction on while the plan does not
// show it), else by straight line from its track.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "atc/service/engine_settings.hpp"
#include "atc/service/intent_book.hpp"
#include "atc/service/service_clock.hpp"
#include "atc/service/track_picture.hpp"
#include "atc/simulator/trajectory.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::service {

/// What renew() made of a track's newest sample.
struct Renewal {
  enum class Kind {
    kConforms,       ///< the current prediction still serves
    kUnpredictable,  ///< no prediction could be made
    kRenewed,        ///< `prediction` replaces the current one
  } kind = Kind::kConforms;
  simulator::Trajectory prediction;
  DetectionMethod method = DetectionMethod::kIntent;
  bool for_intent = false;  ///< renewed for a new intent (a plan, a clearance)
};

/// Not thread-safe. Everything it is given must outlive it.
class PredictionScheduler {
 public:
  PredictionScheduler(const EngineSettings& settings, const TrackPicture& picture,
                      const IntentBook& intents, ServiceClock& clock,
                      simulator::TrajectoryPredictor& predictor)
      : settings_(settings),
        picture_(picture),
        intents_(intents),
        clock_(clock),
        predictor_(predictor) {}

  /// The track's prediction from its newest sample: kept while it conforms (within the
  /// conformance distances, younger than max_prediction_age_s, no new intent), else made again.
  Renewal renew(const TrackState& track, const simulator::Trajectory* current);
  /// The intent of `callsign` changed (a plan, a clearance): predicted again at its next renewal.
  void intent_changed(const std::string& callsign) { intent_changed_.insert(callsign); }
  /// The call signs whose intent changed since their last renewal.
  std::vector<std::string> changed_intents() const {
    return {intent_changed_.begin(), intent_changed_.end()};
  }
  /// `callsign` has no track yet: it is predicted at its first sample anyway.
  void forget_intent(const std::string& callsign) { intent_changed_.erase(callsign); }
  /// The track is gone.
  void forget_track(const std::string& track_id) { made_t_s_.erase(track_id); }

 private:
  /// The aircraft's flight from data time t_s while its pilot has not acted on the clearance in
  /// force yet (its plan does not show it, less than pilot_reaction_s since it was issued): the
  /// clearance flown from the pilot's reaction on (cleared_flight). nullopt otherwise, or when
  /// it could not be flown then.
  std::optional<simulator::Trajectory> flight_before_reaction(const TrackState& track, double t_s);

  const EngineSettings& settings_;
  const TrackPicture& picture_;
  const IntentBook& intents_;
  ServiceClock& clock_;
  simulator::TrajectoryPredictor& predictor_;
  std::map<std::string, double> made_t_s_;  ///< when each track's prediction was made
  std::set<std::string> intent_changed_;    ///< call signs
};

}  // namespace atc::service
