// Scenario file reading, with checks that name the file, line and key, and writing.
#include "atc/simulator/scenario_file.hpp"

#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <istream>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <system_error>
#include <unordered_map>
#include <utility>

#include "atc/icd/utc_time.hpp"

namespace atc::simulator {
namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;
using KnownType = std::function<bool(std::string_view)>;

constexpr std::size_t kMaxCallsignBytes = 8;      // IDL string<8>
constexpr std::size_t kMaxTypeBytes = 4;          // IDL string<4>
constexpr std::size_t kMaxWaypointNameBytes = 8;  // IDL Waypoint.name, string<8>
constexpr std::size_t kMinRoutePoints = 2;
constexpr std::size_t kMaxRoutePoints = 128;  // IDL sequence<Waypoint, 128>
constexpr double kMinAltM = -500.0;
constexpr double kMaxAltM = 20000.0;
constexpr double kMaxTasMps = 400.0;

/// The shortest text that reads back as the same double.
std::string format_number(double v) {
  std::array<char, 32> buf{};
  const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return {buf.data(), result.ptr};
}

std::string json_quoted(const std::string& s) { return Json(s).dump(); }

/// The start time as the file writes it; throws std::invalid_argument outside the years it holds.
std::string start_time_text(std::int64_t time_ns) {
  try {
    return icd::format_utc(time_ns);
  } catch (const std::out_of_range& e) {
    throw std::invalid_argument(std::string("start_time: ") + e.what());
  }
}

std::string member_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string element_path(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

/// Follows the parser's events through one line, so that a syntax error can name the key it
/// is in.
class PathTracker {
 public:
  bool on_event(Json::parse_event_t event, const Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
        open(false);
        break;
      case Json::parse_event_t::array_start:
        open(true);
        break;
      case Json::parse_event_t::key:
        frames_.back().key = parsed.get<std::string>();
        frames_.back().has_key = true;
        break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        frames_.pop_back();
        element_done();
        break;
      case Json::parse_event_t::value:
        element_done();
        break;
    }
    return true;
  }

  /// The value being parsed, "aircraft[2].lat_deg"; empty between the members of the line.
  std::string path() const {
    std::string path;
    for (const Frame& frame : frames_) {
      if (frame.is_array) {
        path = element_path(path, frame.index);
      } else if (frame.has_key) {
        path = member_path(path, frame.key);
      }
    }
    return path;
  }

 private:
  struct Frame {
    bool is_array = false;
    std::string key;  // objects: the member being parsed, if has_key
    bool has_key = false;
    std::size_t index = 0;  // arrays: the element being parsed
  };

  void open(bool is_array) {
    Frame frame;
    frame.is_array = is_array;
    frames_.push_back(std::move(frame));
  }

  void element_done() {
    if (frames_.empty()) return;
    Frame& frame = frames_.back();
    if (frame.is_array) {
      ++frame.index;
    } else {
      frame.has_key = false;
    }
  }

  std::vector<Frame> frames_;
};

bool is_number_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '+' || c == '.';
}

/// Whether the token around the 1-based byte position is NaN or Infinity in any spelling.
bool is_non_finite_literal(std::string_view text, std::size_t byte) {
  if (byte == 0 || byte > text.size()) return false;
  std::size_t begin = byte - 1;
  while (begin > 0 && is_number_char(text[begin - 1])) --begin;
  std::size_t end = byte - 1;
  while (end < text.size() && is_number_char(text[end])) ++end;
  std::string token;
  for (char c : text.substr(begin, end - begin)) {
    token += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (!token.empty() && (token.front() == '-' || token.front() == '+')) token.erase(0, 1);
  return token == "nan" || token == "inf" || token == "infinity";
}

/// nlohmann's message without its "[json.exception...]" prefix.
std::string description(const nlohmann::json::exception& e) {
  const std::string what = e.what();
  const std::size_t bracket = what.find("] ");
  return bracket == std::string::npos ? what : what.substr(bracket + 2);
}

/// Parses one line as JSON; errors name the key they occur in.
Json parse_line(std::string_view text, const std::string& file, std::size_t line) {
  PathTracker tracker;
  try {
    return Json::parse(text, [&tracker](int /*depth*/, Json::parse_event_t event, Json& parsed) {
      return tracker.on_event(event, parsed);
    });
  } catch (const Json::parse_error& e) {
    // "parse error at line 1, column 7: syntax error while parsing value - ..."
    std::string detail = description(e);
    const std::size_t colon = detail.find(": ", detail.find("column "));
    if (colon != std::string::npos) detail.erase(0, colon + 2);
    std::string problem = "malformed JSON at column " + std::to_string(e.byte) + ": " + detail;
    if (is_non_finite_literal(text, e.byte)) problem += " (NaN and Infinity are not JSON numbers)";
    throw ScenarioFileError(file, line, tracker.path(), problem);
  } catch (const Json::out_of_range& e) {
    // The lexer's only range error: a number beyond double, 1e999.
    throw ScenarioFileError(file, line, tracker.path(),
                            "number is not finite (" + description(e) + ")");
  }
}

/// A JSON value and its path in the line, for messages.
struct Field {
  const Json& value;
  std::string path;
};

/// Reads and checks one line's scenario; every error names the file, line and key.
class LineParser {
 public:
  LineParser(const std::string& file, std::size_t line, const KnownType& is_known_type)
      : file_(file), line_(line), is_known_type_(is_known_type) {}

  Scenario scenario(const Json& json) const {
    const Field root{json, ""};
    expect_object(root);
    Scenario scenario;
    const Field id = required(root, "id");
    scenario.id = string(id);
    if (scenario.id.empty()) fail(id.path, "must not be empty");
    if (const auto start = optional(root, "start_time")) {
      const std::string text = string(*start);
      scenario.start_time_ns = icd::parse_utc(text);
      if (!scenario.start_time_ns) {
        fail(start->path, json_quoted(text) +
                              " is not an ISO-8601 UTC time YYYY-MM-DDTHH:MM:SS[.fraction]Z "
                              "in the years 1678..2261");
      }
    }
    const Field list = required(root, "aircraft");
    expect_array(list);
    if (list.value.empty()) fail(list.path, "must hold at least one aircraft");
    std::unordered_map<std::string, std::size_t> index_of_callsign;
    for (std::size_t i = 0; i < list.value.size(); ++i) {
      const Field entry = element(list, i);
      AircraftInit aircraft = this->aircraft(entry);
      const auto [it, inserted] = index_of_callsign.emplace(aircraft.callsign, i);
      if (!inserted) {
        fail(member_path(entry.path, "callsign"), json_quoted(aircraft.callsign) +
                                                      " is also the call sign of " +
                                                      element_path(list.path, it->second));
      }
      scenario.aircraft.push_back(std::move(aircraft));
    }
    if (const auto conflict = optional(root, "conflict")) {
      scenario.conflict = this->conflict(*conflict, index_of_callsign);
    }
    return scenario;
  }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw ScenarioFileError(file_, line_, path, problem);
  }

  [[noreturn]] void fail_type(const Field& field, const char* expected) const {
    fail(field.path, std::string("expected ") + expected + ", got " + field.value.type_name());
  }

  void expect_object(const Field& field) const {
    if (!field.value.is_object()) fail_type(field, "an object");
  }

  void expect_array(const Field& field) const {
    if (!field.value.is_array()) fail_type(field, "an array");
  }

  std::optional<Field> optional(const Field& object, std::string_view key) const {
    const auto it = object.value.find(key);
    if (it == object.value.end()) return std::nullopt;
    return Field{*it, member_path(object.path, key)};
  }

  Field required(const Field& object, std::string_view key) const {
    auto field = optional(object, key);
    if (!field) fail(member_path(object.path, key), "missing required key");
    return std::move(*field);
  }

  static Field element(const Field& array, std::size_t index) {
    return Field{array.value[index], element_path(array.path, index)};
  }

  std::string string(const Field& field) const {
    if (!field.value.is_string()) fail_type(field, "a string");
    return field.value.get<std::string>();
  }

  /// A string of at most max_bytes bytes (the IDL bound).
  std::string bounded_string(const Field& field, std::size_t max_bytes) const {
    std::string value = string(field);
    if (value.size() > max_bytes) {
      fail(field.path,
           json_quoted(value) + " is longer than " + std::to_string(max_bytes) + " bytes");
    }
    return value;
  }

  /// A JSON number; the parser has already refused the non-finite ones.
  double number(const Field& field) const {
    if (!field.value.is_number()) fail_type(field, "a number");
    return field.value.get<double>();
  }

  double number_in(const Field& field, double min, double max) const {
    const double value = number(field);
    if (!(value >= min && value <= max)) {
      fail(field.path,
           field.value.dump() + " is outside " + format_number(min) + ".." + format_number(max));
    }
    return value;
  }

  double non_negative(const Field& field) const {
    const double value = number(field);
    if (!(value >= 0.0)) fail(field.path, field.value.dump() + " is negative");
    return value;
  }

  double positive(const Field& field) const {
    const double value = number(field);
    if (!(value > 0.0)) fail(field.path, field.value.dump() + " is not positive");
    return value;
  }

  double latitude(const Field& field) const { return number_in(field, -90.0, 90.0); }
  double longitude(const Field& field) const { return number_in(field, -180.0, 180.0); }

  AircraftInit aircraft(const Field& entry) const {
    expect_object(entry);
    AircraftInit aircraft;
    const Field callsign = required(entry, "callsign");
    aircraft.callsign = bounded_string(callsign, kMaxCallsignBytes);
    if (aircraft.callsign.empty()) fail(callsign.path, "must not be empty");
    const Field type = required(entry, "type");
    aircraft.type = bounded_string(type, kMaxTypeBytes);
    if (!is_known_type_(aircraft.type)) {
      fail(type.path, json_quoted(aircraft.type) + " is not a known aircraft type");
    }
    aircraft.position.lat_deg = latitude(required(entry, "lat_deg"));
    aircraft.position.lon_deg = longitude(required(entry, "lon_deg"));
    aircraft.alt_m = number_in(required(entry, "alt_m"), kMinAltM, kMaxAltM);
    const Field tas = required(entry, "tas_mps");
    aircraft.tas_mps = number(tas);
    if (!(aircraft.tas_mps > 0.0 && aircraft.tas_mps <= kMaxTasMps)) {
      fail(tas.path,
           tas.value.dump() + " is outside 0.." + format_number(kMaxTasMps) + " (0 excluded)");
    }
    aircraft.heading_deg = number_in(required(entry, "heading_deg"), 0.0, 360.0);
    if (const auto vs = optional(entry, "vs_mps")) aircraft.vs_mps = number(*vs);
    const auto cleared = optional(entry, "cleared_alt_m");
    aircraft.cleared_alt_m = cleared ? number_in(*cleared, kMinAltM, kMaxAltM) : aircraft.alt_m;
    if (const auto mass = optional(entry, "mass_kg")) aircraft.mass_kg = positive(*mass);
    if (const auto quantum = optional(entry, "alt_quantum_m")) {
      aircraft.alt_quantum_m = non_negative(*quantum);
    }

    const Field route = required(entry, "route");
    expect_array(route);
    const std::size_t points = route.value.size();
    if (points < kMinRoutePoints || points > kMaxRoutePoints) {
      fail(route.path, "needs " + std::to_string(kMinRoutePoints) + ".." +
                           std::to_string(kMaxRoutePoints) + " points, has " +
                           std::to_string(points));
    }
    for (std::size_t i = 0; i < points; ++i) aircraft.route.push_back(waypoint(element(route, i)));

    const Field active = required(entry, "active_waypoint");
    if (!active.value.is_number_integer()) fail_type(active, "an integer");
    if (!active.value.is_number_unsigned() || active.value.get<std::uint64_t>() >= points) {
      fail(active.path, active.value.dump() + " is outside 0.." + std::to_string(points - 1) +
                            " (the 0-based index of the TO waypoint)");
    }
    aircraft.active_waypoint = active.value.get<std::size_t>();
    return aircraft;
  }

  Waypoint waypoint(const Field& entry) const {
    expect_object(entry);
    Waypoint waypoint;
    waypoint.name = bounded_string(required(entry, "name"), kMaxWaypointNameBytes);
    waypoint.position.lat_deg = latitude(required(entry, "lat_deg"));
    waypoint.position.lon_deg = longitude(required(entry, "lon_deg"));
    return waypoint;
  }

  ScenarioConflict conflict(
      const Field& entry,
      const std::unordered_map<std::string, std::size_t>& index_of_callsign) const {
    expect_object(entry);
    ScenarioConflict conflict;
    const auto callsign_of_scenario = [&](std::string_view key) {
      const Field field = required(entry, key);
      std::string callsign = string(field);
      if (!index_of_callsign.contains(callsign)) {
        fail(field.path,
             json_quoted(callsign) + " is not the call sign of an aircraft of the scenario");
      }
      return callsign;
    };
    conflict.a = callsign_of_scenario("a");
    conflict.b = callsign_of_scenario("b");
    if (conflict.b == conflict.a) {
      fail(member_path(entry.path, "b"), json_quoted(conflict.b) + " is the same aircraft as a");
    }
    conflict.t_los_s = non_negative(required(entry, "t_los_s"));
    const Field category = required(entry, "category");
    const std::string name = string(category);
    const auto parsed = category_from_string(name);
    if (!parsed)
      fail(category.path, json_quoted(name) + " is not one of same, reciprocal, crossing");
    conflict.category = *parsed;
    return conflict;
  }

  const std::string& file_;
  std::size_t line_;
  const KnownType& is_known_type_;
};

/// Checks that a number can be written as JSON (nlohmann would write NaN as null).
double finite(double value, const std::string& parent, std::string_view key) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(member_path(parent, key) + ": " + format_number(value) +
                                " cannot be written as JSON");
  }
  return value;
}

OrderedJson waypoint_json(const Waypoint& waypoint, const std::string& path) {
  OrderedJson json;
  json["name"] = waypoint.name;
  json["lat_deg"] = finite(waypoint.position.lat_deg, path, "lat_deg");
  json["lon_deg"] = finite(waypoint.position.lon_deg, path, "lon_deg");
  return json;
}

OrderedJson aircraft_json(const AircraftInit& aircraft, const std::string& path) {
  OrderedJson json;
  json["callsign"] = aircraft.callsign;
  json["type"] = aircraft.type;
  json["lat_deg"] = finite(aircraft.position.lat_deg, path, "lat_deg");
  json["lon_deg"] = finite(aircraft.position.lon_deg, path, "lon_deg");
  json["alt_m"] = finite(aircraft.alt_m, path, "alt_m");
  json["tas_mps"] = finite(aircraft.tas_mps, path, "tas_mps");
  json["heading_deg"] = finite(aircraft.heading_deg, path, "heading_deg");
  json["vs_mps"] = finite(aircraft.vs_mps, path, "vs_mps");
  json["cleared_alt_m"] = finite(aircraft.cleared_alt_m, path, "cleared_alt_m");
  if (aircraft.mass_kg) json["mass_kg"] = finite(*aircraft.mass_kg, path, "mass_kg");
  if (aircraft.alt_quantum_m != 0.0) {
    json["alt_quantum_m"] = finite(aircraft.alt_quantum_m, path, "alt_quantum_m");
  }
  OrderedJson route = OrderedJson::array();
  for (std::size_t i = 0; i < aircraft.route.size(); ++i) {
    route.push_back(waypoint_json(aircraft.route[i], element_path(member_path(path, "route"), i)));
  }
  json["route"] = std::move(route);
  json["active_waypoint"] = aircraft.active_waypoint;
  return json;
}

std::string errno_text() { return std::error_code(errno, std::generic_category()).message(); }

}  // namespace

std::vector<Scenario> read_scenarios(std::istream& in, const std::string& name,
                                     const std::function<bool(std::string_view)>& is_known_type) {
  std::vector<Scenario> scenarios;
  std::unordered_map<std::string, std::size_t> line_of_id;
  std::string text;
  for (std::size_t line = 1; std::getline(in, text); ++line) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.find_first_not_of(" \t") == std::string::npos) continue;
    Scenario scenario =
        LineParser(name, line, is_known_type).scenario(parse_line(text, name, line));
    const auto [it, inserted] = line_of_id.emplace(scenario.id, line);
    if (!inserted) {
      throw ScenarioFileError(name, line, "id",
                              json_quoted(scenario.id) +
                                  " is also the id of the scenario on line " +
                                  std::to_string(it->second));
    }
    scenarios.push_back(std::move(scenario));
  }
  if (in.bad()) throw ScenarioFileError(name, 0, "", "read error");
  return scenarios;
}

std::vector<Scenario> read_scenarios(const std::string& path,
                                     const std::function<bool(std::string_view)>& is_known_type) {
  std::ifstream in(path);
  if (!in) throw ScenarioFileError(path, 0, "", "cannot open for reading: " + errno_text());
  return read_scenarios(in, path, is_known_type);
}

std::string to_json_line(const Scenario& scenario) {
  OrderedJson json;
  json["id"] = scenario.id;
  if (scenario.start_time_ns) json["start_time"] = start_time_text(*scenario.start_time_ns);
  if (scenario.conflict) {
    const ScenarioConflict& conflict = *scenario.conflict;
    OrderedJson pair;
    pair["a"] = conflict.a;
    pair["b"] = conflict.b;
    pair["t_los_s"] = finite(conflict.t_los_s, "conflict", "t_los_s");
    pair["category"] = std::string(to_string(conflict.category));
    json["conflict"] = std::move(pair);
  }
  OrderedJson aircraft = OrderedJson::array();
  for (std::size_t i = 0; i < scenario.aircraft.size(); ++i) {
    aircraft.push_back(aircraft_json(scenario.aircraft[i], element_path("aircraft", i)));
  }
  json["aircraft"] = std::move(aircraft);
  try {
    return json.dump();
  } catch (const OrderedJson::type_error& e) {
    throw std::invalid_argument("scenario " + scenario.id + ": " + description(e));
  }
}

void write_scenarios(std::ostream& out, const std::vector<Scenario>& scenarios) {
  for (const Scenario& scenario : scenarios) out << to_json_line(scenario) << '\n';
}

void write_scenarios(const std::string& path, const std::vector<Scenario>& scenarios) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw ScenarioFileError(path, 0, "", "cannot open for writing: " + errno_text());
  write_scenarios(out, scenarios);
  out.close();
  if (!out) throw ScenarioFileError(path, 0, "", "write error: " + errno_text());
}

}  // namespace atc::simulator
