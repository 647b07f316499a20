// The decision process's settings (PAPER_NOTES, Decision process): periods, window, band, reward.
#pragma once

#include "atc/simulator/atc_command.hpp"
#include "atc/trainer/reward.hpp"

namespace atc::trainer {

/// One episode: at most `max_periods` periods of `period_s`, success judged over the window to
/// the scenario's first predicted loss + `window_after_los_s`; commands within `band`.
struct EnvironmentSettings {
  double period_s = 60.0;
  int max_periods = 5;
  double window_after_los_s = 300.0;
  simulator::LevelBand band;
  RewardParameters reward;
};

}  // namespace atc::trainer
