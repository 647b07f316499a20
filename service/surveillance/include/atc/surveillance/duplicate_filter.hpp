// Records already received, for the sources of one redundancy group (the two LANs of a dual
// feed deliver each record twice, byte for byte): a record is a duplicate when the same bytes of
// the same category came within the window before. Shared by the group's feeds.
#pragma once

#include <cstdint>
#include <mutex>
#include <span>
#include <vector>

namespace atc::surveillance {

/// Thread-safe: the group's sources call it from their own threads.
class DuplicateFilter {
 public:
  /// `window_s`: how long (reception time) a record is remembered.
  explicit DuplicateFilter(double window_s);

  /// True if the record (`category`, `bytes`) was already received within the window before (or
  /// after) `received_ns`; else remembers it and returns false.
  bool seen(std::uint8_t category, std::span<const std::uint8_t> bytes, std::int64_t received_ns);

 private:
  struct Slot {
    std::uint64_t hash = 0;  ///< 0: never used
    std::int64_t received_ns = 0;
  };
  bool fresh(const Slot& s, std::int64_t now_ns) const;
  /// Rebuilds the table with its fresh entries, twice as large if they fill a quarter of it.
  void rebuild(std::int64_t now_ns);

  std::mutex mutex_;
  std::int64_t window_ns_;
  std::vector<Slot> slots_;  ///< open addressing, linear probing; a power of two long
  std::size_t used_ = 0;     ///< slots ever filled since the last rebuild
};

}  // namespace atc::surveillance
