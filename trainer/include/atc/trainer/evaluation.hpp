// The evaluation of a decider on a set of scenarios: the figures of PAPER_NOTES (success, reward,
// command mix, closest approach, decision time) and the checks beyond it (neighbour losses the
// commands cause, re-flights under uncertainty).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "atc/simulator/category.hpp"
#include "atc/simulator/scenario.hpp"
#include "atc/trainer/baselines.hpp"
#include "atc/trainer/environment_settings.hpp"
#include "atc/trainer/training_config.hpp"

namespace atc::trainer {

/// How far an evaluation has got (for progress lines).
struct EvaluationProgress {
  std::string phase;  ///< "evaluate", "solvable" (the search pass), "reflown"
  std::size_t done = 0, total = 0;
  std::size_t solved = 0;  ///< solved so far in this phase
  double elapsed_s = 0.0;
};

struct EvaluationOptions {
  /// The decision process: the reference configuration's by default.
  EnvironmentSettings settings = reference_config().environment;
  /// Re-fly every solved episode under uncertainty (ConflictEnvironment::reset with
  /// Uncertainty{noise, perturb, seed}); the seed of scenario s is
  /// derive_seed(uncertainty_seed, s.id) so that each scenario has its own draws.
  bool noise = false;
  bool perturb = false;
  std::uint64_t uncertainty_seed = 0;
  /// Also run a search pass (SearchDecider on the decider's action table) to count the solvable
  /// scenarios; implied when the decider is the search.
  bool solvable = false;
  /// The solvable pass's budget: checks per data second before the first loss.
  double search_checks_per_s = SearchDecider::kChecksPerS;
  /// Called after every scenario of every phase (may be empty).
  std::function<void(const EvaluationProgress&)> progress;
};

/// One scenario's episode.
struct EvaluatedEpisode {
  std::string id;
  simulator::Category category = simulator::Category::kCrossing;
  bool solved = false;
  double reward = 0.0;
  int periods = 0;
  std::vector<GivenCommand> commands;
  std::size_t neighbour_losses = 0;  ///< (pair member, neighbour) losses the commands caused
  std::optional<bool> reflown_loss;  ///< re-flown under uncertainty: any loss involving the pair
  /// Re-flown: the commands given in the re-flight, and its first loss involving the pair (the
  /// pair member, the other aircraft's call sign, the loss), if any.
  std::vector<GivenCommand> reflown_commands;
  struct ReflownLoss {
    policy::PairMember member = policy::PairMember::kA;
    std::string other;
    simulator::LossOfSeparation loss;
  };
  std::optional<ReflownLoss> reflown_first_loss;
  /// Solved: the pair's closest approach over [0, window end] (as EvaluationReport::min_h_m).
  std::optional<double> min_h_m, min_v_m;
};

/// The command mix of the first command of each solved episode.
struct ActionFigures {
  std::size_t altitude = 0, speed = 0, heading = 0;
  std::size_t none = 0;  ///< solved without any command (not expected of a conflict)
  std::size_t offset = 0, direct = 0;
  std::map<long, std::size_t> altitude_m;  ///< signed change, m (climb +)
  std::map<long, std::size_t> speed_kt;    ///< signed change of CAS, kt (faster +)
};

struct CategoryFigures {
  std::size_t scenarios = 0, solved = 0;
};

struct EvaluationReport {
  std::string policy;                   ///< the decider's name
  std::optional<std::string> model_id;  ///< set by the caller for a model
  std::optional<std::string> encoder;   ///< the model's (its file's name), set by the caller
  /// Set by the caller for a model-verified decider (ModelDecider): its k, the decisions found
  /// beyond the k best, verified on the nominal model only, with none verified; how it verifies.
  std::optional<std::size_t> verify_top, verified_first_ranked, verified_beyond_top,
      verified_nominal_only, verified_by_search, none_verified;
  bool verify_bounds = false;           ///< verified at the performance bounds (Verification)
  std::vector<double> verification_us;  ///< each command's check, microseconds
  std::size_t scenarios = 0, solved = 0;
  double mean_reward = 0.0;
  std::optional<std::size_t> solvable;         ///< solved by the search, when known
  std::array<CategoryFigures, 3> by_category;  ///< indexed by simulator::Category
  ActionFigures actions;
  /// The pair's closest approach over [0, window end] of each solved episode (flown to the
  /// window end): horizontal when within 300 m vertically, vertical when within 10 km.
  std::vector<double> min_h_m, min_v_m;
  std::size_t neighbour_losses = 0;               ///< summed over the episodes
  std::size_t neighbour_loss_scenarios = 0;       ///< episodes with at least one
  std::vector<double> decision_us;                ///< the model's decision times (empty otherwise)
  std::map<int, std::size_t> periods_used;        ///< periods per episode -> episodes
  std::optional<std::size_t> search_budget_hits;  ///< the search decider only
  std::optional<std::size_t> reflown, reflown_losses;
  std::optional<std::size_t> reflown_solved;  ///< re-flown episodes that succeeded again
  /// Re-flown episodes with a loss between a pair member and a neighbour that the same uncertain
  /// traffic also has without any command (not counted in reflown_losses).
  std::optional<std::size_t> reflown_losses_anyway;
  bool noise = false, perturb = false;
  double wall_s = 0.0;
  std::vector<EvaluatedEpisode> episodes;  ///< in the scenarios' order
};

/// Flies every scenario with `decider` (one environment on the decider's action table and
/// options.settings) and gathers the report. Per scenario: the decider's episode; the flight to
/// the window end (closest approach of the pair; each (pair member, neighbour) pair in loss
/// over [0, window end] that is not in loss in the same scenario flown without commands counts
/// as a neighbour loss); with noise or perturb, a solved episode is flown again by the decider
/// under uncertainty and counted in reflown_losses if, over [0, window end] as actually flown,
/// the pair loses separation with each other, or a pair member with a neighbour while the same
/// uncertain traffic (the same draws) flown without commands keeps that pair separated: like
/// neighbour_losses, what the commands do not cause is not theirs (reflown_losses_anyway).
/// @throws EnvironmentError from a scenario the environment cannot fly; std::logic_error if the
/// decider returns an infeasible action.
EvaluationReport evaluate(const std::vector<simulator::Scenario>& scenarios, Decider& decider,
                          const EvaluationOptions& options);

/// The report as JSON (keys of docs: scenarios, success_rate, success_ci95, solvable,
/// mean_reward, by_category, actions, min_sep, neighbour_losses, decision_p50_us,
/// decision_p99_us, periods_used, search_budget_hits, reflown, reflown_losses,
/// reflown_losses_anyway, policy,
/// model_id, ...). Unknown figures are null. Episodes are left out unless `with_episodes`.
nlohmann::json to_json(const EvaluationReport& report, bool with_episodes = false);

/// Wilson score interval of `successes` out of `n` at z (95 % by default); {0, 1} for n = 0.
std::pair<double, double> wilson_interval(std::size_t successes, std::size_t n,
                                          double z = 1.959963984540054);

}  // namespace atc::trainer
