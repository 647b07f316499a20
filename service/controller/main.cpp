// atc-controller: a scripted controller that clears verified advice after a delay (thin main).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "atc/common/domain.hpp"
#include "atc/common/input_error.hpp"
#include "atc/common/program.hpp"
#include "atc/common/stop_signal.hpp"
#include "atc/git_revision.hpp"
#include "controller_dds.hpp"

namespace {

constexpr std::string_view kAbout =
    "A scripted controller for demos and tests. For each advisory on atm/advisories whose "
    "first resolution is verified and new for its conflict (resume included), it publishes "
    "that resolution on atm/clearances after --delay data seconds (the data clock: the newest "
    "time on atm/tracks, atm/flight_plans and atm/advisories), as a controller accepting the "
    "advice would; a pending one is dropped if the conflict ends or the advice changes first. "
    "One clearance per call sign: a new one replaces the one in force. When an aircraft's "
    "flight plan is disposed (or its writer is gone), its clearance is disposed and "
    "unregistered. Stopping (SIGINT, SIGTERM) does not withdraw clearances already given: "
    "they are instructions in force. Prints one line per clearance on stdout, "
    "\"HH:MM:SS clear <instruction> (conflict <id>)\", and one per clearance ended, "
    "\"HH:MM:SS end <instruction> (flight plan ended)\", in data time (UTC).";

// Declares the options, parses them, runs.
int program(CLI::App& app, int argc, char** argv) {
  const std::atomic<bool>& stop = atc::common::stop_on_signals();
  double delay_s = 10.0;
  std::optional<std::int64_t> domain;
  std::string profile = atc::dds::kDefaultProfile;
  std::string issued_by = "atc-controller";
  app.add_option("--delay", delay_s, "data seconds from an advisory to its clearance (>= 0)")
      ->capture_default_str();
  app.add_option("--domain", domain, "DDS domain id 0..232 (default: $ATC_DOMAIN, else 0)");
  app.add_option("--profile", profile,
                 "Fast DDS XML participant profile (deploy/dds/NAME.xml; $ATC_DDS_PROFILES "
                 "names their directory)")
      ->capture_default_str();
  app.add_option("--issued-by", issued_by, "name written into each clearance (at most 16 chars)")
      ->capture_default_str();
  std::string pace_with;
  app.add_option("--pace-with", pace_with,
                 "act in step with the atc-advisor of this atm/health instance: wait on its "
                 "health, and publish this controller's own (instance: --issued-by) with the data "
                 "time through which it has acted, never ahead of the service's processed_through "
                 "(atc-loop; atc-sim run --paced-by)");
  app.parse(argc, argv);
  if (!std::isfinite(delay_s) || delay_s < 0.0) {
    std::ostringstream given;
    given << delay_s;
    throw atc::common::UsageError("--delay: " + given.str() +
                                  " is not a finite number of seconds >= 0");
  }
  atc::service::controller::run_controller({.domain_id = atc::common::resolve_domain(domain),
                                            .profile = profile,
                                            .delay_s = delay_s,
                                            .issued_by = issued_by,
                                            .pace_with = pace_with},
                                           stop, std::cout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return atc::common::run_program("atc-controller", kAbout, {ATC_VERSION, ATC_GIT_REVISION},
                                  [&](CLI::App& app) { return program(app, argc, argv); });
}
