// The ICD's messages and enumerations as plain C++ (docs/ICD.md, idl/atm.idl): what every program
// and library takes and gives. No DDS here: atm_dds converts these to and from the wire, one
// converter per topic. Field names, order and meaning are the IDL's; strings and sequences are
// bounded as idl/icd/include/atc/icd/limits.hpp says (a writer refuses a value over its bound).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace atc::icd {

/// Where a track comes from.
enum class TrackSource { kSimulated, kAdsb, kRadar, kFused };
/// The encounter's geometry: same track, reciprocal or crossing.
enum class Category { kSame, kReciprocal, kCrossing };
/// How a conflict was found: the flight plans' intent, or the state vectors alone.
enum class Method { kIntent, kState };
enum class ConflictState {
  kPredicted,  ///< a loss of separation is predicted
  kResolving,  ///< a cleared command removes it; kept until past the closest approach
  kEnded,      ///< over: written once, then disposed and unregistered
};
/// An instruction (the reference paper's Table 1, and resume own navigation). SI: change is
/// metres for levels and offsets, m/s of CAS for speeds.
enum class CommandKind {
  kNone,
  kClimb,        ///< change = + metres from the cleared level
  kDescend,      ///< change = - metres from the cleared level
  kSpeedUp,      ///< change = + m/s of the CAS target
  kSlowDown,     ///< change = - m/s of the CAS target
  kDirectTo,     ///< skip the active waypoint, fly direct to the one after it
  kOffsetLeft,   ///< change = - metres: parallel offset left of the route
  kOffsetRight,  ///< change = + metres: parallel offset right of the route
  kResume,       ///< resume own navigation: route, filed level, own speed schedule
};
/// How an advisory's ranking was found.
enum class Basis { kDqn, kSearch, kUrgent, kCluster, kPending, kResume };
/// Why an advisory has no verified resolution first.
enum class Unverified {
  kNone,          ///< the first resolution is verified
  kSearching,     ///< a search is under way (Basis::kPending)
  kTooLate,       ///< the loss is nearer than the time to act
  kNoSeparation,  ///< every command that may be given was flown: none separates
  kInstructed,    ///< both aircraft are instructed by earlier conflicts' resolutions
  kNoIntent,      ///< an aircraft of the pair has no flight plan to fly a command on
};
enum class HealthState { kStarting, kRunning, kDegraded };

/// One surveillance report of one aircraft (atm/tracks, keyed by track_id).
struct Track {
  std::string track_id;
  std::string callsign;       ///< empty until identified
  std::uint32_t icao24 = 0;   ///< 0 if unknown
  std::string aircraft_type;  ///< ICAO designator, empty if unknown
  std::int64_t time_ns = 0;   ///< data time of the position, ns since the Unix epoch
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;          ///< pressure altitude
  double alt_quantum_m = 0.0;  ///< reporting resolution: 7.62 (25 ft), 30.48 (100 ft), 0 (exact)
  double gs_mps = 0.0;
  double track_deg = 0.0;
  double vs_mps = 0.0;  ///< + up
  TrackSource source = TrackSource::kSimulated;
  bool operator==(const Track&) const = default;
};

struct Waypoint {
  std::string name;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  bool operator==(const Waypoint&) const = default;
};

/// The intent the predictor flies (atm/flight_plans, keyed by callsign).
struct FlightPlan {
  std::string callsign;
  std::string aircraft_type;
  std::vector<Waypoint> route;
  std::uint16_t active_waypoint = 0;  ///< 0-based index of the TO waypoint
  double cleared_alt_m = 0.0;
  double cleared_cas_mps = 0.0;  ///< 0 = the aircraft's own speed schedule
  double offset_m = 0.0;         ///< lateral offset in force, + right of track
  std::int64_t time_ns = 0;  ///< data time at which this plan (with the commands in force) holds
  bool operator==(const FlightPlan&) const = default;
};

/// A predicted loss of separation between two tracks (atm/conflicts, keyed by conflict_id).
struct Conflict {
  std::string conflict_id;  ///< the two track ids in sorted order joined by '~'
  std::string track_a;
  std::string track_b;
  std::string callsign_a;
  std::string callsign_b;
  std::int64_t detected_time_ns = 0;
  std::int64_t los_time_ns = 0;
  std::int64_t los_end_time_ns = 0;
  std::int64_t cpa_time_ns = 0;
  double cpa_h_m = 0.0;
  double cpa_v_m = 0.0;
  double los_lat_deg = 0.0;  ///< midpoint of the pair at first loss
  double los_lon_deg = 0.0;
  double los_alt_m = 0.0;
  Category category = Category::kSame;
  Method method = Method::kIntent;
  ConflictState state = ConflictState::kPredicted;
  bool operator==(const Conflict&) const = default;
};

/// One ranked command of an advisory.
struct Resolution {
  std::string track_id;  ///< the aircraft to instruct
  std::string callsign;
  CommandKind kind = CommandKind::kNone;
  double change = 0.0;   ///< signed, SI, sign agrees with kind; 0 for none, direct, resume
  double target = 0.0;   ///< the resulting level (m) or CAS (m/s); 0 where not applicable
  std::string waypoint;  ///< direct_to: the fix to fly to
  std::uint16_t waypoint_index = 0;  ///< its index in the FlightPlan route
  float q_value = 0.0F;              ///< the network's value; 0 for search results
  bool verified = false;     ///< fast-time prediction: no loss for either aircraft of the pair
  double min_h_sep_m = 0.0;  ///< the pair's predicted closest approach with it
  double min_v_sep_m = 0.0;
  std::string text;  ///< as a controller says it: "CCA1234 climb to 9800 m"
  bool operator==(const Resolution&) const = default;
};

/// Ranked resolutions of one conflict (atm/advisories, keyed by conflict_id).
struct Advisory {
  std::string conflict_id;
  std::string track_a;
  std::string track_b;
  std::int64_t time_ns = 0;      ///< data time of the picture it was computed from
  std::int64_t los_time_ns = 0;  ///< the conflict's predicted first loss
  Category category = Category::kSame;
  ConflictState state = ConflictState::kPredicted;  ///< kEnded is written before the dispose
  Basis basis = Basis::kDqn;
  Unverified unverified = Unverified::kNone;
  std::string trigger_track_id;  ///< the sample that caused it (kept by republications)
  std::int64_t trigger_time_ns = 0;
  std::vector<Resolution> ranked;  ///< best first
  std::string model_id;            ///< first 12 hex digits of the model file's SHA-256
  std::uint32_t compute_us = 0;    ///< sample arrival (DDS reception timestamp) to publish
  bool operator==(const Advisory&) const = default;
};

/// An instruction actually given; atc-sim obeys it (atm/clearances, keyed by callsign).
struct Clearance {
  std::string callsign;
  std::string track_id;
  CommandKind kind = CommandKind::kNone;
  double change = 0.0;
  double target = 0.0;
  std::string waypoint;
  std::uint16_t waypoint_index = 0;
  std::int64_t issued_time_ns = 0;
  std::string conflict_id;  ///< the advisory it answers, "" if none
  std::string issued_by;
  bool operator==(const Clearance&) const = default;
};

struct ReasonCount {
  std::string reason;
  std::uint64_t count = 0;
  bool operator==(const ReasonCount&) const = default;
};

/// A service's state (atm/health, keyed by instance).
struct ServiceHealth {
  std::string instance;
  std::int64_t time_ns = 0;  ///< wall clock
  std::int64_t data_time_ns = 0;
  /// Data time through which the program has done all its work on its input (work under way
  /// counts its wall time one for one); 0 before any.
  std::int64_t processed_through_ns = 0;
  std::uint32_t tracks = 0;
  std::uint32_t conflicts = 0;
  /// Conflicts whose advisory has no verified resolution first (searches under way excluded).
  std::uint32_t conflicts_unverified = 0;
  std::uint64_t samples_received = 0;
  std::uint64_t samples_processed = 0;
  std::uint64_t rejected_samples = 0;
  std::vector<ReasonCount> rejected_by_reason;
  std::uint64_t advisories_published = 0;
  std::uint32_t p50_compute_us = 0;  ///< over the samples processed in the last minute
  std::uint32_t p99_compute_us = 0;
  std::string model_id;
  HealthState state = HealthState::kStarting;
  std::string state_reason;  ///< why degraded: "no model", "no input for 10 s", "p99 over budget"
  bool operator==(const ServiceHealth&) const = default;
};

}  // namespace atc::icd
