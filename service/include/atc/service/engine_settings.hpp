// The advisory engine's settings: the picture's, detection's and advice's, the horizons, and
// how predictions and advice are kept up to date.
#pragma once

#include "atc/service/advisor_config.hpp"
#include "atc/service/conflict_monitor.hpp"
#include "atc/service/resolution_advisor.hpp"
#include "atc/service/track_picture.hpp"
#include "atc/service/track_prediction.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::service {

struct EngineSettings {
  PictureSettings picture;
  MonitorSettings monitor;
  AdviceSettings advice;
  double predict_horizon_s = simulator::kPredictionHorizonS;
  double dt_s = 5.0;  ///< the predictions' time grid
  double advise_before_s = 330.0;
  /// No advice for a conflict until both its aircraft have been in the picture this long in
  /// data time (the service's start, a feed's return, a new scenario's traffic arriving while
  /// the last one's is still there): advice computed from their first samples, before their
  /// neighbours' have come, is verified against too little.
  double settle_s = 1.0;
  /// A clearance is predicted flown this long after it was issued until the plan shows it
  /// (advice.pilot_reaction_s): applied at once, a lateral manoeuvre was predicted a pilot's
  /// reaction ahead of its flight, 1.1 km at 60 s (p95 of the held-out set's offsets and resumes).
  double pilot_reaction_s = 5.0;
  /// A conflict no longer predicted ends this long after, unless predicted again (ConflictBook).
  double end_hold_s = 5.0;
  double reask_interval_s = 60.0;
  /// The ground velocity a track without a plan is predicted with (input.state_velocity).
  StateVelocity state_velocity = StateVelocity::kReported;
  double conformance_h_m = 500.0;
  double conformance_v_m = 60.0;
  /// A conforming prediction is made again once it is this old, so that it keeps reaching the
  /// verification horizon (DESIGN.md, Horizons: 720 s for a loss advised 330 s ahead, verified
  /// to 300 s after it, "even from a prediction a few seconds old").
  double max_prediction_age_s = 30.0;
  double input_timeout_s = 10.0;  ///< wall seconds without an accepted sample: all advice ends
  /// The feed is replayed faster than real time (atc-shadow run: atc-advisor --fast-time): the
  /// wall clock all but stands still, so a silence of the whole feed is also seen in data time
  /// (AdvisoryEngine::on_track).
  bool fast_time = false;
  double hysteresis_q = 0.05;
  /// Searches run on the engine's search thread (the service); false: each runs to its end when
  /// it is started, and its result is published at once (deterministic: tests).
  bool search_on_thread = true;

  /// The predictions' horizon and grid, for the predictor.
  simulator::PredictionSettings prediction() const { return {predict_horizon_s, dt_s, true}; }
  /// The settings of a resolved configuration, with its aircraft type table read (@throws
  /// common::InputError naming the file and line when it cannot be).
  static EngineSettings from(const AdvisorConfig& config);
};

}  // namespace atc::service
