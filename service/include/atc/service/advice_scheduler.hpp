// Which conflicts are advised when, and what is published: the conflicts' samples and their
// advisories, in the order of their losses; advice held while an earlier conflict near it is to
// come; the advice verified with an instruction that changed, advised again; searches started,
// and their results checked again before they are published.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "atc/policy/policy.hpp"
#include "atc/service/advice_trigger.hpp"
#include "atc/service/advisory_ledger.hpp"
#include "atc/service/advisory_update.hpp"
#include "atc/service/command_reach.hpp"
#include "atc/service/conflict_book.hpp"
#include "atc/service/conflict_monitor.hpp"
#include "atc/service/engine_counters.hpp"
#include "atc/service/engine_settings.hpp"
#include "atc/service/first_resolution_keeper.hpp"
#include "atc/service/intent_book.hpp"
#include "atc/service/resolution_advisor.hpp"
#include "atc/service/search_worker.hpp"
#include "atc/service/service_clock.hpp"
#include "atc/service/track_picture.hpp"
#include "atc/service/what_if_world.hpp"

namespace atc::service {

/// Not thread-safe: the engine's (its searches run on their own thread). Everything it is given
/// must outlive it; `policy` may be null (search only).
class AdviceScheduler {
 public:
  AdviceScheduler(const EngineSettings& settings, const policy::Policy* policy,
                  const TrackPicture& picture, const ConflictMonitor& monitor,
                  const ConflictBook& book, const IntentBook& intents, const ServiceClock& clock,
                  simulator::TrajectoryPredictor& predictor, EngineCounters& counters);

  /// The book's events published: each conflict's sample, and its advisory advised, brought up
  /// to date or ended. `trigger`: the sample that caused them (null: time-driven).
  void apply(const std::vector<BookEvent>& events, EngineOutput& out,
             const AdviceTrigger* trigger = nullptr);
  /// After a sample of `track_id` (its `trigger`): its conflicts that have come within the
  /// advice horizon or are due to be asked again, and the unadvised ones near them with earlier
  /// losses, advised in the order of their losses.
  void advise_due(const std::string& track_id, const AdviceTrigger& trigger, EngineOutput& out);
  /// Advises again the conflicts advised without aircraft `id` (first predicted now) whose pair
  /// flies within a command's reach of its prediction (kSearchReachH_m, kSearchReachV_m): a
  /// resolution verified before it was known may lead into it (a climb into its level beside
  /// the pair, though the pair's predictions never come near it).
  void reverify_near(const std::string& id, double t_now_s, const AdviceTrigger* trigger,
                     EngineOutput& out);
  /// Every advisory ends (the input timed out).
  void end_all(EngineOutput& out);
  /// The results of the searches finished (AdvisoryEngine::collect_searches).
  EngineOutput collect_searches(std::size_t at_most);
  /// Advises again, in the order of their losses, the held conflicts that no longer wait.
  EngineOutput advise_held();
  void wait_for_searches() { searches_.wait_idle(); }
  void release_searches() { searches_.release(); }
  /// AdvisoryEngine::set_publisher.
  void set_publisher(std::function<void(const EngineOutput&)> publish) {
    publisher_ = std::move(publish);
  }

  const AdvisoryLedger& ledger() const { return ledger_; }

 private:
  /// Predicted, settled and within advise_before_s of its loss at t_now_s: it may be advised.
  bool advisable(const TrackedConflict& c, double t_now_s) const;
  /// Both aircraft of the conflict, and every aircraft whose prediction comes near theirs before
  /// the window's end, have been in the picture EngineSettings::settle_s: it may be advised.
  bool settled(const TrackedConflict& c) const;
  /// Conflict c as its atm/conflicts sample (times on the data clock; `ended`: state kEnded).
  icd::Conflict conflict_sample(const TrackedConflict& c, bool ended) const;
  void advise(const TrackedConflict& c, double t_now_s, const AdviceTrigger* trigger,
              EngineOutput& out);
  void publish(AdvisoryUpdate update, EngineOutput& out);
  void end_advisory(const std::string& conflict_id, EngineOutput& out);
  /// Advises again the conflicts verified with an earlier conflict's first-ranked instruction
  /// that has changed or gone (the earlier one `conflict_id`; `changed`: its instructions before
  /// and now): those of `after_it` (it came before them before or now) still predicted, or with
  /// a resume due, that the change bears on (bears_on). `trigger`: the sample that changed it.
  void reverify_dependants(const std::string& conflict_id, const Instructions& changed,
                           const std::set<std::string>& after_it, const AdviceTrigger* trigger,
                           EngineOutput& out);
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
  /// c's pair is in a cluster: the other advised conflicts of its aircraft are advised again
  /// now (those advised before the cluster formed were asked of the network), each once.
  void search_cluster(const TrackedConflict& c, double t_now_s, const AdviceTrigger* trigger,
                      EngineOutput& out);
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
  /// Starts the search that `pending` (advise()'s kPending on `picture`) calls for, superseding
  /// any under way for c.
  void start_search(const TrackedConflict& c, const ConflictPicture& picture,
                    const InstructedFlights& flown, const Advice& pending);
  /// Drops the conflict's search under way, if any: a later advice supersedes it.
  void stop_search(const std::string& conflict_id);

  const EngineSettings& settings_;
  const TrackPicture& picture_;
  const ConflictMonitor& monitor_;
  const ConflictBook& book_;
  const ServiceClock& clock_;
  EngineCounters& counters_;
  AdvisoryLedger ledger_;
  WhatIfWorld world_;
  ResolutionAdvisor advisor_;
  FirstResolutionKeeper keeper_;
  std::set<std::string> clustering_;  ///< conflicts advised in the cluster pass under way
  std::function<void(const EngineOutput&)> publisher_;  ///< none: all output returned
  SearchWorker searches_;                               ///< last: its thread stops first
};

}  // namespace atc::service
