// atc-train --start-labels: the network learnt at the scenarios' starts from their labels.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"
#include "atc/git_revision.hpp"
#include "atc/policy/model_file.hpp"
#include "atc/trainer/start_label_learner.hpp"
#include "train_run.hpp"

namespace atc::trainer::app {

int run_supervised(const TrainOptions& o) {
  const TrainingConfig config =
      o.config.empty() ? reference_config() : read_training_config(o.config);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec)
    throw atc::common::InputError("--out " + o.out +
                                  ": cannot create the directory: " + ec.message());
  const ScenarioPool pool = training_pool(o);
  const StartLabels labels = read_start_labels(o.start_labels, pool, config);
  const StartLabelSettings settings{o.epochs, o.open_target};
  nlohmann::json training{{"config", to_json(config)},
                          {"config_hash", config_hash(config)},
                          {"seed", o.seed},
                          {"supervised",
                           {{"start_labels", o.start_labels},
                            {"epochs", settings.epochs},
                            {"open_target", settings.open_target}}},
                          {"git_revision", ATC_GIT_REVISION},
                          {"program", std::string("atc-train ") + ATC_VERSION},
                          {"pool", describe(pool)}};
  {
    std::ofstream run(o.out + "/run.json");
    run << training.dump(2) << '\n';
    if (!run) throw std::runtime_error(o.out + "/run.json: cannot write");
  }
  const std::vector<StartSample> samples = start_samples(pool.scenarios, labels, config, settings);
  atc::common::log_info("{} starts encoded ({}); {} epochs, batch {}, learning rate {}",
                        samples.size(), pool.source, settings.epochs, config.learner.batch_size,
                        config.learner.learning_rate);
  std::ofstream csv(o.out + "/epochs.csv");
  csv << "epoch,loss,start_success\n";
  StartLabelLearner learner(config, o.seed);
  learner.train(samples, settings, [&](const StartEpoch& e) {
    csv << e.epoch << ',' << e.loss << ',' << e.start_success << '\n';
    atc::common::log_info("epoch {}/{}: loss {:.4f}, the best feasible action resolves {:.2f} %",
                          e.epoch, settings.epochs, e.loss, 100.0 * e.start_success);
  });
  if (!csv.flush()) throw std::runtime_error(o.out + "/epochs.csv: cannot write");
  learner.policy(training).save(o.out + "/model.bin");
  atc::common::log_info("model {}/model.bin ({})", o.out,
                        atc::policy::model_id_of_file(o.out + "/model.bin"));
  return 0;
}

}  // namespace atc::trainer::app
