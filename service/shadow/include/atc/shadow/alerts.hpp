// The service's alerts as a recording holds them, judged against the ground truth's losses
// (docs/ICD.md "Shadow report"): an alert is a conflict id from its first PREDICTED publication
// to its ENDED one (raised again within 60 s of its end: the same alert), timed on the data
// clock of the recording.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "atc/recording/recording_reader.hpp"
#include "atc/shadow/data_clock.hpp"
#include "atc/shadow/ground_truth.hpp"
#include "atc/shadow/manoeuvres.hpp"
#include "atc/shadow/recorded_traffic.hpp"

namespace atc::shadow {

/// The same pair raised again within this long (data s) of its alert's end is the same alert.
inline constexpr double kRaisedAgainS = 60.0;
/// An actual loss of the pair starting up to this long (s) after the alert's last predicted end
/// of loss makes the alert a hit.
inline constexpr double kHitAfterS = 120.0;

/// One alert. Times in s from the traffic's epoch (RecordedTraffic::epoch_ns).
struct Alert {
  std::string conflict_id;  ///< the pair's ids sorted, joined by '~'
  std::string track_a, track_b;
  double detected_s = 0.0;        ///< its first publication's detected_time_ns
  double predicted_loss_s = 0.0;  ///< its first publication's los_time_ns
  double last_los_end_s = 0.0;    ///< the last los_end_time_ns it published
  double ended_s = 0.0;           ///< the data time its ENDED publication was received at
  bool ended = false;             ///< false: the recording stops before it ended
  int raised = 1;                 ///< times raised (again within kRaisedAgainS: the same alert)
};

/// The alerts of the conflicts rows in `recording` (every row, in the order recorded), timed by
/// `clock` relative to `epoch_ns`. Sorted by detection, then id.
std::vector<Alert> read_alerts(const recording::RecordingReader& recording, const DataClock& clock,
                               std::int64_t epoch_ns);

/// How an alert turned out (docs/ICD.md "Shadow report"), the first that holds: a hit (an
/// actual loss of the pair starting between detection and last_los_end_s + kHitAfterS, or in
/// progress at detection); valid (a manoeuvre of either aircraft began after detection and
/// before that window's end, and the pair extrapolated in straight lines from their last samples
/// at or before its beginning would have lost separation in the window); relevant (the pair came
/// within 1.5 x the horizontal minimum while vertically within the separation test's threshold,
/// in the window); else nuisance.
enum class AlertOutcome { kHit, kValid, kRelevant, kNuisance };

/// "hit", "valid", "relevant", "nuisance".
std::string_view to_string(AlertOutcome outcome) noexcept;

/// The outcome of `alert` given the actual `losses` (losses_of() of `traffic`). An alert whose
/// aircraft are not both in `traffic` is a nuisance.
AlertOutcome outcome_of(const Alert& alert, const std::vector<Loss>& losses,
                        const RecordedTraffic& traffic, const simulator::SeparationMinima& minima,
                        double max_gap_s = kMaxGapS);

/// Whether `alert` is a single-update alert: it ended before either aircraft's next sample
/// after its detection (an aircraft not in `traffic` has none).
bool single_update(const Alert& alert, const RecordedTraffic& traffic);

/// A manoeuvre of one aircraft of an alert.
struct AlertManoeuvre {
  std::string track_id;
  Manoeuvre manoeuvre;
};

/// The manoeuvres of the alert's two aircraft seen (seen_s) from its detection to `within_s`
/// after it, in the order seen: what the controllers may have instructed. Without flight plans
/// the tracks cannot tell an instruction from a planned change ("intent unknown").
std::vector<AlertManoeuvre> manoeuvres_after(const Alert& alert, const RecordedTraffic& traffic,
                                             double within_s = 300.0);

/// Whether `loss` was missed: no alert of its pair detected at least `min_warning_s` before it
/// began and still up then (not ended before that moment).
bool missed(const Loss& loss, const std::vector<Alert>& alerts, double min_warning_s = 120.0);

}  // namespace atc::shadow
