// The reward of the decision process: equations 3 to 10 of the paper with Table 4's parameters.
#pragma once

#include <optional>

#include "atc/simulator/atc_command.hpp"
#include "atc/simulator/units.hpp"

namespace atc::trainer {

/// Table 4 (PAPER_NOTES, Reward). Changes H in m, speeds V in m/s of CAS.
struct RewardParameters {
  double p_time = 120.0, q_time = 20.0;         ///< r1 on success at minute i: p - q i
  double p_altitude = 50.0, q_altitude = 50.0;  ///< r2: p - |H| / H_max q
  double h_max_m = 1500.0, h_min_m = 300.0;
  double p_speed = 50.0, q_speed = 60.0;  ///< r3: p - |V| / V_max q
  double v_max_mps = simulator::kt_to_mps(30.0), v_min_mps = simulator::kt_to_mps(10.0);
  double p_offset = 25.0;                          ///< r4, lateral offset
  double q_direct = 15.0;                          ///< r4, direct to the next waypoint
  double p_alt_change = 0.0, q_alt_change = 10.0;  ///< r5: p - |(H - H_prev) / (H_max - H_min)| q
  double p_spd_change = 0.0, q_spd_change = 10.0;  ///< r6: p - |(V - V_prev) / (V_max - V_min)| q
  double p_fail = -100.0;                          ///< r7 on failure
  double scale = 100.0;                            ///< R = (sum of components) / scale
  /// Which commands earn r2..r6: those of every period (PAPER_NOTES read literally), or only the
  /// command of the period that ends the episode. Read literally, a command that resolves
  /// nothing still earns its points (+30 for 10 kt) while waiting a minute costs only q_time
  /// (20): giving useless commands for four minutes and resolving in the fifth then pays more
  /// than resolving at once (trainer/README.md, measured).
  bool every_period_commands = false;
};

/// How a period ended.
enum class PeriodOutcome { kContinue, kSuccess, kFailure };

/// The points (before dividing by `scale`) of one period in which `command` was given (kNone
/// for no command), `previous` being the command given before it in the episode (if any; r5
/// and r6 compare with it when both are of the same kind), ending with `outcome` at `minute`
/// (1..5). Pure.
/// With p.every_period_commands false a period that does not end the episode earns no command
/// points.
double period_points(const RewardParameters& p, const simulator::AtcCommand& command,
                     const std::optional<simulator::AtcCommand>& previous, PeriodOutcome outcome,
                     int minute);

}  // namespace atc::trainer
