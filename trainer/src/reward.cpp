// Equations 3 to 10: the reward components of one resolution period.
#include "atc/trainer/reward.hpp"

#include <cmath>

namespace atc::trainer {
namespace {

using simulator::CommandKind;

bool is_altitude(CommandKind k) { return k == CommandKind::kClimb || k == CommandKind::kDescend; }
bool is_speed(CommandKind k) { return k == CommandKind::kSpeedUp || k == CommandKind::kSlowDown; }

}  // namespace

double period_points(const RewardParameters& p, const simulator::AtcCommand& command,
                     const std::optional<simulator::AtcCommand>& previous, PeriodOutcome outcome,
                     int minute) {
  double points = 0.0;
  const CommandKind k = outcome == PeriodOutcome::kContinue && !p.every_period_commands
                            ? CommandKind::kNone
                            : command.kind;
  const double change = command.change;
  if (is_altitude(k)) {
    points += p.p_altitude - std::abs(change) / p.h_max_m * p.q_altitude;  // r2
    if (previous && is_altitude(previous->kind)) {                         // r5
      points += p.p_alt_change -
                std::abs((change - previous->change) / (p.h_max_m - p.h_min_m)) * p.q_alt_change;
    }
  } else if (is_speed(k)) {
    points += p.p_speed - std::abs(change) / p.v_max_mps * p.q_speed;  // r3
    if (previous && is_speed(previous->kind)) {                        // r6
      points +=
          p.p_spd_change -
          std::abs((change - previous->change) / (p.v_max_mps - p.v_min_mps)) * p.q_spd_change;
    }
  } else if (k == CommandKind::kOffsetLeft || k == CommandKind::kOffsetRight) {
    points += p.p_offset;  // r4
  } else if (k == CommandKind::kDirectTo) {
    points += p.q_direct;  // r4
  }
  if (outcome == PeriodOutcome::kSuccess) points += p.p_time - p.q_time * minute;  // r1
  if (outcome == PeriodOutcome::kFailure) points += p.p_fail;                      // r7
  return points;
}

}  // namespace atc::trainer
