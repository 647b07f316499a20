// One SBS-1 feed, line by line: decoded, timed by the receiver's clock (or, for a live feed
// whose lines carry no time, by their reception) and gathered by aircraft into track samples,
// with everything counted.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "atc/icd/types.hpp"
#include "atc/surveillance/receiver_clock.hpp"
#include "atc/surveillance/report_drop.hpp"
#include "atc/surveillance/sbs_message.hpp"
#include "atc/surveillance/sbs_tracker.hpp"

namespace atc::surveillance {

/// What a feed has brought so far.
struct FeedCounts {
  std::uint64_t lines = 0;     ///< blank ones included
  std::uint64_t messages = 0;  ///< MSG lines decoded
  std::uint64_t other = 0;     ///< SEL, ID, AIR, STA, CLK lines
  std::uint64_t samples = 0;   ///< track samples made
  DropCounts drops;            ///< lines refused and positions dropped, by reason
};

/// Not thread-safe: one per feed.
class SbsFeed {
 public:
  /// `iana_zone`: the receiver's time zone (ReceiverClock; throws common::InputError).
  SbsFeed(const std::string& iana_zone, SbsTrackerSettings settings)
      : clock_(iana_zone), tracker_(settings) {}

  /// Takes one line. `received_ns`: when it arrived (UTC ns), for a live feed, whose lines
  /// without a date and time are timed by it; nullopt for a file, whose untimed positions are
  /// dropped (kNoTime). The line's refusal, if any, is in `last_line()`.
  std::optional<icd::Track> on_line(std::string_view line, std::optional<std::int64_t> received_ns);

  const FeedCounts& counts() const { return counts_; }
  const SbsLine& last_line() const { return last_; }
  /// The aircraft heard so far.
  std::size_t aircraft() const { return tracker_.aircraft(); }

 private:
  ReceiverClock clock_;
  SbsTracker tracker_;
  SbsMessage message_;
  SbsLine last_;
  FeedCounts counts_;
};

}  // namespace atc::surveillance
