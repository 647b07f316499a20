// atc-latency's listening side: atm/advisories as heard, and atm/health (tracks and flight plans
// go out through dds::TrafficDds).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "atc/icd/types.hpp"
#include "latency_record.hpp"

namespace atc::service::latency {

/// One participant with the advisory and health readers. take_*() from one thread.
class LatencyDds {
 public:
  /// Throws dds::DdsError.
  LatencyDds(int domain, const std::string& profile);
  ~LatencyDds();
  LatencyDds(const LatencyDds&) = delete;
  LatencyDds& operator=(const LatencyDds&) = delete;

  /// Waits up to `timeout` for advisories; each is stamped with monotonic_ns() when taken.
  std::vector<ReceivedAdvisory> take_advisories(std::chrono::milliseconds timeout);
  /// The newest health sample waiting, if any (non-blocking).
  std::optional<icd::ServiceHealth> take_health();
  /// Waits up to `timeout` for the service's advisory writer, then as long for its health one.
  bool wait_for_service(std::chrono::milliseconds timeout) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace atc::service::latency
