// A scripted controller's decisions on data time: what to clear, when, and when it ends.
#include "atc/service/clearance_scheduler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "atc/service/phraseology.hpp"
#include "atc/service/same_instruction.hpp"

namespace atc::service {

namespace {

constexpr double kNsPerS = 1e9;
constexpr std::int64_t kNsPerSecond = 1'000'000'000;
constexpr std::int64_t kSecondsPerDay = 86'400;
/// A plan's end is remembered this long (data time) to recognise advisories older than it.
constexpr std::int64_t kPlanEndMemory_ns = 3600 * kNsPerSecond;
bool same_instruction(const icd::Resolution& a, const icd::Resolution& b) {
  return a.callsign == b.callsign && a.waypoint == b.waypoint &&
         service::same_instruction({a.kind, a.change}, a.target, {b.kind, b.change}, b.target);
}

bool same_instruction(const icd::Clearance& given, const icd::Resolution& r) {
  return given.callsign == r.callsign && given.waypoint == r.waypoint &&
         service::same_instruction({given.kind, given.change}, given.target, {r.kind, r.change},
                                   r.target);
}

std::string words_of(const ClearanceOrder& c) {
  if (!c.text.empty()) return c.text;
  return instruction_text(c.callsign, simulator::AtcCommand{c.kind, c.change}, c.target, c.waypoint,
                          LevelSystem::kMetric);
}

std::int64_t delay_ns_of(double delay_s) {
  if (!std::isfinite(delay_s) || delay_s < 0.0) {
    throw std::invalid_argument("clearance delay must be a finite number of seconds >= 0, not " +
                                std::to_string(delay_s));
  }
  return std::llround(delay_s * kNsPerS);
}

}  // namespace

ClearanceScheduler::ClearanceScheduler(double delay_s, std::string issued_by)
    : delay_ns_(delay_ns_of(delay_s)), issued_by_(std::move(issued_by)) {}

bool ClearanceScheduler::stale_for_callsign(const icd::Resolution& r,
                                            std::int64_t advisory_time_ns) const {
  const auto ended = plan_ended_ns_.find(r.callsign);
  return ended != plan_ended_ns_.end() && advisory_time_ns < ended->second;
}

void ClearanceScheduler::on_advisory(const icd::Advisory& advisory) {
  if (advisory.state == icd::ConflictState::kEnded) {
    on_advisory_ended(advisory.conflict_id);
    return;
  }
  ConflictRecord& record = conflicts_[advisory.conflict_id];
  const icd::Resolution* first = advisory.ranked.empty() ? nullptr : &advisory.ranked.front();
  // No further instruction (kNone) has nothing to clear.
  if (first == nullptr || !first->verified || first->kind == icd::CommandKind::kNone ||
      stale_for_callsign(*first, advisory.time_ns)) {
    record.pending.reset();
    return;
  }
  if (record.cleared && same_instruction(*record.cleared, *first)) {
    record.pending.reset();
    return;
  }
  if (record.pending && same_instruction(*record.pending, *first)) {
    record.pending = *first;  // the latest words and target; the due time stays
    return;
  }
  record.pending = *first;
  record.due_ns = advisory.time_ns + delay_ns_;
  record.sequence = next_sequence_++;
}

void ClearanceScheduler::on_advisory_ended(const std::string& conflict_id) {
  conflicts_.erase(conflict_id);
}

std::optional<ClearanceOrder> ClearanceScheduler::on_flight_plan_ended(const std::string& callsign,
                                                                       std::int64_t end_time_ns) {
  auto [ended, inserted] = plan_ended_ns_.try_emplace(callsign, end_time_ns);
  if (!inserted) ended->second = std::max(ended->second, end_time_ns);
  for (auto& [id, record] : conflicts_) {
    if (record.pending && record.pending->callsign == callsign) record.pending.reset();
  }
  const auto it = in_force_.find(callsign);
  if (it == in_force_.end()) return std::nullopt;
  ClearanceOrder order = std::move(it->second);
  in_force_.erase(it);
  return order;
}

std::vector<ClearanceOrder> ClearanceScheduler::advance(std::int64_t data_time_ns) {
  now_ns_ = std::max(now_ns_, data_time_ns);
  std::erase_if(plan_ended_ns_,
                [this](const auto& entry) { return entry.second + kPlanEndMemory_ns < now_ns_; });

  struct Due {
    std::int64_t due_ns;
    std::uint64_t sequence;
    const std::string* conflict_id;
    ConflictRecord* record;
  };
  std::vector<Due> due;
  for (auto& [id, record] : conflicts_) {
    if (record.pending && record.due_ns <= now_ns_)
      due.push_back({record.due_ns, record.sequence, &id, &record});
  }
  std::sort(due.begin(), due.end(), [](const Due& a, const Due& b) {
    return a.due_ns != b.due_ns ? a.due_ns < b.due_ns : a.sequence < b.sequence;
  });

  std::vector<ClearanceOrder> issued;
  for (const Due& d : due) {
    const icd::Resolution& r = *d.record->pending;
    // Advised by two conflicts, the instruction in force is not given again: it is given.
    if (const auto given = in_force_.find(r.callsign);
        given != in_force_.end() && same_instruction(given->second, r)) {
      d.record->cleared = std::move(d.record->pending);
      d.record->pending.reset();
      continue;
    }
    ClearanceOrder order{{r.callsign, r.track_id, r.kind, r.change, r.target, r.waypoint,
                          r.waypoint_index, d.due_ns, *d.conflict_id, issued_by_},
                         r.text};
    // A later one for the same call sign in this batch replaces it before anyone heard it.
    std::erase_if(issued, [&](const ClearanceOrder& o) { return o.callsign == order.callsign; });
    in_force_.insert_or_assign(order.callsign, order);
    issued.push_back(std::move(order));
    d.record->cleared = std::move(d.record->pending);
    d.record->pending.reset();
  }
  return issued;
}

std::size_t ClearanceScheduler::pending() const noexcept {
  return static_cast<std::size_t>(std::count_if(conflicts_.begin(), conflicts_.end(),
                                                [](const auto& c) { return c.second.pending; }));
}

const ClearanceOrder* ClearanceScheduler::in_force(const std::string& callsign) const {
  const auto it = in_force_.find(callsign);
  return it == in_force_.end() ? nullptr : &it->second;
}

std::string utc_time_of_day(std::int64_t time_ns) {
  std::int64_t seconds = time_ns / kNsPerSecond;
  if (time_ns % kNsPerSecond < 0) --seconds;  // floor for times before the epoch
  std::int64_t of_day = seconds % kSecondsPerDay;
  if (of_day < 0) of_day += kSecondsPerDay;
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02d:%02d:%02d", static_cast<int>(of_day / 3600),
                static_cast<int>(of_day / 60 % 60), static_cast<int>(of_day % 60));
  return buf;
}

std::string cleared_line(const ClearanceOrder& clearance) {
  return utc_time_of_day(clearance.issued_time_ns) + " clear " + words_of(clearance) +
         " (conflict " + clearance.conflict_id + ")";
}

std::string ended_line(const ClearanceOrder& clearance, std::int64_t time_ns) {
  return utc_time_of_day(time_ns) + " end " + words_of(clearance) + " (flight plan ended)";
}

}  // namespace atc::service
