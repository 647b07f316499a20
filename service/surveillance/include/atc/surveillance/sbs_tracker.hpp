// SBS-1 messages of each aircraft gathered into ICD track samples: a receiver sends position,
// velocity, identity and altitude in separate messages (MSG 1 to 8); a sample is made for each
// new airborne position (MSG 3) with the aircraft's latest velocity (MSG 4), if that is fresh.
//
// Identity: the track id is the address in upper-case hex (ICD "Time and identity"); an address
// dump1090 marks as not an ICAO one ('~': TIS-B, anonymous) is kept apart as "nonicao/HEX", with
// icao24 0, so that it is never taken for (or fused with) the aircraft holding that ICAO address.
// The call sign is the latest MSG 1's, trimmed. A squawk is not an identity: it is not used.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>

#include "atc/icd/types.hpp"
#include "atc/surveillance/report_drop.hpp"
#include "atc/surveillance/sbs_message.hpp"

namespace atc::surveillance {

struct SbsTrackerSettings {
  /// A position goes out with the latest velocity only if that is at most this old (s).
  double max_velocity_age_s = 5.0;
  /// The altitudes' reporting resolution (m): 7.62 (25 ft) as ADS-B reports them.
  double alt_quantum_m = 7.62;
  /// An aircraft not heard for this long (data time) is forgotten, so that a feed running for
  /// weeks keeps only the aircraft it hears now.
  double forget_after_s = 600.0;
};

/// Not thread-safe: one per feed.
class SbsTracker {
 public:
  explicit SbsTracker(SbsTrackerSettings settings = {}) : settings_(settings) {}

  /// Takes message `m`, stamped `time_ns` (UTC ns; nullopt when the line had no time): the track
  /// sample its position makes, or nullopt (a message without a position, or a dropped position,
  /// its reason counted in `drops`).
  std::optional<icd::Track> on_message(const SbsMessage& m, std::optional<std::int64_t> time_ns,
                                       DropCounts& drops);

  /// The aircraft heard and not forgotten (any message).
  std::size_t aircraft() const { return aircraft_.size(); }

 private:
  struct Velocity {
    double gs_kt = 0.0, track_deg = 0.0, vr_fpm = 0.0;
    std::int64_t time_ns = 0;
  };
  struct Aircraft {
    std::int64_t heard_ns = 0;  ///< the newest time of its messages (0: none timed)
    std::string callsign;
    std::optional<Velocity> velocity;
    std::optional<std::int64_t> last_position_ns;
    double last_lat_deg = 0.0, last_lon_deg = 0.0;
  };

  /// Forgets the aircraft not heard for settings_.forget_after_s (every 4,096 messages).
  void forget_silent();

  SbsTrackerSettings settings_;
  std::unordered_map<std::uint64_t, Aircraft> aircraft_;  ///< by address, bit 24: non-ICAO
  std::int64_t newest_ns_ = 0;
  std::uint32_t since_forget_ = 0;
};

/// The track id of an address as the ICD gives it ("4CA7A8"), or "nonicao/4CA7A8".
std::string sbs_track_id(std::uint32_t address, bool non_icao);

}  // namespace atc::surveillance
