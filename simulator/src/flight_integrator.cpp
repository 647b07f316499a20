// CVODE integration of the point-mass model with guidance, root events and re-initialisation.
#include "atc/simulator/flight_integrator.hpp"

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>

#include "atc/common/contract.hpp"
#include "atc/simulator/point_mass_model.hpp"
#include "atc/simulator/units.hpp"
#include "newton_lu_solver.hpp"

namespace atc::simulator {
namespace {

// State vector: latitude and longitude offsets from the reset point (rad) so that the relative
// tolerance acts on the distance flown, altitude, TAS, heading (rad, continuous), mass.
enum Index : sunindextype { kDLat = 0, kDLon, kAlt, kTas, kHeading, kMass, kStates };
static_assert(kStates == detail::kNewtonSize);

void check(int flag, const char* what) {
  if (flag < 0)
    common::contract_failure("atm_sim", fmt::format("CVODE {} failed with flag {}", what, flag));
}

}  // namespace

struct FlightIntegrator::Impl {
  const AircraftPerformance* perf;
  PerformanceScaling scaling;
  IntegratorTolerances tol;
  SUNContext ctx = nullptr;
  void* cvode = nullptr;
  N_Vector y = nullptr;
  N_Vector abstol = nullptr;
  N_Vector dky = nullptr;  ///< scratch for interpolated derivatives
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  bool initialised = false;

  double t = 0.0;
  double lat0_rad = 0.0, lon0_rad = 0.0;
  FlightIntent intent;
  GuidancePlan plan;
  std::optional<OpenLoopControls> open_loop;
  int waypoint_events = 0;
  int level_off_events = 0;
  IntegratorStats finished;  ///< work of the runs before the current restart

  Impl(const AircraftPerformance& p, PerformanceScaling s, IntegratorTolerances tl)
      : perf(&p), scaling(s), tol(tl) {
    check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
    y = N_VNew_Serial(kStates, ctx);
    // CVODE's fused vector operations: fewer calls per step on a vector this short (measured
    // ~4 % of a what-if). The clones of y have them too (dky: the samples' interpolation).
    check(N_VEnableFusedOps_Serial(y, SUNTRUE), "N_VEnableFusedOps_Serial");
    abstol = N_VClone(y);
    dky = N_VClone(y);
    double* a = N_VGetArrayPointer(abstol);
    a[kDLat] = tol.position_rad;
    a[kDLon] = tol.position_rad;
    a[kAlt] = tol.altitude_m;
    a[kTas] = tol.tas_mps;
    a[kHeading] = tol.heading_rad;
    a[kMass] = tol.mass_kg;
    N_VConst(0.0, y);
    cvode = CVodeCreate(CV_BDF, ctx);
    if (cvode == nullptr) check(-1, "CVodeCreate");
  }

  ~Impl() {
    if (cvode != nullptr) CVodeFree(&cvode);
    if (linear_solver != nullptr) SUNLinSolFree(linear_solver);
    if (jacobian != nullptr) SUNMatDestroy(jacobian);
    if (y != nullptr) N_VDestroy(y);
    if (abstol != nullptr) N_VDestroy(abstol);
    if (dky != nullptr) N_VDestroy(dky);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }

  AircraftState state_from(const double* v) const {
    return {{rad_to_deg(lat0_rad + v[kDLat]), wrap_180(rad_to_deg(lon0_rad + v[kDLon]))},
            v[kAlt],
            v[kTas],
            wrap_360(rad_to_deg(v[kHeading])),
            v[kMass]};
  }

  Controls controls_at(const double* v) const {
    if (open_loop) {
      return {open_loop->bank_rad, open_loop->vs_mps, open_loop->accel_mps2, SpeedHold::kCas};
    }
    return guidance_controls(lat0_rad + v[kDLat], lon0_rad + v[kDLon], v[kAlt], v[kTas],
                             v[kHeading], v[kMass], plan, *perf, scaling);
  }

  static int rhs(sunrealtype, N_Vector yv, N_Vector ydot, void* user) {
    const auto* self = static_cast<const Impl*>(user);
    const double* v = N_VGetArrayPointer(yv);
    double* d = N_VGetArrayPointer(ydot);
    const Controls c = self->controls_at(v);
    const StateRates r = point_mass_rates(self->lat0_rad + v[kDLat], v[kAlt], v[kTas], v[kHeading],
                                          v[kMass], c, *self->perf);
    d[kDLat] = r.lat_rad_s;
    d[kDLon] = r.lon_rad_s;
    d[kAlt] = r.h_mps;
    d[kTas] = r.tas_mps2;
    d[kHeading] = r.heading_rad_s;
    d[kMass] = r.mass_kgps;
    return 0;
  }

  // g[0]: distance to go minus the fly-by anticipation (leg switch); g[1]: level-off.
  static int roots(sunrealtype, N_Vector yv, sunrealtype* g, void* user) {
    const auto* self = static_cast<const Impl*>(user);
    const double* v = N_VGetArrayPointer(yv);
    g[0] = 1.0;
    g[1] = 1.0;
    if (self->open_loop) return 0;
    const LegGeometry& leg = self->plan.leg;
    if (leg.has_next_leg) {
      g[0] = leg_to_go_m(leg, self->lat0_rad + v[kDLat], self->lon0_rad + v[kDLon]) -
             leg.turn_anticipation_m;
    }
    if (self->plan.mode != VerticalMode::kLevel) g[1] = v[kAlt] - self->plan.cleared_alt_m;
    return 0;
  }

  // CVODE's counters of the current run (since the last CVodeInit / CVodeReInit).
  IntegratorStats current() const {
    IntegratorStats s;
    if (!initialised) return s;
    CVodeGetNumSteps(cvode, &s.steps);
    CVodeGetNumRhsEvals(cvode, &s.rhs_evaluations);
    return s;
  }

  void restart() {
    const IntegratorStats run = current();
    finished.steps += run.steps;
    finished.rhs_evaluations += run.rhs_evaluations;
    ++finished.restarts;
    if (!initialised) {
      check(CVodeInit(cvode, rhs, t, y), "CVodeInit");
      check(CVodeSVtolerances(cvode, tol.relative, abstol), "CVodeSVtolerances");
      jacobian = SUNDenseMatrix(kStates, kStates, ctx);
      linear_solver = detail::make_newton_lu_solver(ctx);
      if (linear_solver == nullptr) check(-1, "make_newton_lu_solver");
      check(CVodeSetLinearSolver(cvode, linear_solver, jacobian), "CVodeSetLinearSolver");
      check(CVodeSetUserData(cvode, this), "CVodeSetUserData");
      check(CVodeRootInit(cvode, 2, roots), "CVodeRootInit");
      check(CVodeSetMaxNumSteps(cvode, 20000), "CVodeSetMaxNumSteps");
      check(CVodeSetMaxStep(cvode, tol.max_step_s), "CVodeSetMaxStep");
      check(CVodeSetNoInactiveRootWarn(cvode), "CVodeSetNoInactiveRootWarn");
      initialised = true;
    } else {
      check(CVodeReInit(cvode, t, y), "CVodeReInit");
    }
    check(CVodeSetInitStep(cvode, tol.initial_step_s), "CVodeSetInitStep");
  }

  // Re-bases the position offsets on the current point (keeps them small) and restarts.
  void rebase_and_restart() {
    double* v = N_VGetArrayPointer(y);
    lat0_rad += v[kDLat];
    lon0_rad += v[kDLon];
    v[kDLat] = 0.0;
    v[kDLon] = 0.0;
    restart();
  }

  void make_plan() {
    plan = make_guidance_plan(intent, state_from(N_VGetArrayPointer(y)), *perf, scaling);
  }

  // A flight started on a leg whose fly-by point is already behind it (from a track a moment
  // newer than its plan, or a new intent) has switched legs, as the FMS would have at that point:
  // the root finder sees only sign changes, and from past the point it would fly the leg on for
  // ever instead of turning.
  void sequence_passed_legs() {
    if (open_loop) return;
    const double* v = N_VGetArrayPointer(y);
    while (plan.leg.has_next_leg &&
           leg_to_go_m(plan.leg, lat0_rad + v[kDLat], lon0_rad + v[kDLon]) <=
               plan.leg.turn_anticipation_m) {
      ++waypoint_events;
      intent.direct_from.reset();
      ++intent.active_waypoint;
      make_plan();
    }
  }

  void handle_roots() {
    int found[2] = {0, 0};
    check(CVodeGetRootInfo(cvode, found), "CVodeGetRootInfo");
    double* v = N_VGetArrayPointer(y);
    if (found[0] != 0 && plan.leg.has_next_leg) {
      ++waypoint_events;
      intent.direct_from.reset();
      ++intent.active_waypoint;
      plan.leg = make_leg(intent, state_from(v));
    }
    if (found[1] != 0 && plan.mode != VerticalMode::kLevel) {
      ++level_off_events;
      v[kAlt] = intent.cleared_alt_m;
      plan.mode = VerticalMode::kLevel;
    }
    rebase_and_restart();
  }
};

FlightIntegrator::FlightIntegrator(const AircraftPerformance& perf, PerformanceScaling scaling,
                                   IntegratorTolerances tolerances)
    : impl_(std::make_unique<Impl>(perf, scaling, tolerances)) {}
FlightIntegrator::~FlightIntegrator() = default;
FlightIntegrator::FlightIntegrator(FlightIntegrator&&) noexcept = default;
FlightIntegrator& FlightIntegrator::operator=(FlightIntegrator&&) noexcept = default;

void FlightIntegrator::reset(double t_s, const AircraftState& state, const FlightIntent& intent) {
  Impl& m = *impl_;
  m.t = t_s;
  m.lat0_rad = deg_to_rad(state.position.lat_deg);
  m.lon0_rad = deg_to_rad(state.position.lon_deg);
  double* v = N_VGetArrayPointer(m.y);
  v[kDLat] = 0.0;
  v[kDLon] = 0.0;
  v[kAlt] = state.alt_m;
  v[kTas] = state.tas_mps;
  v[kHeading] = deg_to_rad(state.heading_deg);
  v[kMass] = state.mass_kg;
  m.intent = intent;
  m.open_loop.reset();
  m.waypoint_events = 0;
  m.level_off_events = 0;
  m.make_plan();
  m.sequence_passed_legs();
  m.restart();
  m.finished = {};  // the counters start with this aircraft
}

void FlightIntegrator::set_performance(const AircraftPerformance& perf,
                                       PerformanceScaling scaling) {
  impl_->perf = &perf;
  impl_->scaling = scaling;
  if (!impl_->intent.route.empty()) impl_->make_plan();
}

void FlightIntegrator::set_open_loop(std::optional<OpenLoopControls> controls) {
  impl_->open_loop = controls;
  impl_->rebase_and_restart();
}

CommandOutcome FlightIntegrator::apply(const AtcCommand& command, LevelBand band) {
  CommandOutcome outcome = apply_command(command, impl_->intent, state(), *impl_->perf, band);
  if (outcome.accepted()) set_intent(*outcome.intent);
  return outcome;
}

void FlightIntegrator::set_intent(const FlightIntent& intent) {
  impl_->intent = intent;
  impl_->make_plan();
  impl_->sequence_passed_legs();
  impl_->rebase_and_restart();
}

IntegrationStatus FlightIntegrator::advance_to(double t_s) noexcept {
  Impl& m = *impl_;
  while (m.t < t_s) {
    sunrealtype t_reached = m.t;
    const int flag = CVode(m.cvode, t_s, m.y, &t_reached, CV_NORMAL);
    if (flag < 0) return IntegrationStatus::kFailed;
    m.t = t_reached;
    if (flag == CV_ROOT_RETURN) m.handle_roots();
  }
  return IntegrationStatus::kOk;
}

IntegrationStatus FlightIntegrator::sample_at(double t_first_s, double dt_s, std::size_t n,
                                              const SampleSink& sink) {
  Impl& m = *impl_;
  const auto time_of = [&](std::size_t k) { return t_first_s + dt_s * static_cast<double>(k); };
  std::size_t k = 0;
  for (; k < n && time_of(k) <= m.t; ++k) sink(time_of(k), state(), vertical_speed_mps());
  if (k == n) return IntegrationStatus::kOk;
  const double t_last = time_of(n - 1);
  double* at = N_VGetArrayPointer(m.dky);
  while (true) {
    sunrealtype t_reached = m.t;
    const int flag = CVode(m.cvode, t_last, m.y, &t_reached, CV_ONE_STEP);
    if (flag < 0) return IntegrationStatus::kFailed;
    // The times this step (up to the event, if one came) passed, from the step's interpolant.
    for (; k < n && time_of(k) <= t_reached; ++k) {
      if (CVodeGetDky(m.cvode, time_of(k), 0, m.dky) < 0) return IntegrationStatus::kFailed;
      const AircraftState s = m.state_from(at);
      if (CVodeGetDky(m.cvode, time_of(k), 1, m.dky) < 0) return IntegrationStatus::kFailed;
      sink(time_of(k), s, at[kAlt]);
    }
    if (k == n) {  // the state at the last time, as advance_to(t_last) leaves it
      if (CVodeGetDky(m.cvode, t_last, 0, m.y) < 0) return IntegrationStatus::kFailed;
      m.t = t_last;
      // An event after t_last: found again by the next advance, from this state.
      if (flag == CV_ROOT_RETURN) m.rebase_and_restart();
      return IntegrationStatus::kOk;
    }
    m.t = t_reached;
    if (flag == CV_ROOT_RETURN) m.handle_roots();
  }
}

double FlightIntegrator::t_s() const { return impl_->t; }
AircraftState FlightIntegrator::state() const {
  return impl_->state_from(N_VGetArrayPointer(impl_->y));
}
const FlightIntent& FlightIntegrator::intent() const { return impl_->intent; }
VerticalMode FlightIntegrator::vertical_mode() const { return impl_->plan.mode; }
Controls FlightIntegrator::controls() const {
  return impl_->controls_at(N_VGetArrayPointer(impl_->y));
}

double FlightIntegrator::vertical_speed_mps() const {
  Impl& m = *impl_;
  if (m.current().steps == 0) return controls().vs_mps;
  if (CVodeGetDky(m.cvode, m.t, 1, m.dky) < 0) return controls().vs_mps;
  return N_VGetArrayPointer(m.dky)[kAlt];
}
const AircraftPerformance& FlightIntegrator::performance() const { return *impl_->perf; }
int FlightIntegrator::waypoint_events() const { return impl_->waypoint_events; }
int FlightIntegrator::level_off_events() const { return impl_->level_off_events; }
IntegratorStats FlightIntegrator::stats() const {
  const IntegratorStats run = impl_->current();
  return {impl_->finished.steps + run.steps, impl_->finished.rhs_evaluations + run.rhs_evaluations,
          impl_->finished.restarts};
}

}  // namespace atc::simulator
