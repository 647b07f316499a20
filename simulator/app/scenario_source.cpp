// Loading or generating scenarios for atc-sim.
#include "scenario_source.hpp"

#include <cstdio>
#include <stdexcept>

#include "atc/simulator/navdata_reader.hpp"
#include "atc/simulator/performance.hpp"
#include "atc/simulator/scenario_file.hpp"

namespace atc::simulator::app {

ScenarioGenerator make_generator(const ScenarioSource& source) {
  if (source.airways_file.empty()) return ScenarioGenerator(source.seed);
  std::optional<Region> region;
  try {
    if (!source.region.empty()) region = parse_region(source.region);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--region: ") + e.what());
  }
  try {
    return ScenarioGenerator(source.seed, read_earth_awy(source.airways_file, region));
  } catch (const NavdataError& e) {
    throw InputError(e.what());
  }
}

std::vector<Scenario> load_scenarios(const ScenarioSource& source,
                                     std::vector<ScenarioFacts>* facts) {
  if (!source.file.empty()) {
    try {
      const PerformanceTable& table = PerformanceTable::builtin();
      return read_scenarios(source.file, [&](std::string_view t) { return table.contains(t); });
    } catch (const ScenarioFileError& e) {
      throw InputError(e.what());
    }
  }
  if (!source.generate) throw InputError("give --scenarios FILE or --generate N --seed S");
  ScenarioGenerator generator = make_generator(source);
  return generate_scenarios(generator, *source.generate, facts);
}

std::vector<Scenario> generate_scenarios(ScenarioGenerator& generator, std::size_t n,
                                         std::vector<ScenarioFacts>* facts) {
  std::vector<Scenario> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    ScenarioFacts f;
    out.push_back(generator.generate(i, &f));
    if (facts != nullptr) facts->push_back(f);
    if (n >= 50 && (i + 1) % 50 == 0)
      std::fprintf(stderr, "atc-sim: %zu / %zu scenarios\n", i + 1, n);
  }
  return out;
}

}  // namespace atc::simulator::app
