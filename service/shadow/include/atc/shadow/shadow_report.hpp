// The shadow report of a recording (docs/ICD.md "Shadow report"): the traffic, its actual losses,
// the service's alerts and how each turned out, what the controllers were seen to do after
// them, and the service's own figures.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "atc/recording/recording_reader.hpp"
#include "atc/shadow/alerts.hpp"
#include "atc/shadow/nuisance_cause.hpp"
#include "atc/shadow/shifted_conflicts.hpp"
#include "atc/shadow/time_shift.hpp"

namespace atc::shadow {

/// What the evaluation judges by.
struct ReportSettings {
  simulator::SeparationMinima minima;        ///< the deployment's, with its altimetry tolerance
  double vertical_rate_dead_band_mps = 0.0;  ///< printed with the minima (the service's setting)
  double min_warning_s = 120.0;              ///< a loss without an alert this early is missed
  double max_gap_s = kMaxGapS;               ///< gaps between a track's samples not bridged
  double manoeuvre_within_s = 300.0;         ///< manoeuvres seen this long after a detection
};

/// One alert, judged.
struct JudgedAlert {
  Alert alert;
  AlertOutcome outcome = AlertOutcome::kNuisance;
  bool single_update = false;
  std::vector<AlertManoeuvre> manoeuvres;  ///< seen within manoeuvre_within_s of detection
  /// Its first advisory publication's first-ranked resolution, if it had one.
  std::optional<icd::Resolution> advice;
  /// Whether that resolution's aircraft and kind agree with the first manoeuvre seen (nullopt:
  /// no advice, or no manoeuvre seen).
  std::optional<bool> advice_agrees;
  PairApproach closest;  ///< the pair's closest approach over their flights (closest_approach())
  std::optional<NuisanceCause> nuisance_cause;  ///< a nuisance's (nuisance_cause())
};

/// The real traffic's figures leave the time-shifted copies out (their tracks, their alerts and
/// the advice for them); `shifted` holds the copies' own.
struct ShadowReport {
  std::int64_t epoch_ns = 0;  ///< the traffic's t = 0 (UTC ns): every *_s below counts from it
  std::uint64_t flights = 0;  ///< distinct track ids
  std::uint64_t track_samples = 0;
  double flight_hours = 0.0;
  std::vector<Loss> actual_losses;
  std::vector<JudgedAlert> alerts;  ///< by detection
  std::uint64_t missed_losses = 0;
  std::uint64_t advisories = 0;  ///< alerts with at least one advisory
  std::uint64_t advised_agrees = 0;
  double verified_first_share = 0.0;  ///< of the advisories, first-ranked verified at first
  std::optional<double> compute_us_p50, compute_us_p99;  ///< over first publications
  std::optional<double> lead_time_s_p50;                 ///< predicted loss minus detection
  std::optional<double> alert_duration_s_p50;            ///< of the alerts that ended
  std::uint64_t rejected_samples = 0;  ///< every program's, by its last health sample
  std::map<std::string, std::uint64_t> rejected_by_reason;
  std::string model_id;
  /// The time-shifted conflicts, when the recording has a `shifted` table.
  std::optional<ShiftedConflicts> shifted;
  std::uint64_t count(AlertOutcome outcome) const;
  std::uint64_t single_update_alerts() const;
  std::uint64_t alerts_with_manoeuvre() const;
  std::uint64_t nuisances(NuisanceCause cause) const;
};

/// The report of `recording`, whose `shifted` table is `shifted` (read_shifted_copies() of its
/// path; nullopt: it has none, and the report no shifted figures). Throws
/// recording::RecordingError as the reader does.
ShadowReport evaluate(const recording::RecordingReader& recording, const ReportSettings& settings,
                      const std::optional<std::vector<ShiftedCopy>>& shifted = std::nullopt);

/// The same on its traffic already read (read_traffic() with the copies' ids of `shifted`), for
/// a caller that draws it too (report.html).
ShadowReport evaluate(const recording::RecordingReader& recording, const RecordedTraffic& traffic,
                      const ReportSettings& settings,
                      const std::optional<std::vector<ShiftedCopy>>& shifted);

/// The track ids of the copies of `shifted` (none without a table).
std::set<std::string> copy_ids_of(const std::optional<std::vector<ShiftedCopy>>& shifted);

}  // namespace atc::shadow
