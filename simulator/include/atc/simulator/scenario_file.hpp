// The scenario file (ICD "Scenario file"): JSON Lines, one scenario per line, read and written.
#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "atc/common/input_error.hpp"
#include "atc/simulator/scenario.hpp"

namespace atc::simulator {

/// An unreadable or invalid scenario file. what() reads "file:line: key: problem", e.g.
/// "scenarios.jsonl:3: aircraft[2].lat_deg: 123 is outside -90..90"; the line part is left out
/// when the error is not about one line (the file cannot be opened), the key part when the
/// whole line is at fault (a syntax error outside any key).
/// where(): the file name as given to the reader, the 1-based line (0 when the error is not about
/// one line), the path of the offending value ("aircraft[2].route[0].name", 0-based indices; may
/// be empty).
class ScenarioFileError : public common::InputError {
 public:
  ScenarioFileError(std::string file, std::size_t line, std::string key, const std::string& problem)
      : common::InputError({std::move(file), line, std::move(key)}, problem) {}
};

/// Reads every scenario of a scenario file, in file order, checking each line completely.
///
/// Blank lines are skipped (they still count for line numbers); unknown keys are ignored.
/// Required: `id` (non-empty, unique in the file), `aircraft` (at least one), and per aircraft
/// `callsign` (1..8 bytes, unique in the scenario), `type` (at most 4 bytes, accepted by
/// `is_known_type`), `lat_deg` (-90..90), `lon_deg` (-180..180), `alt_m` (-500..20000),
/// `tas_mps` (over 0, at most 400), `heading_deg` (0..360), `route` (2..128 points of `name`
/// (at most 8 bytes), `lat_deg`, `lon_deg`), `active_waypoint` (0-based index of the TO waypoint,
/// 0..route size - 1). Optional: `vs_mps` (default 0), `cleared_alt_m` (-500..20000, default
/// `alt_m`), `mass_kg` (over 0, default unset), `alt_quantum_m` (at least 0, default 0),
/// `start_time` (ISO-8601 UTC "2018-06-01T08:00:00Z", up to 9 fractional digits of seconds,
/// years 1678..2261 so that it fits int64 nanoseconds) and `conflict`, which when present
/// needs `a` and `b` (two different call signs of the scenario), `t_los_s` (at least 0) and
/// `category` ("same", "reciprocal" or "crossing"). Numbers must be finite JSON numbers.
///
/// @param path           the file; its name as given appears in error messages
/// @param is_known_type  whether an ICAO type designator is in the performance table
/// @throws ScenarioFileError on the first error: the file cannot be read, a line is not one
///         JSON object, a key is missing or has the wrong JSON type, or a value is impossible.
std::vector<Scenario> read_scenarios(const std::string& path,
                                     const std::function<bool(std::string_view)>& is_known_type);

/// As read_scenarios(path, ...), from a stream; `name` stands for the file in error messages.
std::vector<Scenario> read_scenarios(std::istream& in, const std::string& name,
                                     const std::function<bool(std::string_view)>& is_known_type);

/// One scenario as one JSON object without a line break, keys in the ICD's order; optional keys
/// (`start_time`, `conflict`, `mass_kg`, a non-zero `alt_quantum_m`) only when set. Numbers are
/// written so that reading them back gives the same doubles exactly. Does not validate.
/// @throws std::invalid_argument for a value that JSON cannot hold: a non-finite number, a
///         start time outside the years 1678..2261, a string that is not UTF-8.
std::string to_json_line(const Scenario& scenario);

/// Writes the scenarios one line each (to_json_line followed by '\n'); the caller checks the
/// stream's state.
/// @throws std::invalid_argument as to_json_line.
void write_scenarios(std::ostream& out, const std::vector<Scenario>& scenarios);

/// Writes the scenarios to a file, replacing it.
/// @throws std::invalid_argument as to_json_line; ScenarioFileError when the file cannot be
///         written.
void write_scenarios(const std::string& path, const std::vector<Scenario>& scenarios);

}  // namespace atc::simulator
