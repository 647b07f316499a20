// The grid encoder: cells around the pair, features normalised with fixed bounds, sparse output.
#include "atc/policy/grid_encoder.hpp"

#include <algorithm>
#include <cmath>

#include "atc/simulator/units.hpp"

namespace atc::policy {
namespace {

constexpr double kRoleA = 1.0, kRoleB = 2.0 / 3.0, kRoleNeighbour = 1.0 / 3.0;
constexpr double kHalfBox_m = GridEncoder::kCell_m * GridEncoder::kColumns / 2.0;  // 100 km

float clamp01(double v) { return static_cast<float>(std::clamp(v, 0.0, 1.0)); }

struct Placed {
  std::size_t aircraft;
  std::uint32_t cell;
  simulator::Enu enu;
  double centre_distance_m;
  bool pair_member;
};

}  // namespace

GridEncoder::GridEncoder(const simulator::PerformanceTable& types) : types_(&types) {}

SparseState GridEncoder::encode(std::span<const Observation> traffic, std::size_t a,
                                std::size_t b) const {
  SparseState out;
  const Observation& pa = traffic[a];
  const Observation& pb = traffic[b];
  // Centre: the midpoint of the pair's current positions (on the chord, back on the ellipsoid).
  const simulator::Ecef ea = simulator::to_ecef(pa.position, 0.0),
                        eb = simulator::to_ecef(pb.position, 0.0);
  using simulator::operator+;
  using simulator::operator*;
  const simulator::LatLon centre = simulator::to_geodetic((ea + eb) * 0.5, nullptr);
  const simulator::LocalFrame frame(centre);
  const double level_l = std::round((pa.alt_m + pb.alt_m) / 2.0 / kLevel_m) * kLevel_m;
  const double bottom_m = level_l - 10.0 * kLevel_m - kLevel_m / 2.0;

  std::vector<Placed> placed;
  placed.reserve(traffic.size());
  for (std::size_t i = 0; i < traffic.size(); ++i) {
    const simulator::Enu e = frame.to_enu(traffic[i].position, 0.0);
    const double column = std::floor((e[0] + kHalfBox_m) / kCell_m);
    const double row = std::floor((e[1] + kHalfBox_m) / kCell_m);
    const double level = std::floor((traffic[i].alt_m - bottom_m) / kLevel_m);
    if (column < 0 || column >= kColumns || row < 0 || row >= kRows || level < 0 ||
        level >= kLevels) {
      ++out.outside;
      continue;
    }
    const auto cell = static_cast<std::uint32_t>((level * kRows + row) * kColumns + column);
    placed.push_back({i, cell, e, std::hypot(e[0], e[1]), i == a || i == b});
  }
  // One aircraft per cell: pair members first, then nearer the centre.
  std::sort(placed.begin(), placed.end(), [](const Placed& x, const Placed& y) {
    if (x.cell != y.cell) return x.cell < y.cell;
    if (x.pair_member != y.pair_member) return x.pair_member;
    return x.centre_distance_m < y.centre_distance_m;
  });
  const double type_scale = 1.0 / static_cast<double>(types_->types().size() + 1);
  for (std::size_t k = 0; k < placed.size(); ++k) {
    if (k > 0 && placed[k].cell == placed[k - 1].cell) {
      ++out.collisions;
      continue;
    }
    const std::size_t i = placed[k].aircraft;
    const Observation& o = traffic[i];
    const simulator::Enu& e = placed[k].enu;
    const double role = i == a ? kRoleA : i == b ? kRoleB : kRoleNeighbour;
    const std::size_t type_index = types_->index_of(o.type);  // size() when unknown: feature 1
    const float features[kFeatures] = {
        static_cast<float>(role),
        static_cast<float>(static_cast<double>(type_index + 1) * type_scale),
        clamp01((e[0] + kHalfBox_m) / (2.0 * kHalfBox_m)),
        clamp01((e[1] + kHalfBox_m) / (2.0 * kHalfBox_m)),
        clamp01((o.alt_m - bottom_m) / (kLevels * kLevel_m)),
        clamp01((o.vs_mps + 20.0) / 40.0),
        clamp01((o.gs_mps - 100.0) / 220.0),
        clamp01(simulator::wrap_360(o.track_deg) / 360.0)};
    for (int f = 0; f < kFeatures; ++f) {
      out.index.push_back(placed[k].cell * kFeatures + static_cast<std::uint32_t>(f));
      out.value.push_back(features[f]);
    }
  }
  return out;
}

}  // namespace atc::policy
