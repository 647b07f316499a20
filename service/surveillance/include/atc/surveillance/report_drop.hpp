// Why a surveillance report (an SBS-1 line, an ASTERIX record) was not turned into a track
// sample: the reasons counted by the decoders and the trackers, by the names the gateway's
// health and summary give them (docs/ICD.md, rejection reasons).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace atc::surveillance {

enum class Drop : std::uint8_t {
  kMalformed,        ///< not a line or record of the format (fields, lengths, syntax)
  kNan,              ///< a number that is not finite
  kLatLon,           ///< a latitude or longitude out of range
  kAltitude,         ///< an altitude outside the ICD's limits
  kSpeed,            ///< a ground speed below 0 or above the ICD's limit, a track outside 0-360
  kTooLong,          ///< a call sign longer than the ICD's bound
  kBadTime,          ///< a date or time that names no instant (a local time in a DST gap)
  kNoTime,           ///< a position without a time to give it
  kTimeBackwards,    ///< a position older than the aircraft's last one
  kTimeAhead,        ///< a live report timed too far ahead of the wall clock
  kNoVelocity,       ///< a position without a velocity fresh enough to go with it
  kNoAltitude,       ///< a position without an altitude
  kOnGround,         ///< a position on the ground (surface traffic is not advised on)
  kUnknownCategory,  ///< an ASTERIX block of a category this gateway does not read
  kStale,            ///< a report older than the source's maximum data age when received
  kDuplicate,        ///< a record already received (the other LAN of a redundant pair)
  kNoPosition,       ///< a report without a position that can be used (a radar not configured)
  kNoIdentity,       ///< a report with neither a Mode S address nor a track number
};
inline constexpr std::size_t kDropKinds = 18;

/// The reason's name (at most icd::kReasonChars characters).
std::string_view drop_name(Drop d);

/// Counts by reason.
struct DropCounts {
  std::array<std::uint64_t, kDropKinds> by_reason{};
  void add(Drop d) { ++by_reason.at(static_cast<std::size_t>(d)); }
  std::uint64_t operator[](Drop d) const { return by_reason.at(static_cast<std::size_t>(d)); }
  std::uint64_t total() const;
};

}  // namespace atc::surveillance
