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
  /// `min_interval_s`: 0 lets every sample through that is newer than its track's last.
  /// A track with no sample for `forget_after_s` of data time is forgotten (its next sample goes
  /// out), so that a gateway running for weeks keeps only the tracks it hears now.
  explicit SampleInterval(double min_interval_s, double forget_after_s = 600.0)
      : min_interval_ns_(static_cast<std::int64_t>(min_interval_s * 1e9)),
        forget_after_ns_(static_cast<std::int64_t>(forget_after_s * 1e9)) {}

  /// Whether `t` goes out: its track's first sample, or one at least the interval after the
  /// last that went out (data time). A sample older than that one never goes out.
  bool admit(const icd::Track& t);
  /// Forgets a track whose instance ended: its next sample goes out whatever its time.
  void forget(const std::string& track_id) { last_ns_.erase(track_id); }
  /// The tracks remembered.
  std::size_t tracks() const { return last_ns_.size(); }

 private:
  std::int64_t min_interval_ns_;
  std::int64_t forget_after_ns_;
  std::unordered_map<std::string, std::int64_t> last_ns_;
  std::int64_t newest_ns_ = 0;
  std::uint32_t since_forget_ = 0;
};

}  // namespace atc::surveillance
