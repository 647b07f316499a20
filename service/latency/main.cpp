// atc-latency: sample-to-advisory latency over real DDS under load (thin main: the options; the
// run in latency_run.cpp).
#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

#include "atc/common/input_error.hpp"
#include "atc/common/program.hpp"
#include "atc/common/stop_signal.hpp"
#include "atc/git_revision.hpp"
#include "latency_run.hpp"

namespace {

constexpr std::string_view kAbout =
    "atc-latency: starts atc-advisor on a private domain (or, with --attach, uses one already "
    "running), publishes over real DDS the tracks and flight plans of N aircraft flown by the "
    "point-mass model in a box up to 1500 km wide (FL200-FL400), each reporting at --update-hz "
    "spread evenly over the period, and plants conflict pairs (replaced by new ones, about 4 "
    "per second; every third a cluster of three converging at one level, which only the "
    "service's search, on its own thread, resolves) so that advisories and searches keep "
    "coming. For each advisory it measures the time from "
    "publishing its trigger sample (trigger_track_id, trigger_time_ns) to receiving it, on "
    "this process's clock; republications (after a background search) are reported apart. "
    "The first --warmup seconds (the service building its picture of N aircraft) are not "
    "measured. --duration counts wall seconds after the warm-up. Progress on stderr; --json "
    "prints the figures as one JSON object on stdout.";

// Declares the options, parses them, runs.
int program(CLI::App& app, int argc, char** argv) {
  const std::atomic<bool>& stop = atc::common::stop_on_signals();
  atc::service::latency::LatencyOptions o;
  app.add_option("--aircraft", o.aircraft, "aircraft in the traffic (>= 2)")->required();
  app.add_option("--update-hz", o.update_hz, "track reports per second per aircraft, (0, 10]")
      ->capture_default_str();
  app.add_option("--duration", o.duration_s, "measured wall seconds, after the warm-up")
      ->capture_default_str();
  app.add_option("--warmup", o.warmup_s, "wall seconds of traffic before measuring")
      ->capture_default_str();
  app.add_option("--profile", o.profile, "Fast DDS XML profile: local, local-udp or local-shm")
      ->capture_default_str();
  app.add_flag("--attach", o.attach,
               "use the atc-advisor already running on --domain (else $ATC_DOMAIN, else 0)");
  app.add_option("--domain", o.domain,
                 "DDS domain id 0..232 (default: a private one, or $ATC_DOMAIN with --attach)");
  app.add_option("--advisor", o.advisor, "the atc-advisor to start")->capture_default_str();
  app.add_option("--model", o.model, "model file for the started atc-advisor (its own default)");
  app.add_option("--config", o.config, "configuration for the started atc-advisor");
  app.add_option("--seed", o.seed, "seed of the traffic")->capture_default_str();
  app.add_flag("--json", o.json, "print the figures as one JSON object on stdout");
  app.add_option("--out", o.out,
                 "CSV file of the advisories measured, one row each: conflict_id, "
                 "trigger_track_id, trigger_time_ns, sent_ns and received_ns (this process's "
                 "monotonic clock), latency_us, compute_us (the service's own figure)");
  app.parse(argc, argv);
  if (const std::string error = atc::service::latency::usage_error(o); !error.empty())
    throw atc::common::UsageError(error);
  try {
    return atc::service::latency::run_latency(o, stop);
  } catch (const std::invalid_argument& e) {
    throw atc::common::InputError(e.what());  // the traffic's settings
  }
}

}  // namespace

int main(int argc, char** argv) {
  return atc::common::run_program("atc-latency", kAbout, {ATC_VERSION, ATC_GIT_REVISION},
                                  [&](CLI::App& app) { return program(app, argc, argv); });
}
