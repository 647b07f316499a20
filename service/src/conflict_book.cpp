// The life of each conflict: predicted, resolving, resume due, ended.
#include "atc/service/conflict_book.hpp"

#include <utility>

namespace atc::service {

std::optional<ClearanceInForce> ConflictBook::clearance_for(const DetectedConflict& c) const {
  for (const auto& [callsign, clearance] : clearances_) {
    if (clearance.kind == simulator::CommandKind::kResume) continue;
    if (clearance.conflict_id == c.id) return clearance;
    const bool to_the_pair = clearance.track_id == c.a || clearance.track_id == c.b;
    if (clearance.conflict_id.empty() && to_the_pair && clearance.issued_t_s >= c.detected_t_s)
      return clearance;
  }
  return std::nullopt;
}

ConflictBook::ConflictBook(double end_hold_s) : end_hold_s_(end_hold_s) {}

bool ConflictBook::resolving_by_clearance(TrackedConflict& c, std::vector<BookEvent>& out) const {
  c.clearance = clearance_for(c.detected);
  if (!c.clearance) return false;
  c.state = ConflictState::kResolving;
  c.not_predicted_since_s.reset();
  out.push_back({BookEvent::Kind::kPublish, c});
  return true;
}

std::vector<BookEvent> ConflictBook::on_detection(const std::vector<ConflictEvent>& events,
                                                  double t_now_s, Ends ends) {
  const bool hold = ends == Ends::kAfterHold && end_hold_s_ > 0.0;
  std::vector<BookEvent> out;
  for (const ConflictEvent& e : events) {
    const auto known = conflicts_.find(e.conflict.id);
    if (e.change != ConflictChange::kCleared) {
      TrackedConflict& c = conflicts_[e.conflict.id];
      c.detected = e.conflict;
      c.state = ConflictState::kPredicted;
      c.clearance.reset();
      c.resume_due = false;
      c.not_predicted_since_s.reset();
      out.push_back({BookEvent::Kind::kPublish, c});
      continue;
    }
    if (known == conflicts_.end()) continue;
    TrackedConflict& c = known->second;
    if (c.state == ConflictState::kResolving) continue;  // cleared by its own resolution
    if (resolving_by_clearance(c, out)) continue;
    if (hold) {
      if (!c.not_predicted_since_s) c.not_predicted_since_s = t_now_s;
      continue;
    }
    c.state = ConflictState::kEnded;
    out.push_back({BookEvent::Kind::kEnd, c});
    conflicts_.erase(known);
  }
  return out;
}

std::vector<BookEvent> ConflictBook::on_aircraft_gone(const std::string& track_id) {
  std::vector<BookEvent> out;
  for (auto it = conflicts_.begin(); it != conflicts_.end();) {
    TrackedConflict& c = it->second;
    if (!c.not_predicted_since_s || (c.detected.a != track_id && c.detected.b != track_id)) {
      ++it;
      continue;
    }
    c.state = ConflictState::kEnded;
    out.push_back({BookEvent::Kind::kEnd, c});
    it = conflicts_.erase(it);
  }
  return out;
}

std::vector<BookEvent> ConflictBook::on_clearance(const ClearanceInForce& clearance) {
  clearances_[clearance.callsign] = clearance;
  std::vector<BookEvent> out;
  if (clearance.kind != simulator::CommandKind::kResume) {
    for (auto& [id, c] : conflicts_)
      if (c.not_predicted_since_s) resolving_by_clearance(c, out);
    return out;
  }
  for (auto it = conflicts_.begin(); it != conflicts_.end();) {
    TrackedConflict& c = it->second;
    const bool ours = c.clearance && c.clearance->callsign == clearance.callsign;
    if (c.resume_due && ours) {
      c.state = ConflictState::kEnded;
      out.push_back({BookEvent::Kind::kEnd, c});
      it = conflicts_.erase(it);
    } else {
      ++it;
    }
  }
  return out;
}

void ConflictBook::on_clearance_ended(const std::string& callsign) { clearances_.erase(callsign); }

std::vector<BookEvent> ConflictBook::advance(double t_now_s) {
  std::vector<BookEvent> out;
  for (auto it = conflicts_.begin(); it != conflicts_.end();) {
    TrackedConflict& c = it->second;
    const double cpa_t_s = c.detected.loss.cpa_t_s;
    if (t_now_s >= cpa_t_s + kEndAfterCpaS) {
      c.state = ConflictState::kEnded;
      out.push_back({BookEvent::Kind::kEnd, c});
      it = conflicts_.erase(it);
      continue;
    }
    if (c.not_predicted_since_s && t_now_s - *c.not_predicted_since_s >= end_hold_s_ &&
        !resolving_by_clearance(c, out)) {
      c.state = ConflictState::kEnded;
      out.push_back({BookEvent::Kind::kEnd, c});
      it = conflicts_.erase(it);
      continue;
    }
    if (c.state == ConflictState::kResolving && !c.resume_due && t_now_s > cpa_t_s) {
      c.resume_due = true;
      out.push_back({BookEvent::Kind::kPublish, c});
    }
    ++it;
  }
  return out;
}

std::vector<BookEvent> ConflictBook::end_all() {
  std::vector<BookEvent> out;
  for (auto& [id, c] : conflicts_) {
    c.state = ConflictState::kEnded;
    out.push_back({BookEvent::Kind::kEnd, std::move(c)});
  }
  conflicts_.clear();
  return out;
}

}  // namespace atc::service
