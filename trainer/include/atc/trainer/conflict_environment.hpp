// The decision process of PAPER_NOTES on top of atm_sim: one scenario's designated pair, 60 s
// periods, one command (or none) to one aircraft of the pair per period, the neighbours flying
// their plans, success and failure by the simulator's one separation check.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "atc/common/input_error.hpp"
#include "atc/policy/action_table.hpp"
#include "atc/policy/state_encoder.hpp"
#include "atc/simulator/conflict_detection.hpp"
#include "atc/simulator/flight_integrator.hpp"
#include "atc/simulator/random.hpp"
#include "atc/simulator/scenario.hpp"
#include "atc/simulator/separation_check.hpp"
#include "atc/simulator/trajectory_predictor.hpp"
#include "atc/trainer/environment_settings.hpp"

namespace atc::trainer {

/// A scenario the environment cannot fly: no pair, an unknown call sign, a pair not in conflict.
class EnvironmentError : public common::InputError {
 public:
  using common::InputError::InputError;
};

/// How an episode is flown. Without uncertainty (training) the flight is the model's: the
/// neighbours are predicted once per episode and that prediction is their flight. With --noise
/// and/or --perturb (the ICD's figures) every aircraft is flown with its own perturbed
/// performance while the success check predicts with the nominal model, from surveilled states.
struct Uncertainty {
  bool noise = false;
  bool perturb = false;
  std::uint64_t seed = 0;  ///< streams "surveillance-noise" and "performance-perturbation"
  bool any() const { return noise || perturb; }
};

/// How a command is checked before it is given (ConflictEnvironment::verdict_if).
enum class Verification {
  kNominal,            ///< the separation check on the predictor's model
  kPerformanceBounds,  ///< also at the bounds of the performance error the ICD's --perturb draws
};

/// One command given in an episode.
struct GivenCommand {
  int period = 0;  ///< 0-based: given at period * period_s
  std::size_t index = 0;
  policy::PolicyAction action;
};

/// What one period gave.
struct StepResult {
  double reward = 0.0;  ///< the period's points / scale
  PeriodOutcome outcome = PeriodOutcome::kContinue;
  bool done = false;
};

/// The decision process. Not thread-safe (one CVODE predictor and integrators per instance): one
/// environment per thread.
class ConflictEnvironment {
 public:
  ConflictEnvironment(policy::ActionTable actions, EnvironmentSettings settings);
  ~ConflictEnvironment();
  ConflictEnvironment(const ConflictEnvironment&) = delete;
  ConflictEnvironment& operator=(const ConflictEnvironment&) = delete;

  /// Starts an episode at the scenario's start. The pair is the scenario's conflict, or, when the
  /// scenario names none, the pair of the first predicted loss of separation (ICD).
  /// @throws EnvironmentError naming the scenario when there is no pair to resolve.
  void reset(const simulator::Scenario& scenario, const Uncertainty& uncertainty = {});
  /// Gives action `index` (a masked action is refused: std::invalid_argument) and flies one period.
  StepResult step(std::size_t index);

  /// What a policy decides on now (encode it with the policy's encoder): every aircraft as
  /// surveillance sees it, the pair first (A, B), and the pair's intents. Valid until the next
  /// step, reset or restore.
  policy::DecisionInput input() const { return {episode_.observations, episode_.intents}; }
  const std::vector<policy::Observation>& observations() const { return episode_.observations; }
  /// Which actions are feasible now.
  const std::vector<bool>& mask() const { return episode_.mask; }
  bool done() const { return episode_.outcome != PeriodOutcome::kContinue; }
  PeriodOutcome outcome() const { return episode_.outcome; }
  int period() const { return episode_.period; }
  double time_s() const { return episode_.period * settings_.period_s; }
  /// End of the success window: the first predicted loss + window_after_los_s.
  double window_end_s() const { return window_end_s_; }
  double first_loss_s() const { return first_loss_s_; }
  bool uncertain() const { return uncertain_; }  ///< reset with --noise and/or --perturb
  double episode_reward() const { return episode_.reward; }
  const std::vector<GivenCommand>& commands() const { return episode_.commands; }
  const policy::ActionTable& actions() const { return actions_; }
  const EnvironmentSettings& settings() const { return settings_; }
  const simulator::Scenario& scenario() const { return *scenario_; }
  /// Indices of the pair in the scenario's aircraft.
  std::size_t pair_index(policy::PairMember m) const {
    return m == policy::PairMember::kA ? a_ : b_;
  }

  /// The pair aircraft as flown now (state and intent with the commands in force).
  simulator::TrafficAircraft pair_aircraft(policy::PairMember m) const;
  /// Whether giving action `index` now would be judged a success at once, i.e. the pair under it
  /// (and the commands already in force) keeps separation to the window end by the separation
  /// check, from the state now. With Verification::kPerformanceBounds it must also keep
  /// separation when the traffic is predicted at the bounds of --perturb's performance error
  /// (uncertainty.hpp): each pair aircraft at its slowest or fastest, the neighbours all at their
  /// slowest or all at their fastest, the eight combinations, so that each (pair aircraft,
  /// neighbour) pair meets all four of its own. The neighbours at the bounds are predicted once
  /// per period: from their surveilled states under uncertainty, else from the scenario's start
  /// (their flight is then their prediction from there). The verdict's `pair` is the nominal
  /// prediction's. Changes nothing that can be seen.
  simulator::SeparationVerdict verdict_if(std::size_t index,
                                          Verification verification = Verification::kNominal);

  /// After success: the pair's closest approach over [success time, window end] by the check
  /// that accepted it; empty otherwise.
  const std::optional<simulator::PairSeparation>& resolved_separation() const {
    return episode_.resolved;
  }
  /// The pair as flown so far from the start (5 s samples), and the neighbours as flown. After
  /// fly_to_window_end() the pair's trajectories reach the window end.
  const simulator::Trajectory& flown(policy::PairMember m) const;
  std::vector<const simulator::Trajectory*> flown_neighbours() const;
  /// Flies the pair on, commands in force, to the window end (for the figures of atc-eval).
  void fly_to_window_end();

  /// The pair's dynamic state, to return to it (search). Restoring re-initialises the
  /// integrators at the saved state: equal to the flight from there within CVODE's tolerances.
  struct Snapshot;
  std::shared_ptr<const Snapshot> snapshot() const;
  void restore(const Snapshot& s);

 private:
  struct Flight;
  void start_pair_and_neighbours(const Uncertainty& u);
  void fly_period(double t_to_s);
  void observe();
  std::vector<const simulator::Trajectory*> predicted_neighbours() const;
  simulator::TrafficAircraft observed(const Flight& f);  // draws noise in --noise mode

  policy::ActionTable actions_;
  EnvironmentSettings settings_;
  simulator::TrajectoryPredictor predictor_;
  simulator::Rng noise_rng_;

  const simulator::Scenario* scenario_ = nullptr;
  std::size_t a_ = 0, b_ = 1;
  double first_loss_s_ = 0.0, window_end_s_ = 0.0;
  bool uncertain_ = false, noise_ = false;

  std::vector<Flight> pair_;    // A, B: flown period by period
  std::vector<Flight> flying_;  // neighbours flown period by period (uncertain mode only)
  std::vector<std::size_t> neighbour_index_;                  // scenario index of each neighbour
  std::vector<simulator::Trajectory> neighbours_flown_;       // from t = 0
  std::vector<simulator::Trajectory> neighbours_predicted_;   // on the grid from some t0
  std::vector<simulator::TrafficAircraft> neighbours_start_;  // as filed, at t = 0
  /// The neighbours predicted at the performance bounds (verdict_if), for one period.
  struct NeighbourBounds {
    int period = -1;  // -1: none yet (reset, restore)
    std::vector<simulator::Trajectory> slowest, fastest;
  };
  NeighbourBounds neighbour_bounds_;
  const NeighbourBounds& neighbours_at_bounds();
  /// Each pair member predicted without a new command (verdict_if), nominal and at the two
  /// performance bounds, for one period.
  struct HeldPredictions {
    int period = -1;  // -1: none yet (reset, restore)
    struct Slot {
      bool made = false;
      std::optional<simulator::Trajectory> trajectory;  // empty if the prediction failed
    };
    std::array<std::array<Slot, 3>, 2> slots;  // [member][nominal, slowest, fastest]
  };
  HeldPredictions held_;

  /// What an episode has done so far and what it sees now (saved whole by snapshot()).
  struct Episode {
    int period = 0;
    PeriodOutcome outcome = PeriodOutcome::kContinue;
    double reward = 0.0;
    std::vector<GivenCommand> commands;
    std::optional<simulator::AtcCommand> previous_command;
    std::optional<simulator::PairSeparation> resolved;
    std::vector<policy::Observation> observations;
    std::array<policy::ReferenceIntent, 2> intents;
    std::vector<bool> mask;
    std::vector<simulator::TrafficAircraft> observed_pair;        // A, B as surveillance sees them
    std::vector<simulator::TrafficAircraft> observed_neighbours;  // under uncertainty only
  };
  Episode episode_;
};

}  // namespace atc::trainer
