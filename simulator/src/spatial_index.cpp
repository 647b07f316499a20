// Uniform-grid bucketing of swept boxes per time slice, by counting sort.
#include "atc/simulator/spatial_index.hpp"

#include <algorithm>
#include <cmath>

#include "atc/common/contract.hpp"

namespace atc::simulator {
namespace {

/// Cells of a grid over at most this many cells per object (plus a few) per slice.
constexpr std::size_t kCellsPerObject = 4;
constexpr std::size_t kMinCells = 64;

[[noreturn]] void index_failure(const char* what) noexcept {
  common::contract_failure("atm_sim spatial index", what);
}

/// One slice's grid: origin, cell size and dimensions.
struct Grid {
  double x0_m = 0.0;
  double y0_m = 0.0;
  double inv_cell = 1.0;  ///< 1 / cell size, 1/m
  std::size_t nx = 1;
  std::size_t ny = 1;

  std::size_t column(double x_m) const noexcept {
    return std::min(nx - 1, static_cast<std::size_t>(std::max(0.0, (x_m - x0_m) * inv_cell)));
  }
  std::size_t row(double y_m) const noexcept {
    return std::min(ny - 1, static_cast<std::size_t>(std::max(0.0, (y_m - y0_m) * inv_cell)));
  }
};

/// The cells a box covers.
struct CellRange {
  std::size_t col_lo, col_hi, row_lo, row_hi;
};

/// Overlap of two non-empty boxes, altitude first (the most selective in layered traffic).
inline bool valid_boxes_overlap(const SweptBox& a, const SweptBox& b) noexcept {
  return a.alt_min_m <= b.alt_max_m && b.alt_min_m <= a.alt_max_m && a.x_min_m <= b.x_max_m &&
         b.x_min_m <= a.x_max_m && a.y_min_m <= b.y_max_m && b.y_min_m <= a.y_max_m;
}

}  // namespace

bool SweptBox::empty() const noexcept {
  const bool finite = std::isfinite(x_min_m) && std::isfinite(x_max_m) && std::isfinite(y_min_m) &&
                      std::isfinite(y_max_m) && std::isfinite(alt_min_m) &&
                      std::isfinite(alt_max_m);
  return !(finite && x_min_m <= x_max_m && y_min_m <= y_max_m && alt_min_m <= alt_max_m);
}

bool SweptBox::overlaps(const SweptBox& o) const noexcept {
  return valid_boxes_overlap(*this, o) && !empty() && !o.empty();
}

std::vector<IndexPair> overlapping_pairs(std::span<const SweptBox> boxes, std::size_t n_objects) {
  std::vector<IndexPair> pairs;
  if (n_objects < 2 || boxes.empty()) return pairs;
  if (boxes.size() % n_objects != 0) index_failure("boxes.size() is not a multiple of n_objects");
  if (n_objects > std::numeric_limits<std::uint32_t>::max()) index_failure("too many objects");
  const std::size_t n_slices = boxes.size() / n_objects;

  double extent_sum_m = 0.0;
  std::size_t n_boxes = 0;
  for (const SweptBox& b : boxes) {
    if (b.empty()) continue;
    extent_sum_m += std::max(b.x_max_m - b.x_min_m, b.y_max_m - b.y_min_m);
    ++n_boxes;
  }
  if (n_boxes < 2) return pairs;
  const double base_cell_m = std::max(1.0, extent_sum_m / static_cast<double>(n_boxes));

  std::vector<std::uint32_t> present;  // indices of the slice's non-empty boxes
  std::vector<CellRange> ranges;       // their cell ranges
  std::vector<std::uint32_t> cell_start;
  std::vector<std::uint32_t> cell_fill;
  std::vector<std::uint32_t> items;
  for (std::size_t s = 0; s < n_slices; ++s) {
    const std::span<const SweptBox> slice = boxes.subspan(s * n_objects, n_objects);
    const std::span<const SweptBox> previous =
        s == 0 ? std::span<const SweptBox>{} : boxes.subspan((s - 1) * n_objects, n_objects);
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
    double x1 = -x0, y1 = -x0;
    present.clear();
    for (std::size_t i = 0; i < n_objects; ++i) {
      const SweptBox& b = slice[i];
      if (b.empty()) continue;
      x0 = std::min(x0, b.x_min_m);
      y0 = std::min(y0, b.y_min_m);
      x1 = std::max(x1, b.x_max_m);
      y1 = std::max(y1, b.y_max_m);
      present.push_back(static_cast<std::uint32_t>(i));
    }
    if (present.size() < 2) continue;

    Grid grid{x0, y0, 1.0 / base_cell_m, 1, 1};
    const std::size_t max_cells = kCellsPerObject * present.size() + kMinCells;
    for (;;) {
      const double nx = std::floor((x1 - x0) * grid.inv_cell) + 1.0;
      const double ny = std::floor((y1 - y0) * grid.inv_cell) + 1.0;
      if (nx * ny <= static_cast<double>(max_cells)) {
        grid.nx = static_cast<std::size_t>(nx);
        grid.ny = static_cast<std::size_t>(ny);
        break;
      }
      grid.inv_cell *= 0.5;
    }
    const std::size_t n_cells = grid.nx * grid.ny;

    // Counting sort of (cell, object) entries; objects stay in increasing order within a cell.
    ranges.resize(present.size());
    cell_start.assign(n_cells + 1, 0);
    for (std::size_t k = 0; k < present.size(); ++k) {
      const SweptBox& b = slice[present[k]];
      CellRange& r = ranges[k];
      r = {grid.column(b.x_min_m), grid.column(b.x_max_m), grid.row(b.y_min_m),
           grid.row(b.y_max_m)};
      for (std::size_t row = r.row_lo; row <= r.row_hi; ++row) {
        for (std::size_t c = r.col_lo; c <= r.col_hi; ++c) ++cell_start[row * grid.nx + c + 1];
      }
    }
    for (std::size_t c = 0; c < n_cells; ++c) cell_start[c + 1] += cell_start[c];
    items.resize(cell_start[n_cells]);
    cell_fill.assign(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t k = 0; k < present.size(); ++k) {
      const CellRange& r = ranges[k];
      for (std::size_t row = r.row_lo; row <= r.row_hi; ++row) {
        for (std::size_t c = r.col_lo; c <= r.col_hi; ++c) {
          items[cell_fill[row * grid.nx + c]++] = present[k];
        }
      }
    }

    for (std::size_t cell = 0; cell < n_cells; ++cell) {
      const std::uint32_t begin = cell_start[cell], end = cell_start[cell + 1];
      for (std::uint32_t p = begin; p + 1 < end; ++p) {
        const std::uint32_t i = items[p];
        const SweptBox& bi = slice[i];
        for (std::uint32_t q = p + 1; q < end; ++q) {
          const std::uint32_t j = items[q];
          const SweptBox& bj = slice[j];
          if (!valid_boxes_overlap(bi, bj)) continue;
          const std::size_t home = grid.row(std::max(bi.y_min_m, bj.y_min_m)) * grid.nx +
                                   grid.column(std::max(bi.x_min_m, bj.x_min_m));
          if (home != cell) continue;
          if (!previous.empty() && previous[i].overlaps(previous[j])) continue;
          pairs.push_back({i, j});
        }
      }
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const IndexPair& l, const IndexPair& r) {
    return l.a != r.a ? l.a < r.a : l.b < r.b;
  });
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

}  // namespace atc::simulator
