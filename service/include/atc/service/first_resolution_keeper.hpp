// Stability of the advice a controller may be acting on: a published verified first resolution
// stays first while it still verifies, checked again as it was verified; a "no further
// instruction" gives way to the instruction it relied on when that one goes uncleared.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "atc/service/advisory_ledger.hpp"
#include "atc/service/engine_counters.hpp"
#include "atc/service/intent_book.hpp"
#include "atc/service/resolution_advisor.hpp"
#include "atc/service/what_if_world.hpp"

namespace atc::service {

/// Not thread-safe: the engine's. Everything it is given must outlive it.
class FirstResolutionKeeper {
 public:
  /// `k`: the most resolutions an advisory ranks.
  FirstResolutionKeeper(ResolutionAdvisor& advisor, AdvisoryLedger& ledger,
                        const IntentBook& intents, std::size_t k, EngineCounters& counters)
      : advisor_(advisor), ledger_(ledger), intents_(intents), k_(k), counters_(counters) {}

  /// A published verified first resolution stays first while it still verifies (checked again
  /// in `picture`, unless its aircraft is now instructed by an earlier conflict): true if it was
  /// put back first of `ranked`.
  bool keep_verified_first(const std::string& conflict_id, const ConflictPicture& picture,
                           const InstructedFlights& flown, std::vector<Resolution>& ranked);
  /// Records what `ranked`, about to be published for conflict `conflict_id` on `picture`,
  /// relies on when its first is a verified "no further instruction": the uncleared
  /// instructions of the pair aircraft in `flown`.
  void remember_relied_on(const std::string& conflict_id, const ConflictPicture& picture,
                          const InstructedFlights& flown, const std::vector<Resolution>& ranked);
  /// A published first resolution checked again on `picture` (its earlier instructions in
  /// `flown`) as it was verified: alone, with the other pair aircraft's command, or with a
  /// partner's. A command that an earlier conflict now gives the same aircraft is taken as given
  /// (flown in the picture), and the rest checked with it. Not verified if an aircraft it
  /// instructs is instructed otherwise by an earlier conflict now, or the partner is no longer
  /// one. Verified: `first` as published, with the closest approach of now.
  Resolution check_again(const ConflictPicture& picture, const InstructedFlights& flown,
                         const Resolution& first);

 private:
  /// A published "no further instruction" that no longer holds because an instruction it relied
  /// on went uncleared with its conflict (relied_on): that instruction is put first of `ranked`
  /// as this conflict's own if it verifies (the controller was about to give it; another
  /// would withdraw it). True if it was.
  bool advise_relied_on(const std::string& conflict_id, const ConflictPicture& picture,
                        const InstructedFlights& flown, std::vector<Resolution>& ranked);

  ResolutionAdvisor& advisor_;
  AdvisoryLedger& ledger_;
  const IntentBook& intents_;
  std::size_t k_;
  EngineCounters& counters_;
};

}  // namespace atc::service
