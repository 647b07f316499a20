// The time-shifted conflicts judged (docs/ICD.md "Shadow report"): each copy's actual loss with
// the flight it was planned to meet, the first alert of that pair, and whether it came at least
// the minimum warning time before the loss; apart from every real figure.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "atc/shadow/alerts.hpp"
#include "atc/shadow/ground_truth.hpp"
#include "atc/shadow/recorded_traffic.hpp"
#include "atc/shadow/time_shift.hpp"

namespace atc::shadow {

/// How one copy turned out: its loss alerted at least the minimum warning time before it began
/// (by missed()'s rule), alerted later (before the loss ended), not alerted, or no loss at all
/// (the real tracks took the pair apart).
enum class ShiftedOutcome { kDetected, kLate, kMissed, kNoLoss };

/// "detected", "late", "missed", "no_loss".
std::string_view to_string(ShiftedOutcome outcome) noexcept;

/// One copy, judged. Times in s from the traffic's epoch.
struct ShiftedConflict {
  ShiftedCopy copy;
  /// The pair's actual loss (losses_of() of the copy and the met flight) nearest the planned
  /// CPA; nullopt if the pair had none, or either track is not in the recording.
  std::optional<Loss> loss;
  /// The pair's closest approach over their flights (closest_approach()).
  std::optional<double> closest_h_m;
  /// The first alert of the pair still up min_warning_s before the loss began or raised later,
  /// detected before the loss ended: its detection.
  std::optional<double> detected_s;
  ShiftedOutcome outcome = ShiftedOutcome::kNoLoss;
  /// The loss's beginning minus the detection, s.
  std::optional<double> lead_s() const;
};

/// What the copies amount to.
struct ShiftedConflicts {
  std::vector<ShiftedConflict> copies;    ///< in the `shifted` table's order
  std::uint64_t conflicts = 0;            ///< copies whose loss happened
  std::uint64_t detected = 0;             ///< of those, kDetected
  std::uint64_t missed = 0;               ///< conflicts - detected (kLate and kMissed)
  std::uint64_t no_loss = 0;              ///< kNoLoss
  std::optional<double> lead_time_s_p50;  ///< over the conflicts alerted (nearest rank)
  /// Alerts of a copy with any aircraft but the one it was planned to meet (a real flight it met
  /// on the way, or another copy).
  std::uint64_t other_alerts = 0;
};

/// Judges `copies` (the recording's `shifted` table) on `traffic` (read with their ids apart)
/// and `alerts`: the recording's alerts that involve a copy. Pure.
ShiftedConflicts judge_shifted(const std::vector<ShiftedCopy>& copies,
                               const RecordedTraffic& traffic, const std::vector<Alert>& alerts,
                               const simulator::SeparationMinima& minima, double min_warning_s,
                               double max_gap_s);

}  // namespace atc::shadow
