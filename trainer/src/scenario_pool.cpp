// Scenario pools: generated or read, with a digest of what they hold.
#include "atc/trainer/scenario_pool.hpp"

#include <algorithm>
#include <atomic>
#include <thread>

#include "atc/common/log.hpp"
#include "atc/policy/checksums.hpp"
#include "atc/simulator/performance.hpp"
#include "atc/simulator/scenario_file.hpp"
#include "atc/simulator/scenario_generator.hpp"

namespace atc::trainer {

ScenarioPool generate_pool(std::size_t n, std::uint64_t seed, bool plausible) {
  ScenarioPool pool;
  pool.source = "generate";
  pool.seed = seed;
  pool.plausible = plausible;
  const simulator::ScenarioGeneratorConfig config =
      plausible ? simulator::plausible({}) : simulator::ScenarioGeneratorConfig{};
  pool.scenarios.resize(n);
  // Scenario i depends only on (seed, i): threads that each take every k-th index with their own
  // generator give the same pool as one thread, in the same order.
  const std::size_t threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1,
                                                      std::max<std::size_t>(n / 64, 1));
  std::atomic<std::size_t> done{0};
  const auto work = [&](std::size_t first) {
    simulator::ScenarioGenerator generator(seed, config);
    for (std::size_t i = first; i < n; i += threads) {
      pool.scenarios[i] = generator.generate(i);
      const std::size_t count = ++done;
      if (n >= 500 && count % 500 == 0) common::log_info("{} / {} scenarios generated", count, n);
    }
  };
  std::vector<std::thread> workers;
  for (std::size_t t = 1; t < threads; ++t) workers.emplace_back(work, t);
  work(0);
  for (std::thread& w : workers) w.join();
  pool.digest = pool_digest(pool.scenarios);
  return pool;
}

ScenarioPool read_pool(const std::string& path) {
  ScenarioPool pool;
  pool.source = "file";
  pool.file = path;
  try {
    const simulator::PerformanceTable& table = simulator::PerformanceTable::builtin();
    pool.scenarios =
        simulator::read_scenarios(path, [&](std::string_view t) { return table.contains(t); });
  } catch (const simulator::ScenarioFileError& e) {
    throw ScenarioPoolError(e.what());
  }
  if (pool.scenarios.empty()) throw ScenarioPoolError(path + ": holds no scenario");
  pool.digest = pool_digest(pool.scenarios);
  return pool;
}

std::string pool_digest(const std::vector<simulator::Scenario>& scenarios) {
  std::string text;
  for (const simulator::Scenario& s : scenarios) {
    text += s.id;
    text += '\n';
    text += simulator::to_json_line(s);
    text += '\n';
  }
  return policy::to_hex(
      policy::sha256({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}));
}

nlohmann::json describe(const ScenarioPool& pool) {
  nlohmann::json j{
      {"source", pool.source}, {"count", pool.scenarios.size()}, {"digest", pool.digest}};
  if (pool.seed) j["seed"] = *pool.seed;
  if (pool.plausible) j["plausible"] = true;
  if (pool.source == "file") {
    j["file"] = pool.file;
    nlohmann::json ids = nlohmann::json::array();
    for (const simulator::Scenario& s : pool.scenarios) ids.push_back(s.id);
    j["ids"] = std::move(ids);
  }
  return j;
}

std::vector<std::string> overlap(const nlohmann::json& pool_description,
                                 const std::vector<simulator::Scenario>& candidates) {
  std::set<std::string> held;
  const std::string source = pool_description.value("source", "");
  if (source == "generate") {
    const auto seed = pool_description.at("seed").get<std::uint64_t>();
    const auto count = pool_description.at("count").get<std::size_t>();
    const std::string prefix = "g" + std::to_string(seed) + "_";
    for (const simulator::Scenario& s : candidates) {
      if (s.id.rfind(prefix, 0) != 0) continue;
      const std::string index = s.id.substr(prefix.size());
      if (!index.empty() && index.find_first_not_of("0123456789") == std::string::npos &&
          std::stoull(index) < count)
        held.insert(s.id);
    }
  } else {
    std::set<std::string> ids;
    for (const auto& id : pool_description.value("ids", nlohmann::json::array()))
      ids.insert(id.get<std::string>());
    for (const simulator::Scenario& s : candidates)
      if (ids.contains(s.id)) held.insert(s.id);
  }
  return {held.begin(), held.end()};
}

}  // namespace atc::trainer
