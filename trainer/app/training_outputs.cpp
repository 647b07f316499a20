// The training log, the averaged curves and their gnuplot plots.
#include "training_outputs.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "atc/common/log.hpp"

namespace atc::trainer::app {

TrainingLog::TrainingLog(const std::string& path) : path_(path), out_(path) {
  if (!out_) throw std::runtime_error(path + ": cannot write the training log");
  out_ << "step,reward,max_q,success,loss,epsilon,periods,scenario\n";
}

void TrainingLog::add(const EpisodeRecord& e) {
  episodes_.push_back(e);
  char line[256];
  std::snprintf(line, sizeof line, "%ld,%.6f,%.6f,%d,", e.step, e.reward, e.max_q,
                e.success ? 1 : 0);
  out_ << line;
  if (e.loss) {
    std::snprintf(line, sizeof line, "%.6g", *e.loss);
    out_ << line;
  }
  std::snprintf(line, sizeof line, ",%.4f,%d,", e.epsilon, e.periods);
  out_ << line << e.scenario << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ": cannot write the training log");
}

bool write_curves(const std::vector<EpisodeRecord>& episodes, const std::string& dir, bool plot,
                  std::size_t window) {
  const std::string csv = dir + "/curves.csv", script = dir + "/curves.gp";
  {
    std::ofstream out(csv);
    out << "step,avg_reward,avg_max_q,success_rate\n";
    double reward = 0.0, q = 0.0, success = 0.0;
    for (std::size_t i = 0; i < episodes.size(); ++i) {
      reward += episodes[i].reward;
      q += episodes[i].max_q;
      success += episodes[i].success ? 1.0 : 0.0;
      if (i >= window) {
        reward -= episodes[i - window].reward;
        q -= episodes[i - window].max_q;
        success -= episodes[i - window].success ? 1.0 : 0.0;
      }
      const auto n = static_cast<double>(std::min(i + 1, window));
      char line[160];
      std::snprintf(line, sizeof line, "%ld,%.6f,%.6f,%.4f\n", episodes[i].step, reward / n, q / n,
                    success / n);
      out << line;
    }
    if (!out) throw std::runtime_error(csv + ": cannot write the curves");
  }
  {
    std::ofstream out(script);
    out << "# Training curves (the paper's figures 5 and 6): gnuplot " << script << "\n"
        << "set datafile separator ','\nset terminal pngcairo size 900,540\nset grid\n"
        << "set key bottom right\nset xlabel 'training steps'\n"
        << "set output '" << dir << "/reward.png'\n"
        << "set ylabel 'average reward (last " << window << " episodes)'\n"
        << "plot '" << csv << "' using 1:2 with lines title 'average reward'\n"
        << "set output '" << dir << "/max_q.png'\n"
        << "set ylabel 'average max Q (last " << window << " episodes)'\n"
        << "plot '" << csv << "' using 1:3 with lines title 'average max Q'\n";
    if (!out) throw std::runtime_error(script + ": cannot write the plot script");
  }
  if (!plot) return true;
  const std::string command = "gnuplot '" + script + "' 2>&1";
  if (std::system(command.c_str()) != 0) {
    atc::common::log_warn("gnuplot failed or is missing: no PNG plots ({})", script);
    return false;
  }
  return true;
}

}  // namespace atc::trainer::app
