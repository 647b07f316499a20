// The traffic side of the DDS contract: tracks and flight plans out, clearances in (atc-sim run
// and atc-latency publish through it).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "atc/dds/participant.hpp"
#include "atc/icd/types.hpp"

namespace atc::dds {

/// One participant with the track and flight-plan writers and the clearance reader; refusals
/// are logged (warn) and counted.
class TrafficDds {
 public:
  TrafficDds(int domain, const std::string& profile);
  ~TrafficDds();
  TrafficDds(const TrafficDds&) = delete;
  TrafficDds& operator=(const TrafficDds&) = delete;

  /// Each returns false (with the reason logged, counted) when the sample is refused.
  bool publish(const icd::Track& track);
  bool publish(const icd::FlightPlan& plan);
  /// Waits up to `timeout` for `count` readers of tracks to match, then as long for as many of
  /// plans.
  bool wait_for_readers(std::chrono::milliseconds timeout, std::size_t count = 1) const;
  /// Ends the aircraft's track or flight plan: disposed and unregistered, no sample written.
  void end_track(const icd::Track& last);
  void end_plan(const icd::FlightPlan& last);
  /// The clearances given since the last call (non-blocking); one withdrawn (disposed, or its
  /// writer gone) is not among them.
  std::vector<icd::Clearance> take_clearances();
  /// Its participant (for a ProgressPacer).
  const Participant& participant() const;
  std::uint64_t refused() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace atc::dds
