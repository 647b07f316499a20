// The track sample that caused an advice computation, as its advisory carries it (the ICD's
// trigger fields) and as atc-advisor measures compute_us from it.
#pragma once

#include <cstdint>
#include <string>

#include "atc/service/track_picture.hpp"

namespace atc::service {

struct AdviceTrigger {
  std::string track_id;         ///< "" for advice no sample caused (time-driven)
  std::int64_t time_ns = 0;     ///< the sample's data time
  std::int64_t arrival_ns = 0;  ///< its reception time (wall clock)

  static AdviceTrigger of(const TrackSample& sample) {
    return {sample.track_id, sample.time_ns, sample.arrival_ns};
  }
  bool empty() const { return track_id.empty(); }
};

}  // namespace atc::service
