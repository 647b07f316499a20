// The conflict scenario generator of PAPER_NOTES (Scenario sample): seeded, on an airway network.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "atc/simulator/airway_generator.hpp"
#include "atc/simulator/performance.hpp"
#include "atc/simulator/route_network.hpp"
#include "atc/simulator/scenario.hpp"

namespace atc::simulator {

/// Shape of the generated samples (defaults: PAPER_NOTES and the issue).
struct ScenarioGeneratorConfig {
  int aircraft_min = 10;
  int aircraft_max = 30;
  double t_los_target_s = 300.0;  ///< the pair's first loss lies in target +- tolerance
  double t_los_tolerance_s = 30.0;
  double share_same = 0.30;  ///< category shares (normalised)
  double share_reciprocal = 0.35;
  double share_crossing = 0.35;
  double level_change_share = 0.35;  ///< pairs where one aircraft is changing level (>= 20 %)
  double blocked_share = 0.35;       ///< scenarios with a neighbour blocking a +-300 m change
  /// Whether a scenario given a blocking neighbour (blocked_share) is retried until a +-300 m
  /// change of a pair aircraft does lose separation with a neighbour; otherwise the blocker is
  /// only placed, and a few of them end up not blocking. False keeps the default sets unchanged.
  bool blocker_must_block = false;
  /// A blocked scenario has a neighbour on each adjacent level of the pair aircraft (300 m above
  /// and below it); with blocker_must_block it is retried until both its +-300 m changes are
  /// blocked.
  bool block_both_levels = false;
  /// If > 0, no pair other than the designated one is in loss, or predicted to lose separation,
  /// within this many seconds of the start: a neighbour that would be is not placed (the test
  /// sets of --plausible; 0 keeps PAPER_NOTES' rule, which training uses).
  double plausible_within_s = 0.0;
  double box_half_width_m = 100000.0;  ///< 200 km x 200 km around the conflict point
  double level_min_m = 6000.0;
  double level_max_m = 12000.0;
  double alt_quantum_m = 0.0;  ///< reporting resolution written into every aircraft
  std::int64_t start_time_ns = 1527840000LL * 1000000000LL;  ///< 2018-06-01T08:00:00Z
};

/// The time from the start within which a loss is "present" in atc-loop (min_warning_s) and a
/// plausible set has none but the designated pair's (seconds).
inline constexpr double kPlausibleWithin_s = 120.0;

/// `config` made plausible, as --plausible does in every program (so that the same N and S give
/// the same scenarios): no pair but the designated one in loss or predicted to lose separation
/// within kPlausibleWithin_s of the start, and a blocker retried until it really blocks.
ScenarioGeneratorConfig plausible(ScenarioGeneratorConfig config);
/// What --plausible means, for the --help of each program that takes it.
inline constexpr const char* kPlausibleHelp =
    "generate scenarios for flying in the loop: no pair but the designated one in loss or "
    "predicted to lose separation within 120 s of the start, and a blocker that blocks (atc-sim, "
    "atc-eval and atc-loop give the same scenarios for the same N and S)";

/// Facts about one generated scenario, for --stats.
struct ScenarioFacts {
  bool level_change = false;  ///< one aircraft of the pair is changing level
  bool blocked = false;       ///< a +-300 m change of a pair aircraft would cause a neighbour loss
  bool both_levels_blocked = false;  ///< both +-300 m changes of one pair aircraft would
};

/// Generates scenarios g<seed>_<index>. Scenario i depends only on (seed, i, config, network):
/// the same N and S give the same scenarios in every program, and a prefix of a larger set is
/// the smaller set. Thread-compatible (one instance per thread).
class ScenarioGenerator {
 public:
  /// Uses the synthetic airway network of the default region generated from `seed`.
  ScenarioGenerator(std::uint64_t seed, ScenarioGeneratorConfig config = {});
  /// Uses a given network (real airways read with --region).
  ScenarioGenerator(std::uint64_t seed, RouteNetwork network, ScenarioGeneratorConfig config = {});

  /// Scenario number `index`; retries internally until one meets every constraint.
  /// @throws std::runtime_error when no attempt meets them (a config that cannot be met).
  Scenario generate(std::size_t index, ScenarioFacts* facts = nullptr);
  /// Scenario number `index` with its designated pair in `category` (a designed mix of
  /// categories); the config's category shares are then not used. It draws the same random
  /// stream as generate(index), so it gives the same scenario when `category` is the one that
  /// generate(index) draws. Same id (g<seed>_<index>) and errors as generate(index).
  Scenario generate(std::size_t index, Category category, ScenarioFacts* facts = nullptr);
  const RouteNetwork& network() const { return network_; }

 private:
  Scenario generate(std::size_t index, std::optional<Category> category, ScenarioFacts* facts);

  std::uint64_t seed_;
  ScenarioGeneratorConfig config_;
  RouteNetwork network_;
  std::vector<std::size_t> crossings_;  ///< indices of network_.crossings() used for crossing pairs
};

/// A deterministic interleaving of exact counts of each category, for a designed set: position i
/// takes, of the categories not yet used up, the one furthest behind its share of the first i + 1
/// positions (ties in the order same, reciprocal, crossing). Its size is the sum of the counts.
std::vector<Category> interleaved_categories(std::size_t same, std::size_t reciprocal,
                                             std::size_t crossing);

/// China's metric flight levels within [min, max]: 300 m steps to 8400 m, then the RVSM levels
/// 8900 m to 12500 m in 300 m steps.
std::vector<double> metric_flight_levels(double min_m, double max_m);

}  // namespace atc::simulator
