// OpenSky state vectors in a file (../shared/realdata/opensky_switzerland_2018/): JSON or CSV,
// gzip or not, in OpenSky's own columns and units or as the `traffic` library exports them, read
// whole into track samples in data time order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "atc/icd/types.hpp"
#include "atc/surveillance/report_drop.hpp"

namespace atc::surveillance {

/// A file read: its samples (in data time order; a row's order kept among equal times), and
/// what it held.
struct OpenSkyFile {
  std::string format;  ///< "json" or "csv"
  std::uint64_t rows = 0;
  std::vector<icd::Track> samples;
  DropCounts drops;           ///< rows refused, by reason
  std::string first_refusal;  ///< the first refused row, "row 17: no_velocity", for the log
};

/// Reads `path` (gzip-compressed or not, told by its first bytes): a JSON array of objects, or a
/// CSV file whose first line names its columns. Columns (or keys), in either spelling:
/// time: `time` (s), `time_s` (s), `timestamp` (ms, or an ISO 8601 UTC text); `icao24` (hex);
/// `callsign`; `lat`/`latitude`/`lat_deg`, `lon`/`longitude`/`lon_deg` (degrees);
/// barometric altitude `baroaltitude` (m), `altitude` or `alt_ft` (ft); ground speed `velocity`
/// (m/s), `groundspeed` or `gs_kt` (kt); track `heading`, `track` or `track_deg` (degrees);
/// vertical rate `vertrate` (m/s), `vertical_rate` or `vrate_fpm` (ft/min); `onground`.
/// Other columns are ignored; an empty field or null is missing. A row without a time is
/// no_time, without a position no_position, without an altitude no_altitude, without ground
/// speed, track and vertical rate no_velocity, on the ground on_ground; values out of the ICD's
/// limits are latlon, altitude, speed; a call sign over 8 characters too_long; an address that
/// is not 6 hex digits malformed. Samples: track_id the address in upper-case hex, source ADS-B,
/// `alt_quantum_m` as given. Throws common::InputError naming the file when it cannot be read,
/// is not JSON or CSV of these columns (a column it needs missing), or holds malformed JSON.
OpenSkyFile read_opensky(const std::string& path, double alt_quantum_m);

}  // namespace atc::surveillance
