// The ICD's bounds (idl/atm.idl's string<N> and sequence<T, N>) as named constants, and the
// validity limits of the values beside them (docs/ICD.md): what a writer refuses as over-long,
// what a reader refuses as impossible. atm_dds checks at compile time that the generated types
// carry the same string bounds.
#pragma once

#include <cstddef>

namespace atc::icd {

// String bounds, in characters.
inline constexpr std::size_t kTrackIdChars = 24;      ///< Track.track_id and every track id field
inline constexpr std::size_t kCallsignChars = 8;      ///< every callsign field
inline constexpr std::size_t kAircraftTypeChars = 4;  ///< an ICAO type designator
inline constexpr std::size_t kWaypointChars = 8;      ///< a fix's name
inline constexpr std::size_t kConflictIdChars = 49;   ///< two track ids joined by '~'
inline constexpr std::size_t kResolutionTextChars = 96;
inline constexpr std::size_t kModelIdChars = 16;
inline constexpr std::size_t kIssuedByChars = 16;
inline constexpr std::size_t kReasonChars = 15;       ///< ReasonCount.reason
inline constexpr std::size_t kInstanceChars = 64;     ///< ServiceHealth.instance
inline constexpr std::size_t kStateReasonChars = 64;  ///< ServiceHealth.state_reason

// Sequence bounds, in elements.
inline constexpr std::size_t kRouteWaypoints = 128;   ///< FlightPlan.route
inline constexpr std::size_t kRankedResolutions = 8;  ///< Advisory.ranked
inline constexpr std::size_t kReasonCounts = 16;      ///< ServiceHealth.rejected_by_reason

// Validity limits of a track or a flight plan (WGS-84, SI).
inline constexpr double kMinLatDeg = -90.0;
inline constexpr double kMaxLatDeg = 90.0;
inline constexpr double kMinLonDeg = -180.0;
inline constexpr double kMaxLonDeg = 180.0;
inline constexpr double kMinAltM = -500.0;  ///< pressure altitude, m
inline constexpr double kMaxAltM = 20000.0;
inline constexpr double kMaxGsMps = 400.0;  ///< ground speed (and a scenario's airspeed), m/s

}  // namespace atc::icd
