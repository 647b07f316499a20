// Data times to wall-clock due times.
#include "atc/common/playback_pacer.hpp"

#include <algorithm>
#include <thread>

namespace atc::common {

bool PlaybackPacer::wait_until_due(std::int64_t data_time_ns, const std::atomic<bool>& stop) {
  if (stop.load()) return false;
  if (fast_) return true;
  if (!first_ns_) {
    first_ns_ = data_time_ns;
    start_ = Clock::now();
    return true;
  }
  const auto since_ns = static_cast<double>(data_time_ns - *first_ns_) / rate_;
  const Clock::time_point due =
      start_ + std::chrono::nanoseconds(static_cast<std::int64_t>(since_ns));
  while (!stop.load()) {
    const Clock::time_point now = Clock::now();
    if (now >= due) return true;
    std::this_thread::sleep_for(
        std::min<Clock::duration>(due - now, std::chrono::milliseconds(200)));
  }
  return false;
}

}  // namespace atc::common
