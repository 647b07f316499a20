// The shadow report: the ground truth, the alerts judged by it, the advice against the
// manoeuvres seen, the service's own figures.
#include "atc/shadow/shadow_report.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <variant>

#include "atc/common/quantile.hpp"

namespace atc::shadow {
namespace {

// Whether resolution `r` is the kind of manoeuvre `m` and goes its way.
bool agrees(const icd::Resolution& r, const AlertManoeuvre& m) {
  if (r.track_id != m.track_id) return false;
  using icd::CommandKind;
  switch (m.manoeuvre.kind) {
    case ManoeuvreKind::kLevelChange:
      return (r.kind == CommandKind::kClimb && m.manoeuvre.change > 0.0) ||
             (r.kind == CommandKind::kDescend && m.manoeuvre.change < 0.0);
    case ManoeuvreKind::kSpeedChange:
      return (r.kind == CommandKind::kSpeedUp && m.manoeuvre.change > 0.0) ||
             (r.kind == CommandKind::kSlowDown && m.manoeuvre.change < 0.0);
    case ManoeuvreKind::kTurn:
      return r.kind == CommandKind::kDirectTo ||
             (r.kind == CommandKind::kOffsetRight && m.manoeuvre.change > 0.0) ||
             (r.kind == CommandKind::kOffsetLeft && m.manoeuvre.change < 0.0);
  }
  return false;
}

// The advisory publications (not ENDED) of each conflict id, in the order recorded.
std::map<std::string, std::vector<icd::Advisory>> advisories_of(
    const recording::RecordingReader& recording) {
  const std::array<const recording::TableSchema*, 1> tables{
      &recording::table_schema<icd::Advisory>()};
  recording::RecordingCursor rows = recording.read(tables, {});
  std::map<std::string, std::vector<icd::Advisory>> out;
  while (std::optional<recording::RecordedSample> row = rows.next()) {
    if (row->disposed) continue;
    auto& a = std::get<icd::Advisory>(row->message);
    if (a.state == icd::ConflictState::kEnded) continue;
    const std::string id = a.conflict_id;
    out[id].push_back(std::move(a));
  }
  return out;
}

// An alert's first advisory publication among its conflict id's `published`: the first after
// `after_s`, the end of the id's previous alert (none: -infinity), and not after the alert's
// end. The advisory is timed by the picture it was computed from, which may be one update older
// than the sample that raised the conflict: its time is no bound on its own.
const icd::Advisory* first_advice(const std::vector<icd::Advisory>& published, const Alert& alert,
                                  double after_s, std::int64_t epoch_ns) {
  for (const icd::Advisory& p : published) {
    const double t_s = static_cast<double>(p.time_ns - epoch_ns) * 1e-9;
    if (alert.ended && t_s > alert.ended_s) break;
    if (t_s > after_s) return &p;
  }
  return nullptr;
}

}  // namespace

std::uint64_t ShadowReport::count(AlertOutcome outcome) const {
  return static_cast<std::uint64_t>(std::count_if(
      alerts.begin(), alerts.end(), [&](const JudgedAlert& a) { return a.outcome == outcome; }));
}
std::uint64_t ShadowReport::single_update_alerts() const {
  return static_cast<std::uint64_t>(std::count_if(
      alerts.begin(), alerts.end(), [](const JudgedAlert& a) { return a.single_update; }));
}
std::uint64_t ShadowReport::nuisances(NuisanceCause cause) const {
  return static_cast<std::uint64_t>(
      std::count_if(alerts.begin(), alerts.end(),
                    [cause](const JudgedAlert& a) { return a.nuisance_cause == cause; }));
}
std::uint64_t ShadowReport::alerts_with_manoeuvre() const {
  return static_cast<std::uint64_t>(std::count_if(
      alerts.begin(), alerts.end(), [](const JudgedAlert& a) { return !a.manoeuvres.empty(); }));
}

std::set<std::string> copy_ids_of(const std::optional<std::vector<ShiftedCopy>>& shifted) {
  std::set<std::string> ids;
  if (shifted)
    for (const ShiftedCopy& c : *shifted) ids.insert(c.copy_id);
  return ids;
}

ShadowReport evaluate(const recording::RecordingReader& recording, const ReportSettings& settings,
                      const std::optional<std::vector<ShiftedCopy>>& shifted) {
  return evaluate(recording, read_traffic(recording, {}, copy_ids_of(shifted)), settings, shifted);
}

ShadowReport evaluate(const recording::RecordingReader& recording, const RecordedTraffic& traffic,
                      const ReportSettings& settings,
                      const std::optional<std::vector<ShiftedCopy>>& shifted) {
  ShadowReport out;
  const std::set<std::string> copy_ids = copy_ids_of(shifted);
  out.epoch_ns = traffic.epoch_ns;
  out.flights = traffic.tracks.size();
  out.track_samples = traffic.track_samples;
  out.flight_hours = flight_hours(traffic.tracks, settings.max_gap_s);
  out.actual_losses = losses_of(traffic.tracks, settings.minima, 1.0, settings.max_gap_s);
  // An alert with a copy in it is the copies' alone.
  std::vector<Alert> alerts, copy_alerts;
  for (Alert& a : read_alerts(recording, traffic.clock, traffic.epoch_ns))
    (copy_ids.contains(a.track_a) || copy_ids.contains(a.track_b) ? copy_alerts : alerts)
        .push_back(std::move(a));
  if (shifted)
    out.shifted = judge_shifted(*shifted, traffic, copy_alerts, settings.minima,
                                settings.min_warning_s, settings.max_gap_s);
  for (const Loss& l : out.actual_losses)
    if (missed(l, alerts, settings.min_warning_s)) ++out.missed_losses;

  // The advisories: each conflict id's publications in the order recorded; an alert's first is
  // the first after the id's previous alert ended (first_advice).
  const std::map<std::string, std::vector<icd::Advisory>> advisories = advisories_of(recording);
  std::vector<double> compute_us, lead_s, duration_s;
  std::uint64_t verified_first = 0;
  std::map<std::string, double> previous_end_s;  // by conflict id: its latest alert's end
  for (const Alert& alert : alerts) {
    JudgedAlert j;
    j.alert = alert;
    j.outcome = outcome_of(alert, out.actual_losses, traffic, settings.minima, settings.max_gap_s);
    j.single_update = single_update(alert, traffic);
    j.manoeuvres = manoeuvres_after(alert, traffic, settings.manoeuvre_within_s);
    if (j.outcome == AlertOutcome::kNuisance)
      j.nuisance_cause =
          nuisance_cause(alert, traffic, settings.minima, settings.vertical_rate_dead_band_mps);
    const std::optional<std::size_t> a = track_index(traffic, alert.track_a);
    const std::optional<std::size_t> b = track_index(traffic, alert.track_b);
    if (a && b)
      j.closest = closest_approach(traffic.tracks[*a], traffic.tracks[*b], settings.minima, 1.0,
                                   settings.max_gap_s);
    lead_s.push_back(alert.predicted_loss_s - alert.detected_s);
    if (alert.ended) duration_s.push_back(alert.ended_s - alert.detected_s);
    const auto previous_end = previous_end_s.find(alert.conflict_id);
    const double after_s = previous_end == previous_end_s.end()
                               ? -std::numeric_limits<double>::infinity()
                               : previous_end->second;
    previous_end_s[alert.conflict_id] =
        alert.ended ? alert.ended_s : std::numeric_limits<double>::infinity();
    if (const auto published = advisories.find(alert.conflict_id); published != advisories.end()) {
      const icd::Advisory* first =
          first_advice(published->second, alert, after_s, traffic.epoch_ns);
      if (first != nullptr) {
        ++out.advisories;
        compute_us.push_back(first->compute_us);
        if (out.model_id.empty()) out.model_id = first->model_id;
        if (!first->ranked.empty()) {
          j.advice = first->ranked.front();
          if (j.advice->verified) ++verified_first;
          if (!j.manoeuvres.empty()) {
            j.advice_agrees = agrees(*j.advice, j.manoeuvres.front());
            if (*j.advice_agrees) ++out.advised_agrees;
          }
        }
      }
    }
    out.alerts.push_back(std::move(j));
  }
  if (out.advisories > 0)
    out.verified_first_share =
        static_cast<double>(verified_first) / static_cast<double>(out.advisories);
  out.compute_us_p50 = common::nearest_rank(compute_us, 0.5);
  out.compute_us_p99 = common::nearest_rank(compute_us, 0.99);
  out.lead_time_s_p50 = common::nearest_rank(lead_s, 0.5);
  out.alert_duration_s_p50 = common::nearest_rank(duration_s, 0.5);

  // The samples refused on the way: each program's (the gateway's, the advisor's) last health.
  const std::array<const recording::TableSchema*, 1> health{
      &recording::table_schema<icd::ServiceHealth>()};
  recording::RecordingCursor rows = recording.read(health, {});
  std::map<std::string, icd::ServiceHealth> last;
  while (std::optional<recording::RecordedSample> row = rows.next())
    if (!row->disposed) {
      auto& h = std::get<icd::ServiceHealth>(row->message);
      const std::string instance = h.instance;
      last[instance] = std::move(h);
    }
  for (const auto& [instance, h] : last) {
    out.rejected_samples += h.rejected_samples;
    for (const icd::ReasonCount& r : h.rejected_by_reason)
      out.rejected_by_reason[r.reason] += r.count;
  }
  return out;
}

}  // namespace atc::shadow
