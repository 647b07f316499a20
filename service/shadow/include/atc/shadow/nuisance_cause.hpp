// Why a nuisance alert was raised (docs/ICD.md "Shadow report"): what the state-based
// prediction assumed that the flights did not do, from the pair's samples at detection and the
// manoeuvres seen in its window.
#pragma once

#include <array>
#include <string_view>

#include "atc/shadow/alerts.hpp"
#include "atc/shadow/recorded_traffic.hpp"
#include "atc/simulator/separation_minima.hpp"

namespace atc::shadow {

/// The first that holds:
/// - kVerticalRate: either aircraft was climbing or descending at detection (its last sample's
///   |vertical rate| over the dead band the service took as level): the prediction carried the
///   rate through the other's level, where the aircraft levelled off or went by;
/// - kTurn: either aircraft turned after detection (or was turning at it: the turn seen after),
///   within the alert's window: the straight line went where the aircraft did not;
/// - kAdjacentLevels: both level at detection on different levels (at least half the vertical
///   minimum apart): the altimetry read them nearer than their levels are;
/// - kStraightLine: both level at one level and flying straight: the predicted closest approach
///   was under the minimum and the flights' was not (a speed change, the tracks' error, a small
///   change of track under the turn threshold).
enum class NuisanceCause { kVerticalRate, kTurn, kAdjacentLevels, kStraightLine };

/// Every cause, in that order (report.json's nuisance_by_cause, report.html's figure).
inline constexpr std::array<NuisanceCause, 4> kNuisanceCauses{
    NuisanceCause::kVerticalRate, NuisanceCause::kTurn, NuisanceCause::kAdjacentLevels,
    NuisanceCause::kStraightLine};

/// "vertical_rate", "turn", "adjacent_levels", "straight_line".
std::string_view to_string(NuisanceCause cause) noexcept;

/// The cause of `alert` (a nuisance), `level_rate_mps` the vertical rate the service took as
/// level (input.vertical_rate_dead_band_mps). An aircraft not in `traffic` is taken as level.
NuisanceCause nuisance_cause(const Alert& alert, const RecordedTraffic& traffic,
                             const simulator::SeparationMinima& minima, double level_rate_mps);

}  // namespace atc::shadow
