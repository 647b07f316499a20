// One sample per track per interval.
#include "atc/surveillance/sample_interval.hpp"

#include <algorithm>

namespace atc::surveillance {

bool SampleInterval::admit(const icd::Track& t) {
  newest_ns_ = std::max(newest_ns_, t.time_ns);
  if (++since_forget_ == 4096) {  // the silent tracks, looked for every 4,096 samples
    since_forget_ = 0;
    const std::int64_t before_ns = newest_ns_ - forget_after_ns_;
    std::erase_if(last_ns_, [before_ns](const auto& entry) { return entry.second < before_ns; });
  }
  const auto [it, first] = last_ns_.try_emplace(t.track_id, t.time_ns);
  if (first) return true;
  if (t.time_ns <= it->second || t.time_ns < it->second + min_interval_ns_) return false;
  it->second = t.time_ns;
  return true;
}

}  // namespace atc::surveillance
