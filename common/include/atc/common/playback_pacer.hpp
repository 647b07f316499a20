// Recorded data played on its own timing: at R times real time from its first time, or at once.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>

namespace atc::common {

/// Paces a file's samples (a capture, SBS-1 lines, a recording) by their data times. Not thread
/// safe: one per file being played.
class PlaybackPacer {
 public:
  /// `rate` > 0: times real time; `fast`: no pacing at all.
  PlaybackPacer(double rate, bool fast) : rate_(rate), fast_(fast) {}

  /// Sleeps until the sample of `data_time_ns` is due: the first at once, each later one when
  /// the wall clock has run (its data time - the first's) / rate since then; a time earlier than
  /// one already played is due at once. Wakes to look at `stop` at least every 200 ms. Returns
  /// false if `stop` was set.
  bool wait_until_due(std::int64_t data_time_ns, const std::atomic<bool>& stop);

 private:
  using Clock = std::chrono::steady_clock;
  double rate_;
  bool fast_;
  std::optional<std::int64_t> first_ns_;
  Clock::time_point start_;
};

}  // namespace atc::common
