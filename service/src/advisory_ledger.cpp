// The ledger of published advisories: their order, what they instruct, what comes before what.
#include "atc/service/advisory_ledger.hpp"

#include <algorithm>

namespace atc::service {

void AdvisoryLedger::record(const AdvisoryUpdate& update) {
  published[update.conflict_id] = update;
  if (update.basis == Basis::kResume && verified_first(update) != nullptr) {
    if (resume_order_.count(update.conflict_id) == 0)
      resume_order_[update.conflict_id] = ++resumes_published_;
  } else {
    resume_order_.erase(update.conflict_id);
  }
}

std::optional<AdvisoryUpdate> AdvisoryLedger::end(const std::string& conflict_id) {
  asked_t_s.erase(conflict_id);
  held.erase(conflict_id);
  relied_on.erase(conflict_id);
  results.erase(conflict_id);
  searching.erase(conflict_id);
  generation.erase(conflict_id);
  resume_order_.erase(conflict_id);
  const auto known = published.find(conflict_id);
  if (known == published.end()) return std::nullopt;
  AdvisoryUpdate ended = std::move(known->second);
  published.erase(known);
  return ended;
}

bool AdvisoryLedger::verified_first_published(const std::string& conflict_id) const {
  const auto a = published.find(conflict_id);
  return a != published.end() && verified_first(a->second) != nullptr;
}

std::size_t AdvisoryLedger::unverified_conflicts() const {
  return static_cast<std::size_t>(
      std::count_if(published.begin(), published.end(), [](const auto& entry) {
        const Unverified u = entry.second.unverified;
        return u != Unverified::kNone && u != Unverified::kSearching;
      }));
}

bool AdvisoryLedger::comes_before(const std::string& id, const AdvisoryUpdate& a,
                                  const TrackedConflict& c) const {
  const auto a_resume = resume_order_.find(id);
  if (a_resume == resume_order_.end())
    return c.resume_due || loss_before(a.los_t_s, id, c.detected.loss.los_t_s, c.detected.id);
  if (!c.resume_due) return false;
  const auto c_resume = resume_order_.find(c.detected.id);
  return c_resume == resume_order_.end() || a_resume->second < c_resume->second;
}

std::set<std::string> AdvisoryLedger::followers(const std::string& conflict_id,
                                                const ConflictBook& book) const {
  std::set<std::string> out;
  const auto x = published.find(conflict_id);
  if (x == published.end()) return out;
  for (const auto& [id, c] : book.conflicts())
    if (id != conflict_id && published.count(id) != 0 && comes_before(conflict_id, x->second, c))
      out.insert(id);
  return out;
}

EarlierInstructions AdvisoryLedger::instructions_before(const TrackedConflict& c,
                                                        const ConflictBook& book,
                                                        const IntentBook& intents) const {
  EarlierInstructions out;
  struct Plan {
    simulator::AtcCommand command;
    double after_los_s;    ///< the loss of the conflict whose resolution it was verified with
    std::string after_id;  ///< that conflict
    std::string other;     ///< that conflict's pair aircraft not instructed ("" if it is this one)
  };
  std::map<std::string, Plan> partner_commands;
  for (const auto& [id, a] : published) {
    if (id == c.detected.id || a.ended || a.ranked.empty()) continue;
    if (!comes_before(id, a, c)) continue;
    const PublishedResolution& first = a.ranked.front();
    if (!first.resolution.verified ||
        first.resolution.command.kind == simulator::CommandKind::kNone)
      continue;
    // A command already cleared is in the aircraft's intent: applied again, it would be flown
    // twice (a second descent, a further speed change).
    if (!intents.in_force(first.callsign, first.resolution.command, first.resolution.target))
      out.by_track[first.track_id] = first.resolution.command;
    const std::optional<PartnerCommand>& with = first.resolution.with;
    if (!with || intents.in_force(with->callsign, with->command, with->target)) continue;
    const std::string& other = a.track_a == first.track_id ? a.track_b : a.track_a;
    partner_commands.emplace(
        with->track_id, Plan{with->command, a.los_t_s, id, other == with->track_id ? "" : other});
  }
  // A partner command is advised by one conflict: the partner's with the pair aircraft not
  // instructed, which the instructed one's command cannot end (the partner's conflict with that
  // one may end once it is cleared, before the partner's is); else the partner's next by loss
  // time, as is the command for the pair's other aircraft (else its text alone would name it,
  // and nobody would clear it).
  const auto advised_by = [&book](const std::string& track, const Plan& after) {
    const TrackedConflict* next = nullptr;
    for (const auto& [id, k] : book.conflicts()) {
      if ((k.detected.a != track && k.detected.b != track) ||
          !loss_before(after.after_los_s, after.after_id, k.detected.loss.los_t_s, id))
        continue;
      if (!after.other.empty() && (k.detected.a == after.other || k.detected.b == after.other))
        return id;
      if (next == nullptr ||
          loss_before(k.detected.loss.los_t_s, id, next->detected.loss.los_t_s, next->detected.id))
        next = &k;
    }
    return next == nullptr ? std::string() : next->detected.id;
  };
  for (const auto& [track, plan] : partner_commands) {
    if (out.by_track.count(track) != 0) continue;  // advised already, as its own
    const std::string advisor = advised_by(track, plan);
    if (advisor == c.detected.id) {
      out.planned.emplace(track, plan.command);
      continue;
    }
    // The conflicts whose losses come before that conflict's take it as flown (it is advised
    // after them); every other, and a resume (advised after every conflict), takes it as flown
    // once that conflict gives it (its first resolution may be another, or none may come to
    // give it: then nobody would clear it).
    const auto k = book.conflicts().find(advisor);
    if (k != book.conflicts().end() && !c.resume_due &&
        loss_before(c.detected.loss.los_t_s, c.detected.id, k->second.detected.loss.los_t_s,
                    advisor)) {
      out.by_track.emplace(track, plan.command);
      continue;
    }
    const auto given = published.find(advisor);
    const PublishedResolution* first =
        given != published.end() ? verified_first(given->second) : nullptr;
    if (first != nullptr && first->track_id == track &&
        same_command(first->resolution.command, plan.command))
      out.by_track.emplace(track, plan.command);
  }
  return out;
}

std::int64_t AdvisoryLedger::processed_through_ns(std::int64_t newest_ns,
                                                  std::int64_t wall_now_ns) const {
  std::int64_t through = newest_ns;
  for (const auto& [id, search] : searching)
    through = std::min(through, search.began_data_ns +
                                    std::max<std::int64_t>(0, wall_now_ns - search.began_wall_ns));
  return through;
}

}  // namespace atc::service
