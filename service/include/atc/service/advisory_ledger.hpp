// What the engine has published, asked and has pending for each conflict: the advisories as
// published, when each was last computed, the searches under way and their results waiting,
// the advice held for an earlier conflict, and what a "no further instruction" relies on.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "atc/service/advisory_update.hpp"
#include "atc/service/conflict_book.hpp"
#include "atc/service/intent_book.hpp"
#include "atc/service/resolution_advisor.hpp"
#include "atc/service/search_job.hpp"

namespace atc::service {

/// What the advisories that come before a conflict c (comes_before) instruct.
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

/// Not thread-safe: the engine's. Entries are by conflict id; the engine writes them, and
/// forgets a conflict's with end().
struct AdvisoryLedger {
  /// A search under way on the search thread.
  struct Searching {
    std::uint64_t generation = 0;
    std::int64_t began_data_ns = 0;  ///< the newest accepted sample's time when it began
    std::int64_t began_wall_ns = 0;
  };

  /// Records `update` as published; a verified resume takes its place in the resumes' order.
  void record(const AdvisoryUpdate& update);
  /// The conflict's advisory ends: its entries are forgotten (the published one returned, if
  /// there was one). Searches under way are the engine's to stop first.
  std::optional<AdvisoryUpdate> end(const std::string& conflict_id);

  /// Whether conflict `conflict_id`'s advisory has a verified first resolution out.
  bool verified_first_published(const std::string& conflict_id) const;
  /// Conflicts whose published advisory has no verified resolution first and no search under
  /// way (health's conflicts_unverified).
  std::size_t unverified_conflicts() const;
  /// Whether advisory `a` (conflict `id`) is solved before conflict c, and c verified with its
  /// instructions as flown: in the order of their losses; a resume after every other resolution
  /// (it must not break what another conflict was advised, and waits until that is cleared),
  /// and after the resumes published verified before it (an order that does not change: two
  /// resumes verified each with the other as flown were cleared one without the other). The
  /// others are not verified with an uncleared resume: it was verified with theirs.
  bool comes_before(const std::string& id, const AdvisoryUpdate& a, const TrackedConflict& c) const;
  /// The advised conflicts of `book` that conflict `conflict_id`'s advisory comes before.
  std::set<std::string> followers(const std::string& conflict_id, const ConflictBook& book) const;
  /// What the advisories that come before c instruct (commands in force for their aircraft,
  /// `intents`, are in their intent already: applied again, they would be flown twice).
  EarlierInstructions instructions_before(const TrackedConflict& c, const ConflictBook& book,
                                          const IntentBook& intents) const;
  /// The data time (ns) through which the searches under way allow the engine's work to count
  /// as done at wall time `wall_now_ns`, given the newest accepted sample's `newest_ns`.
  std::int64_t processed_through_ns(std::int64_t newest_ns, std::int64_t wall_now_ns) const;

  std::map<std::string, AdvisoryUpdate> published;
  std::map<std::string, double> asked_t_s;     ///< last advice computation (service clock)
  std::map<std::string, Searching> searching;  ///< until its result is published
  /// Finished searches whose results wait for an earlier conflict's search.
  std::map<std::string, std::unique_ptr<SearchJob>> results;
  /// Advice computations (and ends): a search's result is taken only if none came after the one
  /// that started it.
  std::map<std::string, std::uint64_t> generation;
  /// Conflicts whose first verified advice was held (for an earlier one), until advised again.
  std::set<std::string> held;
  /// The uncleared instructions of its pair aircraft that a published "no further instruction"
  /// relies on.
  std::map<std::string, Instructions> relied_on;

 private:
  /// The conflicts whose published first resolution is a verified resume, and the order in
  /// which each was first published so (comes_before).
  std::map<std::string, std::uint64_t> resume_order_;
  std::uint64_t resumes_published_ = 0;
};

}  // namespace atc::service
