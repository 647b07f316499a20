// Loading or generating scenarios for atc-sim.
#include "scenario_source.hpp"

#include <array>
#include <charconv>
#include <stdexcept>
#include <string_view>

#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"
#include "atc/simulator/navdata_reader.hpp"
#include "atc/simulator/performance.hpp"
#include "atc/simulator/scenario_file.hpp"

namespace atc::simulator::app {
namespace {

constexpr int kAircraftLimit = 60;

/// A whole decimal number of at most 9 digits (no sign, no spaces).
std::optional<std::size_t> parse_count(std::string_view s) {
  if (s.empty() || s.size() > 9) return std::nullopt;
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return value;
}

double share(const std::optional<double>& value, double fallback, const char* option) {
  if (!value) return fallback;
  if (!(*value >= 0.0 && *value <= 1.0))  // also rejects NaN
    throw common::UsageError(std::string(option) + ": a share in 0..1 is required, got " +
                             std::to_string(*value));
  return *value;
}

}  // namespace

ScenarioGeneratorConfig generator_config(const GeneratorOptions& options) {
  ScenarioGeneratorConfig config;
  if (!options.aircraft.empty()) {
    const std::string& a = options.aircraft;
    const std::size_t dash = a.find('-');
    const std::optional<std::size_t> lo =
        dash == std::string::npos ? std::nullopt : parse_count(std::string_view(a).substr(0, dash));
    const std::optional<std::size_t> hi = dash == std::string::npos
                                              ? std::nullopt
                                              : parse_count(std::string_view(a).substr(dash + 1));
    if (!lo || !hi || *lo < 2 || *lo > *hi || *hi > kAircraftLimit)
      throw common::UsageError("--aircraft: MIN-MAX with 2 <= MIN <= MAX <= " +
                               std::to_string(kAircraftLimit) + " is required, got '" + a + "'");
    config.aircraft_min = static_cast<int>(*lo);
    config.aircraft_max = static_cast<int>(*hi);
  }
  config.blocked_share = share(options.blocked_share, config.blocked_share, "--blocked-share");
  // A set made with --blocked-share holds at least that share of blocked scenarios.
  config.blocker_must_block = options.blocked_share.has_value();
  config.block_both_levels = options.block_both_levels;
  config.level_change_share =
      share(options.level_change_share, config.level_change_share, "--level-change-share");
  return options.plausible ? plausible(config) : config;
}

std::vector<Category> mix_categories(const std::string& mix) {
  if (mix.empty()) return {};
  std::array<std::optional<std::size_t>, 3> counts;  // same, reciprocal, crossing
  std::string_view rest = mix;
  for (;;) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    const std::size_t colon = item.find(':');
    const std::optional<Category> category = colon == std::string_view::npos
                                                 ? std::nullopt
                                                 : category_from_string(item.substr(0, colon));
    const std::optional<std::size_t> count =
        colon == std::string_view::npos ? std::nullopt : parse_count(item.substr(colon + 1));
    if (!category || !count)
      throw common::UsageError("--mix: same:A,reciprocal:B,crossing:C is required, got '" + mix +
                               "' (bad item '" + std::string(item) + "')");
    std::optional<std::size_t>& slot = counts[static_cast<std::size_t>(*category)];
    if (slot)
      throw common::UsageError("--mix: " + std::string(to_string(*category)) + " given twice");
    slot = count;
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  std::vector<Category> categories =
      interleaved_categories(counts[0].value_or(0), counts[1].value_or(0), counts[2].value_or(0));
  if (categories.empty()) throw common::UsageError("--mix: the counts sum to 0 scenarios");
  return categories;
}

std::optional<std::size_t> scenario_count(const ScenarioSource& source) {
  if (source.generator.mix.empty()) return source.generate;
  const std::size_t n = mix_categories(source.generator.mix).size();
  if (source.generate && *source.generate != n)
    throw common::UsageError("--mix: its counts sum to " + std::to_string(n) +
                             " scenarios but --generate is " + std::to_string(*source.generate) +
                             " (give one, or the same number)");
  return n;
}

ScenarioGenerator make_generator(const ScenarioSource& source) {
  const ScenarioGeneratorConfig config = generator_config(source.generator);
  if (source.airways_file.empty()) return ScenarioGenerator(source.seed, config);
  std::optional<Region> region;
  try {
    if (!source.region.empty()) region = parse_region(source.region);
  } catch (const std::invalid_argument& e) {
    throw common::UsageError(std::string("--region: ") + e.what());
  }
  return ScenarioGenerator(source.seed, read_earth_awy(source.airways_file, region), config);
}

std::vector<Scenario> load_scenarios(const ScenarioSource& source,
                                     std::vector<ScenarioFacts>* facts) {
  if (!source.file.empty()) {
    const PerformanceTable& table = PerformanceTable::builtin();
    return read_scenarios(source.file, [&](std::string_view t) { return table.contains(t); });
  }
  const std::optional<std::size_t> n = scenario_count(source);
  if (!n) throw common::UsageError("give --scenarios FILE or --generate N --seed S");
  ScenarioGenerator generator = make_generator(source);
  return generate_scenarios(generator, *n, facts, mix_categories(source.generator.mix));
}

std::vector<Scenario> generate_scenarios(ScenarioGenerator& generator, std::size_t n,
                                         std::vector<ScenarioFacts>* facts,
                                         const std::vector<Category>& categories) {
  if (!categories.empty() && categories.size() != n)
    throw std::invalid_argument("generate_scenarios: one category per scenario is required");
  std::vector<Scenario> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    ScenarioFacts f;
    out.push_back(categories.empty() ? generator.generate(i, &f)
                                     : generator.generate(i, categories[i], &f));
    if (facts != nullptr) facts->push_back(f);
    if (n >= 50 && (i + 1) % 50 == 0) common::log_info("{} / {} scenarios", i + 1, n);
  }
  return out;
}

}  // namespace atc::simulator::app
