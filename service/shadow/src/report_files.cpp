// report.json, alerts.csv and, with time-shifted copies, shifted.csv.
#include "atc/shadow/report_files.hpp"

#include <fstream>
#include <stdexcept>

#include "atc/icd/names.hpp"
#include "atc/icd/utc_time.hpp"
#include "atc/shadow/report_html.hpp"

namespace atc::shadow {
namespace {

nlohmann::ordered_json or_null(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

std::string utc(const ShadowReport& r, double t_s) {
  return icd::format_utc(r.epoch_ns + static_cast<std::int64_t>(std::llround(t_s * 1e9)));
}

std::string number(const std::optional<double>& v) {
  if (!v) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", *v);
  return text;
}

}  // namespace

nlohmann::ordered_json report_json(const ShadowReport& r, const ReportSettings& settings,
                                   const ReportProvenance& provenance) {
  const std::uint64_t alerts = r.alerts.size();
  nlohmann::ordered_json j;
  j["recording"] = provenance.recording;
  j["from"] = r.track_samples > 0 ? nlohmann::ordered_json(icd::format_utc(r.epoch_ns))
                                  : nlohmann::ordered_json(nullptr);
  j["flights"] = r.flights;
  j["track_samples"] = r.track_samples;
  j["flight_hours"] = r.flight_hours;
  j["actual_losses"] = r.actual_losses.size();
  j["alerts"] = alerts;
  j["alerts_hit"] = r.count(AlertOutcome::kHit);
  j["alerts_valid"] = r.count(AlertOutcome::kValid);
  j["alerts_relevant"] = r.count(AlertOutcome::kRelevant);
  j["alerts_nuisance"] = r.count(AlertOutcome::kNuisance);
  j["alerts_single_update"] = r.single_update_alerts();
  nlohmann::ordered_json causes = nlohmann::ordered_json::object();
  for (const NuisanceCause c : kNuisanceCauses) causes[std::string(to_string(c))] = r.nuisances(c);
  j["nuisance_by_cause"] = std::move(causes);
  j["missed_losses"] = r.missed_losses;
  j["lead_time_s_p50"] = or_null(r.lead_time_s_p50);
  j["alert_duration_s_p50"] = or_null(r.alert_duration_s_p50);
  j["alerts_per_flight_hour"] =
      r.flight_hours > 0.0 ? nlohmann::ordered_json(static_cast<double>(alerts) / r.flight_hours)
                           : nlohmann::ordered_json(nullptr);
  j["alerts_with_manoeuvre"] = r.alerts_with_manoeuvre();
  j["advisories"] = r.advisories;
  j["advised_agrees"] = r.advised_agrees;
  j["verified_first_share"] =
      r.advisories > 0 ? nlohmann::ordered_json(r.verified_first_share) : nullptr;
  j["compute_us_p50"] = or_null(r.compute_us_p50);
  j["compute_us_p99"] = or_null(r.compute_us_p99);
  j["rejected_samples"] = r.rejected_samples;
  j["rejected_by_reason"] = r.rejected_by_reason;
  if (r.shifted) {
    j["shifted_copies"] = r.shifted->copies.size();
    j["shifted_conflicts"] = r.shifted->conflicts;
    j["shifted_detected"] = r.shifted->detected;
    j["shifted_lead_time_s_p50"] = or_null(r.shifted->lead_time_s_p50);
    j["shifted_missed"] = r.shifted->missed;
    j["shifted_no_loss"] = r.shifted->no_loss;
    j["shifted_other_alerts"] = r.shifted->other_alerts;
  }
  j["wall_s"] = provenance.wall_s;
  j["model_id"] = r.model_id;
  j["revision"] = provenance.revision;
  j["minima"] = {{"horizontal_m", settings.minima.horizontal_m},
                 {"vertical_m", settings.minima.vertical_m},
                 {"altimetry_tolerance_m", settings.minima.altimetry_tolerance_m},
                 {"vertical_rate_dead_band_mps", settings.vertical_rate_dead_band_mps},
                 {"min_warning_s", settings.min_warning_s},
                 {"max_gap_s", settings.max_gap_s}};
  return j;
}

void write_alerts_csv(std::ostream& out, const ShadowReport& r) {
  out << "conflict_id,track_a,track_b,detected,predicted_loss,ended,outcome,single_update,"
         "closest_h_m,closest_v_m,manoeuvres,advice_track,advice_kind,advice_verified,"
         "advice_agrees,nuisance_cause\n";
  for (const JudgedAlert& j : r.alerts) {
    const Alert& a = j.alert;
    std::string seen;
    for (const AlertManoeuvre& m : j.manoeuvres)
      seen += (seen.empty() ? "" : " ") + m.track_id + ":" +
              std::string(to_string(m.manoeuvre.kind)) + "@" + utc(r, m.manoeuvre.seen_s);
    out << a.conflict_id << ',' << a.track_a << ',' << a.track_b << ',' << utc(r, a.detected_s)
        << ',' << utc(r, a.predicted_loss_s) << ',' << (a.ended ? utc(r, a.ended_s) : "") << ','
        << to_string(j.outcome) << ',' << (j.single_update ? 1 : 0) << ','
        << number(j.closest.min_h_m) << ',' << number(j.closest.min_v_m) << ',' << seen << ',';
    if (j.advice)
      out << j.advice->track_id << ',' << icd::idl_name(j.advice->kind) << ','
          << (j.advice->verified ? 1 : 0) << ',';
    else
      out << ",,,";
    out << (j.advice_agrees ? (*j.advice_agrees ? "1" : "0") : "") << ','
        << (j.nuisance_cause ? to_string(*j.nuisance_cause) : "") << '\n';
  }
}

namespace {

/// shifted.csv: a header, then one row per copy in the order planned.
void write_shifted_csv(std::ostream& out, const ShadowReport& r) {
  out << "copy_track_id,original_track_id,met_track_id,shift_s,crossing_deg,level_m,"
         "target_cpa_m,planned_cpa_m,closest_h_m,planned_loss,loss_begin,detected,lead_s,"
         "outcome\n";
  for (const ShiftedConflict& j : r.shifted->copies) {
    const ShiftedCopy& c = j.copy;
    out << c.copy_id << ',' << c.original_id << ',' << c.met_id << ','
        << number(static_cast<double>(c.shift_ns) * 1e-9) << ',' << number(c.crossing_deg) << ','
        << number(c.level_m) << ',' << number(c.target_cpa_m) << ',' << number(c.cpa_m) << ','
        << number(j.closest_h_m) << ',' << icd::format_utc(c.loss_time_ns) << ','
        << (j.loss ? utc(r, j.loss->begin_s) : "") << ','
        << (j.detected_s ? utc(r, *j.detected_s) : "") << ',' << number(j.lead_s()) << ','
        << to_string(j.outcome) << '\n';
  }
}

}  // namespace

void write_report_files(const std::filesystem::path& dir, const ShadowReport& report,
                        const RecordedTraffic& traffic, const ReportSettings& settings,
                        const ReportProvenance& provenance) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path json_path = dir / "report.json";
  std::ofstream json(json_path);
  json << report_json(report, settings, provenance).dump(2) << '\n';
  if (!json) throw std::runtime_error("cannot write " + json_path.string());
  const std::filesystem::path csv_path = dir / "alerts.csv";
  std::ofstream csv(csv_path);
  write_alerts_csv(csv, report);
  if (!csv) throw std::runtime_error("cannot write " + csv_path.string());
  const std::filesystem::path html_path = dir / "report.html";
  std::ofstream html(html_path);
  write_report_html(html, report, traffic, settings, provenance);
  if (!html) throw std::runtime_error("cannot write " + html_path.string());
  // shifted.csv is there when the recording has copies, and only then: not an older run's.
  const std::filesystem::path shifted_path = dir / "shifted.csv";
  if (!report.shifted) {
    std::filesystem::remove(shifted_path);
    return;
  }
  std::ofstream shifted(shifted_path);
  write_shifted_csv(shifted, report);
  if (!shifted) throw std::runtime_error("cannot write " + shifted_path.string());
}

}  // namespace atc::shadow
