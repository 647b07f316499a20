// Trajectory prediction: the traffic flown forward in fast time, and what-ifs under a command.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "atc/simulator/atc_command.hpp"
#include "atc/simulator/flight_integrator.hpp"
#include "atc/simulator/flight_intent.hpp"
#include "atc/simulator/performance.hpp"
#include "atc/simulator/trajectory.hpp"

namespace atc::simulator {

/// One aircraft of the traffic picture as the predictor sees it.
struct TrafficAircraft {
  std::string id;                             ///< track id or call sign
  const AircraftPerformance* perf = nullptr;  ///< never null (the fallback type when unknown)
  AircraftState state;
  FlightIntent intent;
  double alt_quantum_m = 0.0;
  /// The performance the prediction assumes: the type's model (identity), or a bound of the
  /// performance error that a robust check also predicts with (its mass factor scales
  /// state.mass_kg).
  PerformanceScaling performance{};
};

/// DESIGN.md, Horizons: trajectories are predicted 720 s ahead (a loss advised 330 s ahead,
/// verified to 300 s after it, from a prediction a few seconds old).
inline constexpr double kPredictionHorizonS = 720.0;

/// Horizon and sampling (samples at most 5 s apart).
struct PredictionSettings {
  double horizon_s = kPredictionHorizonS;  ///< from the state's time t0_s
  double dt_s = 5.0;
  /// false: samples at t0_s + k dt_s. true: at the multiples of dt_s from the first at or after
  /// t0_s (the state is flown to it), so that predictions made from states of different times
  /// share one time grid (what detection and the separation check need).
  bool on_grid = false;
};

/// Predicts trajectories with one re-used CVODE integrator. Not thread-safe: one per thread.
class TrajectoryPredictor {
 public:
  explicit TrajectoryPredictor(const IntegratorTolerances& tolerances = kPredictionTolerances);

  /// The aircraft flown from its state at t0_s (data time of the state) to t0_s + horizon.
  /// Returns nullopt if the integration fails (an aircraft far outside its envelope).
  std::optional<Trajectory> predict(const TrafficAircraft& aircraft, double t0_s,
                                    const PredictionSettings& settings = {});
  /// The same under a command given at t0_s; nullopt if refused (reason in *refusal) or failed.
  std::optional<Trajectory> what_if(const TrafficAircraft& aircraft, const AtcCommand& command,
                                    double t0_s, const PredictionSettings& settings = {},
                                    std::string* refusal = nullptr, LevelBand band = {});
  /// The same with the command given later, at act_s (> t0_s: the aircraft flies its intent
  /// until then, and the command is judged feasible in the state it is in then); as what_if when
  /// act_s <= t0_s.
  std::optional<Trajectory> what_if_at(const TrafficAircraft& aircraft, const AtcCommand& command,
                                       double t0_s, double act_s,
                                       const PredictionSettings& settings = {},
                                       std::string* refusal = nullptr, LevelBand band = {});
  /// Every aircraft; an aircraft whose integration fails gets an empty trajectory.
  std::vector<Trajectory> predict_all(std::span<const TrafficAircraft> traffic, double t0_s,
                                      const PredictionSettings& settings = {});

  /// CVODE's work for the last prediction.
  IntegratorStats last_stats() const { return integrator_.stats(); }

 private:
  /// Samples the integrator (reset at t0_s) over the settings' grid; with `command`, gives it
  /// at act_s (refused: nullopt, the reason in *refusal).
  std::optional<Trajectory> fly(const TrafficAircraft& aircraft, double t0_s,
                                const PredictionSettings& settings,
                                const AtcCommand* command = nullptr, double act_s = 0.0,
                                std::string* refusal = nullptr, LevelBand band = {});
  FlightIntegrator integrator_;
};

/// A trajectory point of a state at t_s climbing or descending at vs_mps.
TrajectorySample sample_of(double t_s, const AircraftState& state, double vs_mps);
/// Samples the integrator's present state as a trajectory point.
TrajectorySample sample_of(const FlightIntegrator& integrator, double t_s);

}  // namespace atc::simulator
