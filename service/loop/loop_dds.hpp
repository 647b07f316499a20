// atc-loop's DDS edge: what the service and the controller published, heard as a display would,
// and recorded.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "advice_summary.hpp"
#include "atc/service/track_picture.hpp"
#include "atc/simulator/atc_command.hpp"
#include "atc/simulator/geodesy.hpp"

namespace atc::service::loop {

/// One atm/conflicts sample.
struct ConflictSeen {
  std::string conflict_id;
  std::int64_t detected_time_ns = 0, los_time_ns = 0;
  bool ended = false;  ///< state ENDED, or disposed, or its writer gone
};

/// One atm/advisories sample (times in ns of data time).
struct AdvisorySeen {
  AdvisoryHeard heard;  ///< its times still to be made relative to the scenario (t_s = 0 here)
  std::int64_t time_ns = 0, los_time_ns = 0;
  std::int64_t heard_ns = 0;  ///< the newest data time atc-loop knew when it took it
};

/// One atm/clearances sample.
struct ClearanceSeen {
  std::string callsign, track_id, conflict_id;
  simulator::AtcCommand command;
  std::int64_t issued_time_ns = 0;
};

/// What one take() brought, each topic in arrival order: atm/tracks as the service was told
/// where the aircraft were, atm/flight_plans as it was told their intent.
struct LoopHeard {
  std::vector<ConflictSeen> conflicts;
  std::vector<AdvisorySeen> advisories;
  std::vector<ClearanceSeen> clearances;
  std::vector<TrackSample> tracks;
  std::vector<icd::FlightPlan> plans;
};

/// A participant with readers of atm/conflicts, atm/advisories and atm/clearances that keep
/// every change of an instance until taken (history depth 32: a display's keep-last 1 may see
/// only the last of a burst), and of atm/tracks and atm/flight_plans (the ICD's QoS, as the
/// service reads them). With
/// a record directory, each conflict, advisory and clearance sample with data is also appended,
/// as atc-echo prints it, to DIR/conflicts.jsonl, advisories.jsonl and clearances.jsonl (tracks
/// are not recorded: 30 aircraft give 27,000 a scenario). Not thread-safe.
class LoopDds {
 public:
  /// Throws dds::DdsError or dds::ConfigError; std::runtime_error if a record file cannot be
  /// opened.
  LoopDds(int domain, const std::string& profile, const std::string& record_dir);
  ~LoopDds();
  LoopDds(const LoopDds&) = delete;
  LoopDds& operator=(const LoopDds&) = delete;

  /// Waits up to `timeout` for an advisory, then takes what waits on all three.
  LoopHeard take(std::chrono::milliseconds timeout);
  /// Waits up to `timeout` for the service's and the controller's writers to match.
  bool wait_for_writers(std::chrono::milliseconds timeout) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace atc::service::loop
