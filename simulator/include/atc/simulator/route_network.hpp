// A route network of fixes and bidirectional airways: crossings, spatial queries, statistics.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/random.hpp"
#include "atc/simulator/scenario.hpp"

namespace atc::simulator {

/// A latitude/longitude box, degrees, bounds inclusive. It does not wrap across the antimeridian
/// (lon_min_deg < lon_max_deg always).
struct Region {
  double lat_min_deg = 18.0;
  double lat_max_deg = 54.0;
  double lon_min_deg = 73.0;
  double lon_max_deg = 135.0;

  bool contains(LatLon p) const {
    return p.lat_deg >= lat_min_deg && p.lat_deg <= lat_max_deg && p.lon_deg >= lon_min_deg &&
           p.lon_deg <= lon_max_deg;
  }
};

/// The box of mainland China's airways used for the real-data figures and as the default region.
inline constexpr Region kChinaRegion{18.0, 54.0, 73.0, 135.0};

/// Parses "lat_min,lat_max,lon_min,lon_max" in degrees (as `--region` takes it), e.g.
/// "18,54,73,135". Spaces around the numbers are allowed.
/// @throws std::invalid_argument with a message saying what is wrong: not four numbers, a number
///         that does not parse, a latitude outside [-90, 90], a longitude outside [-180, 180], or a
///         minimum not below its maximum.
Region parse_region(std::string_view text);

/// A named fix (waypoint, navaid or airway crossing point).
struct Fix {
  std::string name;
  LatLon position;
};

/// An airway: a designator and its fixes in stored order. Airways are flown in both directions.
struct Airway {
  std::string designator;
  /// Indices into RouteNetwork::fixes(), at least 2, no fix twice in a row.
  std::vector<std::size_t> fixes;
};

/// Which way an airway is flown: along its stored fix order or against it.
enum class Direction { kForward, kBackward };

/// A point on an airway: the distance along its legs from its first stored fix, m.
struct AirwayPoint {
  std::size_t airway = 0;
  double along_m = 0.0;
};

/// One leg of an airway: the geodesic between two consecutive fixes.
struct Leg {
  std::size_t airway = 0;
  std::size_t index = 0;  ///< leg i joins the airway's fixes i and i + 1
  std::size_t from_fix = 0;
  std::size_t to_fix = 0;
  double start_along_m = 0.0;  ///< along-airway distance of from_fix, m
  double length_m = 0.0;       ///< ellipsoidal distance, m
};

/// Two airways meeting at a point: at a shared fix, or where two legs intersect between fixes.
struct Crossing {
  LatLon point;
  std::optional<std::size_t> fix;  ///< the shared fix; empty when legs intersect between fixes
  AirwayPoint a;                   ///< the point on the first airway (a.airway < b.airway)
  AirwayPoint b;                   ///< the point on the second airway
  double track_a_deg = 0.0;        ///< true track of airway a at the point flown forward, [0, 360)
  double track_b_deg = 0.0;        ///< true track of airway b at the point flown forward, [0, 360)
  /// Angle between the two airways' lines at the point, degrees in [0, 90] (airways have no
  /// direction, so 30 and 150 degrees are the same crossing). At a fix an airway's track is the
  /// circular mean of its inbound and outbound leg tracks there (the one leg's at an end).
  double angle_deg = 0.0;
};

/// The angle between the tracks of two aircraft flying a crossing's airways in the given
/// directions, degrees in [0, 180] (category: same < 45, reciprocal > 135).
double encounter_angle_deg(const Crossing& c, Direction dir_a, Direction dir_b);

/// A flight plan along one airway: the aircraft starts at `start` between waypoints[0] (the fix at
/// or behind it) and waypoints[1] (the active TO waypoint); the last waypoint is the first fix at
/// or beyond the requested distance ahead.
struct AirwayRoute {
  std::vector<Waypoint> waypoints;  ///< at least 2, in the order flown
  LatLon start;
  double start_track_deg = 0.0;  ///< true track at the start, [0, 360)
  AirwayPoint start_point;       ///< the start on the airway (along its stored order)
};

/// Summary figures of a network (the same definitions for real and generated networks).
struct NetworkStats {
  std::size_t fix_count = 0;
  std::size_t airway_count = 0;
  std::size_t leg_count = 0;
  std::size_t crossing_count = 0;      ///< airway pairs meeting at a shared fix
  std::size_t intersection_count = 0;  ///< airway pairs whose legs intersect between fixes
  double leg_km_median = 0.0;          ///< median leg length, km (0 with no legs)
  double crossing_deg_median = 0.0;    ///< median Crossing::angle_deg at shared fixes (0 with none)
};

/// A route network: fixes, airways, legs, crossings, and indices for fast queries. Built once
/// (the constructor computes every index), then immutable: all const members are safe to call from
/// several threads at once.
class RouteNetwork {
 public:
  /// @throws std::invalid_argument if an airway has fewer than 2 fixes, a fix index is out of
  ///         range, or two consecutive fixes of an airway are the same fix or less than 1 m apart.
  RouteNetwork(std::vector<Fix> fixes, std::vector<Airway> airways);

  const std::vector<Fix>& fixes() const { return fixes_; }
  const std::vector<Airway>& airways() const { return airways_; }
  /// Every leg of every airway, grouped by airway in stored order.
  const std::vector<Leg>& all_legs() const { return legs_; }
  /// The legs of one airway in stored order.
  std::span<const Leg> legs(std::size_t airway) const;
  /// The airways passing through a fix (adjacency), each once, ascending.
  std::span<const std::size_t> airways_at(std::size_t fix) const;
  /// The fixes one leg away from a fix (adjacency), each once, ascending.
  std::span<const std::size_t> neighbours(std::size_t fix) const;
  /// The airways with this designator (real designators repeat once split into pieces).
  std::vector<std::size_t> airways_named(std::string_view designator) const;

  /// Total length of an airway, m.
  double length_m(std::size_t airway) const;
  /// The point of an airway at its `position`-th stored fix.
  AirwayPoint at_fix(std::size_t airway, std::size_t position) const;
  /// Position of a point on an airway (along_m clamped to the airway).
  LatLon position(AirwayPoint p) const;
  /// True track of the airway at a point flown in `dir`, degrees [0, 360).
  double track_deg(AirwayPoint p, Direction dir) const;

  /// Every crossing: shared fixes first, then intersections between fixes.
  const std::vector<Crossing>& crossings() const { return crossings_; }
  /// Indices into crossings() of those within `radius_m` of `p` whose angle_deg lies in
  /// [min_angle_deg, max_angle_deg], ascending.
  std::vector<std::size_t> crossings_near(LatLon p, double radius_m, double min_angle_deg,
                                          double max_angle_deg) const;
  /// Indices into all_legs() of the legs passing within `radius_m` of `p`, ascending.
  std::vector<std::size_t> legs_near(LatLon p, double radius_m) const;
  /// A point uniformly distributed over the network's length, at least `margin_m` from both ends
  /// of its airway; empty if no airway is longer than 2 * margin_m.
  std::optional<AirwayPoint> random_point(Rng& rng, double margin_m) const;

  /// A route along `at.airway` flown in `dir`, starting `start_offset_m` after `at` in the
  /// direction of flight (negative: before it) and reaching at least `min_ahead_m` beyond the
  /// start. Empty when the start or that distance ahead lies beyond the airway's ends.
  std::optional<AirwayRoute> route_along(AirwayPoint at, Direction dir, double start_offset_m,
                                         double min_ahead_m) const;

  /// Counts and medians (leg length, crossing angle at shared fixes).
  NetworkStats stats() const;

 private:
  void build_legs();
  void build_adjacency();
  void build_leg_index();
  void build_crossings();
  void build_crossing_index();
  std::size_t leg_at(std::size_t airway, double along_m) const;

  std::vector<Fix> fixes_;
  std::vector<Airway> airways_;
  std::vector<Leg> legs_;
  /// Airway i's legs are legs_[leg_offset_[i], leg_offset_[i + 1]).
  std::vector<std::size_t> leg_offset_;
  std::vector<double> airway_length_m_;
  std::vector<double> cumulative_length_m_;  ///< running total of airway lengths, for random_point
  std::vector<std::vector<std::size_t>> airways_at_;
  std::vector<std::vector<std::size_t>> neighbours_;
  std::vector<Crossing> crossings_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> crossing_cells_;  ///< 1-degree cells
  std::unordered_map<std::int64_t, std::vector<std::size_t>> leg_cells_;       ///< 1-degree cells
};

}  // namespace atc::simulator
