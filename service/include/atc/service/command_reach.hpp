// How far an instruction may take an aircraft from its prediction at any instant: what a check
// of advice must look beyond the minima for.
#pragma once

#include <algorithm>
#include <cmath>

#include "atc/simulator/atc_command.hpp"

namespace atc::service {

/// How far a searched command may take an aircraft from its prediction: the aircraft within it
/// of the pair's and partners' predictions are those a search checks its what-ifs against (a
/// 6 NM offset, a direct-to cutting a corner; the largest level change, 1500 m). The result is
/// checked again with the spatial index's neighbours before it is published.
inline constexpr double kSearchReachH_m = 50e3;
inline constexpr double kSearchReachV_m = 1600.0;
/// Metres along the track per metre of level change: at one CAS the true airspeed changes about
/// 1.8 % per 300 m at FL300 (ISA), 4.4 m/s of 240, 2.8 km over a window of 630 s; a third more
/// for the acceleration and the descent's schedule.
inline constexpr double kLevelChangeReachH = 12.0;

/// A reach, horizontally and vertically (m).
struct Reach {
  double h_m = 0.0, v_m = 0.0;
  void grow(const Reach& r) {
    h_m = std::max(h_m, r.h_m);
    v_m = std::max(v_m, r.v_m);
  }
};

/// An instruction's reach: a level change by its change vertically, and kLevelChangeReachH times
/// that along its track; no command none at all; any other a searched command's.
inline Reach reach_of(const simulator::AtcCommand& command) {
  switch (command.kind) {
    case simulator::CommandKind::kNone:
      return {};
    case simulator::CommandKind::kClimb:
    case simulator::CommandKind::kDescend:
      return {kLevelChangeReachH * std::abs(command.change), std::abs(command.change)};
    default:
      return {kSearchReachH_m, kSearchReachV_m};
  }
}

}  // namespace atc::service
