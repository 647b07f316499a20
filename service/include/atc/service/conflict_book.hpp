// The life of each conflict as the controller sees it (DESIGN.md, "A conflict's life"):
// PREDICTED while its loss is predicted; RESOLVING once a clearance for it is in force and the
// prediction with it is clear; a resume is due once the closest approach has passed; ENDED once
// the resume is cleared, 300 s after the closest approach, or when its aircraft or the input
// are gone.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "atc/icd/types.hpp"
#include "atc/service/conflict_monitor.hpp"
#include "atc/simulator/atc_command.hpp"

namespace atc::service {

using icd::ConflictState;

/// A clearance in force (ICD Clearance), as the book needs it.
struct ClearanceInForce {
  std::string callsign;
  std::string track_id;
  simulator::CommandKind kind = simulator::CommandKind::kNone;
  double change = 0.0;      ///< SI, signed as simulator::AtcCommand::change
  std::string conflict_id;  ///< the advisory it answers; "" if none
  double issued_t_s = 0.0;  ///< data time it was issued
  double target = 0.0;      ///< the resulting level (m) or CAS (m/s); 0 where not applicable
  std::string waypoint;     ///< direct-to: the fix
};

/// One conflict in the book.
struct TrackedConflict {
  DetectedConflict detected;  ///< as last predicted (kept while resolving)
  ConflictState state = ConflictState::kPredicted;
  /// The clearance that resolves it (RESOLVING), when known.
  std::optional<ClearanceInForce> clearance;
  bool resume_due = false;  ///< RESOLVING and past the closest approach: advise a resume
  /// PREDICTED, but its loss no longer predicted since this data time: it ends once the book's
  /// end hold has passed, unless predicted again before (ConflictBook).
  std::optional<double> not_predicted_since_s;
};

/// What a call did to a conflict: it is to be published (new, or its state or content
/// changed), or it ended (to be written once with CONFLICT_ENDED, then disposed and
/// unregistered, with its advisory).
struct BookEvent {
  enum class Kind { kPublish, kEnd } kind = Kind::kPublish;
  TrackedConflict conflict;
};

/// Not thread-safe.
class ConflictBook {
 public:
  /// A conflict is resumed (ended) this long after its closest approach at the latest.
  static constexpr double kEndAfterCpaS = 300.0;

  /// `end_hold_s`: how long a conflict whose loss is no longer predicted, with no clearance for
  /// it, is kept before it ends (data seconds, >= 0; 0: at once). A marginal conflict (closest
  /// approach 9,970 m) flickers out and back with the tracks' noise; ended at once, its advice
  /// ended and the advice of a later conflict that relied on its instruction was replaced.
  explicit ConflictBook(double end_hold_s = 0.0);

  /// How a conflict that the monitor clears ends: after the end hold (its tracks' noise may
  /// bring it back), or at once (an aircraft gone; a new intent, a plan or a clearance, that
  /// clears it for good).
  enum class Ends { kAfterHold, kAtOnce };
  /// The monitor's events at data time t_now_s. Appeared or changed: published (PREDICTED; a
  /// RESOLVING conflict whose loss is predicted again goes back to PREDICTED; one in its end
  /// hold is out of it, and published again). Cleared: RESOLVING if a clearance for it is in
  /// force (one naming its id, or one to either of its aircraft issued since it was detected),
  /// else in its end hold (nothing published, then ENDED by advance()) or ENDED at once.
  std::vector<BookEvent> on_detection(const std::vector<ConflictEvent>& events, double t_now_s,
                                      Ends ends = Ends::kAfterHold);
  /// Aircraft `track_id` is gone (its track ended or dropped): its conflicts in their end hold end
  /// now (the monitor's events end the others).
  std::vector<BookEvent> on_aircraft_gone(const std::string& track_id);
  /// A clearance given (or changed). A resume to an aircraft of a conflict whose resume is due
  /// ends that conflict; a conflict in its end hold that the clearance is for is RESOLVING.
  std::vector<BookEvent> on_clearance(const ClearanceInForce& clearance);
  /// A clearance withdrawn (disposed, or its aircraft's flight plan gone).
  void on_clearance_ended(const std::string& callsign);
  /// Time passes: a RESOLVING conflict past its closest approach has its resume due (published);
  /// any conflict kEndAfterCpaS past its closest approach ends; one in its end hold ends once
  /// the hold has passed (RESOLVING if a clearance for it came meanwhile).
  std::vector<BookEvent> advance(double t_now_s);
  /// Every conflict ends (the input stopped: no stale advice may stand).
  std::vector<BookEvent> end_all();

  const std::map<std::string, TrackedConflict>& conflicts() const { return conflicts_; }

 private:
  std::optional<ClearanceInForce> clearance_for(const DetectedConflict& c) const;
  /// A conflict whose loss is no longer predicted: RESOLVING if a clearance is for it (true,
  /// event added), else nothing (false).
  bool resolving_by_clearance(TrackedConflict& c, std::vector<BookEvent>& out) const;

  double end_hold_s_;

  std::map<std::string, TrackedConflict> conflicts_;
  std::map<std::string, ClearanceInForce> clearances_;  ///< in force, by call sign
};

}  // namespace atc::service
