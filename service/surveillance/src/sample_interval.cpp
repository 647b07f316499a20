// One sample per track per interval.
#include "atc/surveillance/sample_interval.hpp"

namespace atc::surveillance {

bool SampleInterval::admit(const icd::Track& t) {
  const auto [it, first] = last_ns_.try_emplace(t.track_id, t.time_ns);
  if (first) return true;
  if (t.time_ns < it->second + min_interval_ns_ || t.time_ns <= it->second) return false;
  it->second = t.time_ns;
  return true;
}

}  // namespace atc::surveillance
