// The data time at a wall time of the recorder.
#include "atc/shadow/data_clock.hpp"

#include <algorithm>
#include <iterator>

namespace atc::shadow {

DataClock::DataClock(std::vector<std::pair<std::int64_t, std::int64_t>> received_and_data_ns)
    : steps_(std::move(received_and_data_ns)) {
  std::sort(steps_.begin(), steps_.end());
  std::int64_t newest = 0;
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    newest = i == 0 ? steps_[i].second : std::max(newest, steps_[i].second);
    steps_[i].second = newest;
  }
}

std::optional<std::int64_t> DataClock::at(std::int64_t received_ns) const {
  const auto after = std::upper_bound(
      steps_.begin(), steps_.end(), received_ns,
      [](std::int64_t t, const std::pair<std::int64_t, std::int64_t>& s) { return t < s.first; });
  if (after == steps_.begin()) return std::nullopt;
  return std::prev(after)->second;
}

}  // namespace atc::shadow
