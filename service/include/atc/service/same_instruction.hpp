// When two instructions to one aircraft are the same one: shared by the engine's "in force"
// and the scripted controller's "given already".
#pragma once

#include <cmath>

#include "atc/simulator/atc_command.hpp"

namespace atc::service {

/// Changes closer than this (m or m/s) are the same change.
inline constexpr double kSameChange = 1e-3;

/// Whether command `a`, leading to `a_target`, and `b`, leading to `b_target`, are the same
/// instruction: one kind and one change, and, where both give a target (the level in m or the
/// CAS in m/s it leads to; 0: none), targets less than half the change apart. A target half a
/// step or more away is another step of the same size (a second climb of 300 m, given once the
/// first is flown); less is the same target drifting with the aircraft's state between
/// publications.
inline bool same_instruction(const simulator::AtcCommand& a, double a_target,
                             const simulator::AtcCommand& b, double b_target) {
  if (a.kind != b.kind || std::abs(a.change - b.change) >= kSameChange) return false;
  if (a_target == 0.0 || b_target == 0.0) return true;
  return std::abs(a_target - b_target) < 0.5 * std::abs(a.change) + kSameChange;
}

}  // namespace atc::service
