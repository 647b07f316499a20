// Loading or generating the scenarios a subcommand works on.
#pragma once

#include <vector>

#include "atc/simulator/scenario.hpp"
#include "atc/simulator/scenario_generator.hpp"
#include "sim_commands.hpp"

namespace atc::simulator::app {

/// The generator's configuration: the defaults, changed by each option that is given.
/// @throws common::UsageError naming the option for a malformed or out-of-range value.
ScenarioGeneratorConfig generator_config(const GeneratorOptions& options);
/// One category per scenario for a --mix "same:A,reciprocal:B,crossing:C" (any order, a category
/// at most once, an absent one counts 0), interleaved (interleaved_categories); empty for "".
/// @throws common::UsageError naming --mix for a malformed mix or one of no scenarios.
std::vector<Category> mix_categories(const std::string& mix);
/// How many scenarios to generate: the sum of --mix, or --generate N; nullopt for neither.
/// @throws common::UsageError when --mix is given with a --generate N other than its sum.
std::optional<std::size_t> scenario_count(const ScenarioSource& source);
/// The generator for a source (synthetic network, or real airways in a region), configured by
/// its generator options.
ScenarioGenerator make_generator(const ScenarioSource& source);
/// Scenarios 0..n-1 of the generator with their facts; scenario i in categories[i] when
/// `categories` is not empty (it then holds n entries). Progress on stderr for large sets.
std::vector<Scenario> generate_scenarios(ScenarioGenerator& generator, std::size_t n,
                                         std::vector<ScenarioFacts>* facts = nullptr,
                                         const std::vector<Category>& categories = {});
/// Reads the file or generates the scenarios; common::InputError on bad input (file:line: key:
/// ...).
std::vector<Scenario> load_scenarios(const ScenarioSource& source,
                                     std::vector<ScenarioFacts>* facts = nullptr);

}  // namespace atc::simulator::app
