// Pacing by the programs downstream (docs/ICD.md, "Pacing"): a program that publishes data
// (atc-sim run, atc-gateway's file sources, atc-replay) sends a sample only when the programs
// named to it have done their work on what came before, by the data time each publishes in
// ServiceHealth.processed_through_ns: as fast as they allow, never ahead.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "atc/dds/participant.hpp"
#include "atc/dds/reader.hpp"

namespace atc::dds {

/// The stall time of a publisher whose consumers may reject samples (atc-gateway, atc-replay):
/// a rejected sample costs at most this much wall time.
inline constexpr double kRejectionStallS = 1.0;

class ProgressPacer {
 public:
  struct Settings {
    std::vector<std::string> instances;  ///< the ServiceHealth instances paced by (none: inactive)
    double margin_s = 1.0;               ///< a sample this far ahead of the slowest of them may go
    /// With everything sent not yet processed and none of them moving for this long (wall s), the
    /// next sample goes anyway: a consumer's progress does not move for a sample it rejects. 0:
    /// wait for ever.
    double stall_s = 0.0;
  };
  /// Reads atm/health on `participant` (which must outlive it) when `settings` name any
  /// instance. `stopping` is asked while waiting: true ends the wait (false returned).
  ProgressPacer(const Participant& participant, Settings settings, std::function<bool()> stopping);

  bool active() const { return !through_ns_.empty(); }
  /// Waits until every paced instance has been heard from (false if stopped first).
  bool wait_for_all();
  /// Waits until a sample at `time_ns` may go: at most the margin ahead of the slowest instance
  /// (the first margin of data goes out at once: nothing has been processed before it), or
  /// everything sent() has been processed by all of them (data with gaps longer than the margin
  /// goes on), or the stall time has passed.
  bool wait_until(std::int64_t time_ns);
  /// A sample at `time_ns` was sent (for the rule above; a publisher that never calls it is paced
  /// by the margin alone).
  void sent(std::int64_t time_ns);
  /// Waits until every paced instance has processed through `time_ns`.
  bool wait_processed(std::int64_t time_ns);
  /// The waits the stall time ended.
  std::uint64_t stalls() const { return stalls_; }

 private:
  std::int64_t slowest_ns() const;
  /// Takes atm/health for up to 100 ms; whether a paced instance moved.
  bool take_progress();
  template <typename Done>
  bool wait(const Done& done, const char* what, bool may_stall);

  std::function<bool()> stopping_;
  std::int64_t margin_ns_;
  std::chrono::steady_clock::duration stall_;
  std::map<std::string, std::int64_t> through_ns_;  ///< -1: not heard yet
  std::optional<Reader<icd::ServiceHealth>> health_;
  std::int64_t first_ns_ = -1;
  std::int64_t last_sent_ns_ = -1;
  std::uint64_t stalls_ = 0;
};

}  // namespace atc::dds
