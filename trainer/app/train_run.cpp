// atc-train's run (train_run.hpp).
#include "train_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"
#include "atc/git_revision.hpp"
#include "atc/policy/model_file.hpp"
#include "atc/trainer/dqn_learner.hpp"
#include "atc/trainer/scenario_pool.hpp"
#include "atc/trainer/start_labels.hpp"
#include "atc/trainer/training_config.hpp"
#include "training_outputs.hpp"

namespace atc::trainer::app {
namespace {

using Clock = std::chrono::steady_clock;

/// The paper's training pool: 17,865 samples less the 1,000 held out.
constexpr std::size_t kPaperPool = 16865;

std::string format_duration(double s) {
  char text[32];
  if (s >= 3600.0)
    std::snprintf(text, sizeof text, "%.0f h %02.0f min", s / 3600.0, std::fmod(s, 3600.0) / 60.0);
  else if (s >= 60.0)
    std::snprintf(text, sizeof text, "%.0f min %02.0f s", std::floor(s / 60.0), std::fmod(s, 60.0));
  else
    std::snprintf(text, sizeof text, "%.0f s", s);
  return text;
}

}  // namespace

ScenarioPool training_pool(const TrainOptions& o) {
  return o.scenarios.empty() ? generate_pool(o.generate.value_or(kPaperPool), o.seed)
                             : read_pool(o.scenarios);
}

int run_training(const TrainOptions& o) {
  TrainingConfig config = o.config.empty() ? reference_config() : read_training_config(o.config);
  if (o.steps) config.learner.steps = *o.steps;
  if (!o.checkpoints.empty()) config.learner.checkpoints = o.checkpoints;
  std::error_code ec;
  std::filesystem::create_directories(o.out + "/checkpoints", ec);
  if (ec) {
    throw atc::common::InputError("--out " + o.out +
                                  ": cannot create the directory: " + ec.message());
  }

  const ScenarioPool pool = training_pool(o);

  DqnLearner learner(config, o.seed);
  nlohmann::json warm_start = nullptr;
  if (!o.warm_start.empty()) {
    const atc::policy::Policy start = atc::policy::Policy::load(o.warm_start);
    if (start.actions().name() != action_table_of(config).name())
      throw atc::common::InputError("--warm-start " + o.warm_start + ": action table " +
                                    start.actions().name() + ", the configuration's is " +
                                    action_table_of(config).name());
    try {
      learner.start_from(start.network());
    } catch (const std::invalid_argument& e) {
      throw atc::common::InputError("--warm-start " + o.warm_start + ": " + e.what());
    }
    warm_start = {{"model", o.warm_start},
                  {"model_id", atc::policy::model_id_of_file(o.warm_start)}};
  }
  nlohmann::json label_targets = nullptr;
  if (!o.label_targets.empty()) {
    learner.use_start_labels(read_start_labels(o.label_targets, pool, config));
    label_targets = {{"start_labels", o.label_targets}};
  }
  nlohmann::json training{{"config", to_json(config)},
                          {"config_hash", config_hash(config)},
                          {"seeds", learner.seeds().to_json()},
                          {"steps", config.learner.steps},
                          {"git_revision", ATC_GIT_REVISION},
                          {"program", std::string("atc-train ") + ATC_VERSION},
                          {"pool", describe(pool)},
                          {"warm_start", warm_start},
                          {"label_targets", label_targets}};
  {
    // The resolved configuration, seeds and revision, written before training starts.
    std::ofstream run(o.out + "/run.json");
    run << training.dump(2) << '\n';
    if (!run) throw std::runtime_error(o.out + "/run.json: cannot write");
  }
  atc::common::log_info("{} scenarios ({}), {} steps, configuration {}", pool.scenarios.size(),
                        pool.source, config.learner.steps, config_hash(config).substr(0, 12));

  TrainingLog log(o.out + "/train.csv");
  const auto start = Clock::now();
  auto last_report = start;
  std::size_t next_checkpoint = 0;
  const auto& checkpoints = config.learner.checkpoints;
  DqnLearner::Callbacks callbacks;
  callbacks.on_episode = [&](const EpisodeRecord& e) { log.add(e); };
  callbacks.on_step = [&](long step, const DqnLearner& l) {
    while (next_checkpoint < checkpoints.size() && checkpoints[next_checkpoint] < step)
      ++next_checkpoint;
    if (next_checkpoint < checkpoints.size() && checkpoints[next_checkpoint] == step) {
      nlohmann::json at = training;
      at["steps"] = step;
      l.policy(at).save(o.out + "/checkpoints/model-" + std::to_string(step) + ".bin");
    }
    const auto now = Clock::now();
    if (now - last_report < std::chrono::seconds(5) && step != config.learner.steps) return;
    last_report = now;
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const double rate = static_cast<double>(step) / elapsed;
    atc::common::log_info(
        "step {}/{}, {:.0f} steps/s, epsilon {:.3f}, last 100 episodes: mean reward {:.3f}, "
        "success {:.1f} %, ETA {}",
        step, config.learner.steps, rate, l.epsilon_at(step), l.recent_mean_reward(),
        100.0 * l.recent_success_rate(),
        format_duration(static_cast<double>(config.learner.steps - step) / rate));
  };
  learner.train(pool.scenarios, callbacks);
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  learner.policy(training).save(o.out + "/model.bin");
  atc::common::log_info("{} steps in {} ({:.0f} steps/s); model {}/model.bin ({})",
                        config.learner.steps, format_duration(elapsed),
                        static_cast<double>(config.learner.steps) / elapsed, o.out,
                        atc::policy::model_id_of_file(o.out + "/model.bin"));
  write_curves(log.episodes(), o.out, !o.no_plots);
  return 0;
}

}  // namespace atc::trainer::app
