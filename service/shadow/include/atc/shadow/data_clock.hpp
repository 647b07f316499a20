// A recording's data clock: the data time at the moment the recorder received a sample, for the
// messages that carry no time of their own publication (a conflict's ENDED).
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace atc::shadow {

/// The recording's data clock: when the recorder received a sample (its wall clock, ns), the
/// newest track data time it had received by then.
class DataClock {
 public:
  /// Every (received_ns, track time_ns) of the recording's tracks, in any order.
  explicit DataClock(std::vector<std::pair<std::int64_t, std::int64_t>> received_and_data_ns);
  /// The data time (ns) at wall time `received_ns`; nullopt before the first track.
  std::optional<std::int64_t> at(std::int64_t received_ns) const;

 private:
  std::vector<std::pair<std::int64_t, std::int64_t>> steps_;  ///< (received, newest data), rising
};

}  // namespace atc::shadow
