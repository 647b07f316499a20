// atc-sim run: flies scenarios one after another on one data clock, publishes what surveillance
// would see, and obeys clearances like a pilot (the pseudo-pilot).
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <thread>

#include "atc/dds/domain.hpp"
#include "atc/simulator/flight_integrator.hpp"
#include "atc/simulator/random.hpp"
#include "atc/simulator/scenario_traffic.hpp"
#include "atc/simulator/uncertainty.hpp"
#include "atc/simulator/units.hpp"
#include "scenario_source.hpp"
#include "sim_commands.hpp"
#include "traffic_dds.hpp"

namespace atc::simulator::app {
namespace {

using edge::ClearanceReport;
using edge::PlanReport;
using edge::TrackReport;
using edge::TrafficDds;

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }

constexpr std::int64_t kNsPerS = 1000000000LL;

std::int64_t wall_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

struct Flight {
  std::string callsign, type;
  FlightIntegrator integrator;
  double alt_quantum_m;
  std::vector<std::pair<double, AtcCommand>> pending;  ///< (scenario time to apply, command)
  TrackReport last_track;
};

PlanReport plan_of(const Flight& f, std::int64_t time_ns) {
  const FlightIntent& in = f.integrator.intent();
  return {f.callsign,         f.type,      in.route, in.active_waypoint, in.cleared_alt_m,
          in.cleared_cas_mps, in.offset_m, time_ns};
}

}  // namespace

int run_run(const RunOptions& options) {
  const int domain = dds::resolve_domain(options.domain);
  const std::vector<Scenario> scenarios = load_scenarios(options.source);
  if (scenarios.empty()) throw InputError("no scenarios to fly");
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  TrafficDds dds(domain, options.profile, "atc-sim");
  const PerformanceTable& table = PerformanceTable::builtin();
  Rng noise_rng(derive_seed(options.source.seed, "surveillance-noise"));
  Rng perturb_rng(derive_seed(options.source.seed, "performance-perturbation"));

  std::int64_t clock_ns = scenarios.front().start_time_ns.value_or(wall_now_ns());
  const auto wall_start = std::chrono::steady_clock::now();
  const std::int64_t data_start_ns = clock_ns;
  std::size_t aircraft_flown = 0, tracks_published = 0, clearances_obeyed = 0;

  for (const Scenario& scenario : scenarios) {
    if (g_stop) break;
    const std::int64_t scenario_start_ns = clock_ns;
    std::vector<Flight> flights;
    for (const AircraftInit& a : scenario.aircraft) {
      TrafficAircraft flown = traffic_of(a, table);
      PerformanceScaling scaling;
      if (options.perturb) {
        scaling = draw_performance_perturbation(perturb_rng);
        flown.state.mass_kg *= scaling.mass;
      }
      Flight f{a.callsign,
               a.type,
               FlightIntegrator(*flown.perf, scaling),
               options.noise ? ft_to_m(25.0) : a.alt_quantum_m,
               {},
               {}};
      f.integrator.reset(0.0, flown.state, flown.intent);
      flights.push_back(std::move(f));
    }
    aircraft_flown += flights.size();
    for (const Flight& f : flights) dds.publish(plan_of(f, clock_ns));
    std::fprintf(stderr, "atc-sim: scenario %s, %zu aircraft, %g s of data time\n",
                 scenario.id.c_str(), flights.size(), options.duration_s);

    const auto n = static_cast<double>(flights.size());
    for (double second = 0.0; second < options.duration_s && !g_stop; second += 1.0) {
      // Clearances: obeyed after the reaction delay; those issued before this scenario ignored.
      for (const ClearanceReport& c : dds.take_clearances()) {
        if (c.disposed || c.issued_time_ns < scenario_start_ns) continue;
        for (Flight& f : flights) {
          if (f.callsign != c.callsign) continue;
          const double issued_s = static_cast<double>(c.issued_time_ns - scenario_start_ns) / 1e9;
          f.pending.emplace_back(std::max(issued_s, second) + options.reaction_delay_s, c.command);
        }
      }
      for (std::size_t i = 0; i < flights.size(); ++i) {
        Flight& f = flights[i];
        const double t = second + static_cast<double>(i) / n;  // spread evenly over the second
        bool plan_changed = false;
        for (auto it = f.pending.begin(); it != f.pending.end();) {
          if (it->first > t) {
            ++it;
            continue;
          }
          if (f.integrator.advance_to(it->first) != IntegrationStatus::kOk)
            throw std::runtime_error("integration failed");
          const CommandOutcome outcome = f.integrator.apply(it->second);
          if (outcome.accepted()) {
            ++clearances_obeyed;
            plan_changed = true;
            std::fprintf(stderr, "atc-sim: %s %s %.1f\n", f.callsign.c_str(),
                         std::string(to_string(it->second.kind)).c_str(), it->second.change);
          } else {
            std::fprintf(stderr, "atc-sim: %s unable: %s\n", f.callsign.c_str(),
                         outcome.refusal.c_str());
          }
          it = f.pending.erase(it);
        }
        const std::size_t active_before = f.integrator.intent().active_waypoint;
        if (f.integrator.advance_to(t) != IntegrationStatus::kOk)
          throw std::runtime_error("integration failed");
        if (f.integrator.intent().active_waypoint != active_before) plan_changed = true;
        const std::int64_t time_ns =
            scenario_start_ns + static_cast<std::int64_t>(std::llround(t * 1e9));
        if (plan_changed) dds.publish(plan_of(f, time_ns));

        const AircraftState s = f.integrator.state();
        const double vs = f.integrator.controls().vs_mps;
        TrackReport r{f.callsign,      f.callsign,
                      f.type,          time_ns,
                      s.position,      s.alt_m,
                      f.alt_quantum_m, std::sqrt(std::max(0.0, s.tas_mps * s.tas_mps - vs * vs)),
                      s.heading_deg,   vs};
        if (options.noise) {
          const SurveilledState seen =
              add_surveillance_error({r.position, r.alt_m, r.gs_mps, r.track_deg}, noise_rng);
          r.position = seen.position;
          r.alt_m = seen.alt_m;
          r.gs_mps = seen.gs_mps;
          r.track_deg = seen.track_deg;
        }
        if (dds.publish(r)) ++tracks_published;
        f.last_track = r;
      }
      clock_ns = scenario_start_ns + static_cast<std::int64_t>((second + 1.0) * 1e9);
      if (!options.fast) {
        const double data_elapsed_s = static_cast<double>(clock_ns - data_start_ns) / 1e9;
        std::this_thread::sleep_until(
            wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(data_elapsed_s / options.rate)));
      }
    }
    // The scenario is over: its tracks and plans end (written, disposed, unregistered).
    for (const Flight& f : flights) {
      dds.end_track(f.last_track);
      dds.end_plan(plan_of(f, clock_ns));
    }
    clock_ns =
        scenario_start_ns + static_cast<std::int64_t>(std::llround(options.duration_s * 1e9));
  }
  std::fprintf(stderr,
               "atc-sim: %zu aircraft flown, %zu tracks published, %zu clearances obeyed, %llu "
               "samples refused\n",
               aircraft_flown, tracks_published, clearances_obeyed,
               static_cast<unsigned long long>(dds.refused()));
  return 0;
}

}  // namespace atc::simulator::app
