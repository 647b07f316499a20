// One aircraft flown by the point-mass model, integrated by SUNDIALS CVODE, with guidance events.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>

#include "atc/simulator/atc_command.hpp"
#include "atc/simulator/flight_intent.hpp"
#include "atc/simulator/guidance.hpp"
#include "atc/simulator/performance.hpp"

namespace atc::simulator {

/// Fixed controls instead of guidance: for flight-test manoeuvres and closed-form checks.
struct OpenLoopControls {
  double bank_rad = 0.0;
  double vs_mps = 0.0;
  double accel_mps2 = 0.0;
};

/// Integrator tolerances (CVODE BDF, Newton iteration with a dense difference-quotient Jacobian:
/// the guidance loops, time constants of 5 to 20 s, make the problem stiff enough that Adams with
/// fixed-point iteration needed 185 steps per 720 s prediction against BDF's 65).
struct IntegratorTolerances {
  double relative = 1e-6;
  double position_rad = 1e-8;  ///< ~6 cm
  double altitude_m = 1e-3;
  double tas_mps = 1e-4;
  double heading_rad = 1e-6;
  double mass_kg = 1e-2;
  double max_step_s = 60.0;
  double initial_step_s = 1.0;  ///< after each (re)start: skips CVODE's tiny first steps
};

/// Tolerances of fast-time prediction: within 0.5 m horizontally and 0.15 m vertically of a
/// 1e-10 reference over 720 s (30 aircraft, 3 generated scenarios, under a climb), measured.
inline constexpr IntegratorTolerances kPredictionTolerances{.relative = 1e-5};
/// Tolerances of a what-if that verifies a command (atc-advisor): within 46 m horizontally and
/// 8 m vertically of a 1e-10 reference over 630 s (the 100 designed conflicts, both aircraft,
/// climb and descend 600 m, slow down 10 m/s, a 5 NM offset, direct-to), against 4 m and 2.1 m
/// with kPredictionTolerances, in 58 steps against 116, measured. Small beside the 10 km and
/// 300 m minima. The absolute tolerances (about 6 m, 0.1 m, 0.01 m/s, 0.017 degrees, 1 kg)
/// matter after each restart, where the position offsets are near zero: at the flying ones
/// (6 cm) the first steps of each turn are a tenth of a second. Heading's limits the steps of
/// every turn; a heading error decays within the heading loop's 5 s, moving the aircraft by
/// less than a metre (0.006 degrees took 63 steps, 46 m and 13 m).
inline constexpr IntegratorTolerances kVerificationTolerances{.relative = 1e-4,
                                                              .position_rad = 1e-6,
                                                              .altitude_m = 0.1,
                                                              .tas_mps = 1e-2,
                                                              .heading_rad = 3e-4,
                                                              .mass_kg = 1.0};

enum class IntegrationStatus { kOk, kFailed };

/// CVODE's work since reset(), for benchmarks: steps, right-hand sides, and the re-initialisations
/// that events and commands caused.
struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long restarts = 0;
};

/// An aircraft in flight. Waypoint passage (fly-by) and level-off are CVODE root events; a
/// command or event re-initialises the integrator at that instant. Not thread-safe: use one
/// instance per thread (reset() re-uses the CVODE memory).
class FlightIntegrator {
 public:
  explicit FlightIntegrator(const AircraftPerformance& perf, PerformanceScaling scaling = {},
                            IntegratorTolerances tolerances = {});
  ~FlightIntegrator();
  FlightIntegrator(FlightIntegrator&&) noexcept;
  FlightIntegrator& operator=(FlightIntegrator&&) noexcept;
  FlightIntegrator(const FlightIntegrator&) = delete;
  FlightIntegrator& operator=(const FlightIntegrator&) = delete;

  /// Starts from `state` at time t_s flying `intent` (the route must have >= 2 points).
  void reset(double t_s, const AircraftState& state, const FlightIntent& intent);
  /// Re-targets the same integrator at another type (prediction re-uses one per thread).
  void set_performance(const AircraftPerformance& perf, PerformanceScaling scaling = {});
  /// Flies fixed controls (nullopt: back to guidance) from now on.
  void set_open_loop(std::optional<OpenLoopControls> controls);
  /// Applies an ATC command now; a refused command leaves the intent unchanged.
  CommandOutcome apply(const AtcCommand& command, LevelBand band = {});
  /// Replaces the intent now (a flight plan update, a clearance taken over from elsewhere).
  void set_intent(const FlightIntent& intent);

  /// Integrates forward to t_s (>= t_s()); state() is then the state at exactly t_s.
  [[nodiscard]] IntegrationStatus advance_to(double t_s) noexcept;
  /// What sample_at() hands out: the state at t_s and dh/dt there.
  using SampleSink = std::function<void(double t_s, const AircraftState& state, double vs_mps)>;
  /// Integrates forward through the times t_first_s + k dt_s, k = 0..n-1 (t_first_s >= t_s()),
  /// handing the state at each to `sink` from CVODE's interpolant: CVODE is called once per step
  /// and event, not once per time as with advance_to (fast-time prediction). The same states as
  /// advance_to to each time, within CVODE's root-location tolerance. state() is then the state
  /// at the last time.
  [[nodiscard]] IntegrationStatus sample_at(double t_first_s, double dt_s, std::size_t n,
                                            const SampleSink& sink);

  double t_s() const;
  AircraftState state() const;
  const FlightIntent& intent() const;
  VerticalMode vertical_mode() const;
  /// The controls in effect now and the vertical speed they give, for reporting tracks.
  Controls controls() const;
  /// dh/dt now: CVODE's interpolated derivative once a step has been taken since the last
  /// restart (cheap), else the guidance's vertical speed.
  double vertical_speed_mps() const;
  const AircraftPerformance& performance() const;
  /// Root events handled since reset (waypoint passages and level-offs), for tests.
  int waypoint_events() const;
  int level_off_events() const;
  IntegratorStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace atc::simulator
