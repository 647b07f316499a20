// A uniform-grid spatial index over time slices: the pairs whose swept bounding boxes overlap.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace atc::simulator {

/// The region an object may occupy during one time slice: a box in a plane frame (x, y, m) and an
/// altitude range (m), grown by half the separation minima so that overlap is the candidate test.
/// A default box is empty (the object is absent in the slice); so is any box with a non-finite
/// or inverted bound.
struct SweptBox {
  double x_min_m = std::numeric_limits<double>::infinity();
  double x_max_m = -std::numeric_limits<double>::infinity();
  double y_min_m = std::numeric_limits<double>::infinity();
  double y_max_m = -std::numeric_limits<double>::infinity();
  double alt_min_m = std::numeric_limits<double>::infinity();
  double alt_max_m = -std::numeric_limits<double>::infinity();

  /// Grows the box to contain the point (x, y, m; altitude, m).
  void include(double x_m, double y_m, double alt_m) noexcept {
    x_min_m = x_m < x_min_m ? x_m : x_min_m;
    x_max_m = x_m > x_max_m ? x_m : x_max_m;
    y_min_m = y_m < y_min_m ? y_m : y_min_m;
    y_max_m = y_m > y_max_m ? y_m : y_max_m;
    alt_min_m = alt_m < alt_min_m ? alt_m : alt_min_m;
    alt_max_m = alt_m > alt_max_m ? alt_m : alt_max_m;
  }
  /// Grows the box by `horizontal_m` on each side in x and y and `vertical_m` in altitude.
  void inflate(double horizontal_m, double vertical_m) noexcept {
    x_min_m -= horizontal_m;
    x_max_m += horizontal_m;
    y_min_m -= horizontal_m;
    y_max_m += horizontal_m;
    alt_min_m -= vertical_m;
    alt_max_m += vertical_m;
  }
  bool empty() const noexcept;
  /// Closed-box overlap in x, y and altitude (false if either is empty).
  bool overlaps(const SweptBox& other) const noexcept;
};

/// Two objects by index, a < b.
struct IndexPair {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  friend bool operator==(const IndexPair&, const IndexPair&) = default;
};

/// All pairs of objects whose boxes overlap in at least one slice, each once, sorted by (a, b).
/// `boxes[s * n_objects + i]` is object i's box in slice s; boxes.size() must be a multiple of
/// n_objects, and n_objects < 2^32 (checked, aborts otherwise). Each slice is bucketed into a
/// uniform grid (cell size: the mean box extent, coarsened so that there are at most about four
/// cells per object); a pair is tested in the cells both boxes cover and reported from the one
/// cell holding the lower corner of their intersection, and not again from the next slice.
/// Cost per slice O(objects + cells + pairs sharing a cell). Pure; allocates its result.
std::vector<IndexPair> overlapping_pairs(std::span<const SweptBox> boxes, std::size_t n_objects);

}  // namespace atc::simulator
