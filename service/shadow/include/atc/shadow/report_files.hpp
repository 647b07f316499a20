// The shadow report's files (docs/ICD.md "Shadow report"): report.json, the figures with the
// minima they were judged by, alerts.csv, one row per alert, shifted.csv, one row per
// time-shifted copy, and report.html.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "atc/shadow/recorded_traffic.hpp"
#include "atc/shadow/shadow_report.hpp"

namespace atc::shadow {

/// What the report says of the run that made it.
struct ReportProvenance {
  std::string recording;  ///< the recording's path
  std::string revision;   ///< the git revision of this build
  double wall_s = 0.0;    ///< the evaluation's wall time
};

/// report.json's object: the ICD's keys (a figure without data is null), and `minima`.
nlohmann::ordered_json report_json(const ShadowReport& report, const ReportSettings& settings,
                                   const ReportProvenance& provenance);

/// alerts.csv: a header, then one row per alert in detection order.
void write_alerts_csv(std::ostream& out, const ShadowReport& report);

/// Writes DIR/report.json, DIR/alerts.csv, DIR/report.html (write_report_html(), drawn with
/// `traffic`, the traffic `report` was evaluated on) and, when the recording has time-shifted
/// copies, DIR/shifted.csv (else an older run's is removed); DIR is created if needed. Throws
/// std::runtime_error naming the file that cannot be written.
void write_report_files(const std::filesystem::path& dir, const ShadowReport& report,
                        const RecordedTraffic& traffic, const ReportSettings& settings,
                        const ReportProvenance& provenance);

}  // namespace atc::shadow
