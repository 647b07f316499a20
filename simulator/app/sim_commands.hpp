// The subcommands of atc-sim: each takes its parsed options and returns the exit code.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace atc::simulator::app {

/// How the generator is configured for an evaluation set (atc-sim scenarios); each option left
/// empty keeps the generator's default, so that --generate N --seed S alone is unchanged.
struct GeneratorOptions {
  std::string mix;       ///< "same:A,reciprocal:B,crossing:C": exact counts, interleaved
  std::string aircraft;  ///< "MIN-MAX": aircraft in the box at the conflict time, 2..60
  std::optional<double> blocked_share;       ///< 0..1: scenarios given a blocking neighbour
  std::optional<double> level_change_share;  ///< 0..1: pairs with one aircraft changing level
  bool block_both_levels = false;  ///< blockers 300 m above and below the blocked aircraft
  bool plausible = false;          ///< no other pair in or near loss at the start (plausible())
};

/// Where scenarios come from: a file, or N generated from a seed (on real airways if given).
struct ScenarioSource {
  std::string file;
  std::optional<std::size_t> generate;
  std::uint64_t seed = 0;
  std::string airways_file;  ///< earth_awy.dat: build scenarios on real routes
  std::string region;        ///< "lat_min,lat_max,lon_min,lon_max" for the real airways
  GeneratorOptions generator;
};

struct ScenariosOptions {
  ScenarioSource source;
  std::string out;
  bool stats = false;
  bool json = false;
  std::string shared_dir;  ///< for the real-airway figures beside --stats
};
int run_scenarios(const ScenariosOptions& options);

struct DetectOptions {
  std::string scenarios;
  std::string method = "intent";
  double horizon_s = 600.0;
};
int run_detect(const DetectOptions& options);

struct BenchOptions {
  bool json = false;
  int repeats = 7;
};
int run_bench(const BenchOptions& options);

struct RunOptions {
  ScenarioSource source;
  double rate = 1.0;
  bool fast = false;
  double duration_s = 600.0;
  bool noise = false;
  bool perturb = false;
  std::optional<std::int64_t> domain;
  std::string profile = "local";
  double reaction_delay_s = 5.0;
  /// atm/health instances whose processed_through_ns paces the run (no sleeping then).
  std::vector<std::string> paced_by;
  double pace_margin_s = 1.0;  ///< how far a sample may be ahead of the slowest of them
  /// Standard input and output for atc-loop: "end ID" lines in; "start", "state" and "end"
  /// lines out (docs/ICD.md, atc-sim run).
  bool controlled = false;
};
int run_run(const RunOptions& options);

}  // namespace atc::simulator::app
