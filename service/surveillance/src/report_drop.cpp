// The names of the reasons a report is dropped.
#include "atc/surveillance/report_drop.hpp"

#include <numeric>

namespace atc::surveillance {

std::string_view drop_name(Drop d) {
  switch (d) {
    case Drop::kMalformed:
      return "malformed";
    case Drop::kNan:
      return "nan";
    case Drop::kLatLon:
      return "latlon";
    case Drop::kAltitude:
      return "altitude";
    case Drop::kSpeed:
      return "speed";
    case Drop::kTooLong:
      return "too_long";
    case Drop::kBadTime:
      return "bad_time";
    case Drop::kNoTime:
      return "no_time";
    case Drop::kTimeBackwards:
      return "time_backwards";
    case Drop::kTimeAhead:
      return "time_ahead";
    case Drop::kNoVelocity:
      return "no_velocity";
    case Drop::kNoAltitude:
      return "no_altitude";
    case Drop::kOnGround:
      return "on_ground";
    case Drop::kUnknownCategory:
      return "unknown_cat";
    case Drop::kStale:
      return "stale";
    case Drop::kDuplicate:
      return "duplicate";
    case Drop::kNoPosition:
      return "no_position";
    case Drop::kNoIdentity:
      return "no_identity";
  }
  return "unknown";
}

std::uint64_t DropCounts::total() const {
  return std::accumulate(by_reason.begin(), by_reason.end(), std::uint64_t{0});
}

}  // namespace atc::surveillance
