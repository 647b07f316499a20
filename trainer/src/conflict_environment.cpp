// The decision process on atm_sim: the pair flown period by period, the neighbours on their plans.
#include "atc/trainer/conflict_environment.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "atc/simulator/scenario_traffic.hpp"
#include "atc/simulator/separation_check.hpp"
#include "atc/simulator/uncertainty.hpp"
#include "atc/simulator/units.hpp"

namespace atc::trainer {

using simulator::TrafficAircraft;
using simulator::Trajectory;

namespace {
constexpr double kSampleDt_s = 5.0;  // the time grid of every trajectory here

double on_grid_after(double t_s) { return std::ceil(t_s / kSampleDt_s - 1e-9) * kSampleDt_s; }
}  // namespace

/// One aircraft flown by its own integrator (perturbed performance in uncertain mode), with the
/// trajectory it has flown since the start.
struct ConflictEnvironment::Flight {
  TrafficAircraft nominal;  // as the scenario gives it; perf is the predictor's (nominal) model
  std::string type;
  simulator::FlightIntegrator integrator;
  Trajectory flown;
};

struct ConflictEnvironment::Snapshot {
  struct FlightState {
    double t_s;
    simulator::AircraftState state;
    simulator::FlightIntent intent;
    Trajectory flown;
  };
  std::vector<FlightState> pair, flying;
  std::vector<Trajectory> neighbours_predicted;
  Episode episode;
  simulator::Rng noise_rng;
};

ConflictEnvironment::ConflictEnvironment(policy::ActionTable actions, EnvironmentSettings settings)
    : actions_(std::move(actions)), settings_(settings) {}

ConflictEnvironment::~ConflictEnvironment() = default;

void ConflictEnvironment::reset(const simulator::Scenario& scenario,
                                const Uncertainty& uncertainty) {
  scenario_ = &scenario;
  const simulator::PerformanceTable& table = simulator::PerformanceTable::builtin();
  if (scenario.conflict) {
    a_ = simulator::index_of(scenario, scenario.conflict->a);
    b_ = simulator::index_of(scenario, scenario.conflict->b);
    if (a_ >= scenario.aircraft.size() || b_ >= scenario.aircraft.size() || a_ == b_)
      throw EnvironmentError("scenario " + scenario.id + ": conflict pair " + scenario.conflict->a +
                             " / " + scenario.conflict->b + " is not two of its aircraft");
    first_loss_s_ = scenario.conflict->t_los_s;
  } else {
    // ICD: without a designated pair, the pair of the first predicted loss of separation.
    const std::vector<TrafficAircraft> traffic = simulator::traffic_of(scenario, table);
    const std::vector<Trajectory> predicted = predictor_.predict_all(traffic, 0.0);
    const std::vector<simulator::PairConflict> conflicts =
        simulator::detect_conflicts(predicted, 0.0, 600.0);
    const auto first = std::min_element(
        conflicts.begin(), conflicts.end(),
        [](const auto& x, const auto& y) { return x.loss.los_t_s < y.loss.los_t_s; });
    if (first == conflicts.end())
      throw EnvironmentError("scenario " + scenario.id +
                             ": names no conflict and none is predicted within 600 s");
    a_ = first->a;
    b_ = first->b;
    first_loss_s_ = first->loss.los_t_s;
  }
  window_end_s_ = first_loss_s_ + settings_.window_after_los_s;
  if (window_end_s_ <= 0.0)
    throw EnvironmentError("scenario " + scenario.id +
                           ": the success window ends before it starts");

  uncertain_ = uncertainty.any();
  noise_ = uncertainty.noise;
  noise_rng_.seed(simulator::derive_seed(uncertainty.seed, "surveillance-noise"));
  episode_ = Episode{};
  start_pair_and_neighbours(uncertainty);
  observe();
}

void ConflictEnvironment::start_pair_and_neighbours(const Uncertainty& u) {
  const simulator::PerformanceTable& table = simulator::PerformanceTable::builtin();
  simulator::Rng perturb_rng(simulator::derive_seed(u.seed, "performance-perturbation"));
  pair_.clear();
  flying_.clear();
  neighbour_index_.clear();
  neighbours_flown_.clear();
  neighbours_predicted_.clear();
  neighbours_start_.clear();
  neighbour_bounds_ = NeighbourBounds{};
  held_ = HeldPredictions{};
  const double horizon_s = on_grid_after(window_end_s_);

  for (std::size_t i = 0; i < scenario_->aircraft.size(); ++i) {
    const simulator::AircraftInit& init = scenario_->aircraft[i];
    TrafficAircraft nominal = simulator::traffic_of(init, table);
    const bool in_pair = i == a_ || i == b_;
    if (!in_pair) {
      neighbour_index_.push_back(i);
      neighbours_start_.push_back(nominal);
    }
    if (!in_pair && !uncertain_) {
      // Training: the neighbours' flight is their prediction, made once per episode.
      std::optional<Trajectory> t = predictor_.predict(nominal, 0.0, {horizon_s, kSampleDt_s});
      if (!t)
        throw EnvironmentError("scenario " + scenario_->id + ": " + init.callsign +
                               " cannot be flown (integration failed)");
      neighbours_flown_.push_back(std::move(*t));
      continue;
    }
    simulator::PerformanceScaling scaling;
    simulator::AircraftState start = nominal.state;
    if (u.perturb) {
      scaling = simulator::draw_performance_perturbation(perturb_rng);
      start.mass_kg *= scaling.mass;
    }
    Flight f{nominal, init.type, simulator::FlightIntegrator(*nominal.perf, scaling), {}};
    f.flown.id = init.callsign;
    f.flown.alt_quantum_m = init.alt_quantum_m;
    f.flown.t0_s = 0.0;
    f.flown.dt_s = kSampleDt_s;
    f.integrator.reset(0.0, start, nominal.intent);
    f.flown.samples.push_back(simulator::sample_of(f.integrator, 0.0));
    (in_pair ? pair_ : flying_).push_back(std::move(f));
  }
  // pair_ holds A then B whatever their order in the scenario.
  if (a_ > b_) std::swap(pair_[0], pair_[1]);
}

void ConflictEnvironment::fly_period(double t_to_s) {
  const auto fly = [&](Flight& f) {
    for (double t = f.flown.t_end_s() + kSampleDt_s; t <= t_to_s + 1e-9; t += kSampleDt_s) {
      if (f.integrator.advance_to(t) != simulator::IntegrationStatus::kOk)
        throw EnvironmentError("scenario " + scenario_->id + ": " + f.flown.id +
                               " cannot be flown (integration failed at t = " + std::to_string(t) +
                               " s)");
      f.flown.samples.push_back(simulator::sample_of(f.integrator, t));
    }
  };
  for (Flight& f : pair_) fly(f);
  for (Flight& f : flying_) fly(f);
}

TrafficAircraft ConflictEnvironment::observed(const Flight& f) {
  const simulator::AircraftState s = f.integrator.state();
  const double vs = f.integrator.vertical_speed_mps();
  simulator::SurveilledState seen{s.position, s.alt_m, simulator::ground_speed_mps(s, vs),
                                  s.heading_deg};
  TrafficAircraft t = f.nominal;
  if (noise_) {
    seen = simulator::add_surveillance_error(seen, noise_rng_);
    // Reported in 25 ft steps: the separation check's vertical threshold allows for it, so that
    // aircraft on adjacent 300 m levels are not judged in conflict by their rounded reports.
    t.alt_quantum_m = simulator::ft_to_m(25.0);
  }
  t.state.position = seen.position;
  t.state.alt_m = seen.alt_m;
  t.state.tas_mps = std::hypot(seen.gs_mps, vs);
  t.state.heading_deg = seen.track_deg;
  // The predictor knows the filed mass, not a perturbed one.
  t.state.mass_kg = uncertain_ ? f.nominal.state.mass_kg : s.mass_kg;
  t.intent = f.integrator.intent();
  return t;
}

void ConflictEnvironment::observe() {
  const double t = time_s();
  std::vector<policy::Observation>& traffic = episode_.observations;
  traffic.clear();
  traffic.reserve(scenario_->aircraft.size());
  const auto observation_of = [](const TrafficAircraft& a, const std::string& type, double vs) {
    return policy::Observation{a.state.position,
                               a.state.alt_m,
                               simulator::ground_speed_mps(a.state, vs),
                               a.state.heading_deg,
                               vs,
                               type};
  };
  episode_.observed_pair.clear();
  for (const Flight& f : pair_) {
    episode_.observed_pair.push_back(observed(f));
    traffic.push_back(
        observation_of(episode_.observed_pair.back(), f.type, f.integrator.vertical_speed_mps()));
  }
  if (uncertain_) {
    neighbours_predicted_.clear();
    episode_.observed_neighbours.clear();
    const double horizon_s = on_grid_after(window_end_s_ - t);
    for (const Flight& f : flying_) {
      const TrafficAircraft& seen = episode_.observed_neighbours.emplace_back(observed(f));
      traffic.push_back(observation_of(seen, f.type, f.integrator.vertical_speed_mps()));
      std::optional<Trajectory> p = predictor_.predict(seen, t, {horizon_s, kSampleDt_s});
      if (!p)
        throw EnvironmentError("scenario " + scenario_->id + ": " + f.flown.id +
                               " cannot be predicted (integration failed)");
      neighbours_predicted_.push_back(std::move(*p));
    }
  } else {
    const auto k = static_cast<std::size_t>(std::lround(t / kSampleDt_s));
    for (std::size_t n = 0; n < neighbours_flown_.size(); ++n) {
      const simulator::TrajectorySample& s = neighbours_flown_[n].samples.at(k);
      traffic.push_back(policy::Observation{s.position, s.alt_m, s.gs_mps, s.track_deg, s.vs_mps,
                                            scenario_->aircraft[neighbour_index_[n]].type});
    }
  }
  for (std::size_t m = 0; m < 2; ++m)
    episode_.intents[m] = policy::intent_of(episode_.observed_pair[m]);
  episode_.mask =
      actions_.feasible(episode_.observed_pair[0], episode_.observed_pair[1], settings_.band);
}

std::vector<const Trajectory*> ConflictEnvironment::predicted_neighbours() const {
  std::vector<const Trajectory*> out;
  for (const Trajectory& t : uncertain_ ? neighbours_predicted_ : neighbours_flown_)
    out.push_back(&t);
  return out;
}

std::vector<const Trajectory*> ConflictEnvironment::flown_neighbours() const {
  std::vector<const Trajectory*> out;
  if (uncertain_) {
    for (const Flight& f : flying_) out.push_back(&f.flown);
  } else {
    for (const Trajectory& t : neighbours_flown_) out.push_back(&t);
  }
  return out;
}

const Trajectory& ConflictEnvironment::flown(policy::PairMember m) const {
  return pair_[m == policy::PairMember::kA ? 0 : 1].flown;
}

TrafficAircraft ConflictEnvironment::pair_aircraft(policy::PairMember m) const {
  return episode_.observed_pair[m == policy::PairMember::kA ? 0 : 1];
}

StepResult ConflictEnvironment::step(std::size_t index) {
  if (done()) throw std::logic_error("ConflictEnvironment::step after the episode ended");
  if (index >= episode_.mask.size() || !episode_.mask[index])
    throw std::invalid_argument("action " + std::to_string(index) + " is not feasible now");
  const policy::PolicyAction act = actions_.action(index);
  const double t0 = time_s(), t1 = t0 + settings_.period_s;
  if (act.command.kind != simulator::CommandKind::kNone) {
    // In uncertain mode the pilot may still be unable (the mask saw a surveilled state): the
    // period is then flown without it, and the command still counts as given.
    pair_[act.member == policy::PairMember::kA ? 0 : 1].integrator.apply(act.command,
                                                                         settings_.band);
    episode_.commands.push_back({episode_.period, index, act});
  }
  fly_period(t1);
  ++episode_.period;
  const std::vector<const Trajectory*> flown_others = flown_neighbours();
  const bool flown_loss =
      !simulator::check_pair_separation(pair_[0].flown, pair_[1].flown, flown_others, t0, t1)
           .separated;
  observe();
  PeriodOutcome outcome = PeriodOutcome::kFailure;
  if (!flown_loss) {
    const std::vector<const Trajectory*> others = predicted_neighbours();
    const simulator::SeparationVerdict v =
        simulator::check_pair_separation(predictor_, episode_.observed_pair[0],
                                         episode_.observed_pair[1], others, t1, t1, window_end_s_);
    if (v.separated) {
      outcome = PeriodOutcome::kSuccess;
      episode_.resolved = v.pair;
    } else if (episode_.period < settings_.max_periods) {
      outcome = PeriodOutcome::kContinue;
    }
  }
  const double points = period_points(settings_.reward, act.command, episode_.previous_command,
                                      outcome, episode_.period);
  if (act.command.kind != simulator::CommandKind::kNone) episode_.previous_command = act.command;
  StepResult r;
  r.reward = points / settings_.reward.scale;
  r.outcome = outcome;
  r.done = outcome != PeriodOutcome::kContinue;
  episode_.reward += r.reward;
  episode_.outcome = outcome;
  return r;
}

const ConflictEnvironment::NeighbourBounds& ConflictEnvironment::neighbours_at_bounds() {
  if (neighbour_bounds_.period == episode_.period) return neighbour_bounds_;
  const double t = uncertain_ ? time_s() : 0.0;
  const std::vector<TrafficAircraft>& from =
      uncertain_ ? episode_.observed_neighbours : neighbours_start_;
  const simulator::PredictionSettings ps{on_grid_after(window_end_s_ - t), kSampleDt_s};
  const auto predict_at = [&](const simulator::PerformanceScaling& performance) {
    std::vector<Trajectory> out;
    out.reserve(from.size());
    for (TrafficAircraft n : from) {
      n.performance = performance;
      std::optional<Trajectory> p = predictor_.predict(n, t, ps);
      if (!p)
        throw EnvironmentError("scenario " + scenario_->id + ": " + n.id +
                               " cannot be predicted at its performance bounds");
      out.push_back(std::move(*p));
    }
    return out;
  };
  neighbour_bounds_.slowest = predict_at(simulator::kSlowestPerformance);
  neighbour_bounds_.fastest = predict_at(simulator::kFastestPerformance);
  neighbour_bounds_.period = episode_.period;
  return neighbour_bounds_;
}

simulator::SeparationVerdict ConflictEnvironment::verdict_if(std::size_t index,
                                                             Verification verification) {
  const policy::PolicyAction act = actions_.action(index);
  const double t = time_s();
  const simulator::PredictionSettings ps{on_grid_after(window_end_s_ - t), kSampleDt_s};
  // The pair member m predicted at performance p (0 nominal, 1 slowest, 2 fastest), under the
  // action when it is m's; null if the prediction failed. Without the action the prediction is
  // the same for every action of the period: made once (held_).
  constexpr std::array<simulator::PerformanceScaling, 3> kPerformance{
      simulator::PerformanceScaling{}, simulator::kSlowestPerformance,
      simulator::kFastestPerformance};
  std::array<std::optional<Trajectory>, 3> commanded;
  if (held_.period != episode_.period) held_ = HeldPredictions{episode_.period, {}};
  const auto predict = [&](std::size_t m, std::size_t p) -> const Trajectory* {
    TrafficAircraft aircraft = episode_.observed_pair[m];
    aircraft.performance = kPerformance.at(p);
    if (act.command.kind != simulator::CommandKind::kNone &&
        (act.member == policy::PairMember::kA) == (m == 0)) {
      commanded.at(p) = predictor_.what_if(aircraft, act.command, t, ps, nullptr, settings_.band);
      return commanded.at(p) ? &*commanded.at(p) : nullptr;
    }
    HeldPredictions::Slot& slot = held_.slots.at(m).at(p);
    if (!slot.made) slot = {true, predictor_.predict(aircraft, t, ps)};
    return slot.trajectory ? &*slot.trajectory : nullptr;
  };
  const Trajectory* a = predict(0, 0);
  const Trajectory* b = predict(1, 0);
  if (a == nullptr || b == nullptr) return simulator::SeparationVerdict{false, false, {}};
  simulator::SeparationVerdict verdict =
      simulator::check_pair_separation(*a, *b, predicted_neighbours(), t, window_end_s_);
  if (verification == Verification::kNominal || !verdict.separated) return verdict;

  const std::array<const Trajectory*, 2> slowest{predict(0, 1), predict(1, 1)};
  const std::array<const Trajectory*, 2> fastest{predict(0, 2), predict(1, 2)};
  if (slowest[0] == nullptr || slowest[1] == nullptr || fastest[0] == nullptr ||
      fastest[1] == nullptr) {
    verdict.separated = false;
    verdict.prediction_ok = false;
    return verdict;
  }
  const NeighbourBounds& bounds = neighbours_at_bounds();
  for (const std::vector<Trajectory>* neighbours : {&bounds.slowest, &bounds.fastest}) {
    std::vector<const Trajectory*> others;
    others.reserve(neighbours->size());
    for (const Trajectory& n : *neighbours) others.push_back(&n);
    for (const Trajectory* at_a : {slowest[0], fastest[0]}) {
      for (const Trajectory* at_b : {slowest[1], fastest[1]}) {
        if (!simulator::check_pair_separation(*at_a, *at_b, others, t, window_end_s_).separated) {
          verdict.separated = false;
          return verdict;
        }
      }
    }
  }
  return verdict;
}

void ConflictEnvironment::fly_to_window_end() {
  if (!done()) throw std::logic_error("ConflictEnvironment::fly_to_window_end before the end");
  fly_period(on_grid_after(window_end_s_));
}

std::shared_ptr<const ConflictEnvironment::Snapshot> ConflictEnvironment::snapshot() const {
  auto s = std::make_shared<Snapshot>();
  const auto save = [](const Flight& f) {
    return Snapshot::FlightState{f.integrator.t_s(), f.integrator.state(), f.integrator.intent(),
                                 f.flown};
  };
  for (const Flight& f : pair_) s->pair.push_back(save(f));
  for (const Flight& f : flying_) s->flying.push_back(save(f));
  s->neighbours_predicted = neighbours_predicted_;
  s->episode = episode_;
  s->noise_rng = noise_rng_;
  return s;
}

void ConflictEnvironment::restore(const Snapshot& s) {
  const auto load = [](Flight& f, const Snapshot::FlightState& saved) {
    f.integrator.reset(saved.t_s, saved.state, saved.intent);
    f.flown = saved.flown;
  };
  for (std::size_t i = 0; i < pair_.size(); ++i) load(pair_[i], s.pair[i]);
  for (std::size_t i = 0; i < flying_.size(); ++i) load(flying_[i], s.flying[i]);
  neighbours_predicted_ = s.neighbours_predicted;
  neighbour_bounds_ = NeighbourBounds{};
  held_ = HeldPredictions{};
  episode_ = s.episode;
  noise_rng_ = s.noise_rng;
}

}  // namespace atc::trainer
