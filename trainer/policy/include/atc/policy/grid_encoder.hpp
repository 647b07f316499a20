// The paper's grid state encoder (PAPER_NOTES, State), produced as a sparse vector.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/performance.hpp"

namespace atc::policy {

/// One aircraft as the encoder sees it (surveillance-like: no intent).
struct Observation {
  simulator::LatLon position;
  double alt_m = 0.0;
  double gs_mps = 0.0;
  double track_deg = 0.0;
  double vs_mps = 0.0;
  std::string type;  ///< ICAO designator; empty or unknown: encoded as "unknown"
};

/// A sparse state: (index, value) pairs sorted by index; every occupied cell contributes all
/// its features, including those whose value is 0.
struct SparseState {
  std::vector<std::uint32_t> index;
  std::vector<float> value;
  int collisions = 0;  ///< aircraft not encoded because their cell was taken
  int outside = 0;     ///< aircraft outside the box, not encoded
};

/// The grid of PAPER_NOTES: 20 x 20 x 20 cells of 10 km x 10 km x 300 m around the midpoint of
/// the pair's current positions, in its local east-north-up frame. Horizontally the cell edges
/// lie at the centre +- k x 10 km; vertically the cells are centred on the levels L - 10 x 300 m
/// ... L + 9 x 300 m, L the multiple of 300 m nearest the pair's mean altitude, each covering
/// its level +- 150 m. Each cell holds 8 features in [0, 1] (all 0 when empty):
///   0 identity (role): aircraft A 1, aircraft B 2/3, neighbour 1/3 (never 0)
///   1 type: (index in the performance table + 1) / (number of types + 1); unknown types 1
///   2 x, 3 y: position in the box, (x + 100 km) / 200 km (east, north)
///   4 altitude: (h - (L - 10 x 300 m - 150 m)) / 6000 m
///   5 vertical speed: (vs + 20 m/s) / 40 m/s, clamped
///   6 ground speed: (gs - 100 m/s) / 220 m/s, clamped
///   7 heading (track): deg / 360 (faithful to the paper: 359 and 1 degrees land far apart)
/// Index of a feature: ((level x 20 + row) x 20 + column) x 8 + feature, column counting east,
/// row north, level up. Two aircraft in one cell: the pair member is kept, else the one nearer
/// the centre horizontally; the other is counted in `collisions`. Pure; thread-safe.
class GridEncoder {
 public:
  static constexpr int kColumns = 20, kRows = 20, kLevels = 20, kFeatures = 8;
  static constexpr double kCell_m = 10000.0;
  static constexpr double kLevel_m = 300.0;
  static constexpr std::size_t kSize =
      static_cast<std::size_t>(kColumns) * kRows * kLevels * kFeatures;  // 64,000

  explicit GridEncoder(
      const simulator::PerformanceTable& types = simulator::PerformanceTable::builtin());

  /// Encodes the traffic; `a` and `b` index the pair in `traffic`.
  SparseState encode(std::span<const Observation> traffic, std::size_t a, std::size_t b) const;
  std::string name() const { return "grid-20x20x20-v1"; }

 private:
  const simulator::PerformanceTable* types_;
};

}  // namespace atc::policy
