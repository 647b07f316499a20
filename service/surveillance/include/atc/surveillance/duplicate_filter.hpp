// Records already received, for the sources of one redundancy group (the two LANs of a dual
// feed deliver each record twice, byte for byte): a record is a duplicate when the same bytes of
// the same category came within the window before. Shared by the group's feeds.
#pragma once

#include <cstdint>
#include <mutex>
#include <span>
#include <unordered_map>

namespace atc::surveillance {

/// Thread-safe: the group's sources call it from their own threads.
class DuplicateFilter {
 public:
  /// `window_s`: how long (reception time) a record is remembered.
  explicit DuplicateFilter(double window_s)
      : window_ns_(static_cast<std::int64_t>(window_s * 1e9)) {}

  /// True if the record (`category`, `bytes`) was already received within the window before
  /// `received_ns`; else remembers it and returns false.
  bool seen(std::uint8_t category, std::span<const std::uint8_t> bytes, std::int64_t received_ns);

 private:
  std::mutex mutex_;
  std::int64_t window_ns_;
  std::unordered_map<std::uint64_t, std::int64_t> last_ns_;  ///< by the record's hash
  std::int64_t pruned_ns_ = 0;
};

}  // namespace atc::surveillance
