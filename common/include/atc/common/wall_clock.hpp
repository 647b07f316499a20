// The computer's clock as the ICD counts it: nanoseconds since the Unix epoch.
#pragma once

#include <chrono>
#include <cstdint>

namespace atc::common {

/// The wall clock now, ns since the Unix epoch (UTC). Thread safe.
inline std::int64_t wall_clock_ns() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace atc::common
