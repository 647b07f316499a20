// Start-state labels: every action flown for period 0 from each scenario's start, and their file.
#include "atc/trainer/start_labels.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

namespace atc::trainer {
namespace {

constexpr int kFormat = 1;

StartOutcome outcome_of(const StepResult& r) {
  switch (r.outcome) {
    case PeriodOutcome::kSuccess:
      return StartOutcome::kResolves;
    case PeriodOutcome::kFailure:
      return StartOutcome::kLoss;
    case PeriodOutcome::kContinue:
      return StartOutcome::kOpen;
  }
  return StartOutcome::kOpen;
}

bool is_outcome_letter(char c) {
  return c == static_cast<char>(StartOutcome::kMasked) ||
         c == static_cast<char>(StartOutcome::kResolves) ||
         c == static_cast<char>(StartOutcome::kLoss) || c == static_cast<char>(StartOutcome::kOpen);
}

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& problem) {
  throw StartLabelsError(common::InputLocation{path, line, ""}, problem);
}

StartLabel parse_label(const nlohmann::json& j, std::size_t actions, const std::string& path,
                       std::size_t line) {
  StartLabel label;
  if (!j.is_object() || !j.contains("id") || !j["id"].is_string() || !j.contains("outcomes") ||
      !j["outcomes"].is_string() || !j.contains("rewards") || !j["rewards"].is_array())
    fail(path, line, R"(not a label: expected {"id", "outcomes", "rewards"})");
  label.scenario_id = j["id"].get<std::string>();
  const auto letters = j["outcomes"].get<std::string>();
  if (letters.size() != actions || j["rewards"].size() != actions)
    fail(path, line,
         "scenario " + label.scenario_id + ": " + std::to_string(letters.size()) +
             " outcomes and " + std::to_string(j["rewards"].size()) + " rewards, expected " +
             std::to_string(actions) + " of each");
  for (const char c : letters) {
    if (!is_outcome_letter(c))
      fail(path, line,
           "scenario " + label.scenario_id + ": outcome '" + std::string(1, c) +
               "' is none of r, l, o, -");
    label.outcomes.push_back(static_cast<StartOutcome>(c));
  }
  for (const nlohmann::json& r : j["rewards"]) {
    if (!r.is_number())
      fail(path, line, "scenario " + label.scenario_id + ": a reward is no number");
    label.rewards.push_back(r.get<double>());
  }
  return label;
}

}  // namespace

std::size_t StartLabel::resolving() const {
  return static_cast<std::size_t>(
      std::count(outcomes.begin(), outcomes.end(), StartOutcome::kResolves));
}

nlohmann::json summarize(const StartLabels& labels) {
  std::size_t resolvable = 0, resolving = 0;
  std::map<std::string, std::size_t> outcomes{{"r", 0}, {"l", 0}, {"o", 0}, {"-", 0}};
  for (const StartLabel& l : labels.labels) {
    if (l.resolving() > 0) ++resolvable;
    resolving += l.resolving();
    for (const StartOutcome o : l.outcomes) ++outcomes[std::string(1, static_cast<char>(o))];
  }
  const std::size_t n = labels.labels.size();
  const double per = n == 0 ? 0.0 : 1.0 / static_cast<double>(n);
  return {{"scenarios", n},
          {"resolvable", resolvable},
          {"resolvable_share", static_cast<double>(resolvable) * per},
          {"resolving_per_scenario", static_cast<double>(resolving) * per},
          {"outcomes", outcomes}};
}

nlohmann::json labelling_environment(const TrainingConfig& config) {
  const nlohmann::json all = to_json(config);
  return {{"environment", all.at("environment")}, {"reward", all.at("reward")}};
}

StartLabel label_start(ConflictEnvironment& env, const simulator::Scenario& scenario) {
  env.reset(scenario);
  const std::shared_ptr<const ConflictEnvironment::Snapshot> start = env.snapshot();
  StartLabel label;
  label.scenario_id = scenario.id;
  const std::vector<bool> mask = env.mask();
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) {
      label.outcomes.push_back(StartOutcome::kMasked);
      label.rewards.push_back(0.0);
      continue;
    }
    const StepResult r = env.step(i);
    label.outcomes.push_back(outcome_of(r));
    label.rewards.push_back(r.reward);
    env.restore(*start);
  }
  return label;
}

StartLabels label_start_states(const ScenarioPool& pool, const TrainingConfig& config,
                               unsigned threads, const LabelProgress& progress) {
  const std::size_t n = pool.scenarios.size();
  const policy::ActionTable table = action_table_of(config);
  StartLabels out;
  out.pool = describe(pool);
  out.environment = labelling_environment(config);
  out.actions = table.size();
  out.labels.resize(n);
  const unsigned cores = std::max(1U, std::thread::hardware_concurrency());
  const std::size_t workers =
      std::clamp<std::size_t>(threads == 0 ? cores : threads, 1, std::max<std::size_t>(n, 1));
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex report;
  std::exception_ptr failure;
  const auto work = [&] {
    try {
      ConflictEnvironment env(table, config.environment);
      for (std::size_t i = next++; i < n; i = next++) {
        out.labels[i] = label_start(env, pool.scenarios[i]);
        const std::size_t count = ++done;
        if (progress) {
          const std::lock_guard lock(report);
          progress(count, n);
        }
      }
    } catch (...) {
      const std::lock_guard lock(report);
      if (!failure) failure = std::current_exception();
      next = n;
    }
  };
  std::vector<std::thread> pool_threads;
  for (std::size_t t = 1; t < workers; ++t) pool_threads.emplace_back(work);
  work();
  for (std::thread& t : pool_threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return out;
}

void write_start_labels(const std::string& path, const StartLabels& labels) {
  std::ofstream file(path, std::ios::trunc);
  if (!file) throw StartLabelsError(path + ": cannot be written");
  file << nlohmann::json{{"start_labels", kFormat},
                         {"pool", labels.pool},
                         {"environment", labels.environment},
                         {"actions", labels.actions}}
              .dump()
       << '\n';
  for (const StartLabel& l : labels.labels) {
    std::string letters;
    for (const StartOutcome o : l.outcomes) letters.push_back(static_cast<char>(o));
    file << nlohmann::json{{"id", l.scenario_id}, {"outcomes", letters}, {"rewards", l.rewards}}
                .dump()
         << '\n';
  }
  file.flush();
  if (!file) throw StartLabelsError(path + ": cannot be written");
}

StartLabels read_start_labels(const std::string& path, const ScenarioPool& pool,
                              const TrainingConfig& config) {
  std::ifstream file(path);
  if (!file) throw StartLabelsError(path + ": cannot be read");
  std::string text;
  if (!std::getline(file, text)) fail(path, 1, "empty: not a labels file");
  const nlohmann::json header = nlohmann::json::parse(text, nullptr, false);
  if (header.is_discarded() || !header.is_object() || header.value("start_labels", 0) != kFormat ||
      !header.contains("pool") || !header.contains("environment") || !header.contains("actions") ||
      !header["actions"].is_number_unsigned())
    fail(path, 1, "not a start-labels file (version " + std::to_string(kFormat) + ")");
  StartLabels labels;
  labels.pool = header["pool"];
  labels.environment = header["environment"];
  labels.actions = header["actions"].get<std::size_t>();
  const std::string digest = labels.pool.value("digest", "");
  if (digest != pool.digest)
    fail(path, 1,
         "labels of the pool with digest " + digest + ", not of this pool (" + pool.digest +
             "): label it again");
  if (labels.environment != labelling_environment(config))
    fail(path, 1,
         "labelled under another decision process: " + labels.environment.dump() + ", not " +
             labelling_environment(config).dump());
  if (labels.actions != action_table_of(config).size())
    fail(path, 1,
         "labels of " + std::to_string(labels.actions) + " actions, the table has " +
             std::to_string(action_table_of(config).size()));
  std::size_t line = 1;
  while (std::getline(file, text)) {
    ++line;
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded()) fail(path, line, "not JSON");
    StartLabel label = parse_label(j, labels.actions, path, line);
    const std::size_t index = labels.labels.size();
    if (index >= pool.scenarios.size() || label.scenario_id != pool.scenarios[index].id)
      fail(path, line,
           "scenario " + label.scenario_id + " where the pool has " +
               (index < pool.scenarios.size() ? pool.scenarios[index].id : "no more scenarios"));
    labels.labels.push_back(std::move(label));
  }
  if (labels.labels.size() != pool.scenarios.size())
    fail(path, line,
         std::to_string(labels.labels.size()) + " labels for a pool of " +
             std::to_string(pool.scenarios.size()) + " scenarios");
  return labels;
}

}  // namespace atc::trainer
