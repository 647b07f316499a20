// The service's clocks: data seconds since a zero that the first input sets, on the predictions'
// time grid (a multiple of its step), so that the grid falls on whole multiples in data time too;
// and the times of the newest input, in data time and in wall time.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "atc/service/track_picture.hpp"
#include "atc/service/track_prediction.hpp"

namespace atc::service {

/// The data time (ns since the Unix epoch) of `t_s` on the service clock whose zero is
/// `epoch_ns`.
inline std::int64_t data_time_ns(std::int64_t epoch_ns, double t_s) {
  return epoch_ns + std::llround(t_s * 1e9);
}

class ServiceClock {
 public:
  explicit ServiceClock(double step_s) : step_ns_(std::llround(step_s * 1e9)) {}

  /// `time_ns` in seconds on this clock; the first call sets its zero (time_ns rounded down to
  /// the step).
  double at(std::int64_t time_ns) {
    if (!epoch_ns_) epoch_ns_ = time_ns - ((time_ns % step_ns_) + step_ns_) % step_ns_;
    return seconds_since(*epoch_ns_, time_ns);
  }
  /// `time_ns` in seconds on this clock; 0 while either is unknown.
  double seconds_of(std::optional<std::int64_t> time_ns) const {
    return time_ns && epoch_ns_ ? seconds_since(*epoch_ns_, *time_ns) : 0.0;
  }
  /// The picture's data time (its median clock) in seconds on this clock; 0 while either is
  /// unknown.
  double now_s(const TrackPicture& picture) const { return seconds_of(picture.data_time_ns()); }
  /// `t_s` of this clock in data time (ns since the Unix epoch); from 0 before the zero is set.
  std::int64_t data_time_ns(double t_s) const {
    return atc::service::data_time_ns(epoch_ns_.value_or(0), t_s);
  }
  /// The data time of the clock's zero, once an input set it.
  std::optional<std::int64_t> epoch_ns() const { return epoch_ns_; }

  /// An input came at wall time `wall_now_ns` (ns).
  void input_at(std::int64_t wall_now_ns) { wall_now_ns_ = std::max(wall_now_ns_, wall_now_ns); }
  /// A sample of data time `time_ns` was accepted at wall time `wall_now_ns`.
  void accepted(std::int64_t time_ns, std::int64_t wall_now_ns) {
    newest_accepted_ns_ = std::max(newest_accepted_ns_, time_ns);
    last_accepted_wall_ns_ = wall_now_ns;
  }
  /// The latest wall time an input brought (ns), 0 before the first.
  std::int64_t wall_now_ns() const { return wall_now_ns_; }
  /// The data time of the newest accepted sample (ns), 0 before the first.
  std::int64_t newest_accepted_ns() const { return newest_accepted_ns_; }
  /// The wall time of the last accepted sample (ns), 0 before the first.
  std::int64_t last_accepted_wall_ns() const { return last_accepted_wall_ns_; }

 private:
  std::int64_t step_ns_;
  std::optional<std::int64_t> epoch_ns_;
  std::int64_t wall_now_ns_ = 0;
  std::int64_t newest_accepted_ns_ = 0;
  std::int64_t last_accepted_wall_ns_ = 0;
};

}  // namespace atc::service
