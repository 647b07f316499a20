// What the advice scheduler publishes, and the advice it then brings up to date: the conflicts
// verified with an instruction that changed or went.
#include <algorithm>
#include <set>
#include <string>
#include <utility>

#include "atc/service/advice_scheduler.hpp"
#include "atc/service/advisory_stability.hpp"

namespace atc::service {

using simulator::Trajectory;

void AdviceScheduler::publish(AdvisoryUpdate update, EngineOutput& out) {
  const auto known = ledger_.published.find(update.conflict_id);
  Instructions instructions_before;
  if (known != ledger_.published.end()) {
    const AdvisoryUpdate& before = known->second;
    instructions_before = instructions_of(before);
    std::vector<Resolution> a, b;
    for (const PublishedResolution& r : before.ranked) a.push_back(r.resolution);
    for (const PublishedResolution& r : update.ranked) b.push_back(r.resolution);
    if (same_content(a, b) && before.state == update.state && before.basis == update.basis &&
        before.unverified == update.unverified)
      return;                      // nothing a controller would see has changed
    if (update.trigger.empty()) {  // a time-driven update keeps the original trigger
      update.trigger = before.trigger;
      update.republication = !update.trigger.empty();
    }
  }
  const Instructions instructions = instructions_of(update);
  const bool changed_instructions = !same_instructions(instructions_before, instructions);
  // The conflicts it came before, as it was and as it is (its place among resumes changes only
  // with its instructions).
  std::set<std::string> after_it;
  if (changed_instructions) after_it = ledger_.followers(update.conflict_id, book_);
  ledger_.record(update);
  out.advisories.push_back(update);
  if (publisher_) {  // out at once, before the dependants' advice that it may cause
    publisher_(out);
    out = {};
  }
  if (changed_instructions) {
    after_it.merge(ledger_.followers(update.conflict_id, book_));
    // Whom it instructed before matters as much as whom it instructs now.
    Instructions changed = instructions_before;
    changed.insert(changed.end(), instructions.begin(), instructions.end());
    // Its sample caused the dependants' new advice too; a republication's (a search's result, a
    // held advice let go) did not cause theirs now: each keeps its own trigger (a dependant
    // advised again with a sample 2.6 s old read as that sample's first advice).
    const AdviceTrigger trigger = update.trigger;
    reverify_dependants(update.conflict_id, changed, after_it,
                        trigger.empty() || update.republication ? nullptr : &trigger, out);
  }
}

bool AdviceScheduler::bears_on(const Instructions& changed, const AdvisoryUpdate& d,
                               const std::map<std::string, Reach>& instructed_reach) const {
  std::map<std::string, Reach> own{{d.track_a, {}}, {d.track_b, {}}};
  if (d.ranked.empty() || !d.ranked.front().resolution.verified) {
    for (auto& [track, reach] : own) reach = {kSearchReachH_m, kSearchReachV_m};
  } else {
    for (const PublishedResolution& r : d.ranked) {
      if (!r.resolution.verified) continue;
      own[r.track_id].grow(reach_of(r.resolution.command));
      if (const std::optional<PartnerCommand>& with = r.resolution.with)
        own[with->track_id].grow(reach_of(with->command));
    }
  }
  for (auto& [track, reach] : own)
    if (const auto f = instructed_reach.find(track); f != instructed_reach.end())
      reach.grow(f->second);
  const double t_now = clock_.now_s(picture_);
  const double window_end_s =
      std::max(d.los_t_s + ConflictBook::kEndAfterCpaS, t_now + settings_.monitor.detect_horizon_s);
  const simulator::SeparationMinima& minima = settings_.advice.minima;
  for (const auto& [track, command] : changed) {
    if (own.count(track) != 0) return true;
    const Trajectory* x = monitor_.prediction_of(track);
    if (x == nullptr) continue;  // gone: it meets no one
    const Reach rx = reach_of(command);
    for (const auto& [id, reach] : own) {
      const Trajectory* y = monitor_.prediction_of(id);
      if (y == nullptr) continue;
      const simulator::SeparationMinima grown{minima.horizontal_m + rx.h_m + reach.h_m,
                                              minima.vertical_m + rx.v_m + reach.v_m};
      if (simulator::any_loss(*x, *y, t_now, window_end_s, grown)) return true;
    }
  }
  return false;
}

void AdviceScheduler::reverify_dependants(const std::string& conflict_id,
                                          const Instructions& changed,
                                          const std::set<std::string>& after_it,
                                          const AdviceTrigger* trigger, EngineOutput& out) {
  const double t_now = clock_.now_s(picture_);
  std::map<std::string, Reach> instructed_reach;  // every other advisory's instructions
  for (const auto& [id, a] : ledger_.published)
    if (id != conflict_id)
      for (const auto& [track, command] : instructions_of(a))
        instructed_reach[track].grow(reach_of(command));
  std::vector<std::string> dependants;
  for (const std::string& id : after_it) {
    const auto a = ledger_.published.find(id);
    if (a != ledger_.published.end() && !a->second.ended &&
        bears_on(changed, a->second, instructed_reach))
      dependants.push_back(id);
  }
  for (const std::string& id : dependants) {
    const auto c = book_.conflicts().find(id);
    // A resume is an instruction too: verified before an earlier conflict's resume came, it
    // was cleared with it, and both aircraft flew back to one level.
    if (c == book_.conflicts().end() ||
        (c->second.state != ConflictState::kPredicted && !c->second.resume_due))
      continue;
    ++counters_.dependants_reverified;
    const TrackedConflict conflict = c->second;  // advise() may change the book's entry
    advise(conflict, t_now, trigger, out);
  }
}

void AdviceScheduler::end_advisory(const std::string& conflict_id, EngineOutput& out) {
  stop_search(conflict_id);
  const auto known = ledger_.published.find(conflict_id);
  if (known == ledger_.published.end()) {
    ledger_.end(conflict_id);
    return;
  }
  const Instructions lapsed = instructions_of(known->second);  // they hold no longer
  const std::set<std::string> after_it = ledger_.followers(conflict_id, book_);
  AdvisoryUpdate ended = *ledger_.end(conflict_id);
  ended.state = ConflictState::kEnded;
  ended.ended = true;
  out.advisories.push_back(ended);
  if (!lapsed.empty()) reverify_dependants(ended.conflict_id, lapsed, after_it, nullptr, out);
}

void AdviceScheduler::end_all(EngineOutput& out) {
  while (!ledger_.published.empty()) {
    const std::string id = ledger_.published.begin()->first;
    end_advisory(id, out);
  }
}

}  // namespace atc::service
