// An advisory as the engine publishes it and keeps it, and what each input gives to publish.
#pragma once

#include <cstdint>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "atc/icd/types.hpp"
#include "atc/service/advice_trigger.hpp"
#include "atc/service/conflict_book.hpp"
#include "atc/service/resolution_advisor.hpp"

namespace atc::service {

/// An advisory's instructions, by track id: its first-ranked verified command, and the command
/// it was verified together with.
using Instructions = std::vector<std::pair<std::string, simulator::AtcCommand>>;

/// A resolution as published: which aircraft, and the resolution.
struct PublishedResolution {
  std::string track_id;
  std::string callsign;
  Resolution resolution;
};

/// An advisory to publish (or end).
struct AdvisoryUpdate {
  std::string conflict_id, track_a, track_b;
  double t_s = 0.0;      ///< data time of the picture it was computed from (service clock)
  double los_t_s = 0.0;  ///< the conflict's predicted first loss (service clock)
  simulator::Category category = simulator::Category::kCrossing;
  ConflictState state = ConflictState::kPredicted;
  Basis basis = Basis::kDqn;
  Unverified unverified = Unverified::kNone;  ///< why no verified resolution is first
  AdviceTrigger trigger;  ///< the sample that caused it (kept by republications)
  std::vector<PublishedResolution> ranked;
  bool republication = false;  ///< a later result for the same trigger (a finished search)
  bool ended = false;
};

/// DESIGN's order of losses, made total: losses at one time (three converging on one point) in
/// the order of their conflict ids, so that one of them comes first.
inline bool loss_before(double x_los_s, const std::string& x_id, double y_los_s,
                        const std::string& y_id) {
  return x_los_s < y_los_s || (x_los_s == y_los_s && x_id < y_id);
}
/// The same command: kind, and change within 1 mm or 1 mm/s.
bool same_command(const simulator::AtcCommand& a, const simulator::AtcCommand& b);
/// An advisory's first resolution if it is verified, else null.
const PublishedResolution* verified_first(const AdvisoryUpdate& a);
/// What an advisory instructs, by track: its first verified resolution's command, and the one
/// given with it (the partner's next conflict advises it, instructions_before).
Instructions instructions_of(const AdvisoryUpdate& a);
bool same_instructions(const Instructions& x, const Instructions& y);
/// The atm/advisories sample of `update`, its times in data time on the service clock whose
/// zero is `epoch_ns` (ICD Advisory; model_id and compute_us are the publisher's to set).
icd::Advisory advisory_message(const AdvisoryUpdate& update, std::int64_t epoch_ns);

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

}  // namespace atc::service
