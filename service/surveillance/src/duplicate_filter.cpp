// Records already received within a window, by a 64-bit hash of their category and bytes (FNV-1a:
// a false match among the few thousand records of a window is of the order of 1e-12).
#include "atc/surveillance/duplicate_filter.hpp"

#include <algorithm>

namespace atc::surveillance {

bool DuplicateFilter::seen(std::uint8_t category, std::span<const std::uint8_t> bytes,
                           std::int64_t received_ns) {
  std::uint64_t hash = 14695981039346656037ULL;
  const auto mix = [&hash](std::uint8_t b) {
    hash ^= b;
    hash *= 1099511628211ULL;
  };
  mix(category);
  for (const std::uint8_t b : bytes) mix(b);
  const std::lock_guard lock(mutex_);
  if (received_ns - pruned_ns_ > window_ns_) {
    std::erase_if(last_ns_, [&](const auto& e) { return received_ns - e.second > window_ns_; });
    pruned_ns_ = received_ns;
  }
  const auto [at, inserted] = last_ns_.try_emplace(hash, received_ns);
  if (inserted) return false;
  // Either copy may come first, and captures are not always in time order.
  const std::int64_t apart_ns =
      received_ns > at->second ? received_ns - at->second : at->second - received_ns;
  at->second = std::max(at->second, received_ns);
  return apart_ns <= window_ns_;
}

}  // namespace atc::surveillance
