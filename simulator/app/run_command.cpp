// atc-sim run: flies scenarios one after another on one data clock, publishes what surveillance
// would see, and obeys clearances like a pilot (the pseudo-pilot).
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <utility>

#include "atc/common/domain.hpp"
#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"
#include "atc/common/stop_signal.hpp"
#include "atc/dds/progress_pacer.hpp"
#include "atc/dds/traffic.hpp"
#include "atc/simulator/icd_reports.hpp"
#include "atc/simulator/random.hpp"
#include "atc/simulator/scenario_flight.hpp"
#include "atc/simulator/uncertainty.hpp"
#include "atc/simulator/units.hpp"
#include "scenario_source.hpp"
#include "sim_commands.hpp"

namespace atc::simulator::app {
namespace {

using dds::TrafficDds;

// The run stops on SIGINT or SIGTERM, or (--controlled) at the end of its control input.
std::atomic<bool> g_input_ended{false};
bool stopping() { return common::stop_on_signals() || g_input_ended; }

std::int64_t wall_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

icd::FlightPlan plan_of(const ScenarioFlight& flight, std::size_t i, std::int64_t time_ns) {
  return flight_plan_report(flight.callsign(i), flight.type(i), flight.integrator(i).intent(),
                            time_ns);
}

// --controlled: "end ID" on standard input ends scenario ID at the next data second (if it is
// still to fly or flying); the end of the input stops the run.
std::mutex g_end_mutex;
std::set<std::string> g_end_requests;
void read_control_lines() {
  std::string line;
  while (std::getline(std::cin, line)) {
    if (line.rfind("end ", 0) == 0 && line.size() > 4) {
      const std::lock_guard<std::mutex> lock(g_end_mutex);
      g_end_requests.insert(line.substr(4));
    } else if (!line.empty()) {
      common::log_warn("control line not understood (want \"end ID\"): {}", line);
    }
  }
  g_input_ended = true;
}
bool end_requested(const std::string& scenario_id) {
  const std::lock_guard<std::mutex> lock(g_end_mutex);
  return g_end_requests.count(scenario_id) != 0;
}

}  // namespace

int run_run(const RunOptions& options) {
  const int domain = common::resolve_domain(options.domain);
  const std::vector<Scenario> scenarios = load_scenarios(options.source);
  if (scenarios.empty()) throw common::InputError("no scenarios to fly");
  common::stop_on_signals();
  TrafficDds dds(domain, options.profile);
  const PerformanceTable& table = PerformanceTable::builtin();
  dds::ProgressPacer pacer(dds.participant(), {options.paced_by, options.pace_margin_s},
                           [] { return stopping(); });
  if (options.controlled) std::thread(read_control_lines).detach();
  if (pacer.active()) {
    if (!pacer.wait_for_all()) return 0;
    // Every paced program reads tracks and plans: none of the first samples goes unheard.
    dds.wait_for_readers(std::chrono::seconds(10), options.paced_by.size());
  }

  std::int64_t clock_ns = scenarios.front().start_time_ns.value_or(wall_now_ns());
  const auto wall_start = std::chrono::steady_clock::now();
  const std::int64_t data_start_ns = clock_ns;
  std::size_t aircraft_flown = 0, tracks_published = 0, clearances_obeyed = 0;
  const bool sleeps = !options.fast && !pacer.active();

  for (const Scenario& scenario : scenarios) {
    if (stopping()) break;
    const std::int64_t scenario_start_ns = clock_ns;
    // Each scenario's own streams: flown alone, it meets the same errors as in its set.
    Rng noise_rng(scenario_seed(options.source.seed, "surveillance-noise", scenario.id));
    Rng perturb_rng(scenario_seed(options.source.seed, "performance-perturbation", scenario.id));
    ScenarioFlight flight(scenario, table, options.perturb ? &perturb_rng : nullptr);
    std::vector<icd::Track> last_tracks(flight.size());
    aircraft_flown += flight.size();
    for (std::size_t i = 0; i < flight.size(); ++i) dds.publish(plan_of(flight, i, clock_ns));
    common::log_info("scenario {}, {} aircraft, {} s of data time", scenario.id, flight.size(),
                     options.duration_s);
    if (options.controlled) {
      std::printf("start %s %lld\n", scenario.id.c_str(),
                  static_cast<long long>(scenario_start_ns));
      std::fflush(stdout);
    }
    double second = 0.0;
    std::vector<PilotAction> actions;
    std::int64_t last_sample_ns = -1;
    for (; second < options.duration_s && !stopping() &&
           !(options.controlled && end_requested(scenario.id));
         second += 1.0) {
      // Clearances: obeyed the reaction delay after they were issued (at once if that has
      // passed); those issued before this scenario are ignored.
      for (const icd::Clearance& c : dds.take_clearances()) {
        if (c.issued_time_ns < scenario_start_ns) continue;
        const std::size_t i = flight.index_of(c.callsign);
        if (i == flight.size()) continue;
        const double issued_s = static_cast<double>(c.issued_time_ns - scenario_start_ns) / 1e9;
        flight.obey_at(i, issued_s + options.reaction_delay_s, {c.kind, c.change});
      }
      for (std::size_t i = 0; i < flight.size() && !stopping(); ++i) {
        const double t = flight.sample_time_s(second, i);
        const std::int64_t time_ns =
            scenario_start_ns + static_cast<std::int64_t>(std::llround(t * 1e9));
        if (pacer.active() && !pacer.wait_until(time_ns)) break;
        actions.clear();
        const FlightStep step = flight.fly_to(i, t, &actions);
        for (const PilotAction& a : actions) {
          if (a.outcome.accepted()) {
            ++clearances_obeyed;
            common::log_info("{} {} {:.1f}", flight.callsign(i), to_string(a.command.kind),
                             a.command.change);
          } else {
            common::log_warn("{} unable: {}", flight.callsign(i), a.outcome.refusal);
          }
        }
        if (step.plan_changed) dds.publish(plan_of(flight, i, time_ns));

        const AircraftState& s = step.state;
        const double vs = step.vs_mps;
        icd::Track r =
            track_report(flight.callsign(i), flight.type(i), time_ns, s, vs,
                         options.noise ? ft_to_m(25.0) : scenario.aircraft[i].alt_quantum_m);
        if (options.controlled)
          std::printf("state %s %lld %.9f %.9f %.3f\n", r.callsign.c_str(),
                      static_cast<long long>(time_ns), s.position.lat_deg, s.position.lon_deg,
                      s.alt_m);
        if (options.noise) {
          const SurveilledState seen = add_surveillance_error(
              {{r.lat_deg, r.lon_deg}, r.alt_m, r.gs_mps, r.track_deg}, noise_rng);
          r.lat_deg = seen.position.lat_deg;
          r.lon_deg = seen.position.lon_deg;
          r.alt_m = seen.alt_m;
          r.gs_mps = seen.gs_mps;
          r.track_deg = seen.track_deg;
        }
        if (dds.publish(r)) ++tracks_published;
        last_tracks[i] = r;
        last_sample_ns = time_ns;
      }
      if (options.controlled) std::fflush(stdout);
      clock_ns = scenario_start_ns + static_cast<std::int64_t>((second + 1.0) * 1e9);
      if (sleeps) {
        const double data_elapsed_s = static_cast<double>(clock_ns - data_start_ns) / 1e9;
        std::this_thread::sleep_until(
            wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(data_elapsed_s / options.rate)));
      }
    }
    // The scenario is over: once its last samples are processed, its tracks and plans end
    // (written, disposed, unregistered).
    if (pacer.active() && last_sample_ns >= 0 && !pacer.wait_processed(last_sample_ns)) break;
    for (std::size_t i = 0; i < flight.size(); ++i) {
      dds.end_track(last_tracks[i]);
      dds.end_plan(plan_of(flight, i, clock_ns));
    }
    clock_ns = scenario_start_ns + static_cast<std::int64_t>(std::llround(second * 1e9));
    if (options.controlled) {
      std::printf("end %s %lld\n", scenario.id.c_str(), static_cast<long long>(clock_ns));
      std::fflush(stdout);
    }
  }
  common::log_info(
      "{} aircraft flown, {} tracks published, {} clearances obeyed, {} samples refused",
      aircraft_flown, tracks_published, clearances_obeyed, dds.refused());
  return 0;
}

}  // namespace atc::simulator::app
