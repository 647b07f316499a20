// Scenario files: the ICD example, exact round trips, and every rejected input naming line and key.
#include "atc/simulator/scenario_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace atc::simulator {
namespace {

bool known_type(std::string_view type) {
  static const std::set<std::string, std::less<>> kKnown{"A320", "B738", "A333", "E190"};
  return kKnown.contains(type);
}

std::vector<Scenario> read_text(const std::string& text) {
  std::istringstream in(text);
  return read_scenarios(in, "test.jsonl", known_type);
}

/// The message of the ScenarioFileError that reading `text` gives, or "(no error)".
std::string error_of(const std::string& text) {
  try {
    read_text(text);
  } catch (const ScenarioFileError& e) {
    return e.what();
  }
  return "(no error)";
}

/// `text` with its only occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos) {
    ADD_FAILURE() << "'" << from << "' does not occur exactly once";
    return text;
  }
  return text.replace(at, from.size(), to);
}

/// The ICD's example scenario on one line, with the conflict's second aircraft, which the ICD
/// leaves out, added after the first.
const std::string kIcdExample =
    R"({"id": "s000001", "start_time": "2018-06-01T08:00:00Z",)"
    R"( "conflict": {"a": "CCA1234", "b": "CES5678", "t_los_s": 301.5, "category": "crossing"},)"
    R"( "aircraft": [)"
    R"(   {"callsign": "CCA1234", "type": "A320", "lat_deg": 30.1, "lon_deg": 114.2,)"
    R"(    "alt_m": 8900, "tas_mps": 230, "heading_deg": 87.0, "vs_mps": 0,)"
    R"(    "cleared_alt_m": 8900, "mass_kg": 64000,)"
    R"(    "route": [{"name": "P1", "lat_deg": 30.0, "lon_deg": 113.0},)"
    R"(              {"name": "P2", "lat_deg": 30.2, "lon_deg": 116.0}],)"
    R"(    "active_waypoint": 1},)"
    R"(   {"callsign": "CES5678", "type": "B738", "lat_deg": 29.5, "lon_deg": 115.5,)"
    R"(    "alt_m": 8900, "tas_mps": 225, "heading_deg": 0,)"
    R"(    "route": [{"name": "Q1", "lat_deg": 29.4, "lon_deg": 115.5},)"
    R"(              {"name": "Q2", "lat_deg": 31.0, "lon_deg": 115.5}],)"
    R"(    "active_waypoint": 1})"
    R"( ]})";

/// A valid two-aircraft line in which every value the bad-input cases change occurs once.
const std::string kBase =
    R"({"id":"s1","start_time":"2018-06-01T08:00:00Z",)"
    R"("conflict":{"a":"CCA1234","b":"CES5678","t_los_s":301.5,"category":"crossing"},)"
    R"("aircraft":[)"
    R"({"callsign":"CCA1234","type":"A320","lat_deg":30.1,"lon_deg":114.2,"alt_m":8900,)"
    R"("tas_mps":230,"heading_deg":87.0,"vs_mps":0,"cleared_alt_m":8900,"mass_kg":64000,)"
    R"("route":[{"name":"P1","lat_deg":30.0,"lon_deg":113.0},)"
    R"({"name":"P2","lat_deg":30.2,"lon_deg":116.0}],"active_waypoint":1},)"
    R"({"callsign":"CES5678","type":"B738","lat_deg":29.5,"lon_deg":115.5,"alt_m":8950,)"
    R"("tas_mps":231,"heading_deg":271.5,"vs_mps":-1.5,"cleared_alt_m":9200,"mass_kg":70000,)"
    R"("alt_quantum_m":7.62,)"
    R"("route":[{"name":"Q1","lat_deg":29.6,"lon_deg":117.0},)"
    R"({"name":"Q2","lat_deg":29.7,"lon_deg":112.5}],"active_waypoint":1}]})";

/// A valid line for line 1 of the bad-input files, so that the bad line is line 2.
const std::string kFirstLine = replaced(kBase, R"("id":"s1")", R"("id":"s0")");

std::string route_of(std::size_t points) {
  std::string route = R"("route":[)";
  for (std::size_t i = 0; i < points; ++i) {
    if (i > 0) route += ",";
    route += R"({"name":"W)" + std::to_string(i) + R"(","lat_deg":29.0,"lon_deg":113.0})";
  }
  return route + "]";
}

const std::string kBaseRouteB = R"("route":[{"name":"Q1","lat_deg":29.6,"lon_deg":117.0},)"
                                R"({"name":"Q2","lat_deg":29.7,"lon_deg":112.5}])";

/// kBase with one edit.
std::string bad(const std::string& from, const std::string& to) {
  return replaced(kBase, from, to);
}

void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.start_time_ns, b.start_time_ns);
  ASSERT_EQ(a.conflict.has_value(), b.conflict.has_value());
  if (a.conflict) {
    EXPECT_EQ(a.conflict->a, b.conflict->a);
    EXPECT_EQ(a.conflict->b, b.conflict->b);
    EXPECT_EQ(a.conflict->t_los_s, b.conflict->t_los_s);
    EXPECT_EQ(a.conflict->category, b.conflict->category);
  }
  ASSERT_EQ(a.aircraft.size(), b.aircraft.size());
  for (std::size_t i = 0; i < a.aircraft.size(); ++i) {
    SCOPED_TRACE("aircraft " + std::to_string(i));
    const AircraftInit& x = a.aircraft[i];
    const AircraftInit& y = b.aircraft[i];
    EXPECT_EQ(x.callsign, y.callsign);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.position.lat_deg, y.position.lat_deg);
    EXPECT_EQ(x.position.lon_deg, y.position.lon_deg);
    EXPECT_EQ(x.alt_m, y.alt_m);
    EXPECT_EQ(x.tas_mps, y.tas_mps);
    EXPECT_EQ(x.heading_deg, y.heading_deg);
    EXPECT_EQ(x.vs_mps, y.vs_mps);
    EXPECT_EQ(x.cleared_alt_m, y.cleared_alt_m);
    EXPECT_EQ(x.mass_kg, y.mass_kg);
    EXPECT_EQ(x.alt_quantum_m, y.alt_quantum_m);
    EXPECT_EQ(x.active_waypoint, y.active_waypoint);
    ASSERT_EQ(x.route.size(), y.route.size());
    for (std::size_t k = 0; k < x.route.size(); ++k) {
      EXPECT_EQ(x.route[k].name, y.route[k].name);
      EXPECT_EQ(x.route[k].position.lat_deg, y.route[k].position.lat_deg);
      EXPECT_EQ(x.route[k].position.lon_deg, y.route[k].position.lon_deg);
    }
  }
}

TEST(ScenarioFile, IcdExampleParses) {
  const auto scenarios = read_text(kIcdExample + "\n");
  ASSERT_EQ(scenarios.size(), 1U);
  const Scenario& s = scenarios[0];
  EXPECT_EQ(s.id, "s000001");
  EXPECT_EQ(s.start_time_ns, std::int64_t{1527840000} * 1'000'000'000);  // 2018-06-01T08:00Z
  ASSERT_TRUE(s.conflict.has_value());
  EXPECT_EQ(s.conflict->a, "CCA1234");
  EXPECT_EQ(s.conflict->b, "CES5678");
  EXPECT_EQ(s.conflict->t_los_s, 301.5);
  EXPECT_EQ(s.conflict->category, Category::kCrossing);
  ASSERT_EQ(s.aircraft.size(), 2U);
  EXPECT_EQ(s.aircraft[1].callsign, "CES5678");
  const AircraftInit& a = s.aircraft[0];
  EXPECT_EQ(a.callsign, "CCA1234");
  EXPECT_EQ(a.type, "A320");
  EXPECT_EQ(a.position.lat_deg, 30.1);
  EXPECT_EQ(a.position.lon_deg, 114.2);
  EXPECT_EQ(a.alt_m, 8900.0);
  EXPECT_EQ(a.tas_mps, 230.0);
  EXPECT_EQ(a.heading_deg, 87.0);
  EXPECT_EQ(a.vs_mps, 0.0);
  EXPECT_EQ(a.cleared_alt_m, 8900.0);
  EXPECT_EQ(a.mass_kg, 64000.0);
  EXPECT_EQ(a.alt_quantum_m, 0.0);
  ASSERT_EQ(a.route.size(), 2U);
  EXPECT_EQ(a.route[0].name, "P1");
  EXPECT_EQ(a.route[0].position.lat_deg, 30.0);
  EXPECT_EQ(a.route[0].position.lon_deg, 113.0);
  EXPECT_EQ(a.route[1].name, "P2");
  EXPECT_EQ(a.route[1].position.lat_deg, 30.2);
  EXPECT_EQ(a.route[1].position.lon_deg, 116.0);
  EXPECT_EQ(a.active_waypoint, 1U);
}

TEST(ScenarioFile, WritesTheIcdFormat) {
  const Scenario s = read_text(kIcdExample).at(0);
  EXPECT_EQ(to_json_line(s),
            R"({"id":"s000001","start_time":"2018-06-01T08:00:00Z",)"
            R"("conflict":{"a":"CCA1234","b":"CES5678","t_los_s":301.5,"category":"crossing"},)"
            R"("aircraft":[{"callsign":"CCA1234","type":"A320","lat_deg":30.1,"lon_deg":114.2,)"
            R"("alt_m":8900.0,"tas_mps":230.0,"heading_deg":87.0,"vs_mps":0.0,)"
            R"("cleared_alt_m":8900.0,"mass_kg":64000.0,)"
            R"("route":[{"name":"P1","lat_deg":30.0,"lon_deg":113.0},)"
            R"({"name":"P2","lat_deg":30.2,"lon_deg":116.0}],"active_waypoint":1},)"
            R"({"callsign":"CES5678","type":"B738","lat_deg":29.5,"lon_deg":115.5,)"
            R"("alt_m":8900.0,"tas_mps":225.0,"heading_deg":0.0,"vs_mps":0.0,)"
            R"("cleared_alt_m":8900.0,)"
            R"("route":[{"name":"Q1","lat_deg":29.4,"lon_deg":115.5},)"
            R"({"name":"Q2","lat_deg":31.0,"lon_deg":115.5}],"active_waypoint":1}]})");
}

TEST(ScenarioFile, OptionalKeysWrittenOnlyWhenSet) {
  Scenario s = read_text(kIcdExample).at(0);
  s.start_time_ns.reset();
  s.conflict.reset();
  s.aircraft.resize(1);
  s.aircraft[0].mass_kg.reset();
  std::string line = to_json_line(s);
  EXPECT_EQ(line.find("start_time"), std::string::npos) << line;
  EXPECT_EQ(line.find("conflict"), std::string::npos) << line;
  EXPECT_EQ(line.find("mass_kg"), std::string::npos) << line;
  EXPECT_EQ(line.find("alt_quantum_m"), std::string::npos) << line;
  s.aircraft[0].alt_quantum_m = 7.62;
  line = to_json_line(s);
  EXPECT_EQ(line.find("null"), std::string::npos) << line;
  EXPECT_NE(line.find(R"("alt_quantum_m":7.62,)"), std::string::npos) << line;
  expect_same(read_text(line).at(0), s);
}

TEST(ScenarioFile, OptionalKeysDefault) {
  const std::string line =
      R"({"id":"m","aircraft":[{"callsign":"A1","type":"E190","lat_deg":1,"lon_deg":2,)"
      R"("alt_m":3000,"tas_mps":150,"heading_deg":0,)"
      R"("route":[{"name":"X","lat_deg":1,"lon_deg":3},{"name":"Y","lat_deg":1,"lon_deg":4}],)"
      R"("active_waypoint":0}]})";
  const Scenario s = read_text(line).at(0);
  EXPECT_FALSE(s.start_time_ns.has_value());
  EXPECT_FALSE(s.conflict.has_value());
  const AircraftInit& a = s.aircraft.at(0);
  EXPECT_EQ(a.cleared_alt_m, 3000.0);
  EXPECT_EQ(a.vs_mps, 0.0);
  EXPECT_EQ(a.alt_quantum_m, 0.0);
  EXPECT_FALSE(a.mass_kg.has_value());
  EXPECT_EQ(a.active_waypoint, 0U);
}

TEST(ScenarioFile, UnknownKeysAreIgnored) {
  std::string line = replaced(kBase, R"("id":"s1",)", R"("id":"s1","remarks":[1,{"x":null}],)");
  line = replaced(line, R"("callsign":"CES5678",)", R"("callsign":"CES5678","squawk":"7000",)");
  line = replaced(line, R"({"name":"Q1",)", R"({"name":"Q1","fly_over":true,)");
  line = replaced(line, R"("t_los_s":301.5,)", R"("t_los_s":301.5,"cpa_h_m":1200,)");
  expect_same(read_text(line).at(0), read_text(kBase).at(0));
}

TEST(ScenarioFile, FractionalSecondsOfStartTime) {
  const std::int64_t t0_ns = std::int64_t{1527840000} * 1'000'000'000;
  const auto start_of = [](const std::string& time) {
    return read_text(replaced(kBase, "2018-06-01T08:00:00Z", time)).at(0).start_time_ns;
  };
  EXPECT_EQ(start_of("2018-06-01T08:00:00.25Z"), t0_ns + 250'000'000);
  EXPECT_EQ(start_of("2018-06-01T08:00:00.000000001Z"), t0_ns + 1);
  EXPECT_EQ(start_of("1970-01-01T00:00:00Z"), 0);
  EXPECT_EQ(start_of("1969-12-31T23:59:59.5Z"), -500'000'000);
  EXPECT_EQ(start_of("2000-02-29T00:00:00Z"), std::int64_t{951782400} * 1'000'000'000);

  Scenario s = read_text(kBase).at(0);
  s.start_time_ns = t0_ns + 250'000'000;
  EXPECT_NE(to_json_line(s).find(R"("start_time":"2018-06-01T08:00:00.25Z")"), std::string::npos);
  s.start_time_ns = -1;
  EXPECT_NE(to_json_line(s).find(R"("start_time":"1969-12-31T23:59:59.999999999Z")"),
            std::string::npos);
}

/// Random scenarios over the whole valid range, with doubles that need all 17 digits.
std::vector<Scenario> random_scenarios(std::uint64_t seed, std::size_t count) {
  std::mt19937_64 rng(seed);
  const auto uniform = [&rng](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const auto chance = [&rng]() { return std::bernoulli_distribution(0.5)(rng); };
  const std::vector<std::string> types{"A320", "B738", "A333", "E190"};
  std::vector<Scenario> scenarios;
  for (std::size_t n = 0; n < count; ++n) {
    Scenario s;
    s.id = "r" + std::to_string(n);
    if (chance()) {
      s.start_time_ns = std::uniform_int_distribution<std::int64_t>(-9'000'000'000'000'000'000,
                                                                    9'000'000'000'000'000'000)(rng);
    }
    const std::size_t aircraft = std::uniform_int_distribution<std::size_t>(1, 6)(rng);
    for (std::size_t i = 0; i < aircraft; ++i) {
      AircraftInit a;
      a.callsign = "R" + std::to_string(n) + "_" + std::to_string(i);
      a.type = types[std::uniform_int_distribution<std::size_t>(0, types.size() - 1)(rng)];
      a.position = {uniform(-90.0, 90.0), uniform(-180.0, 180.0)};
      a.alt_m = uniform(-500.0, 20000.0);
      a.tas_mps = uniform(1e-9, 400.0);
      a.heading_deg = uniform(0.0, 360.0);
      a.vs_mps = uniform(-50.0, 50.0);
      a.cleared_alt_m = uniform(-500.0, 20000.0);
      if (chance()) a.mass_kg = uniform(1e-300, 1e6);
      if (chance()) a.alt_quantum_m = uniform(0.0, 100.0);
      const std::size_t points = std::uniform_int_distribution<std::size_t>(2, 12)(rng);
      for (std::size_t k = 0; k < points; ++k) {
        a.route.push_back(
            {"W" + std::to_string(k), {uniform(-90.0, 90.0), uniform(-180.0, 180.0)}});
      }
      a.active_waypoint = std::uniform_int_distribution<std::size_t>(0, points - 1)(rng);
      s.aircraft.push_back(a);
    }
    if (aircraft >= 2 && chance()) {
      s.conflict = ScenarioConflict{s.aircraft[0].callsign, s.aircraft[1].callsign,
                                    uniform(0.0, 600.0), Category::kReciprocal};
    }
    scenarios.push_back(s);
  }
  return scenarios;
}

TEST(ScenarioFile, RoundTripIsExact) {
  std::vector<Scenario> scenarios = random_scenarios(42, 200);
  // Values at the edges of the ranges and of double.
  AircraftInit& edge = scenarios[0].aircraft[0];
  edge.position = {std::nextafter(90.0, 0.0), -180.0};
  edge.alt_m = -500.0;
  edge.tas_mps = std::numeric_limits<double>::denorm_min();
  edge.heading_deg = 360.0;
  edge.vs_mps = -0.1;
  edge.cleared_alt_m = 1.0 / 3.0;
  edge.mass_kg = std::numeric_limits<double>::max();
  edge.alt_quantum_m = std::numeric_limits<double>::min();
  const Waypoint last = edge.route.back();
  edge.route.resize(128, last);
  edge.active_waypoint = 127;

  std::ostringstream out;
  write_scenarios(out, scenarios);
  const std::vector<Scenario> read = read_text(out.str());
  ASSERT_EQ(read.size(), scenarios.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    SCOPED_TRACE(scenarios[i].id);
    expect_same(read[i], scenarios[i]);
  }
}

TEST(ScenarioFile, RoundTripThroughAFile) {
  const std::vector<Scenario> scenarios = random_scenarios(7, 5);
  const std::string path =
      (std::filesystem::path(testing::TempDir()) / "scenario_file_test.jsonl").string();
  write_scenarios(path, scenarios);
  const std::vector<Scenario> read = read_scenarios(path, known_type);
  std::filesystem::remove(path);
  ASSERT_EQ(read.size(), scenarios.size());
  for (std::size_t i = 0; i < read.size(); ++i) expect_same(read[i], scenarios[i]);
}

TEST(ScenarioFile, BlankLinesAndCarriageReturnsAreSkipped) {
  const std::string text = "\n" + kFirstLine + "\r\n   \r\n\t\n" + kBase + "\r\n\n";
  const auto scenarios = read_text(text);
  ASSERT_EQ(scenarios.size(), 2U);
  EXPECT_EQ(scenarios[0].id, "s0");
  EXPECT_EQ(scenarios[1].id, "s1");
  // Blank lines still count.
  EXPECT_EQ(error_of("\n\n" + replaced(kBase, R"("lat_deg":29.5)", R"("lat_deg":123)")),
            "test.jsonl:3: aircraft[1].lat_deg: 123 is outside -90..90");
  EXPECT_TRUE(read_text("").empty());
}

TEST(ScenarioFile, BoundaryValuesAreAccepted) {
  const std::vector<std::string> lines{
      bad(R"("lat_deg":29.5)", R"("lat_deg":-90)"),
      bad(R"("lat_deg":29.6)", R"("lat_deg":90)"),
      bad(R"("lon_deg":115.5)", R"("lon_deg":-180)"),
      bad(R"("lon_deg":117.0)", R"("lon_deg":180)"),
      bad(R"("alt_m":8950)", R"("alt_m":-500)"),
      bad(R"("alt_m":8950)", R"("alt_m":20000)"),
      bad(R"("tas_mps":231)", R"("tas_mps":400)"),
      bad(R"("heading_deg":271.5)", R"("heading_deg":0)"),
      bad(R"("heading_deg":271.5)", R"("heading_deg":360)"),
      bad(R"("alt_quantum_m":7.62)", R"("alt_quantum_m":0)"),
      replaced(bad(R"("callsign":"CES5678")", R"("callsign":"CES56789")"), R"("b":"CES5678")",
               R"("b":"CES56789")"),
      bad(R"("name":"Q1")", R"("name":"ABCDEFGH")"),
      bad(R"("t_los_s":301.5)", R"("t_los_s":0)"),
      bad(R"("active_waypoint":1}]})", R"("active_waypoint":0}]})"),
      bad(kBaseRouteB, route_of(128)),
  };
  for (const std::string& line : lines) EXPECT_EQ(error_of(line), "(no error)") << line;
}

TEST(ScenarioFile, ErrorCarriesFileLineAndKey) {
  try {
    read_text(kFirstLine + "\n" + replaced(kBase, R"("lat_deg":29.5)", R"("lat_deg":123)"));
    FAIL() << "no error";
  } catch (const ScenarioFileError& e) {
    EXPECT_EQ(e.where().file, "test.jsonl");
    EXPECT_EQ(e.where().line, 2U);
    EXPECT_EQ(e.where().key, "aircraft[1].lat_deg");
    EXPECT_STREQ(e.what(), "test.jsonl:2: aircraft[1].lat_deg: 123 is outside -90..90");
  }
}

TEST(ScenarioFile, MissingFileIsAnError) {
  try {
    read_scenarios("/nonexistent/scenarios.jsonl", known_type);
    FAIL() << "no error";
  } catch (const ScenarioFileError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/scenarios.jsonl: cannot open", 0), 0U)
        << e.what();
    EXPECT_EQ(e.where().line, 0U);
  }
}

TEST(ScenarioFile, WritingANonFiniteNumberIsAnError) {
  Scenario s = read_text(kBase).at(0);
  s.aircraft[1].alt_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(to_json_line(s), std::invalid_argument);
  s = read_text(kBase).at(0);
  s.aircraft[0].route[1].position.lon_deg = std::numeric_limits<double>::infinity();
  EXPECT_THROW(to_json_line(s), std::invalid_argument);
}

/// A bad second line: what it is, the message's "file:line: key: " prefix, and a part of the
/// problem's description.
struct BadInput {
  std::string name;
  std::string line;
  std::string prefix;
  std::string problem;
};

std::vector<BadInput> bad_inputs() {
  const std::string at = "test.jsonl:2: ";
  const std::string b = at + "aircraft[1].";
  return {
      // Not JSON, or not a JSON object.
      {"NotJson", "not json", at + "malformed JSON", "invalid literal"},
      {"Truncated", kBase.substr(0, kBase.find(R"(,"tas_mps":231)")),
       at + "aircraft[1]: malformed JSON", "end of input"},
      {"TrailingComma", bad(R"("heading_deg":271.5,)", R"("heading_deg":271.5,,)"),
       at + "aircraft[1]: malformed JSON", "syntax error"},
      {"NotAnObject", "[1, 2]", at + "expected an object, got array", ""},
      {"NaN", bad(R"("lat_deg":29.5)", R"("lat_deg":NaN)"), b + "lat_deg: malformed JSON",
       "NaN and Infinity are not JSON numbers"},
      {"MinusInfinity", bad(R"("tas_mps":231)", R"("tas_mps":-Infinity)"),
       b + "tas_mps: malformed JSON", "NaN and Infinity are not JSON numbers"},
      {"LowerCaseNan", bad(R"("lon_deg":112.5)", R"("lon_deg":nan)"),
       b + "route[1].lon_deg: malformed JSON", "NaN and Infinity"},
      {"Overflow", bad(R"("alt_m":8950)", R"("alt_m":1e999)"), b + "alt_m: number is not finite",
       "1e999"},
      {"NegativeOverflow", bad(R"("lon_deg":117.0)", R"("lon_deg":-1e999)"),
       b + "route[0].lon_deg: number is not finite", "-1e999"},
      // Missing required keys.
      {"MissingId", bad(R"("id":"s1",)", ""), at + "id: missing required key", ""},
      {"MissingAircraft", bad(R"("aircraft":[)", R"("traffic":[)"),
       at + "aircraft: missing required key", ""},
      {"MissingCallsign", bad(R"("callsign":"CES5678")", R"("cs":"CES5678")"),
       b + "callsign: missing required key", ""},
      {"MissingType", bad(R"("type":"B738")", R"("icao_type":"B738")"),
       b + "type: missing required key", ""},
      {"MissingLat", bad(R"("lat_deg":29.5)", R"("latitude":29.5)"),
       b + "lat_deg: missing required key", ""},
      {"MissingLon", bad(R"("lon_deg":115.5)", R"("longitude":115.5)"),
       b + "lon_deg: missing required key", ""},
      {"MissingAlt", bad(R"("alt_m":8950)", R"("alt_ft":8950)"), b + "alt_m: missing required key",
       ""},
      {"MissingTas", bad(R"("tas_mps":231)", R"("cas_mps":231)"),
       b + "tas_mps: missing required key", ""},
      {"MissingHeading", bad(R"("heading_deg":271.5)", R"("track_deg":271.5)"),
       b + "heading_deg: missing required key", ""},
      {"MissingRoute", bad(kBaseRouteB, R"("path":[])"), b + "route: missing required key", ""},
      {"MissingActiveWaypoint", bad(R"(,"active_waypoint":1}]})", "}]}"),
       b + "active_waypoint: missing required key", ""},
      {"MissingWaypointName", bad(R"("name":"Q2")", R"("fix":"Q2")"),
       b + "route[1].name: missing required key", ""},
      {"MissingWaypointLat", bad(R"("lat_deg":29.6)", R"("lat":29.6)"),
       b + "route[0].lat_deg: missing required key", ""},
      {"MissingWaypointLon", bad(R"("lon_deg":112.5)", R"("lon":112.5)"),
       b + "route[1].lon_deg: missing required key", ""},
      {"MissingConflictTime", bad(R"("t_los_s":301.5,)", ""),
       at + "conflict.t_los_s: missing required key", ""},
      // Wrong JSON types.
      {"IdNotString", bad(R"("id":"s1")", R"("id":1)"), at + "id: expected a string, got number",
       ""},
      {"AircraftNotArray", bad(R"("aircraft":[)", R"("aircraft":{"x":1},"y":[)"),
       at + "aircraft: expected an array, got object", ""},
      {"AircraftEntryNotObject", bad(R"("active_waypoint":1}]})", R"("active_waypoint":1},7]})"),
       at + "aircraft[2]: expected an object, got number", ""},
      {"AltString", bad(R"("alt_m":8950)", R"("alt_m":"8950")"),
       b + "alt_m: expected a number, got string", ""},
      {"CallsignNumber", bad(R"("callsign":"CES5678")", R"("callsign":5678)"),
       b + "callsign: expected a string, got number", ""},
      {"MassNull", bad(R"("mass_kg":70000)", R"("mass_kg":null)"),
       b + "mass_kg: expected a number, got null", ""},
      {"VsBoolean", bad(R"("vs_mps":-1.5)", R"("vs_mps":true)"),
       b + "vs_mps: expected a number, got boolean", ""},
      {"RouteNotArray", bad(kBaseRouteB, R"("route":"Q1 Q2")"),
       b + "route: expected an array, got string", ""},
      {"WaypointNotObject", bad(R"({"name":"Q2","lat_deg":29.7,"lon_deg":112.5})", R"("Q2")"),
       b + "route[1]: expected an object, got string", ""},
      {"ActiveWaypointFraction", bad(R"(,"active_waypoint":1}]})", R"(,"active_waypoint":1.5}]})"),
       b + "active_waypoint: expected an integer, got number", ""},
      {"ConflictNotObject",
       bad(R"("conflict":{"a":"CCA1234","b":"CES5678","t_los_s":301.5,"category":"crossing"})",
           R"("conflict":[])"),
       at + "conflict: expected an object, got array", ""},
      {"StartTimeNumber",
       bad(R"("start_time":"2018-06-01T08:00:00Z")", R"("start_time":1527840000)"),
       at + "start_time: expected a string, got number", ""},
      // Impossible values.
      {"LatTooHigh", bad(R"("lat_deg":29.5)", R"("lat_deg":123)"),
       b + "lat_deg: 123 is outside -90..90", ""},
      {"LatTooLow", bad(R"("lat_deg":29.5)", R"("lat_deg":-90.5)"),
       b + "lat_deg: -90.5 is outside -90..90", ""},
      {"LonTooHigh", bad(R"("lon_deg":115.5)", R"("lon_deg":180.5)"),
       b + "lon_deg: 180.5 is outside -180..180", ""},
      {"WaypointLatTooHigh", bad(R"("lat_deg":29.7)", R"("lat_deg":91)"),
       b + "route[1].lat_deg: 91 is outside -90..90", ""},
      {"WaypointLonTooLow", bad(R"("lon_deg":117.0)", R"("lon_deg":-181)"),
       b + "route[0].lon_deg: -181 is outside -180..180", ""},
      {"UnknownType", bad(R"("type":"B738")", R"("type":"B999")"),
       b + "type: \"B999\" is not a known aircraft type", ""},
      {"RouteOfOnePoint", bad(kBaseRouteB, route_of(1)), b + "route: needs 2..128 points, has 1",
       ""},
      {"RouteOf129Points", bad(kBaseRouteB, route_of(129)),
       b + "route: needs 2..128 points, has 129", ""},
      {"ActiveWaypointPastEnd", bad(R"(,"active_waypoint":1}]})", R"(,"active_waypoint":2}]})"),
       b + "active_waypoint: 2 is outside 0..1", "TO waypoint"},
      {"ActiveWaypointNegative", bad(R"(,"active_waypoint":1}]})", R"(,"active_waypoint":-1}]})"),
       b + "active_waypoint: -1 is outside 0..1", ""},
      {"AltTooLow", bad(R"("alt_m":8950)", R"("alt_m":-500.5)"),
       b + "alt_m: -500.5 is outside -500..20000", ""},
      {"AltTooHigh", bad(R"("alt_m":8950)", R"("alt_m":20001)"),
       b + "alt_m: 20001 is outside -500..20000", ""},
      {"ClearedAltTooHigh", bad(R"("cleared_alt_m":9200)", R"("cleared_alt_m":25000)"),
       b + "cleared_alt_m: 25000 is outside -500..20000", ""},
      {"TasZero", bad(R"("tas_mps":231)", R"("tas_mps":0)"),
       b + "tas_mps: 0 is outside 0..400 (0 excluded)", ""},
      {"TasTooHigh", bad(R"("tas_mps":231)", R"("tas_mps":400.5)"),
       b + "tas_mps: 400.5 is outside 0..400", ""},
      {"HeadingNegative", bad(R"("heading_deg":271.5)", R"("heading_deg":-1)"),
       b + "heading_deg: -1 is outside 0..360", ""},
      {"HeadingTooHigh", bad(R"("heading_deg":271.5)", R"("heading_deg":360.5)"),
       b + "heading_deg: 360.5 is outside 0..360", ""},
      {"MassZero", bad(R"("mass_kg":70000)", R"("mass_kg":0)"), b + "mass_kg: 0 is not positive",
       ""},
      {"MassNegative", bad(R"("mass_kg":70000)", R"("mass_kg":-70000)"),
       b + "mass_kg: -70000 is not positive", ""},
      {"AltQuantumNegative", bad(R"("alt_quantum_m":7.62)", R"("alt_quantum_m":-7.62)"),
       b + "alt_quantum_m: -7.62 is negative", ""},
      {"DuplicateCallsign", bad(R"("callsign":"CES5678")", R"("callsign":"CCA1234")"),
       b + "callsign: \"CCA1234\" is also the call sign of aircraft[0]", ""},
      {"EmptyCallsign", bad(R"("callsign":"CES5678")", R"("callsign":"")"),
       b + "callsign: must not be empty", ""},
      {"CallsignTooLong", bad(R"("callsign":"CES5678")", R"("callsign":"CES567890")"),
       b + "callsign: \"CES567890\" is longer than 8 bytes", ""},
      {"TypeTooLong", bad(R"("type":"B738")", R"("type":"B7380")"),
       b + "type: \"B7380\" is longer than 4 bytes", ""},
      {"WaypointNameTooLong", bad(R"("name":"Q1")", R"("name":"ABCDEFGHI")"),
       b + "route[0].name: \"ABCDEFGHI\" is longer than 8 bytes", ""},
      {"EmptyAircraft", R"({"id":"s1","aircraft":[]})",
       at + "aircraft: must hold at least one aircraft", ""},
      {"EmptyId", bad(R"("id":"s1")", R"("id":"")"), at + "id: must not be empty", ""},
      {"DuplicateScenarioId", bad(R"("id":"s1")", R"("id":"s0")"),
       at + "id: \"s0\" is also the id of the scenario on line 1", ""},
      {"ConflictAUnknown", bad(R"("a":"CCA1234")", R"("a":"CSN1")"),
       at + "conflict.a: \"CSN1\" is not the call sign of an aircraft of the scenario", ""},
      {"ConflictBUnknown", bad(R"("b":"CES5678")", R"("b":"CSN2")"),
       at + "conflict.b: \"CSN2\" is not the call sign", ""},
      {"ConflictSameAircraft", bad(R"("b":"CES5678")", R"("b":"CCA1234")"),
       at + "conflict.b: \"CCA1234\" is the same aircraft as a", ""},
      {"ConflictTimeNegative", bad(R"("t_los_s":301.5)", R"("t_los_s":-1)"),
       at + "conflict.t_los_s: -1 is negative", ""},
      {"UnknownCategory", bad(R"("category":"crossing")", R"("category":"head-on")"),
       at + "conflict.category: \"head-on\" is not one of same, reciprocal, crossing", ""},
      {"StartTimeNoZone", bad("2018-06-01T08:00:00Z", "2018-06-01T08:00:00"),
       at + "start_time: \"2018-06-01T08:00:00\" is not an ISO-8601 UTC time", ""},
      {"StartTimeOffset", bad("2018-06-01T08:00:00Z", "2018-06-01T08:00:00+08:00"),
       at + "start_time: ", "is not an ISO-8601 UTC time"},
      {"StartTimeSpace", bad("2018-06-01T08:00:00Z", "2018-06-01 08:00:00Z"),
       at + "start_time: ", "is not an ISO-8601 UTC time"},
      {"StartTimeNoDay", bad("2018-06-01T08:00:00Z", "2018-02-29T08:00:00Z"),
       at + "start_time: ", "is not an ISO-8601 UTC time"},
      {"StartTimeHour24", bad("2018-06-01T08:00:00Z", "2018-06-01T24:00:00Z"),
       at + "start_time: ", "is not an ISO-8601 UTC time"},
      {"StartTimeEmptyFraction", bad("2018-06-01T08:00:00Z", "2018-06-01T08:00:00.Z"),
       at + "start_time: ", "is not an ISO-8601 UTC time"},
      {"StartTimeTenDigits", bad("2018-06-01T08:00:00Z", "2018-06-01T08:00:00.1234567890Z"),
       at + "start_time: ", "is not an ISO-8601 UTC time"},
      {"StartTimeSigned", bad("2018-06-01T08:00:00Z", "2018-06-01T08:-1:00Z"),
       at + "start_time: ", "is not an ISO-8601 UTC time"},
      {"StartTimeYear2262", bad("2018-06-01T08:00:00Z", "2262-06-01T08:00:00Z"),
       at + "start_time: ", "is not an ISO-8601 UTC time"},
  };
}

class ScenarioFileBadInput : public testing::TestWithParam<BadInput> {};

TEST_P(ScenarioFileBadInput, NamesLineAndKey) {
  const BadInput& input = GetParam();
  const std::string message = error_of(kFirstLine + "\n" + input.line + "\n");
  EXPECT_EQ(message.substr(0, input.prefix.size()), input.prefix) << message;
  EXPECT_NE(message.find(input.problem), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(ScenarioFile, ScenarioFileBadInput, testing::ValuesIn(bad_inputs()),
                         [](const testing::TestParamInfo<BadInput>& param) {
                           return param.param.name;
                         });

}  // namespace
}  // namespace atc::simulator
