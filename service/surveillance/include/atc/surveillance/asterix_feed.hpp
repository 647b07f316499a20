// One ASTERIX source, datagram by datagram: blocks read with the source's editions, records
// dropped when a redundant twin already brought them, target reports timed (a time of day
// joined to the reception's date, across midnight), placed (a radar plot by its radar's
// configured position), checked for age and limits, and made into ICD track samples, one
// track per address (else per SAC/SIC/track number), with the instances a track leaves ended.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "atc/icd/types.hpp"
#include "atc/surveillance/asterix_report.hpp"
#include "atc/surveillance/duplicate_filter.hpp"
#include "atc/surveillance/report_drop.hpp"
#include "atc/surveillance/stereographic.hpp"

namespace atc::surveillance {

/// A radar's position (WGS-84; height of the antenna above mean sea level, m).
struct SensorPosition {
  double lat_deg = 0.0, lon_deg = 0.0, height_m = 0.0;
};

/// An SDPS's system reference point (WGS-84, degrees): the origin of the oblique stereographic
/// plane (EPSG 9809, scale 1, no false origin) its I062/100 positions are on.
struct SystemReference {
  double lat_deg = 0.0, lon_deg = 0.0;
};

struct AsterixFeedSettings {
  /// The edition of each category the source sends ("2.1"); absent: the newest known.
  std::map<std::uint8_t, std::string> editions;
  /// CAT048 radars by SAC * 256 + SIC: a plot of one not listed has no position (no_position).
  std::map<std::uint16_t, SensorPosition> sensors;
  /// SDPSs by SAC * 256 + SIC: a CAT062 track of one listed, without I062/105, is placed from its
  /// I062/100; of one not listed, it has no position (no_position).
  std::map<std::uint16_t, SystemReference> systems;
  /// The altitude quantum (m) where a report does not give one (CAT062): 7.62, 25 ft.
  double alt_quantum_m = 7.62;
  /// A report older than this when received is stale, dropped (s).
  double max_data_age_s = 10.0;
  /// A report further than this ahead of its reception is dropped (time_ahead, s).
  double max_ahead_s = 30.0;
  /// Times of day are joined to this day (its midnight, UTC ns) instead of the reception's, and
  /// their age is not judged (a recording replayed live); nullopt: the reception's day.
  std::optional<std::int64_t> date_ns;
  /// A track not reported for this long (data time) is forgotten (s).
  double forget_after_s = 600.0;
};

/// What a source has brought.
struct AsterixCounts {
  std::uint64_t datagrams = 0;
  std::uint64_t blocks = 0;
  std::uint64_t service_blocks = 0;  ///< CAT034, CAT065: recognised, skipped
  std::uint64_t records = 0;         ///< records read (duplicates included)
  std::uint64_t reports = 0;         ///< target reports (duplicates excluded)
  std::uint64_t samples = 0;
  std::uint64_t ended = 0;  ///< track instances ended
  DropCounts drops;         ///< records and reports refused, by reason
};

/// Who reported a track: the category and the SAC/SIC of the sensor or system.
struct ReportOrigin {
  std::uint8_t category = 0, sac = 0, sic = 0;
  bool operator==(const ReportOrigin&) const = default;
};

/// What one datagram gave: samples, and track ids whose instances are to be ended (after the
/// samples: a track's last report goes out, then its end), each with its origin.
struct AsterixOutput {
  std::vector<icd::Track> samples;
  std::vector<ReportOrigin> origins;  ///< each sample's
  std::vector<std::string> ended;
  std::vector<ReportOrigin> ended_origins;  ///< each ended track's
  void clear() {
    samples.clear();
    origins.clear();
    ended.clear();
    ended_origins.clear();
  }
};

/// Not thread-safe: one per source (the duplicate filter may be shared by a redundancy group).
class AsterixFeed {
 public:
  /// @throws common::InputError for an edition this build does not know (key "edition").
  AsterixFeed(AsterixFeedSettings settings, std::shared_ptr<DuplicateFilter> duplicates);

  /// Takes one datagram received at `received_ns` (UTC ns: the capture's timestamp, or the wall
  /// clock), appending to `out`.
  void on_datagram(std::span<const std::uint8_t> datagram, std::int64_t received_ns,
                   AsterixOutput& out);

  const AsterixCounts& counts() const { return counts_; }
  /// Data ages (reception minus report time, s) of the timed reports since the last call (stale
  /// ones included), moved out.
  std::vector<double> take_data_ages();
  /// What was wrong with the last malformed datagram, for the log.
  const std::string& last_error() const { return last_error_; }

 private:
  struct TrackState {
    std::int64_t time_ns = 0;
    double alt_m = 0.0;
  };
  void on_report(const asterix::TargetReport& r, std::int64_t received_ns, AsterixOutput& out);
  void forget_silent(std::int64_t now_ns);

  AsterixFeedSettings settings_;
  std::map<std::uint8_t, asterix::Edition> editions_;
  std::map<std::uint16_t, ObliqueStereographic> system_planes_;  ///< settings_.systems'
  std::shared_ptr<DuplicateFilter> duplicates_;
  AsterixCounts counts_;
  std::vector<double> ages_s_;
  std::string last_error_;
  /// By sensor and identity (category, SAC, SIC in the top 24 bits; an address with bit 32, or a
  /// track number): two sensors of one source reporting an address are two reports.
  std::unordered_map<std::uint64_t, TrackState> tracks_;
  /// The identity a sensor's track number last went out under, by sensor and number.
  std::unordered_map<std::uint64_t, std::uint64_t> numbered_;
  std::int64_t forgot_ns_ = 0;
};

/// The UTC instant (ns) of time of day `tod_s` (s since midnight UTC) nearest `reference_ns`:
/// a time of day near 86,399 s received just after midnight belongs to the day before.
std::int64_t join_time_of_day(double tod_s, std::int64_t reference_ns);

/// The WGS-84 position of a radar plot: slant range `rho_m` and azimuth `theta_deg` from
/// `radar`, at altitude `alt_m` (the plot's; its barometric altitude stands in for its height).
/// On a sphere of the Earth's Gaussian radius at the radar's latitude.
std::optional<std::pair<double, double>> polar_to_wgs84(const SensorPosition& radar, double rho_m,
                                                        double theta_deg, double alt_m);

}  // namespace atc::surveillance
