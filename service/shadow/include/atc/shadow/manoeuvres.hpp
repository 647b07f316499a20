// The manoeuvres seen in a track (docs/ICD.md "Shadow report"): a level change of more than
// 150 m from a level, a heading change of more than 10 degrees, a ground-speed change of more
// than 15 kt, each from a steady value, timed at the moment the aircraft left it.
#pragma once

#include <string_view>
#include <vector>

#include "atc/simulator/state_detection.hpp"

namespace atc::shadow {

enum class ManoeuvreKind { kLevelChange, kTurn, kSpeedChange };

/// "level_change", "turn", "speed_change".
std::string_view to_string(ManoeuvreKind kind) noexcept;

struct Manoeuvre {
  ManoeuvreKind kind = ManoeuvreKind::kLevelChange;
  double begin_s = 0.0;  ///< the last sample still at the steady value before the change
  double seen_s = 0.0;   ///< the first sample past the threshold
  double change = 0.0;   ///< signed, at seen_s: m (up +), degrees (right +), m/s (faster +)
};

/// What counts as a manoeuvre.
struct ManoeuvreRules {
  double level_change_m = 150.0;    ///< from a level
  double turn_deg = 10.0;           ///< from a steady track
  double speed_change_mps = 7.716;  ///< 15 kt, from a steady ground speed
  double steady_for_s = 60.0;       ///< a value held this long is steady
  double level_band_m = 15.0;       ///< held within this of the first: a level (about 50 ft)
  double track_band_deg = 2.0;      ///< a steady track
  double speed_band_mps = 1.029;    ///< a steady ground speed (2 kt)
};

/// The manoeuvres of one track's samples (in data time order), in the order seen. After each,
/// the value must be steady again before the next of its kind.
std::vector<Manoeuvre> manoeuvres_of(const std::vector<simulator::StateVector>& samples,
                                     const ManoeuvreRules& rules = {});

}  // namespace atc::shadow
