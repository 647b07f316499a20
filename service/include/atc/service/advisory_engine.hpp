// The advisory service without its DDS edge: each input (a track sample, a flight plan, a
// clearance, the passing of time) in, the conflicts and advisories to publish out. The engine
// takes each input to its part: the picture of tracks and plans, the intents, the predictions,
// detection and the conflicts' book, and the advice scheduler.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "atc/policy/policy.hpp"
#include "atc/service/advice_scheduler.hpp"
#include "atc/service/advisory_update.hpp"
#include "atc/service/conflict_book.hpp"
#include "atc/service/conflict_monitor.hpp"
#include "atc/service/engine_counters.hpp"
#include "atc/service/engine_settings.hpp"
#include "atc/service/intent_book.hpp"
#include "atc/service/prediction_scheduler.hpp"
#include "atc/service/service_clock.hpp"
#include "atc/service/track_picture.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::service {

/// Not thread-safe: the service's loop owns it. `policy` may be null (search only) and must
/// outlive the engine. Neither copied nor moved: its parts hold references to each other.
class AdvisoryEngine {
 public:
  AdvisoryEngine(EngineSettings settings, const policy::Policy* policy);
  AdvisoryEngine(const AdvisoryEngine&) = delete;
  AdvisoryEngine& operator=(const AdvisoryEngine&) = delete;

  /// A track sample (arrival_ns set): validated; if accepted, its aircraft predicted again
  /// unless the sample conforms to its current prediction, checked against its neighbours, and
  /// the advice of its conflicts brought up to date.
  ///
  /// In fast time (EngineSettings::fast_time) a sample input_timeout_s or more of data time
  /// after the newest accepted one, and too far ahead of the data clock to be accepted, is held
  /// until the next: if that one is no more than max_ahead_s before it (the feed goes on from
  /// it), the whole feed was silent for the input timeout, as live operation would have seen by
  /// the wall clock, and the held sample starts a new picture (after the input timeout's ends);
  /// otherwise it is refused as too far ahead (a sample with a bad time cannot empty the picture
  /// alone). A sample held when the feed ends is not taken.
  EngineOutput on_track(const TrackSample& sample, std::int64_t wall_now_ns);
  /// A track sample refused before it became a TrackSample (too_long, by the DDS reader):
  /// counted as received and rejected.
  void on_rejected_track(RejectReason reason) { picture_.count_rejection(reason); }
  /// A track that ended (disposed, or its writer gone): its conflicts end.
  EngineOutput on_track_ended(const std::string& track_id);
  /// A flight plan: nullopt if taken, else why it was refused (the field). Its track is
  /// predicted again with it by predict_new_plans(), or at its next sample.
  std::optional<std::string> on_flight_plan(const icd::FlightPlan& plan);
  /// The aircraft whose plan changed since the last call are predicted with it now, from their
  /// newest samples, as a clearance is: a manoeuvre or a resume that brings a conflict is seen
  /// when its plan comes, not a report later (DESIGN's pop-up conflicts). One whose plan ended is
  /// predicted at its next sample.
  EngineOutput predict_new_plans();
  void on_flight_plan_ended(const std::string& callsign);
  /// A clearance given (its issued_time_ns in data time): its aircraft is predicted with it at
  /// once (from its newest sample), and its conflicts change accordingly.
  EngineOutput on_clearance(const icd::Clearance& clearance);
  void on_clearance_ended(const std::string& callsign);
  /// Time passes (call at least once a second): no input for input_timeout_s of wall time ends
  /// every conflict and advisory and empties the picture (the feed's next samples start a new
  /// one, whatever their data time); stale tracks (track_timeout_s data seconds behind the data
  /// clock, or silent for input_timeout_s of wall time) are dropped; conflicts advance their
  /// life.
  EngineOutput tick(std::int64_t wall_now_ns);
  /// The results of the searches finished on the search thread (called by tick(), and by the
  /// service's loop as often as it can): each replaces its conflict's advisory unless the
  /// conflict was advised again since the search began; the verified resolution that would come
  /// first is checked again on the picture of now (and the next, while one fails). At most
  /// `at_most` results are published, the rest wait for the next call in their order: the
  /// service's loop takes one a batch (each may cost a picture, its checks and its dependants'
  /// advice: three of a cluster at once held a batch of 5,000 aircraft's samples 22 ms, two
  /// loops running beside it).
  EngineOutput collect_searches(std::size_t at_most = std::numeric_limits<std::size_t>::max());
  /// Whether a search is under way (its result not collected yet): it holds the data time
  /// processed through back to its start plus its wall time.
  bool searches_under_way() const { return !advice_.ledger().searching.empty(); }
  /// Each advisory made is given to `publish` at once, with the output before it, rather than
  /// returned with all the output of the input that caused it: a new conflict's first advisory
  /// then does not wait for the dependants' advice its sample also causes (one sample of the
  /// Swiss day under the default minima caused 26 advice computations, 15 ms). Each call then
  /// returns what is left. Not set (tests): everything is returned.
  void set_publisher(std::function<void(const EngineOutput&)> publish) {
    advice_.set_publisher(std::move(publish));
  }
  /// Blocks until the search thread is idle (tests).
  void wait_for_searches() { advice_.wait_for_searches(); }
  /// Lets the searches started since the last call run on the search thread: called once the
  /// output that started them is published (SearchWorker::release).
  void release_searches() { advice_.release_searches(); }

  const TrackPicture& picture() const { return picture_; }
  const ConflictBook& book() const { return book_; }
  const ConflictMonitor& monitor() const { return monitor_; }
  const EngineCounters& counters() const { return counters_; }
  /// The published advisories, by conflict id.
  const std::map<std::string, AdvisoryUpdate>& advisories() const {
    return advice_.ledger().published;
  }
  /// Conflicts whose published advisory has no verified resolution first and no search under
  /// way (health's conflicts_unverified).
  std::size_t unverified_conflicts() const { return advice_.ledger().unverified_conflicts(); }
  /// Data time of the service clock's zero (ns since the Unix epoch), once an input set it.
  std::optional<std::int64_t> epoch_ns() const { return clock_.epoch_ns(); }
  bool input_timed_out() const { return timed_out_; }
  /// Wall time of the last accepted sample (ns), 0 before the first.
  std::int64_t last_accepted_wall_ns() const { return clock_.last_accepted_wall_ns(); }
  /// The data time (ns) through which the engine has done all its work on its input, at wall
  /// time `wall_now_ns`: the newest accepted (or held) sample's time, but no later than each search
  /// under way allows, the data time it began at plus the wall time since (real-time operation
  /// would have moved the data on by that much meanwhile, and no more). 0 before the first sample.
  std::int64_t processed_through_ns(std::int64_t wall_now_ns) const;

 private:
  /// on_track's work on one sample, held or not.
  void take(const TrackSample& sample, std::int64_t wall_now_ns, EngineOutput& out);
  /// Whether `sample` comes after a silence of the whole feed in data time (on_track).
  bool after_silence(const TrackSample& sample) const;
  /// The input timed out: every conflict and advisory ends, the picture empties.
  void time_out(EngineOutput& out);
  /// The track's aircraft predicted again if its sample calls for it (PredictionScheduler), its
  /// conflicts detected and published.
  void predict(const TrackState& track, EngineOutput& out);
  /// The track is gone: its prediction and conflicts.
  void forget_track(const std::string& track_id, EngineOutput& out);

  EngineSettings settings_;
  ServiceClock clock_;
  TrackPicture picture_;
  ConflictMonitor monitor_;
  ConflictBook book_;
  simulator::TrajectoryPredictor predictor_;
  IntentBook intents_;
  PredictionScheduler predictions_;
  EngineCounters counters_;
  bool timed_out_ = false;
  std::optional<TrackSample> held_;  ///< fast time: a sample after a silence, until the next
  AdviceScheduler advice_;           ///< last: its search thread stops first
};

}  // namespace atc::service
