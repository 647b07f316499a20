// Fast-time trajectory prediction with one re-used integrator.
#include "atc/simulator/trajectory_predictor.hpp"

#include <algorithm>
#include <cmath>

namespace atc::simulator {

TrajectorySample sample_of(double t_s, const AircraftState& s, double vs_mps) {
  return make_sample(t_s, s.position, s.alt_m, ground_speed_mps(s, vs_mps), s.heading_deg, vs_mps);
}

TrajectorySample sample_of(const FlightIntegrator& integrator, double t_s) {
  return sample_of(t_s, integrator.state(), integrator.vertical_speed_mps());
}

namespace {

// The state the prediction starts from: the aircraft's, at the mass its assumed performance says.
AircraftState assumed_state(const TrafficAircraft& aircraft) {
  AircraftState s = aircraft.state;
  s.mass_kg *= aircraft.performance.mass;
  return s;
}

}  // namespace

TrajectoryPredictor::TrajectoryPredictor(const IntegratorTolerances& tolerances)
    : integrator_(PerformanceTable::builtin().fallback(), {}, tolerances) {}

std::optional<Trajectory> TrajectoryPredictor::fly(const TrafficAircraft& aircraft, double t0_s,
                                                   const PredictionSettings& settings,
                                                   const AtcCommand* command, double act_s,
                                                   std::string* refusal, LevelBand band) {
  Trajectory trajectory;
  trajectory.id = aircraft.id;
  trajectory.alt_quantum_m = aircraft.alt_quantum_m;
  // On the grid: the first sample at the first multiple of dt_s at or after t0_s (to 1 us).
  const double first_s =
      settings.on_grid ? std::ceil(t0_s / settings.dt_s - 1e-6 / settings.dt_s) * settings.dt_s
                       : t0_s;
  trajectory.t0_s = first_s;
  trajectory.dt_s = settings.dt_s;
  const double span_s = settings.on_grid ? t0_s + settings.horizon_s - first_s : settings.horizon_s;
  const auto n =
      static_cast<std::size_t>(std::floor(std::max(0.0, span_s) / settings.dt_s + 1e-9)) + 1;
  trajectory.samples.reserve(n);
  const auto sink = [&](double t, const AircraftState& s, double vs) {
    trajectory.samples.push_back(sample_of(t, s, vs));
  };
  // Without a command, or with one given later: the samples before it on the intent.
  std::size_t before = n;
  if (command != nullptr) {
    before = 0;
    while (before < n && first_s + static_cast<double>(before) * settings.dt_s < act_s) ++before;
  }
  if (before > 0 &&
      integrator_.sample_at(first_s, settings.dt_s, before, sink) != IntegrationStatus::kOk)
    return std::nullopt;
  if (command == nullptr || before == n) return trajectory;
  if (integrator_.advance_to(act_s) != IntegrationStatus::kOk) return std::nullopt;
  if (const CommandOutcome outcome = integrator_.apply(*command, band); !outcome.accepted()) {
    if (refusal != nullptr) *refusal = outcome.refusal;
    return std::nullopt;
  }
  if (integrator_.sample_at(first_s + static_cast<double>(before) * settings.dt_s, settings.dt_s,
                            n - before, sink) != IntegrationStatus::kOk)
    return std::nullopt;
  return trajectory;
}

std::optional<Trajectory> TrajectoryPredictor::predict(const TrafficAircraft& aircraft, double t0_s,
                                                       const PredictionSettings& settings) {
  integrator_.set_performance(*aircraft.perf, aircraft.performance);
  integrator_.reset(t0_s, assumed_state(aircraft), aircraft.intent);
  return fly(aircraft, t0_s, settings);
}

std::optional<Trajectory> TrajectoryPredictor::what_if(const TrafficAircraft& aircraft,
                                                       const AtcCommand& command, double t0_s,
                                                       const PredictionSettings& settings,
                                                       std::string* refusal, LevelBand band) {
  const CommandOutcome outcome =
      apply_command(command, aircraft.intent, aircraft.state, *aircraft.perf, band);
  if (!outcome.accepted()) {
    if (refusal != nullptr) *refusal = outcome.refusal;
    return std::nullopt;
  }
  integrator_.set_performance(*aircraft.perf, aircraft.performance);
  integrator_.reset(t0_s, assumed_state(aircraft), *outcome.intent);
  return fly(aircraft, t0_s, settings);
}

std::optional<Trajectory> TrajectoryPredictor::what_if_at(const TrafficAircraft& aircraft,
                                                          const AtcCommand& command, double t0_s,
                                                          double act_s,
                                                          const PredictionSettings& settings,
                                                          std::string* refusal, LevelBand band) {
  if (act_s <= t0_s) return what_if(aircraft, command, t0_s, settings, refusal, band);
  integrator_.set_performance(*aircraft.perf, aircraft.performance);
  integrator_.reset(t0_s, assumed_state(aircraft), aircraft.intent);
  return fly(aircraft, t0_s, settings, &command, act_s, refusal, band);
}

std::vector<Trajectory> TrajectoryPredictor::predict_all(std::span<const TrafficAircraft> traffic,
                                                         double t0_s,
                                                         const PredictionSettings& settings) {
  std::vector<Trajectory> out;
  out.reserve(traffic.size());
  for (const TrafficAircraft& a : traffic) {
    std::optional<Trajectory> t = predict(a, t0_s, settings);
    if (!t) {
      t = Trajectory{};
      t->id = a.id;
      t->t0_s = t0_s;
      t->dt_s = settings.dt_s;
    }
    out.push_back(std::move(*t));
  }
  return out;
}

}  // namespace atc::simulator
