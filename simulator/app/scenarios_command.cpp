// atc-sim scenarios: generate conflict scenarios, write them, and report their statistics.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"
#include "atc/simulator/navdata_reader.hpp"
#include "atc/simulator/scenario_file.hpp"
#include "scenario_source.hpp"
#include "sim_commands.hpp"

namespace atc::simulator::app {

int run_scenarios(const ScenariosOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::optional<std::size_t> n = scenario_count(options.source);
  if (!n) throw common::UsageError("scenarios: --generate N (or --mix) is required");
  ScenarioGenerator generator = make_generator(options.source);
  std::vector<ScenarioFacts> facts;
  const std::vector<Scenario> scenarios =
      generate_scenarios(generator, *n, &facts, mix_categories(options.source.generator.mix));
  if (!options.out.empty()) {
    write_scenarios(options.out, scenarios);
  } else if (!options.json) {
    for (const Scenario& s : scenarios) std::cout << to_json_line(s) << '\n';
  }
  if (!options.stats) return 0;

  nlohmann::json j;
  j["count"] = scenarios.size();
  std::size_t amin = SIZE_MAX, amax = 0, same = 0, reciprocal = 0, crossing = 0, changes = 0,
              blocked = 0, both_levels = 0;
  double tmin = 1e300, tmax = -1e300;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const Scenario& s = scenarios[i];
    amin = std::min(amin, s.aircraft.size());
    amax = std::max(amax, s.aircraft.size());
    tmin = std::min(tmin, s.conflict->t_los_s);
    tmax = std::max(tmax, s.conflict->t_los_s);
    switch (s.conflict->category) {
      case Category::kSame:
        ++same;
        break;
      case Category::kReciprocal:
        ++reciprocal;
        break;
      case Category::kCrossing:
        ++crossing;
        break;
    }
    if (facts[i].level_change) ++changes;
    if (facts[i].blocked) ++blocked;
    if (facts[i].both_levels_blocked) ++both_levels;
  }
  const double count = static_cast<double>(std::max<std::size_t>(1, scenarios.size()));
  j["aircraft_min"] = amin;
  j["aircraft_max"] = amax;
  j["t_los_s_min"] = tmin;
  j["t_los_s_max"] = tmax;
  j["categories"] = {{"same", same}, {"reciprocal", reciprocal}, {"crossing", crossing}};
  j["level_change_share"] = static_cast<double>(changes) / count;
  j["blocked_share"] = static_cast<double>(blocked) / count;
  j["both_levels_blocked_share"] = static_cast<double>(both_levels) / count;
  const NetworkStats net = generator.network().stats();
  j["leg_km_median"] = net.leg_km_median;
  j["crossing_deg_median"] = net.crossing_deg_median;
  if (const std::optional<NetworkStats> real = real_china_stats(options.shared_dir)) {
    j["real_china_leg_km_median"] = real->leg_km_median;
    j["real_china_crossing_deg_median"] = real->crossing_deg_median;
  } else {
    j["real_china_leg_km_median"] = nullptr;
    j["real_china_crossing_deg_median"] = nullptr;
    common::log_warn("{}/realdata/airways_traffic/earth_awy.dat not found: no real-airway figures",
                     options.shared_dir);
  }
  j["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.json) {
    std::cout << j.dump() << std::endl;
  } else {
    std::cerr << j.dump(2) << std::endl;
  }
  return 0;
}

}  // namespace atc::simulator::app
