// The scenarios a trainer program works on, as its command line names them: a scenario file
// (--scenarios FILE) or a generated pool (--generate N --seed S [--plausible]).
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "atc/trainer/scenario_pool.hpp"

namespace atc::trainer::app {

struct PoolOptions {
  std::string scenarios;
  std::optional<std::size_t> generate;
  std::optional<std::uint64_t> seed;
  bool plausible = false;
};

/// Declares --scenarios, --generate, --seed and --plausible on `app` (--generate needs --seed,
/// --plausible needs --generate, --scenarios excludes --generate).
void add_pool_options(CLI::App& app, PoolOptions& o);

/// @throws common::UsageError when the options name no pool.
void require_pool(const PoolOptions& o);

/// The pool the options name. @throws common::UsageError when they name none; ScenarioPoolError
/// for a bad scenario file.
ScenarioPool load_pool(const PoolOptions& o);

}  // namespace atc::trainer::app
