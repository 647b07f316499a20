// What atc-train writes beside the model: the per-episode log, the averaged curves and their plots.
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "atc/trainer/dqn_learner.hpp"

namespace atc::trainer::app {

/// DIR/train.csv, one line per episode, flushed as it goes:
///   step,reward,max_q,success,loss,epsilon,periods,scenario
/// (loss empty before learning starts).
class TrainingLog {
 public:
  explicit TrainingLog(const std::string& path);
  void add(const EpisodeRecord& e);
  const std::vector<EpisodeRecord>& episodes() const { return episodes_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::vector<EpisodeRecord> episodes_;
};

/// DIR/curves.csv: step and the averages over the last `window` episodes of reward, max Q and
/// success, one line per episode; DIR/curves.gp the gnuplot script that draws DIR/reward.png and
/// DIR/max_q.png from it (the paper's figures 5 and 6). With `plot`, runs gnuplot; returns false
/// (with a line on stderr) if gnuplot is not there or fails, the CSV and script being written
/// regardless.
bool write_curves(const std::vector<EpisodeRecord>& episodes, const std::string& dir, bool plot,
                  std::size_t window = 100);

}  // namespace atc::trainer::app
