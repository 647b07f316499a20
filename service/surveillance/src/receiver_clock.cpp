// Local civil time to UTC through the system's time-zone database, the offset kept while it holds.
#include "atc/surveillance/receiver_clock.hpp"

#include <date/tz.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "atc/common/input_error.hpp"

namespace atc::surveillance {
namespace {

using Seconds = std::chrono::seconds;
constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr std::int64_t kNsPerDay = 86'400 * kNsPerS;
// Periods reaching further than this (some 34,000 years) are taken as unbounded: the database's
// first and last periods start and end at the ends of its time line.
constexpr std::int64_t kUnboundedS = std::int64_t{1} << 40;

}  // namespace

ReceiverClock::ReceiverClock(const std::string& iana_zone) : zone_name_(iana_zone) {
  try {
    zone_ = date::locate_zone(iana_zone);
  } catch (const std::runtime_error& e) {
    throw common::InputError({"", 0, "sbs_timezone"},
                             "unknown time zone \"" + iana_zone +
                                 "\" (an IANA name such as Asia/Tokyo or Europe/Zurich; the "
                                 "system's tzdata has them under /usr/share/zoneinfo)");
  }
}

std::optional<std::int64_t> ReceiverClock::utc_ns(const CivilTime& t) {
  const std::int64_t local_ns = t.days * kNsPerDay + t.ns_of_day;
  const std::int64_t local_s =
      local_ns >= 0 ? local_ns / kNsPerS : (local_ns - kNsPerS + 1) / kNsPerS;
  if (local_s >= unique_begin_s_ && local_s < unique_end_s_) {
    last_utc_ns_ = std::max(last_utc_ns_, local_ns - offset_s_ * kNsPerS);
    return local_ns - offset_s_ * kNsPerS;
  }
  const date::local_seconds local{Seconds{local_s}};
  const date::local_info info = zone_->get_info(local);
  if (info.result == date::local_info::nonexistent) return std::nullopt;
  if (info.result == date::local_info::ambiguous) {
    const std::int64_t earlier = local_ns - info.first.offset.count() * kNsPerS;
    const std::int64_t later = local_ns - info.second.offset.count() * kNsPerS;
    const std::int64_t utc = last_utc_ns_ > earlier ? later : earlier;
    last_utc_ns_ = std::max(last_utc_ns_, utc);
    return utc;
  }
  // Unique: the local times this offset alone shows run from its period's start to its end,
  // less the hours its neighbours show too (a repeated hour) or no one shows (a gap).
  const date::sys_info& period = info.first;
  offset_s_ = period.offset.count();
  const std::int64_t period_begin_s = period.begin.time_since_epoch().count();
  const std::int64_t period_end_s = period.end.time_since_epoch().count();
  std::int64_t begin_s = INT64_MIN, end_s = INT64_MAX;
  if (period_begin_s > -kUnboundedS) {
    const date::sys_info before = zone_->get_info(period.begin - Seconds{1});
    begin_s = period_begin_s + std::max(offset_s_, before.offset.count());
  }
  if (period_end_s < kUnboundedS) {
    const date::sys_info after = zone_->get_info(period.end);
    end_s = period_end_s + std::min(offset_s_, after.offset.count());
  }
  unique_begin_s_ = begin_s;
  unique_end_s_ = end_s;
  const std::int64_t utc = local_ns - offset_s_ * kNsPerS;
  last_utc_ns_ = std::max(last_utc_ns_, utc);
  return utc;
}

}  // namespace atc::surveillance
