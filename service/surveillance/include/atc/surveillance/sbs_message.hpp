// One line of an SBS-1 (BaseStation) feed, as dump1090 serves it on port 30003: 22
// comma-separated fields, CRLF or LF. Only MSG lines carry aircraft data; SEL, ID, AIR, STA and
// CLK lines are recognised and carry nothing we use.
//
//   MSG,type,session,aircraft,HEX,flight,date_gen,time_gen,date_log,time_log,callsign,alt,gs,
//   track,lat,lon,vr,squawk,alert,emergency,spi,on_ground
//
// Units as the format has them: feet, knots, degrees, feet per minute. Flags are -1 (or 1) for
// set, 0 for clear, empty for not reported. Dates and times are the receiver's local civil time.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "atc/surveillance/report_drop.hpp"

namespace atc::surveillance {

/// A civil date and time as a clock shows it, with no zone: days since 1970-01-01 of that
/// calendar, and nanoseconds since its midnight.
struct CivilTime {
  std::int64_t days = 0;
  std::int64_t ns_of_day = 0;
  bool operator==(const CivilTime&) const = default;
};

/// A MSG line's fields (each empty field absent).
struct SbsMessage {
  int type = 0;                   ///< transmission type 1 to 8
  std::uint32_t address = 0;      ///< the 24-bit address
  bool non_icao = false;          ///< the address came with dump1090's '~' (not an ICAO address)
  std::optional<CivilTime> time;  ///< generated (fields 7-8), else logged (9-10)
  std::string callsign;           ///< trimmed; empty if not reported
  std::optional<double> alt_ft, gs_kt, track_deg, lat_deg, lon_deg, vr_fpm;
  std::string squawk;  ///< four octal digits, empty if not reported
  std::optional<bool> alert, emergency, spi, on_ground;
};

/// What a line was.
enum class SbsLineKind : std::uint8_t {
  kMessage,  ///< a MSG line: `message` holds it
  kOther,    ///< SEL, ID, AIR, STA or CLK: nothing for a track
  kBlank,    ///< an empty line
  kDropped,  ///< refused: `drop` says why, `field` which (1-based; 0: the line as a whole)
};

struct SbsLine {
  SbsLineKind kind = SbsLineKind::kBlank;
  Drop drop = Drop::kMalformed;
  int field = 0;
};

/// Decodes one line (without or with its CR, LF or CRLF) into `message` (overwritten; valid only
/// when the result is kMessage). Dates run from 1970 to 2199; others are malformed. Values are
/// checked against the ICD's limits: a latitude of 123 is kLatLon, a NaN kNan, an altitude beyond
/// the limits kAltitude, a ground speed beyond them or a track outside 0-360 kSpeed, a call sign
/// over 8 characters kTooLong.
SbsLine parse_sbs_line(std::string_view line, SbsMessage& message);

}  // namespace atc::surveillance
