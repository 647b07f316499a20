// When each conflict is advised, and what is published for it.
#include "atc/service/advice_scheduler.hpp"

#include <algorithm>
#include <optional>
#include <utility>

#include "atc/service/advisory_stability.hpp"
#include "atc/service/track_prediction.hpp"

namespace atc::service {

using simulator::Trajectory;

AdviceScheduler::AdviceScheduler(const EngineSettings& settings, const policy::Policy* policy,
                                 const TrackPicture& picture, const ConflictMonitor& monitor,
                                 const ConflictBook& book, const IntentBook& intents,
                                 const ServiceClock& clock,
                                 simulator::TrajectoryPredictor& predictor,
                                 EngineCounters& counters)
    : settings_(settings),
      picture_(picture),
      monitor_(monitor),
      book_(book),
      clock_(clock),
      counters_(counters),
      world_(settings, picture, monitor, book, intents, ledger_, clock, predictor),
      advisor_(policy, settings.advice),
      keeper_(advisor_, ledger_, intents, settings.advice.k, counters),
      searches_(policy, settings.advice, settings.search_on_thread) {}

bool AdviceScheduler::advisable(const TrackedConflict& c, double t_now_s) const {
  return c.state == ConflictState::kPredicted && !c.not_predicted_since_s && settled(c) &&
         c.detected.loss.los_t_s - t_now_s <= settings_.advise_before_s;
}

bool AdviceScheduler::settled(const TrackedConflict& c) const {
  if (settings_.settle_s <= 0.0) return true;  // advised from the first samples
  const std::optional<std::int64_t> now = picture_.data_time_ns();
  if (!now) return false;
  const auto settled_track = [&](const std::string& id) {
    const TrackState* track = picture_.find(id);
    return track != nullptr && seconds_since(track->first_time_ns, *now) >= settings_.settle_s;
  };
  if (!settled_track(c.detected.a) || !settled_track(c.detected.b)) return false;
  // And the aircraft near the pair: a conflict of theirs with an earlier loss may be advisable
  // only once they have settled, and advised first it would change this one's advice.
  const double t_now = clock_.now_s(picture_);
  for (const std::string& id : {c.detected.a, c.detected.b})
    if (const Trajectory* p = monitor_.prediction_of(id))
      for (const Trajectory* t :
           monitor_.near(*p, t_now, c.detected.loss.los_t_s + ConflictBook::kEndAfterCpaS,
                         {c.detected.a, c.detected.b}))
        if (!settled_track(t->id)) return false;
  return true;
}

icd::Conflict AdviceScheduler::conflict_sample(const TrackedConflict& c, bool ended) const {
  const DetectedConflict& d = c.detected;
  const auto data_ns = [this](double t_s) { return clock_.data_time_ns(t_s); };
  icd::Conflict s;
  s.conflict_id = d.id;
  s.track_a = d.a;
  s.track_b = d.b;
  if (const TrackState* a = picture_.find(d.a)) s.callsign_a = a->sample.callsign;
  if (const TrackState* b = picture_.find(d.b)) s.callsign_b = b->sample.callsign;
  s.detected_time_ns = data_ns(d.detected_t_s);
  s.los_time_ns = data_ns(d.loss.los_t_s);
  s.los_end_time_ns = data_ns(d.loss.los_end_t_s);
  s.cpa_time_ns = data_ns(d.loss.cpa_t_s);
  s.cpa_h_m = d.loss.cpa_h_m;
  s.cpa_v_m = d.loss.cpa_v_m;
  s.los_lat_deg = d.loss.los_position.lat_deg;
  s.los_lon_deg = d.loss.los_position.lon_deg;
  s.los_alt_m = d.loss.los_alt_m;
  s.category = d.loss.category;
  s.method = d.method;
  s.state = ended ? icd::ConflictState::kEnded : c.state;
  return s;
}

void AdviceScheduler::apply(const std::vector<BookEvent>& events, EngineOutput& out,
                            const AdviceTrigger* trigger) {
  const double t_now = clock_.now_s(picture_);
  for (const BookEvent& e : events) {
    const TrackedConflict& c = e.conflict;
    out.conflicts.push_back(conflict_sample(c, e.kind == BookEvent::Kind::kEnd));
    if (e.kind == BookEvent::Kind::kEnd) {
      end_advisory(c.detected.id, out);
      continue;
    }
    const auto published = ledger_.published.find(c.detected.id);
    if (c.state == ConflictState::kPredicted) {
      // Asked again at once: the book publishes a conflict only when it is new or changed
      // materially.
      if (advisable(c, t_now)) advise(c, t_now, trigger, out);
      continue;
    }
    if (c.resume_due) {
      advise(c, t_now, trigger, out);
    } else if (published != ledger_.published.end()) {
      AdvisoryUpdate resolving = published->second;
      resolving.state = c.state;
      resolving.republication = trigger == nullptr;
      if (trigger != nullptr) resolving.trigger = *trigger;
      publish(std::move(resolving), out);
    }
  }
}

void AdviceScheduler::advise_due(const std::string& track_id, const AdviceTrigger& trigger,
                                 EngineOutput& out) {
  // The conflicts of this aircraft that have come within the advice horizon, or are due to be
  // asked again.
  const double t_now = clock_.now_s(picture_);
  std::vector<TrackedConflict> due;
  for (const auto& [id, c] : book_.conflicts()) {
    if (c.detected.a != track_id && c.detected.b != track_id) continue;
    const auto asked = ledger_.asked_t_s.find(id);
    const double since_s = asked == ledger_.asked_t_s.end() ? 1e300 : t_now - asked->second;
    if (c.resume_due) {
      // A resume not verified yet (the pair too close still) is checked again each grid step.
      if (!ledger_.verified_first_published(id) && since_s >= settings_.dt_s) due.push_back(c);
      continue;
    }
    if (!advisable(c, t_now) || since_s < settings_.reask_interval_s) continue;
    due.push_back(c);
  }
  // In the order of the losses (DESIGN): the conflicts near them (of the same aircraft, or of
  // aircraft within a command's reach) with an earlier loss that have not been advised yet go
  // first, so that their instructions are in place (a later one advised first was advised again
  // when they came, and its first resolution replaced).
  std::set<std::string> aircraft;
  for (const TrackedConflict& c : due) aircraft.insert({c.detected.a, c.detected.b});
  bool near_found = false;  // the aircraft near them, looked up once one is needed
  std::vector<TrackedConflict> unasked;
  for (const auto& [id, c] : book_.conflicts()) {
    const std::string& conflict_id = id;
    if (due.empty() || ledger_.asked_t_s.count(id) != 0 || c.resume_due || !advisable(c, t_now) ||
        std::any_of(due.begin(), due.end(), [&conflict_id](const TrackedConflict& d) {
          return d.detected.id == conflict_id;
        }))
      continue;
    if (!near_found && aircraft.count(c.detected.a) == 0 && aircraft.count(c.detected.b) == 0) {
      aircraft = involved_with(aircraft);
      near_found = true;
    }
    if (aircraft.count(c.detected.a) != 0 || aircraft.count(c.detected.b) != 0)
      unasked.push_back(c);
  }
  due.insert(due.end(), unasked.begin(), unasked.end());
  std::sort(due.begin(), due.end(), [](const TrackedConflict& x, const TrackedConflict& y) {
    return loss_before(x.detected.loss.los_t_s, x.detected.id, y.detected.loss.los_t_s,
                       y.detected.id);
  });
  for (const TrackedConflict& c : due) {
    // Advising one may have advised, changed or ended another of the list.
    const auto now = book_.conflicts().find(c.detected.id);
    if (now == book_.conflicts().end()) continue;
    const auto asked = ledger_.asked_t_s.find(c.detected.id);
    if (asked != ledger_.asked_t_s.end() && asked->second == t_now) continue;
    advise(now->second, t_now, &trigger, out);
  }
}

void AdviceScheduler::reverify_near(const std::string& id, double t_now_s,
                                    const AdviceTrigger* trigger, EngineOutput& out) {
  const Trajectory* prediction = monitor_.prediction_of(id);
  if (prediction == nullptr) return;
  std::set<std::string> near;
  for (const Trajectory* t :
       monitor_.near(*prediction, t_now_s, t_now_s + settings_.predict_horizon_s, {id},
                     kSearchReachH_m, kSearchReachV_m))
    near.insert(t->id);
  std::vector<TrackedConflict> again;
  for (const auto& [conflict_id, a] : ledger_.published) {
    if (a.ended || (near.count(a.track_a) == 0 && near.count(a.track_b) == 0)) continue;
    if (a.track_a == id || a.track_b == id) continue;  // advised with it already
    const auto c = book_.conflicts().find(conflict_id);
    if (c == book_.conflicts().end() || c->second.state != ConflictState::kPredicted ||
        c->second.resume_due)
      continue;
    again.push_back(c->second);
  }
  for (const TrackedConflict& c : again) {
    ++counters_.newcomers_reverified;
    advise(c, t_now_s, trigger, out);
  }
}

void AdviceScheduler::advise(const TrackedConflict& c, double t_now_s, const AdviceTrigger* trigger,
                             EngineOutput& out) {
  const std::string& id = c.detected.id;
  ledger_.asked_t_s[id] = t_now_s;
  ledger_.held.erase(id);
  ++counters_.advisories_computed;
  AdvisoryUpdate u;
  u.conflict_id = id;
  u.track_a = c.detected.a;
  u.track_b = c.detected.b;
  u.t_s = t_now_s;
  u.los_t_s = c.detected.loss.los_t_s;
  u.category = c.detected.loss.category;
  u.state = c.state;
  if (trigger != nullptr) u.trigger = *trigger;
  InstructedFlights flown;
  const std::optional<ConflictPicture> p = world_.picture_of(c, t_now_s, flown);
  if (!p) {
    u.basis = Basis::kSearch;  // nothing can be verified without both aircraft's intent
    u.unverified = Unverified::kNoIntent;
    ledger_.relied_on.erase(id);
    publish(std::move(u), out);
    return;
  }
  std::vector<Resolution> ranked;
  if (c.resume_due && c.clearance) {
    const policy::PairMember member =
        c.clearance->track_id == c.detected.a ? policy::PairMember::kA : policy::PairMember::kB;
    ranked.push_back(advisor_.verify(*p, member, {simulator::CommandKind::kResume, 0.0}));
    u.basis = Basis::kResume;
    stop_search(id);
  } else {
    Advice advice = advisor_.advise(*p);
    // Stability: the verified first resolution a controller may be acting on stays first while it
    // verifies (a search under way for something else is then not needed).
    const bool kept = keeper_.keep_verified_first(id, *p, flown, advice.ranked);
    // An earlier conflict near it is being searched: this one is verified with that one's
    // instruction in place, once it is found. Verified without it, its first resolution would be
    // withdrawn when it came.
    const bool held = !kept && advice.verified_found() && !ledger_.verified_first_published(id) &&
                      waits_for_earlier(c);
    if (kept) advice.basis = ledger_.published.at(id).basis;
    if (held) {
      // Advised again once nothing earlier near it is to come (advise_held), or before as a
      // dependant of the earlier one's advice.
      ledger_.held.insert(id);
      for (Resolution& r : advice.ranked) r.verified = false;
      advice.basis = Basis::kPending;
      ++counters_.advice_held_for_earlier;
    } else if (advice.basis == Basis::kPending) {
      start_search(c, *p, flown, advice);
      if (!settings_.search_on_thread) {  // it ran to its end: its result is the advice
        for (const std::unique_ptr<SearchJob>& job : searches_.finished()) advice = job->result();
        ledger_.searching.erase(id);
        ++counters_.searches_finished;
      }
    } else {
      stop_search(id);  // this advice supersedes a search under way
    }
    u.basis = advice.basis;
    ranked = std::move(advice.ranked);
    const auto published = ledger_.published.find(id);
    if (published != ledger_.published.end()) {
      std::vector<Resolution> before;
      for (const PublishedResolution& r : published->second.ranked) before.push_back(r.resolution);
      ranked = keep_published_order(before, std::move(ranked), settings_.hysteresis_q);
    }
  }
  u.unverified = advisor_.why_unverified(*p, u.basis, ranked);
  keeper_.remember_relied_on(id, *p, flown, ranked);
  for (Resolution& r : ranked) {
    const PairAircraft& who = p->pair.at(r.member == policy::PairMember::kA ? 0 : 1);
    u.ranked.push_back({who.track_id, who.callsign, std::move(r)});
  }
  publish(std::move(u), out);
  if (p->cluster) search_cluster(c, t_now_s, trigger, out);
}

std::set<std::string> AdviceScheduler::involved_with(
    const std::set<std::string>& instructed) const {
  const double t_now = clock_.now_s(picture_);
  std::set<std::string> involved = instructed;
  for (const std::string& id : instructed)
    if (const Trajectory* p = monitor_.prediction_of(id))
      for (const Trajectory* t : monitor_.near(*p, t_now, t_now + settings_.predict_horizon_s, {id},
                                               kSearchReachH_m, kSearchReachV_m))
        involved.insert(t->id);
  return involved;
}

bool AdviceScheduler::waits_for_earlier(const TrackedConflict& c) const {
  const double t_now = clock_.now_s(picture_);
  std::optional<std::set<std::string>> involved;  // c's pair and the aircraft near it, on need
  for (const auto& [id, k] : book_.conflicts()) {
    if (id == c.detected.id ||
        !loss_before(k.detected.loss.los_t_s, id, c.detected.loss.los_t_s, c.detected.id))
      continue;
    // Being searched, held itself, or within the advice horizon and not asked yet (an aircraft
    // of it or near it still settling): its advice is still to come.
    const bool to_come = ledger_.searching.count(id) != 0 || ledger_.held.count(id) != 0 ||
                         (k.state == ConflictState::kPredicted && !k.resume_due &&
                          !k.not_predicted_since_s && ledger_.asked_t_s.count(id) == 0 &&
                          k.detected.loss.los_t_s - t_now <= settings_.advise_before_s);
    if (!to_come) continue;
    if (!involved) involved = involved_with({c.detected.a, c.detected.b});
    if (involved->count(k.detected.a) != 0 || involved->count(k.detected.b) != 0) return true;
  }
  return false;
}

EngineOutput AdviceScheduler::advise_held() {
  EngineOutput out;
  const double t_now = clock_.now_s(picture_);
  std::vector<TrackedConflict> ready;
  for (const std::string& id : ledger_.held) {
    const auto c = book_.conflicts().find(id);
    if (c != book_.conflicts().end() && !waits_for_earlier(c->second)) ready.push_back(c->second);
  }
  std::sort(ready.begin(), ready.end(), [](const TrackedConflict& x, const TrackedConflict& y) {
    return loss_before(x.detected.loss.los_t_s, x.detected.id, y.detected.loss.los_t_s,
                       y.detected.id);
  });
  for (const TrackedConflict& c : ready) {
    // Advising one may have advised or ended another of the list.
    const auto now = book_.conflicts().find(c.detected.id);
    if (now == book_.conflicts().end() || ledger_.held.count(c.detected.id) == 0) continue;
    advise(now->second, t_now, nullptr, out);
  }
  return out;
}

void AdviceScheduler::search_cluster(const TrackedConflict& c, double t_now_s,
                                     const AdviceTrigger* trigger, EngineOutput& out) {
  const bool outermost = clustering_.empty();
  clustering_.insert(c.detected.id);
  std::vector<TrackedConflict> others;
  const std::set<std::string> pair{c.detected.a, c.detected.b};
  for (const auto& [id, other] : book_.conflicts()) {
    if (other.state != ConflictState::kPredicted || other.resume_due) continue;
    if (ledger_.published.count(id) == 0 || clustering_.count(id) != 0) continue;
    if (pair.count(other.detected.a) != 0 || pair.count(other.detected.b) != 0)
      others.push_back(other);
  }
  for (const TrackedConflict& o : others) {
    if (!clustering_.insert(o.detected.id).second) continue;  // done further down already
    advise(o, t_now_s, trigger, out);
  }
  if (outermost) clustering_.clear();
}

}  // namespace atc::service
