// Readers of earth_awy.dat and X-Plane fix.dat, and the real China airway figures.
#include "atc/simulator/navdata_reader.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <system_error>
#include <unordered_map>

namespace atc::simulator {
namespace {

/// Reads a file line by line with CR stripped; calls f(line_number, line).
template <typename F>
void for_each_line(const std::string& path, F&& f) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw NavdataError(path, 0, "cannot open");
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!f(number, std::string_view(line))) return;
  }
}

std::vector<std::string_view> split_whitespace(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

template <typename T>
T parse_field(std::string_view field, const std::string& path, std::size_t line, const char* what) {
  T v{};
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (ec != std::errc() || end != field.data() + field.size()) {
    throw NavdataError(path, line,
                       std::string(what) + " \"" + std::string(field) + "\" is not a number");
  }
  return v;
}

LatLon parse_position(std::string_view lat, std::string_view lon, const std::string& path,
                      std::size_t line) {
  const LatLon p{parse_field<double>(lat, path, line, "latitude"),
                 parse_field<double>(lon, path, line, "longitude")};
  if (!(std::abs(p.lat_deg) <= 90.0) || !(std::abs(p.lon_deg) <= 180.0)) {
    throw NavdataError(path, line,
                       "position " + std::string(lat) + " " + std::string(lon) + " out of range");
  }
  return p;
}

bool blank(std::string_view line) {
  return line.find_first_not_of(" \t") == std::string_view::npos;
}

/// Fix identity by name and position.
class FixTable {
 public:
  std::size_t index_of(const std::string& name, LatLon p) {
    std::vector<std::size_t>& same_name = by_name_[name];
    for (std::size_t i : same_name) {
      if (distance_m(fixes_[i].position, p) < kSameFixTolerance_m) return i;
    }
    same_name.push_back(fixes_.size());
    fixes_.push_back({name, p});
    return fixes_.size() - 1;
  }
  std::vector<Fix> release() { return std::move(fixes_); }

 private:
  std::vector<Fix> fixes_;
  std::unordered_map<std::string, std::vector<std::size_t>> by_name_;
};

}  // namespace

std::vector<AirwayRow> read_earth_awy_rows(const std::string& path) {
  std::vector<AirwayRow> rows;
  for_each_line(path, [&](std::size_t number, std::string_view line) {
    if (blank(line)) return true;
    const std::vector<std::string_view> f = split_whitespace(line);
    if (f.size() != 5) {
      throw NavdataError(
          path, number, "expected 5 fields ROUTE SEQ FIX LAT LON, got " + std::to_string(f.size()));
    }
    rows.push_back({std::string(f[0]), parse_field<int>(f[1], path, number, "SEQ"),
                    std::string(f[2]), parse_position(f[3], f[4], path, number), number});
    return true;
  });
  return rows;
}

RouteNetwork build_route_network(const std::vector<AirwayRow>& rows,
                                 const std::optional<Region>& region) {
  FixTable table;
  std::vector<Airway> airways;
  Airway current;
  const AirwayRow* previous = nullptr;
  const auto finish = [&] {
    if (current.fixes.size() >= 2) airways.push_back(current);
    current.fixes.clear();
  };
  for (const AirwayRow& row : rows) {
    if (region && !region->contains(row.position)) {
      finish();
      previous = nullptr;
      continue;
    }
    const bool continues = previous != nullptr && previous->route == row.route &&
                           row.seq > previous->seq &&
                           distance_m(previous->position, row.position) <= kMaxAirwayLeg_m;
    if (!continues) finish();
    current.designator = row.route;
    const std::size_t fix = table.index_of(row.fix, row.position);
    if (current.fixes.empty() || current.fixes.back() != fix) current.fixes.push_back(fix);
    previous = &row;
  }
  finish();
  return RouteNetwork(table.release(), std::move(airways));
}

RouteNetwork read_earth_awy(const std::string& path, const std::optional<Region>& region) {
  return build_route_network(read_earth_awy_rows(path), region);
}

std::vector<Fix> read_fix_dat(const std::string& path, const std::optional<Region>& region) {
  std::vector<Fix> fixes;
  bool ended = false;
  std::size_t last_line = 0;
  for_each_line(path, [&](std::size_t number, std::string_view line) {
    last_line = number;
    if (number <= 2 || blank(line)) return true;  // "I" or "A", then the version and copyright line
    const std::vector<std::string_view> f = split_whitespace(line);
    if (f.size() == 1 && f[0] == "99") {
      ended = true;
      return false;
    }
    if (f.size() != 3) {
      throw NavdataError(path, number,
                         "expected 3 fields LAT LON IDENT, got " + std::to_string(f.size()));
    }
    const LatLon p = parse_position(f[0], f[1], path, number);
    if (!region || region->contains(p)) fixes.push_back({std::string(f[2]), p});
    return true;
  });
  if (!ended) throw NavdataError(path, last_line, "missing the end line 99");
  return fixes;
}

std::optional<NetworkStats> real_china_stats(const std::string& shared_dir) {
  const std::filesystem::path path = std::filesystem::path(shared_dir) / kEarthAwyRelativePath;
  if (!std::filesystem::exists(path)) return std::nullopt;
  return read_earth_awy(path.string(), kChinaRegion).stats();
}

}  // namespace atc::simulator
