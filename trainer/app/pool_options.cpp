// The scenario options of atc-eval and atc-label (pool_options.hpp).
#include "pool_options.hpp"

#include "atc/common/input_error.hpp"
#include "atc/simulator/scenario_generator.hpp"

namespace atc::trainer::app {

void add_pool_options(CLI::App& app, PoolOptions& o) {
  CLI::Option* scenarios =
      app.add_option("--scenarios", o.scenarios, "scenario file (JSON Lines, ICD)");
  CLI::Option* generate = app.add_option("--generate", o.generate, "generate N conflict scenarios")
                              ->check(CLI::Range(std::size_t{1}, std::size_t{10000000}));
  CLI::Option* seed =
      app.add_option("--seed", o.seed, "seed of the generated scenarios (ids g<seed>_<index>)");
  generate->needs(seed);
  scenarios->excludes(generate);
  app.add_flag("--plausible", o.plausible, atc::simulator::kPlausibleHelp)->needs(generate);
}

void require_pool(const PoolOptions& o) {
  if (o.scenarios.empty() && !o.generate)
    throw common::UsageError("give --scenarios FILE or --generate N --seed S");
}

ScenarioPool load_pool(const PoolOptions& o) {
  require_pool(o);
  return o.scenarios.empty() ? generate_pool(*o.generate, *o.seed, o.plausible)
                             : read_pool(o.scenarios);
}

}  // namespace atc::trainer::app
