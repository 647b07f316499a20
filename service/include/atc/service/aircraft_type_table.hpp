// A deployment's aircraft types by address (docs/ICD.md, "Aircraft type table"): real feeds
// rarely carry the type, and the figures an aircraft is flown with in fast time depend on it.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace atc::service {

/// ICAO type designators by 24-bit aircraft address.
using AircraftTypeTable = std::map<std::uint32_t, std::string>;

/// Parses the table: a header line `icao24,icao_type`, then one row per aircraft, its address in
/// hexadecimal (1 to 6 digits, either case) and its ICAO designator (2 to 4 letters or digits,
/// taken in upper case); blank lines and lines starting with '#' are skipped. An address listed
/// twice with different types is an error; twice with the same type is kept once. A designator
/// the performance table does not know is kept (the aircraft then flies the fallback type).
/// @throws common::InputError naming `source`, the line and what is wrong.
AircraftTypeTable parse_aircraft_type_table(std::string_view text, const std::string& source);

/// Reads the file at `path`. @throws common::InputError (it cannot be read, or parse's errors).
AircraftTypeTable read_aircraft_type_table(const std::string& path);

}  // namespace atc::service
