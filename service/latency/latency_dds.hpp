// atc-latency's listening side: atm/advisories and atm/health as plain structs (no DDS types
// here; latency_dds.cpp is the one file that includes them; tracks and flight plans go out
// through atm_traffic_dds).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "latency_record.hpp"

namespace atc::service::latency {

/// The figures of one atm/health sample that the run reports.
struct HealthHeard {
  std::int64_t time_ns = 0;  ///< the service's wall clock
  std::uint64_t samples_received = 0;
  std::uint32_t p50_compute_us = 0, p99_compute_us = 0;
  std::string state, state_reason;
};

/// One participant with the advisory and health readers. take_*() from one thread.
class LatencyDds {
 public:
  /// Throws dds::DdsError.
  LatencyDds(int domain, const std::string& profile);
  ~LatencyDds();
  LatencyDds(const LatencyDds&) = delete;
  LatencyDds& operator=(const LatencyDds&) = delete;

  /// Waits up to `timeout` for advisories; each is stamped with monotonic_ns() when taken.
  std::vector<AdvisoryHeard> take_advisories(std::chrono::milliseconds timeout);
  /// The newest health sample waiting, if any (non-blocking).
  std::optional<HealthHeard> take_health();
  /// Waits up to `timeout` for the service's advisory writer, then as long for its health one.
  bool wait_for_service(std::chrono::milliseconds timeout) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace atc::service::latency
