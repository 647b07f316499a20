// OpenSky state vector files: read through zlib (which passes plain files through), parsed as
// JSON or CSV by the columns they name, checked row by row against the ICD's limits.
#include "atc/surveillance/opensky_file.hpp"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "atc/common/input_error.hpp"
#include "atc/icd/limits.hpp"
#include "atc/icd/utc_time.hpp"
#include "atc/simulator/units.hpp"
#include "atc/surveillance/sbs_tracker.hpp"

namespace atc::surveillance {
namespace {

enum class Field { kTime, kIcao24, kCallsign, kLat, kLon, kAlt, kGs, kTrack, kVrate, kOnGround };
constexpr std::size_t kFields = 10;

/// A column's name, what it holds, and its value in SI (time: ns) per unit of the file's.
struct ColumnName {
  std::string_view name;
  Field field;
  double to_si;
};
constexpr std::array<ColumnName, 24> kColumns{{
    {"time", Field::kTime, 1e9},
    {"time_s", Field::kTime, 1e9},
    {"timestamp", Field::kTime, 1e6},  // ms; or an ISO 8601 text
    {"icao24", Field::kIcao24, 1.0},
    {"callsign", Field::kCallsign, 1.0},
    {"lat", Field::kLat, 1.0},
    {"latitude", Field::kLat, 1.0},
    {"lat_deg", Field::kLat, 1.0},
    {"lon", Field::kLon, 1.0},
    {"longitude", Field::kLon, 1.0},
    {"lon_deg", Field::kLon, 1.0},
    {"baroaltitude", Field::kAlt, 1.0},
    {"altitude", Field::kAlt, simulator::kFeetToMetres},
    {"alt_ft", Field::kAlt, simulator::kFeetToMetres},
    {"velocity", Field::kGs, 1.0},
    {"groundspeed", Field::kGs, simulator::kKnotsToMps},
    {"gs_kt", Field::kGs, simulator::kKnotsToMps},
    {"heading", Field::kTrack, 1.0},
    {"track", Field::kTrack, 1.0},
    {"track_deg", Field::kTrack, 1.0},
    {"vertrate", Field::kVrate, 1.0},
    {"vertical_rate", Field::kVrate, simulator::kFeetPerMinuteToMps},
    {"vrate_fpm", Field::kVrate, simulator::kFeetPerMinuteToMps},
    {"onground", Field::kOnGround, 1.0},
}};

const ColumnName* column_named(std::string_view name) {
  for (const ColumnName& c : kColumns)
    if (c.name == name) return &c;
  return nullptr;
}

// One row as read: each field's text or number, if present.
struct Row {
  std::optional<double> number[kFields];
  std::optional<std::string> text[kFields];
  bool malformed = false;  ///< a field that is neither a number nor the text it should be
};

std::string read_whole(const std::string& path) {
  gzFile in = gzopen(path.c_str(), "rb");
  if (in == nullptr) throw common::InputError({path, 0, ""}, "cannot open the file");
  std::string out;
  std::array<char, 1 << 16> buffer{};
  while (true) {
    const int n = gzread(in, buffer.data(), static_cast<unsigned>(buffer.size()));
    if (n < 0) {
      int code = 0;
      const std::string why = gzerror(in, &code);
      gzclose(in);
      throw common::InputError({path, 0, ""}, "cannot read it: " + why);
    }
    if (n == 0) break;
    out.append(buffer.data(), static_cast<std::size_t>(n));
  }
  gzclose(in);
  return out;
}

std::optional<double> number_of(std::string_view s) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

// "2018-08-01 05:00:00+00:00", "2018-08-01T05:00:00Z": ns since the Unix epoch.
std::optional<std::int64_t> iso_time(std::string s) {
  if (s.size() > 10 && s[10] == ' ') s[10] = 'T';
  if (s.ends_with("+00:00")) s.replace(s.size() - 6, 6, "Z");
  return icd::parse_utc(s);
}

// Sets field `c` of `row` from a text (CSV) value.
void set_text(Row& row, const ColumnName& c, std::string_view value) {
  const auto f = static_cast<std::size_t>(c.field);
  if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
    value = value.substr(1, value.size() - 2);
  if (value.empty()) return;
  switch (c.field) {
    case Field::kIcao24:
    case Field::kCallsign:
      row.text[f] = std::string(value);
      return;
    case Field::kOnGround:
      if (value == "true" || value == "True" || value == "1")
        row.number[f] = 1.0;
      else if (value == "false" || value == "False" || value == "0")
        row.number[f] = 0.0;
      else
        row.malformed = true;
      return;
    default:
      if (const auto v = number_of(value)) {
        row.number[f] = *v * c.to_si;
      } else if (c.field == Field::kTime) {
        if (const auto t = iso_time(std::string(value)))
          row.number[f] = static_cast<double>(*t);
        else
          row.malformed = true;
      } else {
        row.malformed = true;
      }
  }
}

// Sets field `c` of `row` from a JSON value.
void set_json(Row& row, const ColumnName& c, const nlohmann::json& v) {
  const auto f = static_cast<std::size_t>(c.field);
  if (v.is_null()) return;
  if (v.is_string()) return set_text(row, c, v.get_ref<const std::string&>());
  if (v.is_boolean() && c.field == Field::kOnGround) {
    row.number[f] = v.get<bool>() ? 1.0 : 0.0;
  } else if (v.is_number() && c.field != Field::kIcao24 && c.field != Field::kCallsign) {
    row.number[f] = v.get<double>() * c.to_si;
  } else {
    row.malformed = true;
  }
}

// The sample of a row, or why there is none.
std::optional<icd::Track> sample_of(const Row& r, double alt_quantum_m, Drop& why) {
  const auto n = [&r](Field f) { return r.number[static_cast<std::size_t>(f)]; };
  const auto& address = r.text[static_cast<std::size_t>(Field::kIcao24)];
  std::uint32_t icao = 0;
  if (r.malformed || !address || address->size() != 6 ||
      std::from_chars(address->data(), address->data() + 6, icao, 16).ptr != address->data() + 6) {
    why = Drop::kMalformed;
    return std::nullopt;
  }
  for (const std::optional<double>& v : r.number) {
    if (v && !std::isfinite(*v)) {
      why = Drop::kNan;
      return std::nullopt;
    }
  }
  if (!n(Field::kTime)) return why = Drop::kNoTime, std::nullopt;
  if (!n(Field::kLat) || !n(Field::kLon)) return why = Drop::kNoPosition, std::nullopt;
  if (n(Field::kOnGround).value_or(0.0) != 0.0) return why = Drop::kOnGround, std::nullopt;
  if (!n(Field::kAlt)) return why = Drop::kNoAltitude, std::nullopt;
  if (!n(Field::kGs) || !n(Field::kTrack) || !n(Field::kVrate))
    return why = Drop::kNoVelocity, std::nullopt;
  icd::Track t;
  t.track_id = sbs_track_id(icao, false);
  t.icao24 = icao;
  std::string callsign = r.text[static_cast<std::size_t>(Field::kCallsign)].value_or("");
  while (!callsign.empty() && callsign.back() == ' ') callsign.pop_back();
  if (callsign.size() > icd::kCallsignChars) return why = Drop::kTooLong, std::nullopt;
  t.callsign = std::move(callsign);
  t.time_ns = static_cast<std::int64_t>(std::llround(*n(Field::kTime)));
  t.lat_deg = *n(Field::kLat);
  t.lon_deg = *n(Field::kLon);
  if (!(t.lat_deg >= icd::kMinLatDeg && t.lat_deg <= icd::kMaxLatDeg &&
        t.lon_deg >= icd::kMinLonDeg && t.lon_deg <= icd::kMaxLonDeg))
    return why = Drop::kLatLon, std::nullopt;
  t.alt_m = *n(Field::kAlt);
  if (!(t.alt_m >= icd::kMinAltM && t.alt_m <= icd::kMaxAltM))
    return why = Drop::kAltitude, std::nullopt;
  t.alt_quantum_m = alt_quantum_m;
  t.gs_mps = *n(Field::kGs);
  t.track_deg = *n(Field::kTrack);
  if (!(t.gs_mps >= 0.0 && t.gs_mps <= icd::kMaxGsMps && t.track_deg >= 0.0 &&
        t.track_deg <= 360.0))
    return why = Drop::kSpeed, std::nullopt;
  t.track_deg = std::fmod(t.track_deg, 360.0);
  t.vs_mps = *n(Field::kVrate);
  t.source = icd::TrackSource::kAdsb;
  return t;
}

// Each row of a JSON array of objects.
template <class OnRow>
void json_rows(const std::string& text, const std::string& path, OnRow&& on_row) {
  nlohmann::json all;
  try {
    all = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw common::InputError({path, 0, ""}, std::string("malformed JSON: ") + e.what());
  }
  if (!all.is_array()) throw common::InputError({path, 0, ""}, "not a JSON array of state vectors");
  for (const nlohmann::json& object : all) {
    Row row;
    if (!object.is_object()) {
      row.malformed = true;
    } else {
      for (const auto& [key, value] : object.items())
        if (const ColumnName* c = column_named(key)) set_json(row, *c, value);
    }
    on_row(row);
  }
}

// Each row of a CSV file whose first line names its columns.
template <class OnRow>
void csv_rows(const std::string& text, const std::string& path, OnRow&& on_row) {
  std::size_t at = 0;
  const auto next_line = [&](std::string_view& line) {
    if (at >= text.size()) return false;
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    line = std::string_view(text).substr(at, end - at);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    at = end + 1;
    return true;
  };
  const auto split = [](std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t from = 0;
    while (true) {
      const std::size_t comma = line.find(',', from);
      out.push_back(line.substr(from, comma == std::string_view::npos ? comma : comma - from));
      if (comma == std::string_view::npos) return out;
      from = comma + 1;
    }
  };
  std::string_view line;
  if (!next_line(line)) throw common::InputError({path, 0, ""}, "empty: no header line");
  std::vector<const ColumnName*> columns;
  for (const std::string_view name : split(line)) columns.push_back(column_named(name));
  for (const Field needed : {Field::kTime, Field::kIcao24, Field::kLat, Field::kLon}) {
    if (std::none_of(columns.begin(), columns.end(),
                     [&](const ColumnName* c) { return c != nullptr && c->field == needed; }))
      throw common::InputError({path, 1, ""},
                               "the header names no time, icao24, latitude or longitude column "
                               "(OpenSky's or the traffic library's names)");
  }
  while (next_line(line)) {
    if (line.empty()) continue;
    Row row;
    const std::vector<std::string_view> fields = split(line);
    if (fields.size() != columns.size()) row.malformed = true;
    for (std::size_t i = 0; i < fields.size() && i < columns.size(); ++i)
      if (columns[i] != nullptr) set_text(row, *columns[i], fields[i]);
    on_row(row);
  }
}

}  // namespace

OpenSkyFile read_opensky(const std::string& path, double alt_quantum_m) {
  const std::string text = read_whole(path);
  OpenSkyFile out;
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  out.format = first != std::string::npos && text[first] == '[' ? "json" : "csv";
  const auto on_row = [&](const Row& row) {
    ++out.rows;
    Drop why = Drop::kMalformed;
    if (std::optional<icd::Track> t = sample_of(row, alt_quantum_m, why)) {
      out.samples.push_back(std::move(*t));
      return;
    }
    out.drops.add(why);
    if (out.first_refusal.empty())
      out.first_refusal = "row " + std::to_string(out.rows) + ": " + std::string(drop_name(why));
  };
  if (out.format == "json") {
    json_rows(text, path, on_row);
  } else {
    csv_rows(text, path, on_row);
  }
  std::stable_sort(out.samples.begin(), out.samples.end(),
                   [](const icd::Track& a, const icd::Track& b) { return a.time_ns < b.time_ns; });
  return out;
}

}  // namespace atc::surveillance
