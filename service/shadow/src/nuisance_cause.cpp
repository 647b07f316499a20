// The cause of a nuisance alert, from the pair's last samples at detection and their turns.
#include "atc/shadow/nuisance_cause.hpp"

#include <cmath>

namespace atc::shadow {

std::string_view to_string(NuisanceCause cause) noexcept {
  switch (cause) {
    case NuisanceCause::kVerticalRate:
      return "vertical_rate";
    case NuisanceCause::kTurn:
      return "turn";
    case NuisanceCause::kAdjacentLevels:
      return "adjacent_levels";
    case NuisanceCause::kStraightLine:
      return "straight_line";
  }
  return "straight_line";
}

NuisanceCause nuisance_cause(const Alert& alert, const RecordedTraffic& traffic,
                             const simulator::SeparationMinima& minima, double level_rate_mps) {
  const simulator::StateVector* at[2] = {nullptr, nullptr};
  const std::optional<std::size_t> index[2] = {track_index(traffic, alert.track_a),
                                               track_index(traffic, alert.track_b)};
  for (int m = 0; m < 2; ++m)
    if (index[m]) at[m] = last_at_or_before(traffic.states[*index[m]], alert.detected_s);
  for (const simulator::StateVector* s : at)
    if (s != nullptr && std::abs(s->vs_mps) > level_rate_mps) return NuisanceCause::kVerticalRate;
  const double window_end_s = alert.last_los_end_s + kHitAfterS;
  for (const std::optional<std::size_t>& i : index)
    if (i)
      for (const Manoeuvre& m : traffic.manoeuvres[*i])
        if (m.kind == ManoeuvreKind::kTurn && m.seen_s >= alert.detected_s &&
            m.begin_s <= window_end_s)
          return NuisanceCause::kTurn;
  if (at[0] != nullptr && at[1] != nullptr &&
      std::abs(at[0]->alt_m - at[1]->alt_m) >= 0.5 * minima.vertical_m)
    return NuisanceCause::kAdjacentLevels;
  return NuisanceCause::kStraightLine;
}

}  // namespace atc::shadow
