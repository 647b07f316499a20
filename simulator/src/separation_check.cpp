// The pair separation check: predict the pair under its commands, test it against everyone.
#include "atc/simulator/separation_check.hpp"

#include <array>
#include <cmath>

namespace atc::simulator {

SeparationVerdict check_pair_separation(const Trajectory& a, const Trajectory& b,
                                        std::span<const Trajectory* const> neighbours,
                                        double t_from_s, double t_to_s,
                                        const SeparationMinima& minima) {
  SeparationVerdict verdict;
  verdict.pair = analyze_pair(a, b, t_from_s, t_to_s, minima);
  if (verdict.pair.loss) return verdict;
  const std::array<const Trajectory*, 2> subjects{&a, &b};
  verdict.separated = !any_loss(subjects, neighbours, t_from_s, t_to_s, minima);
  return verdict;
}

SeparationVerdict check_pair_separation(const Trajectory& a, const Trajectory& b,
                                        std::span<const Trajectory* const> neighbours,
                                        double t_from_s, double t_to_s,
                                        const SeparationMinima& minima,
                                        const SeparationMinima& b_minima) {
  SeparationVerdict verdict;
  verdict.pair = analyze_pair(a, b, t_from_s, t_to_s, minima);
  if (verdict.pair.loss) return verdict;
  const std::array<const Trajectory*, 1> what_if{&a}, as_predicted{&b};
  verdict.separated = !any_loss(what_if, neighbours, t_from_s, t_to_s, minima) &&
                      !any_loss(as_predicted, neighbours, t_from_s, t_to_s, b_minima);
  return verdict;
}

SeparationVerdict check_pair_separation(TrajectoryPredictor& predictor, const TrafficAircraft& a,
                                        const TrafficAircraft& b,
                                        std::span<const Trajectory* const> neighbours, double t0_s,
                                        double t_from_s, double t_to_s,
                                        const SeparationMinima& minima) {
  PredictionSettings settings;
  if (!neighbours.empty()) settings.dt_s = neighbours.front()->dt_s;
  settings.horizon_s = std::ceil((t_to_s - t0_s) / settings.dt_s) * settings.dt_s;
  const std::optional<Trajectory> ta = predictor.predict(a, t0_s, settings);
  const std::optional<Trajectory> tb = predictor.predict(b, t0_s, settings);
  if (!ta || !tb) {
    SeparationVerdict failed;
    failed.prediction_ok = false;
    return failed;
  }
  return check_pair_separation(*ta, *tb, neighbours, t_from_s, t_to_s, minima);
}

}  // namespace atc::simulator
