// What atc-loop heard of the advice for each conflict of one scenario, and the figures of it:
// first advisory, first verified resolution and its lead, verified resolutions withdrawn.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "atc/simulator/atc_command.hpp"

namespace atc::service::loop {

/// An advisory's first-ranked resolution, as heard.
struct FirstResolution {
  std::string track_id;
  simulator::AtcCommand command;
  bool verified = false;
};

/// The same instruction: one aircraft, one kind, the same change within 1e-3 (m or m/s); or no
/// further instruction in both (kNone), whichever pair member each names.
bool same_instruction(const FirstResolution& a, const FirstResolution& b);

/// One advisory sample heard (times in data seconds from the scenario's start).
struct AdvisoryHeard {
  std::string conflict_id;
  double t_s = 0.0;      ///< Advisory.time_ns: the picture it was computed from
  double los_t_s = 0.0;  ///< Advisory.los_time_ns
  bool resume = false;   ///< basis RESUME (the way back after the conflict, not a resolution)
  bool ended = false;    ///< state ENDED, or disposed
  std::optional<FirstResolution> first;
  /// atc-loop's data time when it heard it: an end's time (an ended advisory's time_ns is its
  /// last advice's, which may be seconds before the end).
  double heard_t_s = 0.0;
};

/// One clearance heard.
struct ClearanceHeard {
  std::string conflict_id;  ///< the advisory it answers
  double issued_t_s = 0.0;
};

/// The advice of one conflict over the scenario.
struct ConflictAdvice {
  std::string conflict_id;
  double first_advisory_t_s = 0.0;
  std::optional<double> first_verified_t_s;  ///< the first advisory with a verified first
  std::optional<double> verified_lead_s;     ///< its predicted loss minus its time
  std::size_t clearances = 0;
  /// A verified first resolution replaced (by another, an unverified one or none) while no
  /// clearance answered the conflict and the conflict had not ended, each time it happened.
  std::size_t withdrawn_verified = 0;
};

/// The data time by which one program's messages may precede another's under the loop's pacing
/// (atc-sim's --pace-margin): the service's picture time (its median clock) trails the newest
/// sample, which the controller's clock may have reached.
inline constexpr double kProgramsSkewS = 1.0;

/// The advice of every conflict advised in a scenario, in order of first advisory. Advisories
/// in the order they were heard; a clearance counts for an advisory computed at or after its
/// issue time less kProgramsSkewS (whatever order the two topics were heard in), and so does the
/// conflict's end: a replacement that close to either is part of that change. Resume advisories
/// are not resolutions: they neither make a conflict verified nor withdraw anything; a conflict
/// heard only ended or resuming (advised before the advisories given) is not summarized. A "no
/// further instruction" replaced by the instruction another conflict's advisory last advised
/// verified first (one of those it was separated by, now the conflict's own) withdraws nothing:
/// the instruction to give is the same.
std::vector<ConflictAdvice> summarize_advice(const std::vector<AdvisoryHeard>& advisories,
                                             const std::vector<ClearanceHeard>& clearances);

}  // namespace atc::service::loop
