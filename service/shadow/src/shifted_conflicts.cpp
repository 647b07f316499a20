// Each time-shifted copy's loss with the flight it was planned to meet, and its alert.
#include "atc/shadow/shifted_conflicts.hpp"

#include <algorithm>
#include <string>

#include "atc/common/quantile.hpp"

namespace atc::shadow {
namespace {

const FlownTrack* copy_track(const RecordedTraffic& traffic, const std::string& id) {
  const auto at = std::lower_bound(
      traffic.copies.begin(), traffic.copies.end(), id,
      [](const FlownTrack& t, const std::string& wanted) { return t.id < wanted; });
  return at == traffic.copies.end() || at->id != id ? nullptr : &*at;
}

/// How far `loss` is from the instant t_s: 0 if t_s is within it.
double distance_s(const Loss& loss, double t_s) {
  return std::max({0.0, loss.begin_s - t_s, t_s - loss.end_s});
}

}  // namespace

std::string_view to_string(ShiftedOutcome outcome) noexcept {
  switch (outcome) {
    case ShiftedOutcome::kDetected:
      return "detected";
    case ShiftedOutcome::kLate:
      return "late";
    case ShiftedOutcome::kMissed:
      return "missed";
    case ShiftedOutcome::kNoLoss:
      return "no_loss";
  }
  return "no_loss";
}

std::optional<double> ShiftedConflict::lead_s() const {
  if (!loss || !detected_s) return std::nullopt;
  return loss->begin_s - *detected_s;
}

ShiftedConflicts judge_shifted(const std::vector<ShiftedCopy>& copies,
                               const RecordedTraffic& traffic, const std::vector<Alert>& alerts,
                               const simulator::SeparationMinima& minima, double min_warning_s,
                               double max_gap_s) {
  ShiftedConflicts out;
  std::vector<double> lead_s;
  for (const ShiftedCopy& c : copies) {
    ShiftedConflict& j = out.copies.emplace_back();
    j.copy = c;
    const FlownTrack* copy = copy_track(traffic, c.copy_id);
    const std::optional<std::size_t> met = track_index(traffic, c.met_id);
    if (copy == nullptr || !met) {
      ++out.no_loss;
      continue;
    }
    const FlownTrack& y = traffic.tracks[*met];
    j.closest_h_m = closest_approach(*copy, y, minima, 1.0, max_gap_s).min_h_m;
    const double planned_s = static_cast<double>(c.cpa_time_ns - traffic.epoch_ns) * 1e-9;
    for (const Loss& l : losses_of({*copy, y}, minima, 1.0, max_gap_s))
      if (!j.loss || distance_s(l, planned_s) < distance_s(*j.loss, planned_s)) j.loss = l;
    if (!j.loss) {
      ++out.no_loss;
      continue;
    }
    ++out.conflicts;
    const Loss& loss = *j.loss;
    const auto alert = std::find_if(alerts.begin(), alerts.end(), [&](const Alert& a) {
      return a.conflict_id == loss.pair && a.detected_s <= loss.end_s &&
             (!a.ended || a.ended_s >= loss.begin_s - min_warning_s);
    });
    if (alert != alerts.end()) {
      j.detected_s = alert->detected_s;
      lead_s.push_back(loss.begin_s - alert->detected_s);
    }
    // Alerts come by detection: the first of the pair up at the warning time, if there is one,
    // is this one, so missed() and the lead agree.
    j.outcome = !missed(loss, alerts, min_warning_s) ? ShiftedOutcome::kDetected
                : j.detected_s                       ? ShiftedOutcome::kLate
                                                     : ShiftedOutcome::kMissed;
    if (j.outcome == ShiftedOutcome::kDetected) ++out.detected;
  }
  out.missed = out.conflicts - out.detected;
  out.lead_time_s_p50 = common::nearest_rank(lead_s, 0.5);
  for (const Alert& a : alerts) {
    const bool planned = std::any_of(copies.begin(), copies.end(), [&](const ShiftedCopy& c) {
      return (a.track_a == c.copy_id && a.track_b == c.met_id) ||
             (a.track_b == c.copy_id && a.track_a == c.met_id);
    });
    if (!planned) ++out.other_alerts;
  }
  return out;
}

}  // namespace atc::shadow
