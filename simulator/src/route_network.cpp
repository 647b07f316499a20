// Route network: legs, adjacency, crossings, grid indices, routes along airways, statistics.
#include "atc/simulator/route_network.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>
#include <tuple>
#include <utility>

#include "atc/simulator/units.hpp"

namespace atc::simulator {
namespace {

/// Tolerance of the along-airway bounds of route_along, m.
constexpr double kAlongTolerance_m = 1e-6;
/// Two intersections of one airway pair closer than this are one crossing (a fix on a leg).
constexpr double kSameIntersection_m = 10.0;
/// Cells of the spatial indices, degrees.
constexpr double kCell_deg = 1.0;
constexpr int kLonCells = 360;

/// The intersection of the great-circle arcs a0-a1 and b0-b1 (each shorter than half the
/// circumference), if they intersect: spherical, exact up to the ellipsoid's flattening.
std::optional<LatLon> arc_intersection(LatLon a0, LatLon a1, LatLon b0, LatLon b1) {
  const Vec3 pa0 = unit_vector(a0), pa1 = unit_vector(a1), pb0 = unit_vector(b0),
             pb1 = unit_vector(b1);
  const Vec3 na = cross(pa0, pa1), nb = cross(pb0, pb1);
  Vec3 x = cross(na, nb);
  const double len = norm(x);
  if (len <= 1e-12 * norm(na) * norm(nb)) return std::nullopt;  // the same or parallel circles
  for (double& c : x) c /= len;
  const Vec3 mid_a = pa0 + pa1;
  if (dot(x, mid_a) < 0.0) {
    for (double& c : x) c = -c;
  }
  constexpr double kEps = -1e-15;
  const auto on_arc = [&](const Vec3& p0, const Vec3& p1, const Vec3& n) {
    return dot(cross(p0, x), n) >= kEps && dot(cross(x, p1), n) >= kEps && dot(x, p0 + p1) > 0.0;
  };
  if (!on_arc(pa0, pa1, na) || !on_arc(pb0, pb1, nb)) return std::nullopt;
  return from_unit_vector(x);
}

/// Circular mean of two directions, degrees [0, 360).
double mean_direction_deg(double a_deg, double b_deg) {
  const double x = std::cos(deg_to_rad(a_deg)) + std::cos(deg_to_rad(b_deg));
  const double y = std::sin(deg_to_rad(a_deg)) + std::sin(deg_to_rad(b_deg));
  return wrap_360(rad_to_deg(std::atan2(y, x)));
}

/// The angle between two undirected lines with these directions, degrees [0, 90].
double line_angle_deg(double a_deg, double b_deg) {
  const double d = std::abs(wrap_180(a_deg - b_deg));
  return std::min(d, 180.0 - d);
}

/// Track at `x` along the geodesic from -> to, degrees [0, 360).
double track_on_leg_deg(LatLon from, LatLon to, LatLon x) {
  if (distance_m(x, to) >= distance_m(x, from)) return bearing_deg(x, to);
  return wrap_360(bearing_deg(x, from) + 180.0);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

int lat_cell(double lat_deg) {
  return std::clamp(static_cast<int>(std::floor((lat_deg + 90.0) / kCell_deg)), 0, 179);
}

int lon_cell(double lon_deg) {
  const int c = static_cast<int>(std::floor((wrap_180(lon_deg) + 180.0) / kCell_deg));
  return ((c % kLonCells) + kLonCells) % kLonCells;
}

std::int64_t cell_key(int lat_c, int lon_c) {
  return static_cast<std::int64_t>(lat_c) * kLonCells + lon_c;
}

/// Calls f(key) for every cell of the box [lat0, lat1] x [lon0, lon0 + lon_span] (span may wrap).
template <typename F>
void for_cells(double lat0_deg, double lat1_deg, double lon0_deg, double lon_span_deg, F&& f) {
  const int la0 = lat_cell(lat0_deg), la1 = lat_cell(lat1_deg);
  const int lo0 = lon_cell(lon0_deg), lo1 = lon_cell(lon0_deg + lon_span_deg);
  const int lon_count = lon_span_deg >= 359.0 ? kLonCells : (lo1 - lo0 + kLonCells) % kLonCells + 1;
  for (int la = la0; la <= la1; ++la) {
    for (int k = 0; k < lon_count; ++k) f(cell_key(la, (lo0 + k) % kLonCells));
  }
}

/// Calls f(key) for every cell that a circle of radius_m around p may touch.
template <typename F>
void for_cells_near(LatLon p, double radius_m, F&& f) {
  const double dlat_deg = radius_m / 110.0e3 + 1e-9;
  const double lat0 = std::max(-90.0, p.lat_deg - dlat_deg),
               lat1 = std::min(90.0, p.lat_deg + dlat_deg);
  const double cos_lat = std::cos(deg_to_rad(std::max(std::abs(lat0), std::abs(lat1))));
  const double dlon_deg = cos_lat > 1e-3 ? std::min(180.0, dlat_deg / cos_lat) : 180.0;
  for_cells(lat0, lat1, p.lon_deg - dlon_deg, 2.0 * dlon_deg, f);
}

/// Equirectangular distance, m: within 1 % of the geodesic up to a few hundred km, for prefilters.
double approx_distance_m(LatLon a, LatLon b) {
  const double dx = deg_to_rad(wrap_180(b.lon_deg - a.lon_deg)) *
                    std::cos(deg_to_rad(0.5 * (a.lat_deg + b.lat_deg)));
  return kMeanEarthRadius * std::hypot(dx, deg_to_rad(b.lat_deg - a.lat_deg));
}

/// Whether p may lie within radius_m of q (no false negatives below ~2000 km).
bool maybe_within(LatLon p, LatLon q, double radius_m) {
  return approx_distance_m(p, q) <= 1.02 * radius_m + 1.0e3;
}

/// Distance from p to the segment a-b in an equirectangular plane around p, m: a prefilter for
/// legs of up to ~500 km (it errs by a few percent at most).
double approx_segment_distance_m(LatLon p, LatLon a, LatLon b) {
  const double k = std::cos(deg_to_rad(p.lat_deg));
  const auto plane = [&](LatLon q) {
    return std::array<double, 2>{deg_to_rad(wrap_180(q.lon_deg - p.lon_deg)) * k * kMeanEarthRadius,
                                 deg_to_rad(q.lat_deg - p.lat_deg) * kMeanEarthRadius};
  };
  const auto [ax, ay] = plane(a);
  const auto [bx, by] = plane(b);
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  const double t = len2 > 0.0 ? std::clamp(-(ax * dx + ay * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(ax + t * dx, ay + t * dy);
}

double parse_number(std::string_view field, const char* what) {
  while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
  while (!field.empty() && field.back() == ' ') field.remove_suffix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (field.empty() || ec != std::errc() || end != field.data() + field.size() ||
      !std::isfinite(v)) {
    throw std::invalid_argument(std::string("region: ") + what + " \"" + std::string(field) +
                                "\" is not a number");
  }
  return v;
}

}  // namespace

Region parse_region(std::string_view text) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    fields.push_back(text.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (fields.size() != 4) {
    throw std::invalid_argument(
        "region \"" + std::string(text) +
        "\": expected four comma-separated numbers lat_min,lat_max,lon_min,lon_max "
        "in degrees, got " +
        std::to_string(fields.size()) + " field(s)");
  }
  const Region r{parse_number(fields[0], "lat_min"), parse_number(fields[1], "lat_max"),
                 parse_number(fields[2], "lon_min"), parse_number(fields[3], "lon_max")};
  const std::string where = "region \"" + std::string(text) + "\": ";
  if (r.lat_min_deg < -90.0 || r.lat_max_deg > 90.0) {
    throw std::invalid_argument(where + "latitudes must lie in [-90, 90]");
  }
  if (r.lon_min_deg < -180.0 || r.lon_max_deg > 180.0) {
    throw std::invalid_argument(where + "longitudes must lie in [-180, 180]");
  }
  if (!(r.lat_min_deg < r.lat_max_deg))
    throw std::invalid_argument(where + "lat_min must be below lat_max");
  if (!(r.lon_min_deg < r.lon_max_deg))
    throw std::invalid_argument(where + "lon_min must be below lon_max");
  return r;
}

double encounter_angle_deg(const Crossing& c, Direction dir_a, Direction dir_b) {
  const double ta = c.track_a_deg + (dir_a == Direction::kBackward ? 180.0 : 0.0);
  const double tb = c.track_b_deg + (dir_b == Direction::kBackward ? 180.0 : 0.0);
  return std::abs(wrap_180(ta - tb));
}

RouteNetwork::RouteNetwork(std::vector<Fix> fixes, std::vector<Airway> airways)
    : fixes_(std::move(fixes)), airways_(std::move(airways)) {
  for (std::size_t a = 0; a < airways_.size(); ++a) {
    const Airway& aw = airways_[a];
    const std::string which = "airway " + std::to_string(a) + " (" + aw.designator + ")";
    if (aw.fixes.size() < 2) throw std::invalid_argument(which + " has fewer than 2 fixes");
    for (std::size_t i = 0; i < aw.fixes.size(); ++i) {
      if (aw.fixes[i] >= fixes_.size())
        throw std::invalid_argument(which + " refers to a missing fix");
      if (i > 0 &&
          (aw.fixes[i] == aw.fixes[i - 1] ||
           distance_m(fixes_[aw.fixes[i - 1]].position, fixes_[aw.fixes[i]].position) < 1.0)) {
        throw std::invalid_argument(which + " repeats fix " + fixes_[aw.fixes[i]].name +
                                    " in a row");
      }
    }
  }
  build_legs();
  build_adjacency();
  build_leg_index();
  build_crossings();
  build_crossing_index();
}

void RouteNetwork::build_legs() {
  leg_offset_.assign(1, 0);
  double total_m = 0.0;
  for (std::size_t a = 0; a < airways_.size(); ++a) {
    const std::vector<std::size_t>& f = airways_[a].fixes;
    double along_m = 0.0;
    for (std::size_t i = 0; i + 1 < f.size(); ++i) {
      const double len_m = distance_m(fixes_[f[i]].position, fixes_[f[i + 1]].position);
      legs_.push_back({a, i, f[i], f[i + 1], along_m, len_m});
      along_m += len_m;
    }
    leg_offset_.push_back(legs_.size());
    airway_length_m_.push_back(along_m);
    total_m += along_m;
    cumulative_length_m_.push_back(total_m);
  }
}

void RouteNetwork::build_adjacency() {
  airways_at_.assign(fixes_.size(), {});
  neighbours_.assign(fixes_.size(), {});
  for (std::size_t a = 0; a < airways_.size(); ++a) {
    for (std::size_t f : airways_[a].fixes) airways_at_[f].push_back(a);
  }
  for (const Leg& leg : legs_) {
    neighbours_[leg.from_fix].push_back(leg.to_fix);
    neighbours_[leg.to_fix].push_back(leg.from_fix);
  }
  const auto sort_unique = [](std::vector<std::size_t>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  for (auto& v : airways_at_) sort_unique(v);
  for (auto& v : neighbours_) sort_unique(v);
}

void RouteNetwork::build_crossings() {
  // Shared fixes: each pair of airways through a fix, at each airway's first pass of it.
  const auto track_at_position = [this](std::size_t airway, std::size_t pos) {
    const std::vector<std::size_t>& f = airways_[airway].fixes;
    const LatLon here = fixes_[f[pos]].position;
    if (pos == 0) return bearing_deg(here, fixes_[f[1]].position);
    const double in_deg = wrap_360(bearing_deg(here, fixes_[f[pos - 1]].position) + 180.0);
    if (pos + 1 == f.size()) return in_deg;
    return mean_direction_deg(in_deg, bearing_deg(here, fixes_[f[pos + 1]].position));
  };
  const auto first_position = [this](std::size_t airway, std::size_t fix) {
    const std::vector<std::size_t>& f = airways_[airway].fixes;
    return static_cast<std::size_t>(std::find(f.begin(), f.end(), fix) - f.begin());
  };
  for (std::size_t fix = 0; fix < fixes_.size(); ++fix) {
    const std::vector<std::size_t>& through = airways_at_[fix];
    for (std::size_t i = 0; i < through.size(); ++i) {
      const std::size_t pa = first_position(through[i], fix);
      const double ta = track_at_position(through[i], pa);
      for (std::size_t j = i + 1; j < through.size(); ++j) {
        const std::size_t pb = first_position(through[j], fix);
        const double tb = track_at_position(through[j], pb);
        crossings_.push_back({fixes_[fix].position, fix, at_fix(through[i], pa),
                              at_fix(through[j], pb), ta, tb, line_angle_deg(ta, tb)});
      }
    }
  }
  // Intersections between fixes: candidate leg pairs share a cell of the leg index.
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const auto& [key, in_cell] : leg_cells_) {
    for (std::size_t i = 0; i < in_cell.size(); ++i) {
      for (std::size_t j = i + 1; j < in_cell.size(); ++j) {
        const Leg& u = legs_[in_cell[i]];
        const Leg& v = legs_[in_cell[j]];
        if (u.airway == v.airway || u.from_fix == v.from_fix || u.from_fix == v.to_fix ||
            u.to_fix == v.from_fix || u.to_fix == v.to_fix) {
          continue;
        }
        pairs.emplace_back(std::min(in_cell[i], in_cell[j]), std::max(in_cell[i], in_cell[j]));
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<Crossing> found;
  for (auto [i, j] : pairs) {
    const Leg& u = legs_[i].airway < legs_[j].airway ? legs_[i] : legs_[j];
    const Leg& v = legs_[i].airway < legs_[j].airway ? legs_[j] : legs_[i];
    const LatLon u0 = fixes_[u.from_fix].position, u1 = fixes_[u.to_fix].position;
    const LatLon v0 = fixes_[v.from_fix].position, v1 = fixes_[v.to_fix].position;
    const std::optional<LatLon> x = arc_intersection(u0, u1, v0, v1);
    if (!x) continue;
    const double ta = track_on_leg_deg(u0, u1, *x), tb = track_on_leg_deg(v0, v1, *x);
    found.push_back({*x,
                     std::nullopt,
                     {u.airway, u.start_along_m + std::min(u.length_m, distance_m(u0, *x))},
                     {v.airway, v.start_along_m + std::min(v.length_m, distance_m(v0, *x))},
                     ta,
                     tb,
                     line_angle_deg(ta, tb)});
  }
  std::sort(found.begin(), found.end(), [](const Crossing& l, const Crossing& r) {
    return std::tie(l.a.airway, l.b.airway, l.a.along_m) <
           std::tie(r.a.airway, r.b.airway, r.a.along_m);
  });
  for (std::size_t k = 0; k < found.size(); ++k) {
    const bool repeat = k > 0 && found[k].a.airway == found[k - 1].a.airway &&
                        found[k].b.airway == found[k - 1].b.airway &&
                        found[k].a.along_m - found[k - 1].a.along_m < kSameIntersection_m;
    if (!repeat) crossings_.push_back(found[k]);
  }
}

void RouteNetwork::build_leg_index() {
  for (std::size_t l = 0; l < legs_.size(); ++l) {
    const LatLon p0 = fixes_[legs_[l].from_fix].position, p1 = fixes_[legs_[l].to_fix].position;
    const double lon_span = std::abs(wrap_180(p1.lon_deg - p0.lon_deg));
    const double lon0 = wrap_180(p1.lon_deg - p0.lon_deg) >= 0.0 ? p0.lon_deg : p1.lon_deg;
    // Half a degree of margin covers the bulge of a geodesic of up to ~700 km at these latitudes.
    for_cells(std::min(p0.lat_deg, p1.lat_deg) - 0.5, std::max(p0.lat_deg, p1.lat_deg) + 0.5,
              lon0 - 0.5, lon_span + 1.0, [&](std::int64_t key) { leg_cells_[key].push_back(l); });
  }
}

void RouteNetwork::build_crossing_index() {
  for (std::size_t c = 0; c < crossings_.size(); ++c) {
    const LatLon p = crossings_[c].point;
    crossing_cells_[cell_key(lat_cell(p.lat_deg), lon_cell(p.lon_deg))].push_back(c);
  }
}

std::span<const Leg> RouteNetwork::legs(std::size_t airway) const {
  return std::span<const Leg>(legs_).subspan(leg_offset_[airway],
                                             leg_offset_[airway + 1] - leg_offset_[airway]);
}

std::span<const std::size_t> RouteNetwork::airways_at(std::size_t fix) const {
  return airways_at_[fix];
}

std::span<const std::size_t> RouteNetwork::neighbours(std::size_t fix) const {
  return neighbours_[fix];
}

std::vector<std::size_t> RouteNetwork::airways_named(std::string_view designator) const {
  std::vector<std::size_t> out;
  for (std::size_t a = 0; a < airways_.size(); ++a) {
    if (airways_[a].designator == designator) out.push_back(a);
  }
  return out;
}

double RouteNetwork::length_m(std::size_t airway) const { return airway_length_m_[airway]; }

AirwayPoint RouteNetwork::at_fix(std::size_t airway, std::size_t position) const {
  if (position == 0) return {airway, 0.0};
  const Leg& leg = legs_[leg_offset_[airway] + position - 1];
  return {airway, leg.start_along_m + leg.length_m};
}

std::size_t RouteNetwork::leg_at(std::size_t airway, double along_m) const {
  const std::span<const Leg> l = legs(airway);
  const auto it = std::upper_bound(l.begin(), l.end(), along_m,
                                   [](double s, const Leg& leg) { return s < leg.start_along_m; });
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - l.begin()) - 1));
  return leg_offset_[airway] + k;
}

LatLon RouteNetwork::position(AirwayPoint p) const {
  const double along_m = std::clamp(p.along_m, 0.0, airway_length_m_[p.airway]);
  const Leg& leg = legs_[leg_at(p.airway, along_m)];
  const LatLon from = fixes_[leg.from_fix].position, to = fixes_[leg.to_fix].position;
  const double s_m = std::min(along_m - leg.start_along_m, leg.length_m);
  if (s_m <= 0.0) return from;
  if (s_m >= leg.length_m) return to;
  return destination(from, bearing_deg(from, to), s_m);
}

double RouteNetwork::track_deg(AirwayPoint p, Direction dir) const {
  const Leg& leg = legs_[leg_at(p.airway, std::clamp(p.along_m, 0.0, airway_length_m_[p.airway]))];
  const double forward_deg =
      track_on_leg_deg(fixes_[leg.from_fix].position, fixes_[leg.to_fix].position, position(p));
  return dir == Direction::kForward ? forward_deg : wrap_360(forward_deg + 180.0);
}

std::vector<std::size_t> RouteNetwork::crossings_near(LatLon p, double radius_m,
                                                      double min_angle_deg,
                                                      double max_angle_deg) const {
  std::vector<std::size_t> out;
  for_cells_near(p, radius_m, [&](std::int64_t key) {
    const auto it = crossing_cells_.find(key);
    if (it == crossing_cells_.end()) return;
    for (std::size_t c : it->second) {
      const Crossing& x = crossings_[c];
      if (x.angle_deg >= min_angle_deg && x.angle_deg <= max_angle_deg &&
          maybe_within(p, x.point, radius_m) && distance_m(p, x.point) <= radius_m) {
        out.push_back(c);
      }
    }
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::size_t> RouteNetwork::legs_near(LatLon p, double radius_m) const {
  std::vector<std::size_t> candidates;
  for_cells_near(p, radius_m, [&](std::int64_t key) {
    const auto it = leg_cells_.find(key);
    if (it != leg_cells_.end())
      candidates.insert(candidates.end(), it->second.begin(), it->second.end());
  });
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::vector<std::size_t> out;
  for (std::size_t l : candidates) {
    const LatLon a = fixes_[legs_[l].from_fix].position, b = fixes_[legs_[l].to_fix].position;
    if (approx_segment_distance_m(p, a, b) > 1.1 * radius_m + 5.0e3) continue;
    const double along = along_track_m(a, b, p);
    const double d_m = along <= 0.0                 ? distance_m(p, a)
                       : along >= legs_[l].length_m ? distance_m(p, b)
                                                    : std::abs(cross_track_m(a, b, p));
    if (d_m <= radius_m) out.push_back(l);
  }
  return out;
}

std::optional<AirwayPoint> RouteNetwork::random_point(Rng& rng, double margin_m) const {
  if (cumulative_length_m_.empty() || cumulative_length_m_.back() <= 0.0) return std::nullopt;
  const auto pick = [&](const std::vector<double>& cumulative) {
    const double s = uniform(rng, 0.0, cumulative.back());
    const auto a = static_cast<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), s) - cumulative.begin());
    return std::min(a, cumulative.size() - 1);
  };
  // Rejection keeps the point uniform over the eligible length; a few tries almost always do.
  for (int attempt = 0; attempt < 64; ++attempt) {
    const std::size_t a = pick(cumulative_length_m_);
    const double len_m = airway_length_m_[a];
    if (len_m <= 2.0 * margin_m) continue;
    return AirwayPoint{a, uniform(rng, margin_m, len_m - margin_m)};
  }
  std::vector<double> usable;
  double total_m = 0.0;
  for (double len_m : airway_length_m_) {
    total_m += std::max(0.0, len_m - 2.0 * margin_m);
    usable.push_back(total_m);
  }
  if (total_m <= 0.0) return std::nullopt;
  const std::size_t a = pick(usable);
  return AirwayPoint{a, uniform(rng, margin_m, airway_length_m_[a] - margin_m)};
}

std::optional<AirwayRoute> RouteNetwork::route_along(AirwayPoint at, Direction dir,
                                                     double start_offset_m,
                                                     double min_ahead_m) const {
  const double len_m = airway_length_m_[at.airway];
  const bool forward = dir == Direction::kForward;
  // s: distance flown along the airway in the direction of flight from its first fix in that
  // direction.
  const double start_s = (forward ? at.along_m : len_m - at.along_m) + start_offset_m;
  if (start_s < -kAlongTolerance_m || start_s + min_ahead_m > len_m + kAlongTolerance_m)
    return std::nullopt;
  const std::vector<std::size_t>& f = airways_[at.airway].fixes;
  const std::size_t n = f.size();
  const auto fix_at = [&](std::size_t k) { return forward ? f[k] : f[n - 1 - k]; };
  const auto s_at = [&](std::size_t k) {
    const double along = at_fix(at.airway, forward ? k : n - 1 - k).along_m;
    return forward ? along : len_m - along;
  };
  std::size_t first = 0;
  while (first + 2 < n && s_at(first + 1) <= start_s) ++first;
  AirwayRoute route;
  for (std::size_t k = first; k < n; ++k) {
    route.waypoints.push_back({fixes_[fix_at(k)].name, fixes_[fix_at(k)].position});
    if (k > first && s_at(k) >= start_s + min_ahead_m - kAlongTolerance_m) break;
  }
  const double start_along = std::clamp(forward ? start_s : len_m - start_s, 0.0, len_m);
  route.start_point = {at.airway, start_along};
  route.start = position(route.start_point);
  route.start_track_deg = track_deg(route.start_point, dir);
  return route;
}

NetworkStats RouteNetwork::stats() const {
  NetworkStats s;
  s.fix_count = fixes_.size();
  s.airway_count = airways_.size();
  s.leg_count = legs_.size();
  std::vector<double> leg_km;
  leg_km.reserve(legs_.size());
  for (const Leg& leg : legs_) leg_km.push_back(leg.length_m / 1000.0);
  std::vector<double> angles_deg;
  for (const Crossing& c : crossings_) {
    if (c.fix) {
      angles_deg.push_back(c.angle_deg);
      ++s.crossing_count;
    } else {
      ++s.intersection_count;
    }
  }
  s.leg_km_median = median(std::move(leg_km));
  s.crossing_deg_median = median(std::move(angles_deg));
  return s;
}

}  // namespace atc::simulator
