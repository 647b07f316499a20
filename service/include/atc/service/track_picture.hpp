// The service's track picture: validated tracks, their data clock, flight plans and types.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "atc/icd/types.hpp"
#include "atc/service/aircraft_type_table.hpp"
#include "atc/service/alpha_beta_filter.hpp"
#include "atc/simulator/performance.hpp"

namespace atc::service {

/// One ICD Track sample as the service received it: the track, and when it arrived.
struct TrackSample : icd::Track {
  std::int64_t arrival_ns = 0;  ///< DDS reception time, wall clock ns (latency is measured from it)
};

/// Why a sample was rejected (the ICD's ReasonCount.reason values).
enum class RejectReason {
  kNan,            ///< a NaN or infinite number
  kLatLon,         ///< latitude outside [-90, 90] or longitude outside [-180, 180]
  kAltitude,       ///< altitude below -500 m or above 20,000 m
  kSpeed,          ///< ground speed negative or above 400 m/s
  kTimeBackwards,  ///< not after the track's last accepted sample (a duplicate time included)
  kTimeAhead,      ///< more than max_ahead_s ahead of the data clock
  kWallAhead,      ///< more than max_wall_ahead_s ahead of the wall clock
  kEmptyId,        ///< empty track id
  kTooLong,        ///< a string over its IDL bound (found by the DDS conversion)
};
inline constexpr std::size_t kRejectReasonCount = 9;
inline constexpr std::array<RejectReason, kRejectReasonCount> kAllRejectReasons{
    RejectReason::kNan,       RejectReason::kLatLon,        RejectReason::kAltitude,
    RejectReason::kSpeed,     RejectReason::kTimeBackwards, RejectReason::kTimeAhead,
    RejectReason::kWallAhead, RejectReason::kEmptyId,       RejectReason::kTooLong};

/// The ICD name: nan, latlon, altitude, speed, time_backwards, time_ahead, wall_ahead, empty_id,
/// too_long.
std::string_view to_string(RejectReason reason) noexcept;

/// Rejected samples by reason, indexed by static_cast<std::size_t>(RejectReason).
using RejectionCounts = std::array<std::uint64_t, kRejectReasonCount>;

/// The counts as ServiceHealth.rejected_by_reason carries them: the reasons with any, in
/// kAllRejectReasons' order.
std::vector<icd::ReasonCount> reason_counts(const RejectionCounts& counts);

/// Why a plan is unusable: "<field>: <problem>", e.g. "route[2].lat_deg: outside [-90, 90]";
/// nullopt when it is fine. Checks: empty call sign, NaN or infinite numbers, waypoints outside
/// [-90, 90] / [-180, 180], a route of fewer than 2 points, active_waypoint not in the route,
/// cleared_alt_m outside [-500, 20000], negative cleared_cas_mps.
std::optional<std::string> flight_plan_error(const icd::FlightPlan& plan);

/// The data clock: the median of one time per track, O(log n) per change.
///
/// For an even count it is the upper of the two middle values (index n / 2 of the sorted times):
/// a real sample time, and one that keeps moving with the live tracks when half of them stop
/// reporting (with two tracks and one of them silent, the lower middle would hold the clock, and
/// so the other track, still while the silent one is never stale).
/// Two balanced multisets: low_ holds the n / 2 smallest, high_ the rest; median = min(high_).
class DataClock {
 public:
  void insert(std::int64_t time_ns);
  /// Removes one occurrence of time_ns. Precondition: it is present (aborts otherwise).
  void erase(std::int64_t time_ns) noexcept;
  /// Replaces one occurrence of old_ns by new_ns without allocating. Precondition as erase.
  void replace(std::int64_t old_ns, std::int64_t new_ns) noexcept;
  /// The median, nullopt when empty.
  std::optional<std::int64_t> median_ns() const noexcept;
  std::size_t size() const noexcept { return low_.size() + high_.size(); }

 private:
  void rebalance() noexcept;
  std::multiset<std::int64_t> low_;
  std::multiset<std::int64_t> high_;
};

/// One track of the picture.
struct TrackState {
  TrackSample sample;      ///< the newest accepted sample
  AlphaBetaFilter filter;  ///< smoothed position and velocity, updated with every accepted sample
  std::uint64_t accepted_samples = 0;
  std::int64_t first_time_ns = 0;  ///< data time of its first accepted sample in the picture
};

/// The result of TrackPicture::offer: accepted (the track as updated, and whether it is new) or
/// rejected (the reason). The track reference is valid until the picture next changes.
class OfferResult {
 public:
  static OfferResult accepted(const TrackState& track, bool is_new) noexcept {
    return OfferResult(&track, is_new, RejectReason::kNan);
  }
  static OfferResult rejected(RejectReason reason) noexcept {
    return OfferResult(nullptr, false, reason);
  }
  bool is_accepted() const noexcept { return track_ != nullptr; }
  /// The track; precondition is_accepted() (aborts otherwise).
  const TrackState& track() const noexcept;
  /// Whether the sample started a track (false when rejected).
  bool is_new() const noexcept { return is_new_; }
  /// Why; precondition !is_accepted() (aborts otherwise).
  RejectReason reason() const noexcept;

 private:
  OfferResult(const TrackState* track, bool is_new, RejectReason reason) noexcept
      : track_(track), is_new_(is_new), reason_(reason) {}
  const TrackState* track_;
  bool is_new_;
  RejectReason reason_;
};

/// How the track picture is run (the [picture] section of the configuration).
struct PictureSettings {
  double max_ahead_s = 30;          ///< a sample further ahead of the data clock is rejected, s
  double max_wall_ahead_s = 86400;  ///< a sample further ahead of the wall clock is rejected, s
  double track_timeout_s = 30;      ///< a track further behind the data clock is stale, data s
  /// A sample's vertical rate under this in magnitude is taken as 0 (level), m/s: real feeds
  /// report level aircraft at +-64 ft/min, ADS-B's step.
  double vertical_rate_dead_band_mps = 0;
  AlphaBetaGains gains;                ///< of every track's filter
  double filter_max_gap_s = kMaxGapS;  ///< a longer gap between a track's fixes restarts its filter
  /// The type of the performance table an aircraft of unknown type is flown as, and its ceiling
  /// when the traffic flies above the type's own (0: the type's own).
  std::string fallback_type{simulator::PerformanceTable::kFallbackType};
  double fallback_ceiling_m = 0.0;
  AircraftTypeTable types_by_address;  ///< the deployment's table (aircraft.types_path)
};

/// Which performance figures a track is flown with.
enum class TypeSource {
  kTrack,       ///< the track's own aircraft_type
  kFlightPlan,  ///< the joined flight plan's aircraft_type (the track's is empty or unknown)
  kTypeTable,   ///< the deployment's type table by address (neither of those is known)
  kFallback,    ///< none is known: the fallback type (PictureSettings)
};
struct TrackPerformance {
  const simulator::AircraftPerformance& performance;
  TypeSource source;
  bool is_fallback() const noexcept { return source == TypeSource::kFallback; }
};

/// The service's picture of the traffic: one TrackState per track id, the data clock over them,
/// the flight plans by call sign, and counters of what was received, accepted and rejected.
///
/// offer() checks a sample, in this order, each failure one reason: empty track id (empty_id);
/// time (an integer, so never NaN), lat, lon, alt, alt_quantum, gs, track, vs NaN or infinite
/// (nan); latitude or longitude out of range (latlon); altitude outside [-500, 20000] m
/// (altitude); ground speed outside [0, 400] m/s (speed); a time not after the track's last
/// accepted one (time_backwards: a duplicate time carries nothing new); more than max_ahead_s
/// ahead of the data clock (time_ahead; not checked while the picture is empty, as there is no
/// clock yet); more than max_wall_ahead_s ahead of the wall clock (wall_ahead; replayed history,
/// far behind the wall clock, is fine). Bounds are inclusive: exactly 30 s ahead is accepted.
/// A rejected sample changes nothing but the counters.
///
/// The data clock is DataClock over the newest accepted time of each track; its cost is
/// O(log n) per sample (5,000 tracks at 1 Hz: about 13 comparisons each).
///
/// Not thread-safe: one thread (the service's loop) owns it.
class TrackPicture {
 public:
  using TrackMap = std::map<std::string, TrackState, std::less<>>;

  /// Throws std::invalid_argument naming the setting when one is negative, not finite or above
  /// 1e9 s, the dead band is outside [0, 10] m/s, the filter's longest gap outside (0, 3600] s,
  /// the fallback type is not in `table` or its ceiling is negative, or the gains fail
  /// check_gains(). `table` must outlive the picture.
  explicit TrackPicture(PictureSettings settings = {}, const simulator::PerformanceTable& table =
                                                           simulator::PerformanceTable::builtin());

  /// Checks `sample` (see the class comment) against the data clock and `wall_now_ns` (wall
  /// clock, ns since the Unix epoch), then accepts it (creating or updating its track, its
  /// filter and the clock; a vertical rate within the dead band kept as 0) or rejects it.
  /// noexcept: an allocation failure terminates.
  OfferResult offer(const TrackSample& sample, std::int64_t wall_now_ns) noexcept;

  /// Counts a sample rejected before it reached the picture (too_long, by the DDS conversion)
  /// as received and rejected.
  void count_rejection(RejectReason reason) noexcept;

  /// Removes the tracks whose newest accepted sample is more than track_timeout_s behind the
  /// data clock (as it is when called: removing them may make others stale at the next call)
  /// and returns their ids, oldest first. O(k log n) for k dropped tracks.
  std::vector<std::string> drop_stale();

  /// Removes a track (its DDS instance was disposed or its writer is gone); false if unknown.
  bool remove_track(std::string_view track_id);

  /// The data clock, ns since the Unix epoch; nullopt while the picture is empty.
  std::optional<std::int64_t> data_time_ns() const noexcept { return clock_.median_ns(); }

  /// The track, or nullptr.
  const TrackState* find(std::string_view track_id) const noexcept;
  const TrackMap& tracks() const noexcept { return tracks_; }
  std::size_t size() const noexcept { return tracks_.size(); }
  bool empty() const noexcept { return tracks_.empty(); }

  /// Samples offered plus those counted by count_rejection (= accepted() + rejected()).
  std::uint64_t received() const noexcept { return accepted_ + rejected(); }
  std::uint64_t accepted() const noexcept { return accepted_; }
  std::uint64_t rejected() const noexcept;
  const RejectionCounts& rejected_by_reason() const noexcept { return rejected_by_reason_; }
  std::uint64_t rejected(RejectReason reason) const noexcept {
    return rejected_by_reason_[static_cast<std::size_t>(reason)];
  }

  /// Stores (or replaces) the plan for its call sign, or returns flight_plan_error() and keeps
  /// nothing (counted in rejected_plans()).
  std::optional<std::string> set_flight_plan(icd::FlightPlan plan);
  /// Removes the plan of a call sign (disposed); false if there was none.
  bool remove_flight_plan(std::string_view callsign);
  /// The plan joined to the track by call sign; nullptr when none or the call sign is empty.
  /// The plan filed under `callsign`, if any.
  const icd::FlightPlan* flight_plan(std::string_view callsign) const noexcept;
  const icd::FlightPlan* flight_plan_of(const TrackState& track) const noexcept;
  std::size_t flight_plan_count() const noexcept { return plans_.size(); }
  std::uint64_t rejected_plans() const noexcept { return rejected_plans_; }

  /// The figures the track is flown with: its own type if the table knows it, else its flight
  /// plan's, else the type table's for its address, else the fallback type (unknown types are
  /// never rejected).
  TrackPerformance performance_of(const TrackState& track) const noexcept;

  const PictureSettings& settings() const noexcept { return settings_; }

 private:
  std::optional<RejectReason> check(const TrackSample& sample, const TrackState* track,
                                    std::int64_t wall_now_ns) const noexcept;

  PictureSettings settings_;
  const simulator::PerformanceTable* table_;
  /// The fallback type's figures with its ceiling as set; shared by copies of the picture (a
  /// search's), so that the aircraft flown with it keep a valid pointer.
  std::shared_ptr<const simulator::AircraftPerformance> fallback_;
  std::int64_t max_ahead_ns_;
  std::int64_t max_wall_ahead_ns_;
  std::int64_t track_timeout_ns_;

  TrackMap tracks_;
  DataClock clock_;
  /// (newest accepted time, track id) of every track, oldest first; the ids view tracks_' keys.
  std::set<std::pair<std::int64_t, std::string_view>> by_time_;
  std::map<std::string, icd::FlightPlan, std::less<>> plans_;

  std::uint64_t accepted_ = 0;
  RejectionCounts rejected_by_reason_{};
  std::uint64_t rejected_plans_ = 0;
};

}  // namespace atc::service
