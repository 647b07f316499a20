// atc-loop's check of the service's prediction of each cleared aircraft: what the service
// predicts for it when the clearance comes (its newest sample, its plan, the clearance applied:
// track_prediction's intent_aircraft, flown by the simulator's predictor) against where it flew,
// 60, 120 and 300 s later.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "atc/service/conflict_book.hpp"
#include "atc/service/track_picture.hpp"
#include "loss_classes.hpp"

namespace atc::service::loop {

/// The horizons measured, s after the clearance.
inline constexpr double kPredictionHorizonsS[] = {60.0, 120.0, 300.0};

/// What the service had of a cleared aircraft when its clearance came.
struct ClearedAircraft {
  TrackSample sample;                 ///< the newest heard at or before the clearance
  icd::FlightPlan plan;               ///< the newest heard at or before it (does not hold it yet)
  ClearanceInForce clearance;         ///< issued_t_s on the service's clock below (t0_ns)
  std::optional<double> filed_alt_m;  ///< the plan's level as first heard, for a resume
  double pilot_reaction_s = 0.0;      ///< after the clearance, as the service predicts it
  /// The aircraft's next clearance, s from the scenario's start: the prediction holds until then
  /// (it flies this clearance, not the next), so no later horizon is measured.
  std::optional<double> superseded_s;
};

/// The prediction's error at one horizon.
struct PredictionError {
  std::string callsign;
  simulator::CommandKind kind = simulator::CommandKind::kNone;
  double issued_s = 0.0;   ///< from the scenario's start
  double horizon_s = 0.0;  ///< after the clearance
  double h_m = 0.0;        ///< horizontal distance predicted to flown, m
  double v_m = 0.0;        ///< altitude predicted minus flown, m
};

/// The errors at each horizon that `truth` (the aircraft's true states, t_s from `start_ns`)
/// reaches before the clearance is superseded; none when the service could not fly the
/// clearance (the reason in *refusal).
std::vector<PredictionError> prediction_errors(const ClearedAircraft& cleared,
                                               const FlownTrack& truth, std::int64_t start_ns,
                                               std::string* refusal = nullptr);

/// Per horizon ("60", "120", "300"): n, and the horizontal and absolute vertical error's
/// median, 95th percentile (nearest rank) and maximum, m.
nlohmann::ordered_json summarize_errors(const std::vector<PredictionError>& errors);

}  // namespace atc::service::loop
