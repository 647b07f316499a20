// The traffic side of the DDS contract: tracks and flight plans out, clearances in (no DDS types
// here). atc-sim run and atc-latency publish through it.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "atc/simulator/atc_command.hpp"
#include "atc/simulator/scenario.hpp"

namespace atc::simulator::edge {

struct TrackReport {
  std::string track_id, callsign, type;
  std::int64_t time_ns = 0;
  LatLon position;
  double alt_m = 0, alt_quantum_m = 0, gs_mps = 0, track_deg = 0, vs_mps = 0;
};

struct PlanReport {
  std::string callsign, type;
  std::vector<Waypoint> route;
  std::size_t active_waypoint = 1;
  double cleared_alt_m = 0, cleared_cas_mps = 0, offset_m = 0;
  std::int64_t time_ns = 0;
};

struct ClearanceReport {
  std::string callsign, track_id;
  AtcCommand command;
  std::string waypoint;
  std::int64_t issued_time_ns = 0;
  std::string conflict_id, issued_by;
  bool disposed = false;  ///< the clearance was withdrawn (disposed or its writer gone)
};

/// One participant with the track and flight-plan writers and the clearance reader; refusals
/// are logged (warn).
class TrafficDds {
 public:
  TrafficDds(int domain, const std::string& profile);
  ~TrafficDds();
  /// Each returns false (with the reason on stderr, counted) when the sample is refused.
  bool publish(const TrackReport& track);
  /// Waits up to `timeout` for `count` readers of tracks to match, then as long for as many of
  /// plans.
  bool wait_for_readers(std::chrono::milliseconds timeout, std::size_t count = 1) const;
  bool publish(const PlanReport& plan);
  /// Ends the aircraft's track or flight plan: disposed and unregistered, no sample written.
  void end_track(const TrackReport& last);
  void end_plan(const PlanReport& last);
  /// Clearances received since the last call (non-blocking).
  std::vector<ClearanceReport> take_clearances();
  /// From the first call on, atm/health is read: the (instance, processed_through_ns) of each
  /// sample since the last call, waiting up to `timeout` when none is there.
  std::vector<std::pair<std::string, std::int64_t>> take_progress(std::chrono::nanoseconds timeout);
  std::uint64_t refused() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace atc::simulator::edge
