// Alerts from a recording's conflicts, and what the ground truth makes of them.
#include "atc/shadow/alerts.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <tuple>
#include <variant>

namespace atc::shadow {
namespace {

double seconds(std::int64_t t_ns, std::int64_t epoch_ns) {
  return static_cast<double>(t_ns - epoch_ns) * 1e-9;
}

struct ConflictRow {
  std::int64_t received_ns = 0;
  std::size_t order = 0;  ///< as read: ties of received_ns keep it
  icd::Conflict conflict;
  bool disposed = false;
};

}  // namespace

std::vector<Alert> read_alerts(const recording::RecordingReader& recording, const DataClock& clock,
                               std::int64_t epoch_ns) {
  const std::array<const recording::TableSchema*, 1> tables{
      &recording::table_schema<icd::Conflict>()};
  recording::RecordingCursor rows = recording.read(tables, {});
  std::map<std::string, std::vector<ConflictRow>> by_id;
  std::size_t order = 0;
  while (std::optional<recording::RecordedSample> row = rows.next()) {
    auto& c = std::get<icd::Conflict>(row->message);
    by_id[c.conflict_id].push_back({row->received_ns, order++, std::move(c), row->disposed});
  }
  std::vector<Alert> out;
  for (auto& [id, history] : by_id) {
    std::sort(history.begin(), history.end(), [](const ConflictRow& x, const ConflictRow& y) {
      return std::tie(x.received_ns, x.order) < std::tie(y.received_ns, y.order);
    });
    std::optional<Alert> open;
    std::optional<Alert> closed;  ///< the last one ended, while it may be raised again
    for (const ConflictRow& r : history) {
      const icd::Conflict& c = r.conflict;
      if (r.disposed || c.state == icd::ConflictState::kEnded) {
        if (!open) continue;
        open->ended = true;
        open->ended_s = seconds(clock.at(r.received_ns).value_or(epoch_ns), epoch_ns);
        closed = std::move(open);
        open.reset();
        continue;
      }
      const double detected_s = seconds(c.detected_time_ns, epoch_ns);
      if (!open) {
        if (closed && detected_s - closed->ended_s <= kRaisedAgainS) {
          open = std::move(closed);
          closed.reset();
          open->ended = false;
          ++open->raised;
        } else {
          if (closed) out.push_back(std::move(*closed));
          closed.reset();
          open = Alert{c.conflict_id, c.track_a, c.track_b, detected_s,
                       seconds(c.los_time_ns, epoch_ns)};
        }
      }
      open->last_los_end_s = seconds(c.los_end_time_ns, epoch_ns);
    }
    if (closed) out.push_back(std::move(*closed));
    if (open) out.push_back(std::move(*open));
  }
  std::sort(out.begin(), out.end(), [](const Alert& x, const Alert& y) {
    return std::tie(x.detected_s, x.conflict_id) < std::tie(y.detected_s, y.conflict_id);
  });
  return out;
}

AlertOutcome outcome_of(const Alert& alert, const std::vector<Loss>& losses, const FlownTrack& a,
                        const FlownTrack& b, const simulator::SeparationMinima& minima,
                        double max_gap_s) {
  const double window_end_s = alert.last_los_end_s + kHitAfterS;
  const auto in_window = [&](const Loss& l) {
    const bool starts_in = l.begin_s >= alert.detected_s && l.begin_s <= window_end_s;
    const bool in_progress = l.begin_s <= alert.detected_s && l.end_s >= alert.detected_s;
    return starts_in || in_progress;
  };
  for (const Loss& l : losses)
    if (l.pair == alert.conflict_id && in_window(l)) return AlertOutcome::kHit;
  simulator::SeparationMinima near = minima;
  near.horizontal_m *= 1.5;
  for (const Loss& l : losses_of({a, b}, near, 1.0, max_gap_s))
    if (l.begin_s <= window_end_s && l.end_s >= alert.detected_s) return AlertOutcome::kRelevant;
  return AlertOutcome::kNeither;
}

bool missed(const Loss& loss, const std::vector<Alert>& alerts, double min_warning_s) {
  return std::none_of(alerts.begin(), alerts.end(), [&](const Alert& a) {
    return a.conflict_id == loss.pair && a.detected_s <= loss.begin_s - min_warning_s &&
           (!a.ended || a.ended_s >= loss.begin_s - min_warning_s);
  });
}

}  // namespace atc::shadow
