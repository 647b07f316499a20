// At most one published sample per track per interval: a receiver sends an aircraft's position
// twice a second or more, the service needs one a second.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>

#include "atc/icd/types.hpp"

namespace atc::surveillance {

/// Not thread-safe.
class SampleInterval {
 public:
  /// `min_interval_s`: 0 lets every sample through.
  explicit SampleInterval(double min_interval_s)
      : min_interval_ns_(static_cast<std::int64_t>(min_interval_s * 1e9)) {}

  /// Whether `t` goes out: its track's first sample, or one at least the interval after the
  /// last that went out (data time). A sample older than that one never goes out.
  bool admit(const icd::Track& t);
  /// Forgets a track (it ended): its next sample goes out.
  void forget(const std::string& track_id) { last_ns_.erase(track_id); }

 private:
  std::int64_t min_interval_ns_;
  std::unordered_map<std::string, std::int64_t> last_ns_;
};

}  // namespace atc::surveillance
