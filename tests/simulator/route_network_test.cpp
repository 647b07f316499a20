// Route network: a hand-made network, the airway generator, the real navigation data readers.
#include "atc/simulator/route_network.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <string>

#include "atc/simulator/airway_generator.hpp"
#include "atc/simulator/navdata_reader.hpp"
#include "atc/simulator/units.hpp"

namespace atc::simulator {
namespace {

const std::string kShared = ATC_SHARED_DIR;
const std::string kEarthAwy = kShared + "/realdata/airways_traffic/earth_awy.dat";
const std::string kFixDat = kShared + "/realdata/xplane_navdata_2013/fix.dat";

/// A plus sign of two airways crossing at right angles at fix C, and a third airway meeting A at
/// 30 degrees without a shared fix.
RouteNetwork plus_network() {
  const LatLon c{30.0, 110.0};
  std::vector<Fix> fixes{
      {"WESTA", destination(c, 270.0, 100e3)}, {"CENTR", c},
      {"EASTA", destination(c, 90.0, 100e3)},  {"NORTA", destination(c, 0.0, 100e3)},
      {"SOUTA", destination(c, 180.0, 100e3)}, {"EASTB", destination(c, 90.0, 200e3)}};
  const LatLon mid_ab = destination(c, 90.0, 150e3);
  fixes.push_back({"SKEWA", destination(mid_ab, 30.0, 50e3)});
  fixes.push_back({"SKEWB", destination(mid_ab, 210.0, 50e3)});
  std::vector<Airway> airways{{"A1", {0, 1, 2, 5}}, {"B2", {3, 1, 4}}, {"G3", {6, 7}}};
  return RouteNetwork(std::move(fixes), std::move(airways));
}

std::string temp_file(const std::string& name, const std::string& content) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() /
      ("atc_route_network_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p, std::ios::binary) << content;
  return p.string();
}

TEST(RouteNetwork, LegsAdjacencyAndCrossings) {
  const RouteNetwork net = plus_network();
  ASSERT_EQ(net.legs(0).size(), 3u);
  EXPECT_NEAR(net.legs(0)[0].length_m, 100e3, 1.0);
  EXPECT_NEAR(net.length_m(0), 300e3, 3.0);
  EXPECT_EQ(std::vector<std::size_t>(net.airways_at(1).begin(), net.airways_at(1).end()),
            (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(std::vector<std::size_t>(net.neighbours(1).begin(), net.neighbours(1).end()),
            (std::vector<std::size_t>{0, 2, 3, 4}));
  ASSERT_EQ(net.crossings().size(), 2u);
  const Crossing& at_fix = net.crossings()[0];
  ASSERT_TRUE(at_fix.fix.has_value());
  EXPECT_EQ(*at_fix.fix, 1u);
  EXPECT_NEAR(at_fix.angle_deg, 90.0, 0.1);
  EXPECT_NEAR(at_fix.a.along_m, 100e3, 1.0);
  EXPECT_NEAR(at_fix.b.along_m, 100e3, 1.0);
  const Crossing& between = net.crossings()[1];
  EXPECT_FALSE(between.fix.has_value());
  // The skewed airway runs 30 degrees off north; A1's track there has turned 0.8 degrees from east
  // (geodesic convergence over 150 km at 30N).
  EXPECT_NEAR(between.angle_deg, 60.8, 0.1);
  EXPECT_NEAR(between.a.along_m, 250e3, 50.0);
  EXPECT_NEAR(encounter_angle_deg(between, Direction::kForward, Direction::kForward) +
                  encounter_angle_deg(between, Direction::kForward, Direction::kBackward),
              180.0, 1e-9);
  const NetworkStats s = net.stats();
  EXPECT_EQ(s.crossing_count, 1u);
  EXPECT_EQ(s.intersection_count, 1u);
  EXPECT_EQ(s.leg_count, 6u);
  EXPECT_NEAR(s.crossing_deg_median, 90.0, 0.1);
}

TEST(RouteNetwork, SpatialQueries) {
  const RouteNetwork net = plus_network();
  const LatLon c{30.0, 110.0};
  EXPECT_EQ(net.crossings_near(c, 10e3, 0.0, 90.0), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(net.crossings_near(c, 10e3, 0.0, 80.0).empty());
  EXPECT_EQ(net.crossings_near(c, 200e3, 45.0, 75.0), (std::vector<std::size_t>{1}));
  // 20 km north of EASTA: the second leg of B2 is 100 km away, A1's legs 20 km.
  const std::vector<std::size_t> near =
      net.legs_near(destination(destination(c, 90.0, 100e3), 0.0, 20e3), 21e3);
  ASSERT_EQ(near.size(), 2u);
  EXPECT_EQ(net.all_legs()[near[0]].airway, 0u);
  EXPECT_EQ(net.all_legs()[near[1]].airway, 0u);
}

TEST(RouteNetwork, RouteAlongBothDirections) {
  const RouteNetwork net = plus_network();
  const AirwayPoint centre = net.at_fix(0, 1);
  // Forward, starting 30 km before CENTR, reaching 150 km ahead: WESTA CENTR EASTA EASTB.
  const std::optional<AirwayRoute> fwd = net.route_along(centre, Direction::kForward, -30e3, 150e3);
  ASSERT_TRUE(fwd.has_value());
  ASSERT_EQ(fwd->waypoints.size(), 4u);
  EXPECT_EQ(fwd->waypoints[0].name, "WESTA");
  EXPECT_EQ(fwd->waypoints[3].name, "EASTB");
  EXPECT_NEAR(distance_m(fwd->start, destination({30.0, 110.0}, 270.0, 30e3)), 0.0, 1.0);
  EXPECT_NEAR(wrap_180(fwd->start_track_deg - 90.0), 0.0, 0.5);
  // Backward from 30 km after CENTR (in the westbound sense), 50 km ahead: CENTR WESTA.
  const std::optional<AirwayRoute> back = net.route_along(centre, Direction::kBackward, 30e3, 50e3);
  ASSERT_TRUE(back.has_value());
  ASSERT_EQ(back->waypoints.size(), 2u);
  EXPECT_EQ(back->waypoints[0].name, "CENTR");
  EXPECT_EQ(back->waypoints[1].name, "WESTA");
  EXPECT_NEAR(wrap_180(back->start_track_deg - 270.0), 0.0, 0.5);
  EXPECT_NEAR(back->start_point.along_m, 70e3, 1.0);
  // Starting exactly on a fix: that fix is the FROM waypoint.
  const std::optional<AirwayRoute> on_fix = net.route_along(centre, Direction::kForward, 0.0, 10e3);
  ASSERT_TRUE(on_fix.has_value());
  EXPECT_EQ(on_fix->waypoints[0].name, "CENTR");
  EXPECT_EQ(on_fix->waypoints[1].name, "EASTA");
  // Beyond the ends.
  EXPECT_FALSE(net.route_along(centre, Direction::kForward, -101e3, 10e3).has_value());
  EXPECT_FALSE(net.route_along(centre, Direction::kForward, 0.0, 201e3).has_value());
  EXPECT_FALSE(net.route_along(centre, Direction::kBackward, 0.0, 101e3).has_value());
}

TEST(RouteNetwork, RandomPointKeepsMargin) {
  const RouteNetwork net = plus_network();
  Rng rng(7);
  for (int i = 0; i < 200; ++i) {
    const std::optional<AirwayPoint> p = net.random_point(rng, 40e3);
    ASSERT_TRUE(p.has_value());
    EXPECT_GE(p->along_m, 40e3);
    EXPECT_LE(p->along_m, net.length_m(p->airway) - 40e3);
  }
  EXPECT_FALSE(net.random_point(rng, 200e3).has_value());
}

TEST(RouteNetwork, RejectsBadAirways) {
  const std::vector<Fix> fixes{{"AAAAA", {30.0, 110.0}}, {"BBBBB", {31.0, 110.0}}};
  EXPECT_THROW(RouteNetwork(fixes, {{"A1", {0}}}), std::invalid_argument);
  EXPECT_THROW(RouteNetwork(fixes, {{"A1", {0, 2}}}), std::invalid_argument);
  EXPECT_THROW(RouteNetwork(fixes, {{"A1", {0, 1, 1}}}), std::invalid_argument);
}

TEST(Region, ParsesAndReportsErrors) {
  const Region r = parse_region("18, 54,73,135");
  EXPECT_EQ(r.lat_min_deg, 18.0);
  EXPECT_EQ(r.lat_max_deg, 54.0);
  EXPECT_EQ(r.lon_min_deg, 73.0);
  EXPECT_EQ(r.lon_max_deg, 135.0);
  EXPECT_TRUE(r.contains({30.0, 110.0}));
  EXPECT_FALSE(r.contains({30.0, 140.0}));
  const auto message = [](const std::string& text) {
    try {
      parse_region(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("18,54,73").find("four comma-separated numbers"), std::string::npos);
  EXPECT_NE(message("18,54,73,135,1").find("got 5"), std::string::npos);
  EXPECT_NE(message("18,5x,73,135").find("lat_max \"5x\" is not a number"), std::string::npos);
  EXPECT_NE(message("18,54,,135").find("lon_min"), std::string::npos);
  EXPECT_NE(message("-95,54,73,135").find("[-90, 90]"), std::string::npos);
  EXPECT_NE(message("18,54,73,185").find("[-180, 180]"), std::string::npos);
  EXPECT_NE(message("54,18,73,135").find("lat_min must be below lat_max"), std::string::npos);
  EXPECT_NE(message("18,54,135,73").find("lon_min must be below lon_max"), std::string::npos);
}

TEST(AirwayGenerator, SameSeedSameNetwork) {
  Rng r1(42), r2(42), r3(43);
  const RouteNetwork a = generate_airways({}, r1), b = generate_airways({}, r2),
                     c = generate_airways({}, r3);
  ASSERT_EQ(a.fixes().size(), b.fixes().size());
  ASSERT_EQ(a.airways().size(), b.airways().size());
  for (std::size_t i = 0; i < a.fixes().size(); ++i) {
    EXPECT_EQ(a.fixes()[i].name, b.fixes()[i].name);
    EXPECT_EQ(a.fixes()[i].position.lat_deg, b.fixes()[i].position.lat_deg);
    EXPECT_EQ(a.fixes()[i].position.lon_deg, b.fixes()[i].position.lon_deg);
  }
  for (std::size_t i = 0; i < a.airways().size(); ++i) {
    EXPECT_EQ(a.airways()[i].designator, b.airways()[i].designator);
    EXPECT_EQ(a.airways()[i].fixes, b.airways()[i].fixes);
  }
  EXPECT_NE(a.fixes()[0].name + a.fixes()[1].name, c.fixes()[0].name + c.fixes()[1].name);
}

/// Airway pairs that run parallel: every fix of one lies 10-20 nm abeam a leg of the other.
std::size_t count_parallel_pairs(const RouteNetwork& net) {
  std::size_t pairs = 0;
  for (std::size_t a = 0; a < net.airways().size(); ++a) {
    const std::vector<std::size_t> candidates =
        net.legs_near(net.position(net.at_fix(a, 0)), nm_to_m(21.0));
    std::set<std::size_t> others;
    for (std::size_t l : candidates) {
      if (net.all_legs()[l].airway != a) others.insert(net.all_legs()[l].airway);
    }
    for (std::size_t b : others) {
      bool abeam = net.airways()[a].fixes.size() >= 3;
      for (std::size_t f : net.airways()[a].fixes) {
        double nearest_m = 1e12;
        for (const Leg& leg : net.legs(b)) {
          const LatLon p0 = net.fixes()[leg.from_fix].position,
                       p1 = net.fixes()[leg.to_fix].position;
          const LatLon p = net.fixes()[f].position;
          const double along = along_track_m(p0, p1, p);
          // A fix abeam a turn projects beyond the legs' ends by up to offset * tan(half the turn).
          if (along >= -15e3 && along <= leg.length_m + 15e3) {
            nearest_m = std::min(nearest_m, std::abs(cross_track_m(p0, p1, p)));
          }
        }
        abeam = abeam && nearest_m >= nm_to_m(9.5) && nearest_m <= nm_to_m(20.5);
      }
      if (abeam) ++pairs;
    }
  }
  return pairs;
}

TEST(AirwayGenerator, Structure) {
  Rng rng(1);
  const RouteNetwork net = generate_airways({}, rng);
  const NetworkStats s = net.stats();
  EXPECT_GT(s.airway_count, 100u);
  EXPECT_GT(s.crossing_count, 200u);
  EXPECT_EQ(s.intersection_count, 0u) << "every crossing of legs must have become a shared fix";
  std::set<std::string> names, designators;
  for (const Fix& f : net.fixes()) {
    EXPECT_EQ(f.name.size(), 5u);
    EXPECT_TRUE(kChinaRegion.contains(f.position)) << f.name;
    names.insert(f.name);
  }
  EXPECT_EQ(names.size(), net.fixes().size()) << "fix names must be unique";
  for (const Airway& a : net.airways()) designators.insert(a.designator);
  EXPECT_EQ(designators.size(), net.airways().size()) << "designators must be unique";
  EXPECT_GT(count_parallel_pairs(net), 5u);
  // Every airway can be flown both ways: from the same start, opposite tracks and fixes.
  for (std::size_t a = 0; a < net.airways().size(); ++a) {
    const double len_m = net.length_m(a);
    const AirwayPoint mid{a, 0.5 * len_m};
    const auto fwd = net.route_along(mid, Direction::kForward, -0.2 * len_m, 0.6 * len_m);
    const auto back = net.route_along(mid, Direction::kBackward, 0.2 * len_m, 0.25 * len_m);
    ASSERT_TRUE(fwd && back) << a;
    EXPECT_NEAR(distance_m(fwd->start, back->start), 0.0, 1.0);
    EXPECT_NEAR(std::abs(wrap_180(fwd->start_track_deg - back->start_track_deg)), 180.0, 1e-6);
    EXPECT_EQ(fwd->waypoints[1].name, back->waypoints[0].name);
    EXPECT_EQ(fwd->waypoints[0].name, back->waypoints[1].name);
  }
}

TEST(AirwayGenerator, SmallRegion) {
  Rng rng(3);
  AirwayGeneratorConfig config;
  config.region = parse_region("45,48,5,10");
  const RouteNetwork net = generate_airways(config, rng);
  EXPECT_GE(net.airways().size(), 3u);
  for (const Fix& f : net.fixes()) EXPECT_TRUE(config.region.contains(f.position)) << f.name;
}

TEST(AirwayGenerator, MediansWithinFactorOfRealChina) {
  const std::optional<NetworkStats> real = real_china_stats(kShared);
  if (!real)
    GTEST_SKIP() << "no real airway data at " << kEarthAwy << ": cannot compare the medians";
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Rng rng(seed);
    const NetworkStats gen = generate_airways({}, rng).stats();
    std::cout << "seed " << seed << ": generated leg median " << gen.leg_km_median
              << " km, crossing median " << gen.crossing_deg_median << " deg (" << gen.fix_count
              << " fixes, " << gen.airway_count << " airways, " << gen.crossing_count
              << " crossings); real China " << real->leg_km_median << " km, "
              << real->crossing_deg_median << " deg\n";
    EXPECT_LE(gen.leg_km_median, 1.5 * real->leg_km_median);
    EXPECT_GE(gen.leg_km_median, real->leg_km_median / 1.5);
    EXPECT_LE(gen.crossing_deg_median, 1.5 * real->crossing_deg_median);
    EXPECT_GE(gen.crossing_deg_median, real->crossing_deg_median / 1.5);
  }
}

TEST(NavdataReader, EarthAwyRowsAndChinaBox) {
  if (!std::filesystem::exists(kEarthAwy)) GTEST_SKIP() << "no " << kEarthAwy;
  const std::vector<AirwayRow> rows = read_earth_awy_rows(kEarthAwy);
  EXPECT_EQ(rows.size(), 102204u);  // README: 102,204 rows, 9,667 designators
  std::set<std::string> designators;
  for (const AirwayRow& r : rows) designators.insert(r.route);
  EXPECT_EQ(designators.size(), 9667u);
  EXPECT_EQ(rows.back().fix, "KPT");  // CR stripped from the last field
  EXPECT_EQ(rows.back().position.lon_deg, 10.349833);
  std::size_t in_china = 0;
  std::set<std::string> china_routes;
  for (const AirwayRow& r : rows) {
    if (kChinaRegion.contains(r.position)) {
      ++in_china;
      china_routes.insert(r.route);
    }
  }
  EXPECT_NEAR(static_cast<double>(in_china), 6400.0, 200.0);            // README: about 6.4k points
  EXPECT_NEAR(static_cast<double>(china_routes.size()), 1060.0, 60.0);  // and 1.06k routes
  const RouteNetwork china = build_route_network(rows, kChinaRegion);
  const NetworkStats s = china.stats();
  std::cout << "real China: " << s.fix_count << " fixes, " << s.airway_count << " airways, "
            << s.leg_count << " legs, " << s.crossing_count << " crossings at fixes, "
            << s.intersection_count << " between fixes; leg median " << s.leg_km_median
            << " km, crossing median " << s.crossing_deg_median << " deg\n";
  EXPECT_GT(s.airway_count, 1000u);
  for (const Leg& leg : china.all_legs())
    EXPECT_LE(leg.length_m, kMaxAirwayLeg_m) << china.airways()[leg.airway].designator;
  for (const Fix& f : china.fixes()) EXPECT_TRUE(kChinaRegion.contains(f.position)) << f.name;
}

TEST(NavdataReader, FixDatCountsAndChinaBox) {
  if (!std::filesystem::exists(kFixDat)) GTEST_SKIP() << "no " << kFixDat;
  const std::vector<Fix> all = read_fix_dat(kFixDat, std::nullopt);
  EXPECT_EQ(all.size(), 119719u);       // README: 119,719 fixes worldwide
  EXPECT_EQ(all.back().name, "ZZZZ1");  // CR stripped
  const std::vector<Fix> china = read_fix_dat(kFixDat, kChinaRegion);
  EXPECT_NEAR(static_cast<double>(china.size()), 2900.0, 150.0);  // README: about 2.9k
  const std::vector<Fix> europe = read_fix_dat(kFixDat, parse_region("35,72,-12,40"));
  EXPECT_NEAR(static_cast<double>(europe.size()), 19000.0, 1000.0);  // README: about 19k
}

/// The message of the NavdataError that `f` throws, checked to name `file` and `line`.
template <typename F>
std::string navdata_error(F&& f, const std::string& file, std::size_t line) {
  try {
    f();
  } catch (const NavdataError& e) {
    EXPECT_EQ(e.where().file, file);
    EXPECT_EQ(e.where().line, line);
    std::string what = e.what();
    EXPECT_NE(what.find(file + ":" + std::to_string(line) + ": "), std::string::npos) << what;
    return what;
  }
  ADD_FAILURE() << "no NavdataError";
  return {};
}

TEST(NavdataReader, MalformedLinesNameFileAndLine) {
  const std::string good =
      "A1 001 HCE 33.114350 139.788483\r\nA1 002 KARTA 33.193211 138.972397\r\n";
  const std::string fields = temp_file("fields.dat", good + "A1 003 KEC 33.447742\r\n");
  EXPECT_NE(
      navdata_error([&] { read_earth_awy_rows(fields); }, fields, 3).find("expected 5 fields"),
      std::string::npos);
  const std::string number =
      temp_file("number.dat", good + "\r\nA1 003 KEC 33.4x7742 135.794494\r\n");
  EXPECT_NE(
      navdata_error([&] { read_earth_awy_rows(number); }, number, 4).find("latitude \"33.4x7742\""),
      std::string::npos);
  const std::string seq = temp_file("seq.dat", "A1 0x1 HCE 33.114350 139.788483\n");
  EXPECT_NE(navdata_error([&] { read_earth_awy_rows(seq); }, seq, 1).find("SEQ"),
            std::string::npos);
  const std::string range = temp_file("range.dat", good + "A1 003 KEC 93.0 135.794494\r\n");
  EXPECT_NE(navdata_error([&] { read_earth_awy_rows(range); }, range, 3).find("out of range"),
            std::string::npos);
  const std::string header = "I\r\n600 Version - data cycle 2013.10\r\n\r\n";
  const std::string fix_fields =
      temp_file("fix_fields.dat", header + " 39.955873 -081.753000 ZZV65\r\n 10.0 ZZZZ1\r\n99\r\n");
  EXPECT_NE(navdata_error([&] { read_fix_dat(fix_fields, std::nullopt); }, fix_fields, 5)
                .find("expected 3 fields"),
            std::string::npos);
  const std::string no_end = temp_file("no_end.dat", header + " 39.955873 -081.753000 ZZV65\r\n");
  EXPECT_NE(navdata_error([&] { read_fix_dat(no_end, std::nullopt); }, no_end, 4).find("99"),
            std::string::npos);
  const std::string ok = temp_file("ok.dat", header + " 39.955873 -081.753000 ZZV65\r\n99\r\n");
  ASSERT_EQ(read_fix_dat(ok, std::nullopt).size(), 1u);
  EXPECT_EQ(read_fix_dat(ok, std::nullopt)[0].name, "ZZV65");
  EXPECT_THROW(read_fix_dat(kShared + "/no/such/fix.dat", std::nullopt), std::runtime_error);
  for (const std::string& p : {fields, number, seq, range, fix_fields, no_end, ok})
    std::filesystem::remove(p);
}

TEST(NavdataReader, SplitsFarApartPointsAndKeepsFixIdentityByPosition) {
  // ZZ9 jumps 30 degrees (two airways); "DUPE" names two different fixes far apart.
  const std::string path = temp_file("split.dat",
                                     "ZZ9 001 ALPHA 30.0 110.0\nZZ9 002 DUPE 30.5 110.0\nZZ9 003 "
                                     "GAMMA 0.0 110.0\nZZ9 004 DUPE 0.5 110.0\n"
                                     "ZZ8 001 DUPE 30.5 110.0\nZZ8 002 DELTA 31.0 110.5\n");
  const RouteNetwork net = read_earth_awy(path, std::nullopt);
  EXPECT_EQ(net.airways().size(), 3u);
  EXPECT_EQ(net.fixes().size(), 5u);  // ALPHA, DUPE (30.5N), GAMMA, DUPE (0.5N), DELTA
  EXPECT_EQ(net.airways_named("ZZ9").size(), 2u);
  EXPECT_EQ(net.stats().crossing_count, 1u);  // ZZ9 and ZZ8 share the northern DUPE
  const RouteNetwork north = read_earth_awy(path, parse_region("10,40,100,120"));
  EXPECT_EQ(north.airways().size(), 2u);  // the southern piece lies outside
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace atc::simulator
