// Records already received within a window, by a 64-bit hash of their category and bytes (a false
// match among the few thousand records of a window is of the order of 1e-12), in an open-address
// table whose expired entries are dropped when it is rebuilt: nothing is allocated per record.
#include "atc/surveillance/duplicate_filter.hpp"

#include <algorithm>
#include <cstring>

namespace atc::surveillance {
namespace {

constexpr std::size_t kFirstSize = 4096;

std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDULL;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ULL;
  h ^= h >> 33;
  return h;
}

// A hash of the record, eight bytes at a time; never 0 (the empty slot's mark).
std::uint64_t record_hash(std::uint8_t category, std::span<const std::uint8_t> bytes) {
  std::uint64_t h =
      mix(0x9E3779B97F4A7C15ULL ^ (std::uint64_t{category} << 32U) ^ std::uint64_t{bytes.size()});
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t word = 0;
    std::memcpy(&word, bytes.data() + i, 8);
    h = mix(h ^ word);
  }
  std::uint64_t tail = 0;
  if (i < bytes.size()) std::memcpy(&tail, bytes.data() + i, bytes.size() - i);
  h = mix(h ^ tail ^ 0xA5A5A5A5A5A5A5A5ULL);
  return h == 0 ? 1 : h;
}

}  // namespace

DuplicateFilter::DuplicateFilter(double window_s)
    : window_ns_(static_cast<std::int64_t>(window_s * 1e9)), slots_(kFirstSize) {}

bool DuplicateFilter::fresh(const Slot& s, std::int64_t now_ns) const {
  const std::int64_t apart =
      now_ns > s.received_ns ? now_ns - s.received_ns : s.received_ns - now_ns;
  return s.hash != 0 && apart <= window_ns_;
}

void DuplicateFilter::rebuild(std::int64_t now_ns) {
  std::vector<Slot> old;
  old.swap(slots_);
  std::size_t live = 0;
  for (const Slot& s : old) live += fresh(s, now_ns) ? 1U : 0U;
  std::size_t size = std::max(kFirstSize, old.size());
  while (live * 4 > size) size *= 2;
  slots_.assign(size, Slot{});
  used_ = 0;
  const std::size_t mask = size - 1;
  for (const Slot& s : old) {
    if (!fresh(s, now_ns)) continue;
    std::size_t at = s.hash & mask;
    while (slots_[at].hash != 0) at = (at + 1) & mask;
    slots_[at] = s;
    ++used_;
  }
}

bool DuplicateFilter::seen(std::uint8_t category, std::span<const std::uint8_t> bytes,
                           std::int64_t received_ns) {
  const std::uint64_t hash = record_hash(category, bytes);
  const std::lock_guard lock(mutex_);
  if (used_ * 2 >= slots_.size()) rebuild(received_ns);
  const std::size_t mask = slots_.size() - 1;
  std::size_t at = hash & mask;
  for (; slots_[at].hash != 0; at = (at + 1) & mask) {
    if (slots_[at].hash != hash) continue;
    // Either copy may come first, and captures are not always in time order.
    const bool duplicate = fresh(slots_[at], received_ns);
    slots_[at].received_ns = std::max(slots_[at].received_ns, received_ns);
    return duplicate;
  }
  slots_[at] = {hash, received_ns};
  ++used_;
  return false;
}

}  // namespace atc::surveillance
