// Readers of real navigation data (earth_awy.dat airways, X-Plane fix.dat) with a region filter.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "atc/common/input_error.hpp"
#include "atc/simulator/route_network.hpp"

namespace atc::simulator {

/// A malformed line of a navigation data file; what() reads "<file>:<line>: <reason>", where()
/// gives the file and the 1-based line.
class NavdataError : public common::InputError {
 public:
  NavdataError(const std::string& file, std::size_t line, const std::string& reason)
      : common::InputError({file, line, ""}, reason) {}
};

/// One row of `earth_awy.dat`: `ROUTE SEQ FIX LAT LON`.
struct AirwayRow {
  std::string route;
  int seq = 0;
  std::string fix;
  LatLon position;
  std::size_t line = 0;  ///< 1-based line number in the file
};

/// Consecutive points of one designator farther apart than this belong to different airways
/// (designators are reused by several regions and concatenated in the file), m.
inline constexpr double kMaxAirwayLeg_m = 500.0e3;
/// Two fixes with the same name closer than this are one fix (names repeat worldwide, hundreds of
/// km apart at least; a few fixes appear with coordinates differing by up to ~9 km), m.
inline constexpr double kSameFixTolerance_m = 20.0e3;

/// Reads every row of an `earth_awy.dat` (space separated, CRLF or LF, bytes kept as they are).
/// Blank lines are skipped.
/// @throws NavdataError for a line that is not 5 fields, an unparsable SEQ or coordinate, or a
///         coordinate out of range, or a file that cannot be opened (line 0).
std::vector<AirwayRow> read_earth_awy_rows(const std::string& path);

/// Builds a network from airway rows: a row starts a new airway when its designator differs from
/// the previous row's, its SEQ does not increase, or it lies more than kMaxAirwayLeg_m from the
/// previous point; with a region, points outside it end the airway too. Pieces of one point are
/// dropped, a point that is the same fix as the one before is skipped. Fixes are identified by
/// name and position (kSameFixTolerance_m).
RouteNetwork build_route_network(const std::vector<AirwayRow>& rows,
                                 const std::optional<Region>& region);

/// read_earth_awy_rows + build_route_network.
RouteNetwork read_earth_awy(const std::string& path, const std::optional<Region>& region);

/// Reads an X-Plane `fix.dat` (FixXP700: a header of two lines, then `lat lon IDENT`, ended by a
/// line `99`; CRLF or LF, Latin-1 kept as bytes), keeping the fixes inside `region` if given.
/// @throws NavdataError for a malformed line, a coordinate out of range, or a missing `99` end
///         line, or a file that cannot be opened (line 0).
std::vector<Fix> read_fix_dat(const std::string& path, const std::optional<Region>& region);

/// Where the real airway list lies below the shared directory.
inline constexpr const char* kEarthAwyRelativePath = "realdata/airways_traffic/earth_awy.dat";

/// Statistics of the real airways in kChinaRegion, read from
/// `<shared_dir>/realdata/airways_traffic/ earth_awy.dat`; empty when that file does not exist.
/// @throws NavdataError if the file exists but is malformed.
std::optional<NetworkStats> real_china_stats(const std::string& shared_dir);

}  // namespace atc::simulator
