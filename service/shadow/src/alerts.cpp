// Alerts from a recording's conflicts, and what the ground truth makes of them.
#include "atc/shadow/alerts.hpp"

#include <algorithm>
#include <array>
#include <iterator>
#include <map>
#include <tuple>
#include <utility>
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
    const std::string id = c.conflict_id;
    by_id[id].push_back({row->received_ns, order++, std::move(c), row->disposed});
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
        closed = std::exchange(open, std::nullopt);
        continue;
      }
      const double detected_s = seconds(c.detected_time_ns, epoch_ns);
      if (!open) {
        if (closed && detected_s - closed->ended_s <= kRaisedAgainS) {
          open = std::exchange(closed, std::nullopt);
          open->ended = false;
          ++open->raised;
        } else {
          if (closed) out.push_back(*std::exchange(closed, std::nullopt));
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

std::string_view to_string(AlertOutcome outcome) noexcept {
  switch (outcome) {
    case AlertOutcome::kHit:
      return "hit";
    case AlertOutcome::kValid:
      return "valid";
    case AlertOutcome::kRelevant:
      return "relevant";
    case AlertOutcome::kNuisance:
      return "nuisance";
  }
  return "nuisance";
}

AlertOutcome outcome_of(const Alert& alert, const std::vector<Loss>& losses,
                        const RecordedTraffic& traffic, const simulator::SeparationMinima& minima,
                        double max_gap_s) {
  const double window_end_s = alert.last_los_end_s + kHitAfterS;
  for (const Loss& l : losses) {
    const bool starts_in = l.begin_s >= alert.detected_s && l.begin_s <= window_end_s;
    const bool in_progress = l.begin_s <= alert.detected_s && l.end_s >= alert.detected_s;
    if (l.pair == alert.conflict_id && (starts_in || in_progress)) return AlertOutcome::kHit;
  }
  const std::optional<std::size_t> a = track_index(traffic, alert.track_a);
  const std::optional<std::size_t> b = track_index(traffic, alert.track_b);
  if (!a || !b) return AlertOutcome::kNuisance;
  const std::vector<simulator::StateVector>& sa = traffic.states[*a];
  const std::vector<simulator::StateVector>& sb = traffic.states[*b];
  for (const std::size_t own : {*a, *b})
    for (const Manoeuvre& m : traffic.manoeuvres[own]) {
      if (m.begin_s <= alert.detected_s || m.begin_s > window_end_s) continue;
      const simulator::StateVector* before_a = last_at_or_before(sa, m.begin_s);
      const simulator::StateVector* before_b = last_at_or_before(sb, m.begin_s);
      if (before_a == nullptr || before_b == nullptr) continue;
      const double from_s = std::max(before_a->t_s, before_b->t_s);
      if (simulator::analyze_state_pair(*before_a, *before_b, from_s, window_end_s - from_s, minima)
              .loss)
        return AlertOutcome::kValid;
    }
  simulator::SeparationMinima near = minima;
  near.horizontal_m *= 1.5;
  for (const Loss& l : losses_of({traffic.tracks[*a], traffic.tracks[*b]}, near, 1.0, max_gap_s))
    if (l.begin_s <= window_end_s && l.end_s >= alert.detected_s) return AlertOutcome::kRelevant;
  return AlertOutcome::kNuisance;
}

bool single_update(const Alert& alert, const RecordedTraffic& traffic) {
  if (!alert.ended) return false;
  for (const std::string& id : {alert.track_a, alert.track_b}) {
    const std::optional<std::size_t> i = track_index(traffic, id);
    if (!i) continue;
    const std::vector<simulator::StateVector>& states = traffic.states[*i];
    const auto next =
        std::upper_bound(states.begin(), states.end(), alert.detected_s,
                         [](double t, const simulator::StateVector& s) { return t < s.t_s; });
    if (next != states.end() && next->t_s <= alert.ended_s) return false;
  }
  return true;
}

std::vector<AlertManoeuvre> manoeuvres_after(const Alert& alert, const RecordedTraffic& traffic,
                                             double within_s) {
  std::vector<AlertManoeuvre> out;
  for (const std::string& id : {alert.track_a, alert.track_b}) {
    const std::optional<std::size_t> i = track_index(traffic, id);
    if (!i) continue;
    for (const Manoeuvre& m : traffic.manoeuvres[*i])
      if (m.seen_s >= alert.detected_s && m.seen_s <= alert.detected_s + within_s)
        out.push_back({id, m});
  }
  std::stable_sort(out.begin(), out.end(), [](const AlertManoeuvre& a, const AlertManoeuvre& b) {
    return a.manoeuvre.seen_s < b.manoeuvre.seen_s;
  });
  return out;
}

bool missed(const Loss& loss, const std::vector<Alert>& alerts, double min_warning_s) {
  return std::none_of(alerts.begin(), alerts.end(), [&](const Alert& a) {
    return a.conflict_id == loss.pair && a.detected_s <= loss.begin_s - min_warning_s &&
           (!a.ended || a.ended_s >= loss.begin_s - min_warning_s);
  });
}

}  // namespace atc::shadow
