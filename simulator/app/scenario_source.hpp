// Loading or generating the scenarios a subcommand works on.
#pragma once

#include <vector>

#include "atc/simulator/scenario.hpp"
#include "atc/simulator/scenario_generator.hpp"
#include "sim_commands.hpp"

namespace atc::simulator::app {

/// The generator for a source (synthetic network, or real airways in a region).
ScenarioGenerator make_generator(const ScenarioSource& source);
/// Scenarios 0..n-1 of the generator with their facts; progress on stderr for large sets.
std::vector<Scenario> generate_scenarios(ScenarioGenerator& generator, std::size_t n,
                                         std::vector<ScenarioFacts>* facts = nullptr);
/// Reads the file or generates the scenarios; InputError on bad input (file:line: key: ...).
std::vector<Scenario> load_scenarios(const ScenarioSource& source,
                                     std::vector<ScenarioFacts>* facts = nullptr);

}  // namespace atc::simulator::app
