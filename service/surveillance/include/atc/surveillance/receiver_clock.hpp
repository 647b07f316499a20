// A receiver's local civil time turned into UTC: SBS-1 feeds stamp each line with the clock of
// the computer that received it, in its time zone. The zone is an IANA name read from the
// system's time-zone database (tzdata, through Debian's libhowardhinnant-date); the offset found
// for one line is kept for every later line until the zone's rules change it, so a line costs
// a comparison, not a look-up.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "atc/surveillance/sbs_message.hpp"

namespace date {
class time_zone;
}

namespace atc::surveillance {

class ReceiverClock {
 public:
  /// @throws common::InputError naming the zone if the database does not know it.
  explicit ReceiverClock(const std::string& iana_zone = "UTC");

  /// The UTC instant (ns since the Unix epoch) of local time `t`; nullopt if no instant shows
  /// that local time (it falls in the gap when clocks go forward). A local time shown twice
  /// (the hour repeated when clocks go back) is the earlier instant, unless this clock has
  /// already given a later one: then the later (a feed's times go forward).
  std::optional<std::int64_t> utc_ns(const CivilTime& t);

  const std::string& zone_name() const { return zone_name_; }

 private:
  std::string zone_name_;
  const date::time_zone* zone_ = nullptr;
  /// Local seconds [begin, end) over which the offset is the one kept.
  std::int64_t unique_begin_s_ = 0, unique_end_s_ = 0;
  std::int64_t offset_s_ = 0;
  std::int64_t last_utc_ns_ = INT64_MIN;
};

}  // namespace atc::surveillance
