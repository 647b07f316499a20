// Aircraft performance: parsing the table, thrust, drag and fuel flow, and the climb calibration.
#include "atc/simulator/performance.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "atc/simulator/isa.hpp"
#include "atc/simulator/units.hpp"

namespace atc::simulator {
namespace detail {
extern const std::string_view kEmbeddedPerformanceCsv;
}

double AircraftPerformance::max_climb_thrust_n(const Atmosphere& atm) const {
  const double sigma = atm.density_kgpm3 / kIsaRho0;
  return climb_thrust_calibration * engine_count * max_thrust_per_engine_n * thrust_climb_ratio_sl *
         std::pow(sigma, thrust_lapse_exp_sigma);
}

double AircraftPerformance::fuel_flow_kgps(double thrust_n) const {
  const double x = std::clamp(thrust_n / (engine_count * max_thrust_per_engine_n), 0.03, 1.2);
  const double per_engine =
      ff_scale * (ff_c1 - std::exp(-ff_c2 * (x * std::exp(ff_c3 * x) - std::log(ff_c1) / ff_c2)));
  return engine_count * per_engine;
}

double AircraftPerformance::drag_n(double tas_mps, const Atmosphere& atm, double mass_kg,
                                   double gamma_rad, double bank_rad) const {
  const double q = 0.5 * atm.density_kgpm3 * tas_mps * tas_mps;
  const double cl = mass_kg * kG0 * std::cos(gamma_rad) / (q * wing_area_m2 * std::cos(bank_rad));
  return q * wing_area_m2 * (cd0 + k * cl * cl);
}

namespace {

// The thrust factor that lets the type climb at its WRAP constant-Mach mean rate at FL330
// (typical mass, climb Mach, ISA, wings level): T_needed = D + m g0 ROC / (V f). Called on the
// freshly parsed figures, whose factor is still 1.
double climb_calibration(const AircraftPerformance& p) {
  const double h = fl_to_m(330);
  const double v = mach_to_tas(p.climb_mach, h);
  const double f = energy_share_factor(SpeedHold::kMach, p.climb_mach, h);
  const double gamma = std::asin(p.climb_rate_mach_mps / v);
  const double needed = p.drag_n(v, h, p.typical_mass_kg, gamma, 0.0) +
                        p.typical_mass_kg * kG0 * p.climb_rate_mach_mps / (v * f);
  return std::max(1.0, needed / p.max_climb_thrust_n(h));
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(sep, start);
    out.push_back(line.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return out;
}

}  // namespace

PerformanceTable PerformanceTable::parse(std::string_view csv, std::string_view source_name) {
  PerformanceTable table;
  std::vector<std::string> header;
  std::size_t line_no = 0;
  std::size_t pos = 0;
  while (pos < csv.size()) {
    const std::size_t end = std::min(csv.find('\n', pos), csv.size());
    std::string_view line = csv.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line.front() == '#') continue;
    const auto fields = split(line, ',');
    const auto where = [&](std::string_view column) {
      return std::string(source_name) + ":" + std::to_string(line_no) + ": " + std::string(column);
    };
    if (header.empty()) {
      for (auto f : fields) header.emplace_back(f);
      continue;
    }
    if (fields.size() != header.size()) {
      throw std::runtime_error(where("row") + ": " + std::to_string(fields.size()) +
                               " fields, the header has " + std::to_string(header.size()));
    }
    std::map<std::string, std::string_view, std::less<>> row;
    for (std::size_t i = 0; i < fields.size(); ++i) row.emplace(header[i], fields[i]);
    const auto text = [&](std::string_view column) -> std::string_view {
      const auto it = row.find(column);
      if (it == row.end()) throw std::runtime_error(where(column) + ": column missing");
      return it->second;
    };
    const auto number = [&](std::string_view column) {
      const std::string_view s = text(column);
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
      if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v) || v < 0.0) {
        throw std::runtime_error(where(column) + ": '" + std::string(s) +
                                 "' is not a non-negative number");
      }
      return v;
    };
    AircraftPerformance p;
    p.icao_type = std::string(text("icao_type"));
    p.mtow_kg = number("mtow_kg");
    p.oew_kg = number("oew_kg");
    p.typical_mass_kg = number("typical_mass_kg");
    p.wing_area_m2 = number("wing_area_m2");
    p.cd0 = number("cd0");
    p.k = number("k");
    p.engine_count = static_cast<int>(number("engine_count"));
    p.max_thrust_per_engine_n = number("max_thrust_per_engine_n");
    p.thrust_climb_ratio_sl = number("thrust_climb_ratio_sl");
    p.thrust_lapse_exp_sigma = number("thrust_lapse_exp_sigma");
    p.cruise_mach = number("cruise_mach");
    p.ceiling_m = number("ceiling_m");
    p.climb_cas_mps = number("climb_cas_mps");
    p.climb_mach = number("climb_mach");
    p.climb_rate_cas_mps = number("climb_rate_cas_mps");
    p.climb_rate_mach_mps = number("climb_rate_mach_mps");
    p.descent_mach = number("descent_mach");
    p.descent_cas_mps = number("descent_cas_mps");
    p.descent_rate_mach_mps = number("descent_rate_mach_mps");
    p.descent_rate_cas_mps = number("descent_rate_cas_mps");
    p.v_min_cas_mps = number("v_min_cas_mps");
    p.v_mo_cas_mps = number("v_mo_cas_mps");
    p.m_mo = number("m_mo");
    p.ff_c1 = number("ff_c1");
    p.ff_c2 = number("ff_c2");
    p.ff_c3 = number("ff_c3");
    p.ff_scale = number("ff_scale");
    if (p.icao_type.empty() || p.icao_type.size() > 4 || p.engine_count < 1 ||
        p.wing_area_m2 <= 0.0 || p.typical_mass_kg <= 0.0 || p.v_min_cas_mps >= p.v_mo_cas_mps) {
      throw std::runtime_error(where("row") + ": implausible figures for type '" + p.icao_type +
                               "'");
    }
    p.climb_thrust_calibration = climb_calibration(p);
    table.types_.push_back(std::move(p));
  }
  if (table.types_.empty())
    throw std::runtime_error(std::string(source_name) + ": no aircraft types");
  const auto it = std::find_if(table.types_.begin(), table.types_.end(),
                               [](const auto& p) { return p.icao_type == kFallbackType; });
  if (it == table.types_.end()) {
    throw std::runtime_error(std::string(source_name) + ": the fallback type " +
                             std::string(kFallbackType) + " is missing");
  }
  table.fallback_index_ = static_cast<std::size_t>(it - table.types_.begin());
  return table;
}

const PerformanceTable& PerformanceTable::builtin() {
  static const PerformanceTable table =
      parse(detail::kEmbeddedPerformanceCsv, "simulator/data/aircraft_performance.csv");
  return table;
}

const AircraftPerformance* PerformanceTable::find(std::string_view icao_type) const {
  for (const auto& p : types_) {
    if (p.icao_type == icao_type) return &p;
  }
  return nullptr;
}

const AircraftPerformance& PerformanceTable::find_or_fallback(std::string_view icao_type) const {
  const AircraftPerformance* p = find(icao_type);
  return p != nullptr ? *p : fallback();
}

const AircraftPerformance& PerformanceTable::fallback() const { return types_[fallback_index_]; }

std::size_t PerformanceTable::index_of(std::string_view icao_type) const {
  for (std::size_t i = 0; i < types_.size(); ++i) {
    if (types_[i].icao_type == icao_type) return i;
  }
  return types_.size();
}

}  // namespace atc::simulator
