// A scripted controller's decisions: which advice to clear, when, and when a clearance ends.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "atc/icd/types.hpp"
#include "atc/simulator/atc_command.hpp"

namespace atc::service {

/// An instruction given (an ICD Clearance), with the words said for it (the resolution's text,
/// "CCA1234 climb to 9800 m").
struct ClearanceOrder : icd::Clearance {
  std::string text;
};

/// Decides, on data time, what a controller who accepts the advice clears. No DDS, no I/O.
///
/// Rules:
/// - An advisory is *new* for the controller when its first resolution is verified and differs
///   (call sign, kind, change within 1e-3, waypoint, target by half the change or more: the same
///   step again from the level or speed the first one reached) both from the one pending for its
///   conflict
///   and from the last one cleared for it. A new one is scheduled for data time
///   `advisory.time_ns + delay`, replacing any pending one of that conflict. A republication with
///   the pending one's instruction keeps its due time (taking the latest target and text); one
///   back to what was already cleared for the conflict drops the pending one.
/// - A pending clearance is dropped when its conflict ends (on_advisory_ended, or an advisory in
///   state kEnded), when its advisory changes to an unverified first resolution, to none or to
///   "no further instruction" (kind kNone: nothing to clear), and
///   when the aircraft's flight plan ends before it is due.
/// - One clearance per call sign (the Clearance topic is keyed by call sign): a new one replaces
///   the one in force. One that falls due with the instruction in force for its call sign (two
///   conflicts advising one instruction) is not issued again: it counts as cleared for its
///   conflict. When several fall due for one call sign in one advance(), only the last
///   (by due time, then by arrival) is issued: a keep-last reader would see either.
/// - When an aircraft's flight plan ends (disposed, or its writer gone), its clearance in force
///   is returned to be ended (disposed and unregistered, ICD "Time and identity"), and advisories
///   computed from a picture older than that end are ignored for that call sign, so that a
///   repeated call sign never inherits an old instruction.
/// - A clearance for an aircraft whose flight plan is not known is still issued: the advisory
///   shows the service sees the aircraft, and the plan may be published later (the simulator
///   publishes it, a gateway may never); an unknown plan therefore needs no notification, and
///   only the end of a plan is reported to the scheduler.
/// - The data clock never runs back: advance() with an earlier time changes nothing.
/// A clearance already given is never withdrawn except at its plan's end.
/// Not thread safe.
class ClearanceScheduler {
 public:
  /// `delay_s`: data seconds from an advisory's time to its clearance, finite and >= 0 (else
  /// std::invalid_argument). `issued_by`: the name written into each clearance.
  ClearanceScheduler(double delay_s, std::string issued_by);

  /// Takes a new or republished advisory (state kEnded: as on_advisory_ended); its first ranked
  /// resolution is what a controller acts on.
  void on_advisory(const icd::Advisory& advisory);
  /// The conflict ended or its advisory was disposed: its pending clearance is dropped and its
  /// history forgotten. The clearance in force stays (it is an instruction given).
  void on_advisory_ended(const std::string& conflict_id);
  /// The flight plan of `callsign` ended; `end_time_ns` is the data time of its last sample.
  /// Drops its pending clearances; returns the clearance in force for it, now ended, if any.
  std::optional<ClearanceOrder> on_flight_plan_ended(const std::string& callsign,
                                                     std::int64_t end_time_ns);
  /// Moves the data clock to `data_time_ns` and returns the clearances due by then, in due
  /// order, each with issued_time_ns its due time. They are in force from now on.
  std::vector<ClearanceOrder> advance(std::int64_t data_time_ns);

  /// The data clock: the latest time given to advance(); 0 before the first.
  std::int64_t now_ns() const noexcept { return now_ns_; }
  /// Clearances scheduled and not yet due.
  std::size_t pending() const noexcept;
  /// The clearance in force for `callsign`, if any.
  const ClearanceOrder* in_force(const std::string& callsign) const;

 private:
  /// What the controller did and will do about one conflict.
  struct ConflictRecord {
    std::optional<icd::Resolution> pending;
    std::int64_t due_ns = 0;
    std::uint64_t sequence = 0;  ///< arrival order of the pending one, to break due-time ties
    std::optional<icd::Resolution> cleared;
  };

  bool stale_for_callsign(const icd::Resolution& r, std::int64_t advisory_time_ns) const;

  std::int64_t delay_ns_;
  std::string issued_by_;
  std::int64_t now_ns_ = 0;
  std::uint64_t next_sequence_ = 0;
  std::map<std::string, ConflictRecord> conflicts_;    ///< by conflict id
  std::map<std::string, ClearanceOrder> in_force_;     ///< by call sign
  std::map<std::string, std::int64_t> plan_ended_ns_;  ///< by call sign, pruned after 1 h
};

/// "08:00:06" : the UTC time of day of a data time (ns since the Unix epoch).
std::string utc_time_of_day(std::int64_t time_ns);

/// One line of the controller's log for a clearance given:
/// "08:00:06 clear CCA1234 climb to 9800 m (conflict CCA1234~CES5678)". The words are the
/// resolution's text, or instruction_text() in metric levels when the text is empty.
std::string cleared_line(const ClearanceOrder& clearance);

/// One line for a clearance ended at data time `time_ns`:
/// "08:10:00 end CCA1234 climb to 9800 m (flight plan ended)".
std::string ended_line(const ClearanceOrder& clearance, std::int64_t time_ns);

}  // namespace atc::service
