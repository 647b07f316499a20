// The shadow report's files (docs/ICD.md "Shadow report"): report.json, the figures with the
// minima they were judged by, and alerts.csv, one row per alert.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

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

/// Writes DIR/report.json and DIR/alerts.csv (DIR created if needed). Throws
/// std::runtime_error naming the file that cannot be written.
void write_report_files(const std::filesystem::path& dir, const ShadowReport& report,
                        const ReportSettings& settings, const ReportProvenance& provenance);

}  // namespace atc::shadow
