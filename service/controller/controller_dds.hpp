// atc-controller's DDS edge: advisories, flight plans and tracks in, clearances out.
#pragma once

#include <atomic>
#include <iosfwd>
#include <string>

#include "atc/dds/profiles.hpp"

namespace atc::service::controller {

/// What the controller runs with (its command line, resolved).
struct ControllerOptions {
  int domain_id = 0;                           ///< resolved by common::resolve_domain()
  std::string profile = dds::kDefaultProfile;  ///< Fast DDS XML participant profile
  double delay_s = 10.0;  ///< data seconds from an advisory to its clearance, >= 0
  std::string issued_by = "atc-controller";  ///< Clearance.issued_by (at most its IDL bound)
  /// When set, the controller acts in step with this atc-advisor instance (atm/health key): it
  /// waits on that instance's health rather than on advisories, and publishes its own atm/health
  /// (instance `issued_by`) with processed_through_ns the data time through which it has acted,
  /// never ahead of the service's own (atc-sim run --paced-by waits for both).
  std::string pace_with;
};

/// Runs the scripted controller (ClearanceScheduler) on one participant until `stop` is true
/// (checked at least every 100 ms): reads atm/advisories, atm/flight_plans and atm/tracks on
/// this thread (the data clock is the newest time_ns seen on the three, ignoring times more than
/// 24 h ahead of the wall clock), writes each clearance due on atm/clearances and ends
/// (end_instance: dispose and unregister) the clearance of an aircraft whose flight plan is
/// disposed or whose plan's writer is gone. With `pace_with`, also as ControllerOptions says.
/// Writes one line per clearance given or ended to `out` (cleared_line, ended_line), flushed;
/// problems go to stderr. Clearances in force are left in force when it returns. Throws
/// dds::ConfigError (bad profile, an over-long `issued_by`) or dds::DdsError at start-up; nothing
/// after.
void run_controller(const ControllerOptions& options, const std::atomic<bool>& stop,
                    std::ostream& out);

}  // namespace atc::service::controller
