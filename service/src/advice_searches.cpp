// The searches of the advice scheduler: started on the search thread, superseded, and their
// results checked again on the picture of their time before they are published.
#include <algorithm>
#include <deque>
#include <memory>
#include <optional>
#include <utility>

#include "atc/service/advice_scheduler.hpp"

namespace atc::service {

using simulator::Trajectory;

void AdviceScheduler::start_search(const TrackedConflict& c, const ConflictPicture& p,
                                   const InstructedFlights& flown, const Advice& pending) {
  const std::string& id = c.detected.id;
  const std::uint64_t generation = ++ledger_.generation[id];
  // What the search reads, held by it: the predictions (shared, so that newer ones may replace
  // them here meanwhile) and the instructed aircraft's flights (copied).
  std::deque<Trajectory> owned = flown.trajectories;
  std::map<const Trajectory*, const Trajectory*> copy_of;
  for (std::size_t i = 0; i < owned.size(); ++i) copy_of[&flown.trajectories[i]] = &owned[i];
  std::vector<std::shared_ptr<const Trajectory>> shared;
  const auto held = [&](const Trajectory* t) -> const Trajectory* {
    if (t == nullptr) return nullptr;
    if (const auto copy = copy_of.find(t); copy != copy_of.end()) return copy->second;
    std::shared_ptr<const Trajectory> s = monitor_.shared_prediction_of(t->id);
    if (s.get() != t) return nullptr;  // neither a prediction nor a flight: never the case
    shared.push_back(std::move(s));
    return t;
  };
  ConflictPicture picture = p;
  picture.neighbours_of = nullptr;
  for (PairAircraft& m : picture.pair) m.prediction = held(m.prediction);
  for (PairAircraft& m : picture.partners) m.prediction = held(m.prediction);
  for (const Trajectory*& t : picture.neighbours) t = held(t);
  std::erase(picture.neighbours, nullptr);
  // Everyone a what-if of the pair or a partner may meet: near their predictions by the reach
  // of the commands searched (an offset, a direct-to cutting a corner, the largest level
  // change), as flown with their instructions.
  const std::vector<std::string> pair{c.detected.a, c.detected.b};
  std::vector<const Trajectory*> around;
  std::vector<const Trajectory*> subjects;
  for (const PairAircraft& m : p.pair) subjects.push_back(m.prediction);
  for (const PairAircraft& m : p.partners) subjects.push_back(m.prediction);
  for (const Trajectory* s : subjects) {
    if (s == nullptr) continue;
    for (const Trajectory* t :
         monitor_.near(*s, p.t_s, p.window_end_s, pair, kSearchReachH_m, kSearchReachV_m)) {
      for (const Trajectory* as_flown : flown.flights_of(t->id, t)) {
        const Trajectory* h = held(as_flown);
        if (h != nullptr && std::find(around.begin(), around.end(), h) == around.end())
          around.push_back(h);
      }
    }
  }
  // A search already under way for the conflict is replaced; the time it began at holds.
  ledger_.searching
      .try_emplace(id, AdvisoryLedger::Searching{generation, clock_.newest_accepted_ns(),
                                                 clock_.wall_now_ns()})
      .first->second.generation = generation;
  searches_.submit(std::make_unique<SearchJob>(id, generation, std::move(picture), pending,
                                               std::move(shared), std::move(owned), around,
                                               settings_.advice.minima));
}

void AdviceScheduler::stop_search(const std::string& conflict_id) {
  ++ledger_.generation[conflict_id];
  ledger_.results.erase(conflict_id);
  if (ledger_.searching.erase(conflict_id) != 0) searches_.cancel(conflict_id);
}

EngineOutput AdviceScheduler::collect_searches(std::size_t at_most) {
  EngineOutput out;
  for (std::unique_ptr<SearchJob>& job : searches_.finished()) {
    const auto search = ledger_.searching.find(job->conflict_id());
    // Advised again since it began (or ended): its result is no longer the latest advice.
    if (search == ledger_.searching.end() || search->second.generation != job->generation())
      continue;
    ++counters_.searches_finished;
    ledger_.results[job->conflict_id()] = std::move(job);
  }
  // In the order of the losses: an earlier conflict's instruction is in place for the later.
  std::vector<std::pair<double, std::string>> ready;
  for (auto it = ledger_.results.begin(); it != ledger_.results.end();) {
    const auto c = book_.conflicts().find(it->first);
    if (c == book_.conflicts().end()) {
      it = ledger_.results.erase(it);
      continue;
    }
    ready.emplace_back(c->second.detected.loss.los_t_s, it->first);
    ++it;
  }
  std::sort(ready.begin(), ready.end());
  std::size_t published = 0;
  for (const auto& [los_t_s, id] : ready) {
    if (published == at_most) break;
    const auto held = ledger_.results.find(id);
    if (held == ledger_.results.end()) continue;
    const auto conflict = book_.conflicts().find(id);
    const auto search = ledger_.searching.find(id);
    // Advised again or ended since (publishing an earlier one may have done either).
    if (conflict == book_.conflicts().end() || search == ledger_.searching.end() ||
        search->second.generation != held->second->generation() ||
        ledger_.published.count(id) == 0) {
      ledger_.results.erase(held);
      continue;
    }
    const TrackedConflict c = conflict->second;
    if (waits_for_earlier(c)) continue;
    const std::unique_ptr<SearchJob> job = std::move(held->second);
    ledger_.results.erase(held);
    ledger_.searching.erase(search);
    // Checked once more on the picture as it is now (newer samples, the spatial index's
    // neighbours rather than the search's): the first resolution published verified must be.
    InstructedFlights flown;
    const std::optional<ConflictPicture> p = world_.picture_of(c, clock_.now_s(picture_), flown);
    if (!p) continue;
    // Each verified resolution that would come first, until one holds or none is left.
    Advice advice = job->result();
    while (advice.verified_found()) {
      Resolution& first = advice.ranked.front();
      if (keeper_.check_again(*p, flown, first).verified) break;
      ++counters_.search_results_refuted;
      first.verified = false;
      std::stable_partition(advice.ranked.begin(), advice.ranked.end(),
                            [](const Resolution& r) { return r.verified; });
    }
    AdvisoryUpdate u = ledger_.published.at(id);
    u.basis = advice.basis;
    u.t_s = p->t_s;
    u.unverified = advisor_.why_unverified(*p, advice.basis, advice.ranked);
    u.ranked.clear();
    for (const Resolution& r : advice.ranked) {
      const PairAircraft& who = p->pair.at(r.member == policy::PairMember::kA ? 0 : 1);
      u.ranked.push_back({who.track_id, who.callsign, r});
    }
    u.republication = true;
    publish(std::move(u), out);
    ++published;
  }
  return out;
}

}  // namespace atc::service
