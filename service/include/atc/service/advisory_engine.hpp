// The advisory service without its DDS edge: each input (a track sample, a flight plan, a
// clearance, the passing of time) in, the conflicts and advisories to publish out.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "atc/policy/policy.hpp"
#include "atc/service/advisor_config.hpp"
#include "atc/service/conflict_book.hpp"
#include "atc/service/conflict_monitor.hpp"
#include "atc/service/resolution_advisor.hpp"
#include "atc/service/search_worker.hpp"
#include "atc/service/track_picture.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::service {

/// An advisory's instructions, by track id: its first-ranked verified command, and the command
/// it was verified together with.
using Instructions = std::vector<std::pair<std::string, simulator::AtcCommand>>;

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
  double conformance_h_m = 500.0;
  double conformance_v_m = 60.0;
  /// A conforming prediction is made again once it is this old, so that it keeps reaching the
  /// verification horizon (DESIGN.md, Horizons: 720 s for a loss advised 330 s ahead, verified
  /// to 300 s after it, "even from a prediction a few seconds old").
  double max_prediction_age_s = 30.0;
  double input_timeout_s = 10.0;  ///< wall seconds without an accepted sample: all advice ends
  double hysteresis_q = 0.05;
  /// Searches run on the engine's search thread (the service); false: each runs to its end when
  /// it is started, and its result is published at once (deterministic: tests).
  bool search_on_thread = true;

  /// The settings of a resolved configuration.
  static EngineSettings from(const AdvisorConfig& config);
};

/// A resolution as published: which aircraft, and the resolution.
struct PublishedResolution {
  std::string track_id;
  std::string callsign;
  Resolution resolution;
};

/// The data time (ns since the Unix epoch) of `t_s` on the service clock whose zero is
/// `epoch_ns`.
inline std::int64_t data_time_ns(std::int64_t epoch_ns, double t_s) {
  return epoch_ns + std::llround(t_s * 1e9);
}

/// An advisory to publish (or end).
struct AdvisoryUpdate {
  std::string conflict_id, track_a, track_b;
  double t_s = 0.0;      ///< data time of the picture it was computed from (service clock)
  double los_t_s = 0.0;  ///< the conflict's predicted first loss (service clock)
  simulator::Category category = simulator::Category::kCrossing;
  ConflictState state = ConflictState::kPredicted;
  Basis basis = Basis::kDqn;
  Unverified unverified = Unverified::kNone;  ///< why no verified resolution is first
  std::string trigger_track_id;  ///< the sample that caused it (kept by republications)
  std::int64_t trigger_time_ns = 0;
  std::int64_t trigger_arrival_ns = 0;  ///< that sample's reception time (compute_us from it)
  std::vector<PublishedResolution> ranked;
  bool republication = false;  ///< a later result for the same trigger (a finished search)
  bool ended = false;
};

struct EngineOutput {
  /// atm/conflicts samples: state kEnded is written once, then disposed and unregistered.
  std::vector<icd::Conflict> conflicts;
  std::vector<AdvisoryUpdate> advisories;
  bool empty() const { return conflicts.empty() && advisories.empty(); }
  /// Adds `more` after what is here.
  void append(EngineOutput more) {
    conflicts.insert(conflicts.end(), std::make_move_iterator(more.conflicts.begin()),
                     std::make_move_iterator(more.conflicts.end()));
    advisories.insert(advisories.end(), std::make_move_iterator(more.advisories.begin()),
                      std::make_move_iterator(more.advisories.end()));
  }
};

/// Counters for health.
struct EngineCounters {
  std::uint64_t predictions = 0;            ///< predictions made
  std::uint64_t conforming_samples = 0;     ///< accepted samples that needed no new prediction
  std::uint64_t advisories_computed = 0;    ///< advice computations (network or search)
  std::uint64_t dependants_reverified = 0;  ///< of them, because an earlier advisory changed
  std::uint64_t newcomers_reverified = 0;   ///< of them, because an aircraft came in near
  std::uint64_t unpredictable = 0;          ///< samples whose aircraft could not be predicted
  /// Published verified first resolutions kept first when the conflict was advised again.
  std::uint64_t verified_kept = 0;
  /// Published verified first resolutions that no longer verified when advised again.
  std::uint64_t verified_lost = 0;
  /// Searches whose result was taken (not advised again meanwhile).
  std::uint64_t searches_finished = 0;
  /// Verified resolutions of search results that did not verify on the picture of the time the
  /// result came, checked in turn while one would come first (published as not verified).
  std::uint64_t search_results_refuted = 0;
  /// Verified first advice held back (published as not verified) while an earlier conflict near
  /// it was searched.
  std::uint64_t advice_held_for_earlier = 0;
};

/// Not thread-safe: the service's loop owns it. `policy` may be null (search only) and must
/// outlive the engine.
class AdvisoryEngine {
 public:
  AdvisoryEngine(EngineSettings settings, const policy::Policy* policy);

  /// A track sample (arrival_ns set): validated; if accepted, its aircraft predicted again
  /// unless the sample conforms to its current prediction, checked against its neighbours, and
  /// the advice of its conflicts brought up to date.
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
  /// every conflict and advisory; stale tracks (track_timeout_s data seconds behind the data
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
  /// Blocks until the search thread is idle (tests).
  void wait_for_searches() { searches_.wait_idle(); }
  /// Lets the searches started since the last call run on the search thread: called once the
  /// output that started them is published (SearchWorker::release).
  void release_searches() { searches_.release(); }

  const TrackPicture& picture() const { return picture_; }
  const ConflictBook& book() const { return book_; }
  const ConflictMonitor& monitor() const { return monitor_; }
  const EngineCounters& counters() const { return counters_; }
  /// The published advisories, by conflict id.
  const std::map<std::string, AdvisoryUpdate>& advisories() const { return published_; }
  /// Conflicts whose published advisory has no verified resolution first and no search under
  /// way (health's conflicts_unverified).
  std::size_t unverified_conflicts() const;
  /// Data time of the service clock's zero (ns since the Unix epoch), once an input set it.
  std::optional<std::int64_t> epoch_ns() const { return epoch_ns_; }
  bool input_timed_out() const { return timed_out_; }
  /// Wall time of the last accepted sample (ns), 0 before the first.
  std::int64_t last_accepted_wall_ns() const { return last_accepted_wall_ns_; }
  /// The data time (ns) through which the engine has done all its work on its input, at wall
  /// time `wall_now_ns`: the newest accepted sample's time, but no later than each search under
  /// way allows, the data time it began at plus the wall time since (real-time operation would
  /// have moved the data on by that much meanwhile, and no more). 0 before the first sample.
  std::int64_t processed_through_ns(std::int64_t wall_now_ns) const;

 private:
  struct Flown;
  double clock_s(std::int64_t time_ns);
  std::optional<simulator::TrafficAircraft> aircraft_of(const TrackState& track);
  void predict(const TrackState& track, EngineOutput& out);
  void apply(const std::vector<BookEvent>& events, EngineOutput& out,
             const TrackSample* trigger = nullptr);
  /// Conflict c as its atm/conflicts sample (times on the data clock; `ended`: state kEnded).
  icd::Conflict conflict_sample(const TrackedConflict& c, bool ended) const;
  void advise(const TrackedConflict& c, double t_now_s, const TrackSample* trigger,
              EngineOutput& out);
  /// A published verified first resolution stays first while it still verifies (checked again
  /// in `picture`, unless its aircraft is now instructed by an earlier conflict): true if it was
  /// put back first of `ranked`.
  bool keep_verified_first(const std::string& conflict_id, const ConflictPicture& picture,
                           const Flown& flown, std::vector<Resolution>& ranked);
  /// A published "no further instruction" that no longer holds because an instruction it relied
  /// on went uncleared with its conflict (relied_on_): that instruction is put first of `ranked`
  /// as this conflict's own if it verifies (the controller was about to give it; another
  /// would withdraw it). True if it was.
  bool advise_relied_on(const std::string& conflict_id, const ConflictPicture& picture,
                        const Flown& flown, std::vector<Resolution>& ranked);
  /// Records what `ranked`, about to be published for conflict `conflict_id` on `picture`,
  /// relies on when its first is a verified "no further instruction": the uncleared
  /// instructions of the pair aircraft in `flown`.
  void remember_relied_on(const std::string& conflict_id, const ConflictPicture& picture,
                          const Flown& flown, const std::vector<Resolution>& ranked);
  void publish(AdvisoryUpdate update, EngineOutput& out);
  void end_advisory(const std::string& conflict_id, EngineOutput& out);
  /// Advises again the conflicts verified with an earlier conflict's first-ranked instruction
  /// that has changed or gone (the earlier one `conflict_id`; `changed`: its instructions before
  /// and now): those of `after_it` (it came before them before or now) still predicted, or with
  /// a resume due, that the change bears on (bears_on). `trigger`: the sample that changed it.
  void reverify_dependants(const std::string& conflict_id, const Instructions& changed,
                           const std::set<std::string>& after_it, const TrackSample* trigger,
                           EngineOutput& out);
  /// The advised conflicts that conflict `conflict_id`'s advisory comes before (comes_before).
  std::set<std::string> followers(const std::string& conflict_id) const;
  /// How far an aircraft's instruction may take it from its prediction at any instant: a level
  /// change by its change vertically, and kLevelChangeReachH times that along its track; no
  /// command not at all; any other by a searched command's reach.
  struct Reach {
    double h_m = 0.0, v_m = 0.0;
    void grow(const Reach& r) {
      h_m = std::max(h_m, r.h_m);
      v_m = std::max(v_m, r.v_m);
    }
  };
  static Reach reach_of(const simulator::AtcCommand& command);
  /// Whether instructions `changed` (to an aircraft, before or now) bear on advisory `d`: one is
  /// to an aircraft d instructs or checks (its pair, the partners of its verified resolutions),
  /// or its aircraft's prediction and one of those's come within the verification minima grown
  /// by both reaches before d's window ends (at the latest, a resume's: the detection horizon).
  /// d's aircraft reach by d's verified resolutions and by `instructed_reach`, the other
  /// advisories' instructions to them; with none verified, by a searched command's. Each
  /// aircraft flies within its reach of its prediction at every instant, so no other change can
  /// make d's verified resolutions fail.
  bool bears_on(const Instructions& changed, const AdvisoryUpdate& d,
                const std::map<std::string, Reach>& instructed_reach) const;
  /// Advises again the conflicts advised without aircraft `id` (first predicted now) whose pair
  /// flies within a command's reach of its prediction (kSearchReachH_m, kSearchReachV_m): a
  /// resolution verified before it was known may lead into it (a climb into its level beside
  /// the pair, though the pair's predictions never come near it).
  void reverify_near(const std::string& id, double t_now_s, const TrackSample* trigger,
                     EngineOutput& out);
  /// Earlier conflicts' first-ranked resolutions as flown, kept alive while a picture is used.
  /// Earlier conflicts' instructions and the aircraft flown with them so far (a picture's).
  struct Flown {
    std::map<std::string, simulator::AtcCommand> instructed;  ///< by track id
    std::deque<simulator::Trajectory> trajectories;
    std::map<std::string, simulator::TrafficAircraft> aircraft;
    std::map<std::string, const simulator::Trajectory*> substitute;  ///< null: not flown
    /// The same flights with the instruction begun the time to act after the picture's time,
    /// when it may be cleared and flown at the latest (absent: not flown so).
    std::map<std::string, const simulator::Trajectory*> late;
    /// Instructed aircraft in a conflict with a pair aircraft whose loss comes first: that
    /// conflict's advice answers for the two, with the instruction in place.
    std::set<std::string> answered;
    /// How aircraft `id` is checked against: its flights with its instruction if flown (the
    /// later may be null), and `prediction`, unless it is answered for. An instruction not
    /// cleared yet may never be flown: its conflict may end first, resolved by another's
    /// clearance, and a resolution verified only with it in place was lost then.
    std::array<const simulator::Trajectory*, 3> flights_of(
        const std::string& id, const simulator::Trajectory* prediction) const;
  };
  /// The aircraft `id` flying its instruction in `flown` (flown on first need, from its sample
  /// on and from the time to act later: flown.late), or nullptr when it has none or it cannot
  /// be flown.
  const simulator::Trajectory* flown_with_instruction(const std::string& id, Flown& flown);
  /// Whether `command`, leading to `target` (0: not known or none), is the clearance in force
  /// for `callsign` (it is in the aircraft's plan): same_instruction. A second climb of the same
  /// size to the next level is not the first.
  bool in_force(const std::string& callsign, const simulator::AtcCommand& command,
                double target = 0.0) const;
  /// Whether advisory `a` (conflict `id`) is solved before conflict c, and c verified with its
  /// instructions as flown: in the order of their losses; a resume after every other resolution
  /// (it must not break what another conflict was advised, and waits until that is cleared),
  /// and after the resumes published verified before it (an order that does not change: two
  /// resumes verified each with the other as flown were cleared one without the other). The
  /// others are not verified with an uncleared resume: it was verified with theirs.
  bool comes_before(const std::string& id, const AdvisoryUpdate& a, const TrackedConflict& c) const;
  /// The conflicts whose published first resolution is a verified resume, and the order in
  /// which each was first published so (comes_before).
  std::map<std::string, std::uint64_t> resume_order_;
  std::uint64_t resumes_published_ = 0;
  /// What the advisories that come before c (comes_before) instruct.
  struct EarlierInstructions {
    /// Their first-ranked verified commands, and the partner commands those were verified
    /// together with (a cluster), by the track they instruct.
    std::map<std::string, simulator::AtcCommand> by_track;
    /// Partner commands that c advises (c is the partner's conflict with the pair aircraft not
    /// instructed by the resolution verified with it, else the partner's next conflict by loss
    /// time after that one; no earlier advisory gives it as its own): it comes first when it
    /// verifies. The conflicts whose losses come before c's take it as flown (by_track), every
    /// other once c gives it.
    std::map<std::string, simulator::AtcCommand> planned;
  };
  EarlierInstructions instructions_before(const TrackedConflict& c) const;
  std::optional<ConflictPicture> picture_of(const TrackedConflict& c, double t_now_s, Flown& flown);
  /// The aircraft in another predicted conflict with c's track_a (bit 1), track_b (bit 2) or
  /// both (3: c's pair is in a cluster).
  std::map<std::string, int> conflict_partners(const TrackedConflict& c) const;
  /// c's pair is in a cluster: the other advised conflicts of its aircraft are advised again
  /// now (those advised before the cluster formed were asked of the network), each once.
  void search_cluster(const TrackedConflict& c, double t_now_s, const TrackSample* trigger,
                      EngineOutput& out);
  policy::Observation observation_of(const TrackState& track) const;
  double now_s() const;

  EngineSettings settings_;
  const policy::Policy* policy_;
  TrackPicture picture_;
  ConflictMonitor monitor_;
  ConflictBook book_;
  ResolutionAdvisor advisor_;
  simulator::TrajectoryPredictor predictor_;
  std::optional<std::int64_t> epoch_ns_;
  std::int64_t last_accepted_wall_ns_ = 0;
  bool timed_out_ = false;
  std::map<std::string, double> prediction_made_t_s_;  ///< by track id
  /// Call signs whose plan or clearance changed: their tracks are predicted at the next sample.
  std::set<std::string> intent_changed_;
  std::map<std::string, ClearanceInForce> clearances_;  ///< in force, by call sign
  /// The level of each plan as last seen with no clearance in force: what a resume returns to.
  struct FiledLevel {
    double alt_m = 0.0;
    std::int64_t since_ns = 0;     ///< the time of the first plan that showed it
    std::optional<double> before;  ///< the level it replaced
  };
  std::map<std::string, FiledLevel> filed_alt_m_;  ///< by call sign
  std::optional<double> filed_alt_of(const std::string& callsign) const;
  std::map<std::string, AdvisoryUpdate> published_;  ///< by conflict id
  std::map<std::string, double> asked_t_s_;          ///< last advice computation
  /// A search under way on the search thread.
  struct Searching {
    std::uint64_t generation = 0;
    std::int64_t began_data_ns = 0;  ///< the newest accepted sample's time when it began
    std::int64_t began_wall_ns = 0;
  };
  std::map<std::string, Searching> searching_;  ///< by conflict id, until its result is published
  /// Finished searches whose results wait for an earlier conflict's search (waits_for_earlier),
  /// by conflict id.
  std::map<std::string, std::unique_ptr<SearchJob>> results_;
  /// The aircraft that an instruction yet to be found for any of `instructed` may bear on: they
  /// and those whose predictions come within a command's reach of theirs (kSearchReachH_m,
  /// kSearchReachV_m) within the prediction horizon.
  std::set<std::string> involved_with(const std::set<std::string>& instructed) const;
  /// A conflict with an earlier loss near c (its pair involved with c's) has advice still to
  /// come: it is being searched, its own first advice is held, or it is within the advice
  /// horizon and not asked yet (an aircraft of it or near it settling: at a picture's first
  /// second, a later conflict's climb was verified, and replaced 0.5 s later when the earlier
  /// one's descent into that level came). c's first verified advice and its search's result
  /// wait for it (DESIGN's order of losses), rather than be published and replaced a moment
  /// later.
  bool waits_for_earlier(const TrackedConflict& c) const;
  /// Conflicts whose first verified advice was held (waits_for_earlier), until advised again.
  std::set<std::string> held_;
  /// By conflict id: the uncleared instructions of its pair aircraft that its published "no
  /// further instruction" relies on (remember_relied_on).
  std::map<std::string, Instructions> relied_on_;
  /// Advises again, in the order of their losses, the held conflicts that no longer wait.
  EngineOutput advise_held();
  /// Whether conflict `conflict_id`'s advisory has a verified first resolution out.
  bool verified_first_published(const std::string& conflict_id) const;
  /// Advice computations (and ends) per conflict: a search's result is taken only if none came
  /// after the one that started it.
  std::map<std::string, std::uint64_t> generation_;
  /// Starts the search that `pending` (advise()'s kPending on `picture`) calls for, superseding
  /// any under way for c.
  void start_search(const TrackedConflict& c, const ConflictPicture& picture, const Flown& flown,
                    const Advice& pending);
  /// Drops the conflict's search under way, if any: a later advice supersedes it.
  void stop_search(const std::string& conflict_id);
  /// A published first resolution checked again on `picture` (its earlier instructions in
  /// `flown`) as it was verified: alone, with the other pair aircraft's command, or with a
  /// partner's. A command that an earlier conflict now gives the same aircraft is taken as given
  /// (flown in the picture), and the rest checked with it. Not verified if an aircraft it
  /// instructs is instructed otherwise by an earlier conflict now, or the partner is no longer
  /// one. Verified: `first` as published, with the closest approach of now.
  Resolution check_again(const ConflictPicture& picture, const Flown& flown,
                         const Resolution& first);
  /// How far a searched command may take an aircraft from its prediction: the aircraft within
  /// it of the pair's and partners' predictions are those a search checks its what-ifs against
  /// (a 6 NM offset, a direct-to cutting a corner; the largest level change, 1500 m). The result
  /// is checked again with the spatial index's neighbours before it is published.
  static constexpr double kSearchReachH_m = 50e3;
  static constexpr double kSearchReachV_m = 1600.0;
  /// Metres along the track per metre of level change: at one CAS the true airspeed changes
  /// about 1.8 % per 300 m at FL300 (ISA), 4.4 m/s of 240, 2.8 km over a window of 630 s; a
  /// third more for the acceleration and the descent's schedule.
  static constexpr double kLevelChangeReachH = 12.0;
  std::int64_t newest_accepted_ns_ = 0;  ///< data time of the newest accepted sample
  /// Both aircraft of the conflict, and every aircraft whose prediction comes near theirs before
  /// the window's end, have been in the picture EngineSettings::settle_s: it may be advised.
  bool settled(const TrackedConflict& c) const;
  /// The aircraft's flight from data time t_s while its pilot has not acted on the clearance in
  /// force yet (its plan does not show it, less than pilot_reaction_s since it was issued): the
  /// clearance flown from the pilot's reaction on (cleared_flight). nullopt otherwise, or when
  /// it could not be flown then.
  std::optional<simulator::Trajectory> flight_before_reaction(
      const TrackState& track, double t_s, const simulator::PredictionSettings& settings);
  /// The track of the aircraft with this call sign (`track_id` tried first), or nullptr.
  const TrackState* track_flying(const std::string& callsign, const std::string& track_id) const;
  /// Predicted, settled and within advise_before_s of its loss at t_now_s: it may be advised.
  bool advisable(const TrackedConflict& c, double t_now_s) const;
  std::int64_t wall_now_ns_ = 0;      ///< the latest wall time an input brought
  std::set<std::string> clustering_;  ///< conflicts advised in the cluster pass under way
  EngineCounters counters_;
  SearchWorker searches_;  ///< last: its thread stops first
};

}  // namespace atc::service
