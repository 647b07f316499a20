// atc-latency's bookkeeping: when each track sample was published, which advisories came back
// for which trigger, and the figures made from them.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace atc::service::latency {

/// The one clock both ends of a measurement are read on (this process, monotonic), ns.
inline std::int64_t monotonic_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// Track samples as published: (track id, data time) -> when it was written.
class PublishLog {
 public:
  void add(const std::string& track_id, std::int64_t time_ns, std::int64_t sent_ns);
  /// When the sample was written, if it was ours.
  std::optional<std::int64_t> sent_ns(const std::string& track_id, std::int64_t time_ns) const;
  std::uint64_t size() const { return size_; }

 private:
  /// Per track, (data time, sent) in publishing order (data times increase).
  std::unordered_map<std::string, std::vector<std::pair<std::int64_t, std::int64_t>>> tracks_;
  std::uint64_t size_ = 0;
};

/// One atm/advisories sample as received.
struct ReceivedAdvisory {
  std::string conflict_id, trigger_track_id;
  std::int64_t trigger_time_ns = 0;
  std::int64_t received_ns = 0;  ///< monotonic_ns() when taken
  std::uint32_t compute_us = 0;  ///< the service's own figure (arrival to publish)
  bool ended = false;            ///< state CONFLICT_ENDED: the advisory's end, not advice
  bool first_verified = false;   ///< ranked[0].verified
  bool any_verified = false;     ///< some resolution verified
};

/// Nearest-rank percentiles of a set of microsecond figures (all 0 when empty).
struct Percentiles {
  std::uint64_t count = 0;
  double p50_us = 0, p99_us = 0, max_us = 0;
};
Percentiles percentiles_of(const std::vector<double>& values_us);

/// One counted advisory (a first publication for its trigger), as `--out` writes it.
struct MeasuredAdvisory {
  std::string conflict_id, trigger_track_id;
  std::int64_t trigger_time_ns = 0;
  std::int64_t sent_ns = 0, received_ns = 0;  ///< monotonic_ns() of the trigger and the advisory
  std::uint32_t compute_us = 0;
};

/// What the advisories say about latency.
struct LatencyFigures {
  /// First publication per (advisory, trigger), trigger published in the measured window.
  Percentiles latency;
  /// Later publications with the same trigger (after a background search), from the trigger.
  Percentiles republication;
  Percentiles compute;         ///< the service's compute_us of the publications counted in latency
  std::uint64_t excluded = 0;  ///< no trigger, or a trigger this run did not publish
  std::uint64_t warmup = 0;    ///< triggered before the measured window (republications too)
  std::uint64_t ended = 0;     ///< ENDED samples (not advice)
  std::uint64_t first_verified = 0;  ///< counted publications whose first resolution is verified
  /// Counted publications with a verified resolution that is not first (a rule violation).
  std::uint64_t verified_not_first = 0;
  std::vector<MeasuredAdvisory> measured;  ///< the publications counted in latency, as heard
};

/// Matches each advisory to the sample that triggered it. Triggers with a data time before
/// `measured_from_ns` count as warm-up.
LatencyFigures analyse(const PublishLog& log, const std::vector<ReceivedAdvisory>& heard,
                       std::int64_t measured_from_ns);

}  // namespace atc::service::latency
