// Trajectory-based conflict detection: per-interval closed form, block boxes and a spatial index.
#include "atc/simulator/conflict_detection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>

#include "atc/common/contract.hpp"
#include "atc/simulator/spatial_index.hpp"
#include "atc/simulator/units.hpp"
#include "linear_encounter.hpp"

namespace atc::simulator {
namespace {

using detail::RelativeMotion;

/// Loss intervals of adjacent sample intervals closer than this are one loss, s.
constexpr double kMergeGapS = 1e-9;
/// A later closest approach must be closer by this to replace an earlier one, m.
constexpr double kCpaTieM = 1e-6;
/// Sample intervals per bounding box in the any_loss set check and in the spatial index.
constexpr std::int64_t kCheckBlock = 8;
constexpr std::int64_t kIndexBlock = 12;

[[noreturn]] void grid_failure(const Trajectory& a, const Trajectory& b) noexcept {
  common::contract_failure(
      "atm_sim conflict detection",
      fmt::format(
          "trajectories '{}' (t0 {:.9g} s, dt {:.9g} s) and '{}' (t0 {:.9g} s, dt {:.9g} s) "
          "are not on one time grid: equal dt_s > 0 and t0_s differing by whole steps "
          "are required",
          a.id, a.t0_s, a.dt_s, b.id, b.t0_s, b.dt_s));
}

[[noreturn]] void index_failure(std::size_t index, std::size_t size) noexcept {
  common::contract_failure("atm_sim conflict detection",
                           fmt::format("subject index {} out of range ({})", index, size));
}

std::int64_t floor_div(std::int64_t n, std::int64_t d) noexcept {
  return n / d - ((n % d != 0) && ((n < 0) != (d < 0)) ? 1 : 0);
}

std::int64_t size_of(const Trajectory& t) noexcept {
  return static_cast<std::int64_t>(t.samples.size());
}

/// b's sample 0 on a's grid (a's sample index); aborts unless the grids are aligned.
std::int64_t grid_offset(const Trajectory& a, const Trajectory& b) noexcept {
  if (!(a.dt_s > 0.0) || !(std::abs(a.dt_s - b.dt_s) <= 1e-9 * a.dt_s)) grid_failure(a, b);
  const double steps = (b.t0_s - a.t0_s) / a.dt_s;
  const double rounded = std::round(steps);
  if (!(std::abs(steps - rounded) * a.dt_s <= 1e-6)) grid_failure(a, b);
  return static_cast<std::int64_t>(rounded);
}

/// The common samples of a pair within a window, on a's grid.
struct PairGrid {
  double t_ref_s = 0.0;  ///< time of a's sample 0
  double dt_s = 0.0;
  std::int64_t off_b = 0;  ///< b's sample 0 as an index of a
  std::int64_t first = 0;  ///< first common sample (index of a)
  std::int64_t last = 0;   ///< last common sample (index of a), >= first
  double t_lo_s = 0.0;     ///< the window clipped to the common span
  double t_hi_s = 0.0;
};

std::optional<PairGrid> pair_grid(const Trajectory& a, const Trajectory& b, double t_from_s,
                                  double t_to_s) noexcept {
  if (a.samples.empty() || b.samples.empty()) return std::nullopt;
  PairGrid g;
  g.t_ref_s = a.t0_s;
  g.dt_s = a.dt_s;
  g.off_b = grid_offset(a, b);
  g.first = std::max<std::int64_t>(0, g.off_b);
  g.last = std::min(size_of(a) - 1, g.off_b + size_of(b) - 1);
  if (g.first > g.last) return std::nullopt;
  g.t_lo_s = std::max(t_from_s, g.t_ref_s + static_cast<double>(g.first) * g.dt_s);
  g.t_hi_s = std::min(t_to_s, g.t_ref_s + static_cast<double>(g.last) * g.dt_s);
  if (!(g.t_lo_s <= g.t_hi_s)) return std::nullopt;
  return g;
}

/// One sample interval of a pair grid, clipped to the window: samples k and k_next of a
/// (k_next == k when the pair has a single common sample), tau range from the interval's start.
struct GridSegment {
  std::int64_t k = 0;
  std::int64_t k_next = 0;
  double t0_s = 0.0;
  double tau_lo_s = 0.0;
  double tau_hi_s = 0.0;
};

/// Calls f(segment) for each sample interval meeting the clipped window, in time order, until f
/// returns true; returns whether it did.
template <class F>
bool for_each_segment(const PairGrid& g, F&& f) {
  if (g.first == g.last) {
    return f(
        GridSegment{g.first, g.first, g.t_ref_s + static_cast<double>(g.first) * g.dt_s, 0.0, 0.0});
  }
  const auto start = static_cast<std::int64_t>(std::floor((g.t_lo_s - g.t_ref_s) / g.dt_s));
  for (std::int64_t k = std::clamp(start, g.first, g.last - 1); k < g.last; ++k) {
    const double t0 = g.t_ref_s + static_cast<double>(k) * g.dt_s;
    const double tau_lo = std::max(0.0, g.t_lo_s - t0);
    const double tau_hi = std::min(g.dt_s, g.t_hi_s - t0);
    if (tau_lo <= tau_hi && f(GridSegment{k, k + 1, t0, tau_lo, tau_hi})) return true;
    if (t0 + g.dt_s >= g.t_hi_s) break;
  }
  return false;
}

const TrajectorySample& sample(const Trajectory& t, std::int64_t k) noexcept {
  return t.samples[static_cast<std::size_t>(k)];
}

RelativeMotion motion(const Trajectory& a, const Trajectory& b, const PairGrid& g,
                      const GridSegment& s) noexcept {
  const TrajectorySample& a0 = sample(a, s.k);
  const TrajectorySample& a1 = sample(a, s.k_next);
  const TrajectorySample& b0 = sample(b, s.k - g.off_b);
  const TrajectorySample& b1 = sample(b, s.k_next - g.off_b);
  RelativeMotion m;
  m.dp0_m = a0.surface - b0.surface;
  m.dh0_m = a0.alt_m - b0.alt_m;
  if (s.k_next != s.k) {
    m.dv_mps = ((a1.surface - b1.surface) - m.dp0_m) * (1.0 / g.dt_s);
    m.dw_mps = ((a1.alt_m - b1.alt_m) - m.dh0_m) / g.dt_s;
  }
  return m;
}

/// Position, altitude and category of a pair at tau into a grid segment.
void fill_loss_point(LossOfSeparation& los, const Trajectory& a, const Trajectory& b,
                     const PairGrid& g, const GridSegment& s, double tau_s) noexcept {
  const double f = s.k_next == s.k ? 0.0 : tau_s / g.dt_s;
  const auto lerp = [f](double x0, double x1) { return x0 + (x1 - x0) * f; };
  const TrajectorySample& a0 = sample(a, s.k);
  const TrajectorySample& a1 = sample(a, s.k_next);
  const TrajectorySample& b0 = sample(b, s.k - g.off_b);
  const TrajectorySample& b1 = sample(b, s.k_next - g.off_b);
  Ecef mid{};
  for (std::size_t i = 0; i < 3; ++i) {
    mid[i] = 0.5 * (lerp(a0.surface[i], a1.surface[i]) + lerp(b0.surface[i], b1.surface[i]));
  }
  los.los_position = to_geodetic(mid, nullptr);
  los.los_alt_m = 0.5 * (lerp(a0.alt_m, a1.alt_m) + lerp(b0.alt_m, b1.alt_m));
  const double track_a = a0.track_deg + wrap_180(a1.track_deg - a0.track_deg) * f;
  const double track_b = b0.track_deg + wrap_180(b1.track_deg - b0.track_deg) * f;
  los.category = categorize(track_a, track_b);
}

/// What the bounding box of one sample interval rules out.
struct SegmentClearance {
  bool vertical = false;    ///< |dh| >= V' throughout (both ends beyond V' on one side)
  bool horizontal = false;  ///< distance >= H throughout (both ends beyond H along one ECEF axis)
};

SegmentClearance clearance(const Trajectory& a, const Trajectory& b, const PairGrid& g,
                           const GridSegment& s, double h_m, double v_m) noexcept {
  const TrajectorySample& a0 = sample(a, s.k);
  const TrajectorySample& a1 = sample(a, s.k_next);
  const TrajectorySample& b0 = sample(b, s.k - g.off_b);
  const TrajectorySample& b1 = sample(b, s.k_next - g.off_b);
  SegmentClearance c;
  const double dh0 = a0.alt_m - b0.alt_m, dh1 = a1.alt_m - b1.alt_m;
  c.vertical = (dh0 >= v_m && dh1 >= v_m) || (dh0 <= -v_m && dh1 <= -v_m);
  for (std::size_t i = 0; i < 3 && !c.horizontal; ++i) {
    const double d0 = a0.surface[i] - b0.surface[i], d1 = a1.surface[i] - b1.surface[i];
    c.horizontal = (d0 >= h_m && d1 >= h_m) || (d0 <= -h_m && d1 <= -h_m);
  }
  return c;
}

/// Bounding box of one trajectory over one time block: ECEF of the ground points and altitude.
struct BlockBox {
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()};
  double alt_lo_m = std::numeric_limits<double>::infinity();
  double alt_hi_m = -std::numeric_limits<double>::infinity();

  /// Whether the two boxes come within the minima (empty boxes never do).
  bool near(const BlockBox& o, double h_m, double v_m) const noexcept {
    if (!(alt_lo_m - o.alt_hi_m < v_m && o.alt_lo_m - alt_hi_m < v_m)) return false;
    for (std::size_t i = 0; i < 3; ++i) {
      if (!(lo[i] - o.hi[i] < h_m && o.lo[i] - hi[i] < h_m)) return false;
    }
    return true;
  }
};

/// The blocks of a common grid over a window: block j covers samples [(j0 + j) K, (j0 + j + 1) K]
/// of the reference trajectory's grid, clipped to the window's samples [g_lo, g_hi].
struct Blocks {
  const Trajectory* ref = nullptr;
  std::int64_t size = 0;  ///< samples per block, K
  std::int64_t g_lo = 0;
  std::int64_t g_hi = 0;
  std::int64_t j0 = 0;
  std::int64_t count = 0;

  double start_s(std::int64_t j) const noexcept {
    return ref->t0_s + static_cast<double>((j0 + j) * size) * ref->dt_s;
  }
};

/// Blocks over [t_from_s, t_to_s] on ref's grid, limited to the samples of `span` (its
/// trajectories' union); count 0 if none.
Blocks make_blocks(const Trajectory& ref, std::int64_t size, double t_from_s, double t_to_s,
                   std::int64_t span_lo, std::int64_t span_hi) noexcept {
  Blocks b;
  b.ref = &ref;
  b.size = size;
  const double lo = std::floor((t_from_s - ref.t0_s) / ref.dt_s);
  const double hi = std::ceil((t_to_s - ref.t0_s) / ref.dt_s);
  if (!(lo <= hi)) return b;
  b.g_lo = std::max(span_lo, static_cast<std::int64_t>(std::max(lo, -9e15)));
  b.g_hi = std::min(span_hi, static_cast<std::int64_t>(std::min(hi, 9e15)));
  if (b.g_lo > b.g_hi) return b;
  b.j0 = floor_div(b.g_lo, size);
  b.count = std::max<std::int64_t>(1, floor_div(b.g_hi - 1, size) - b.j0 + 1);
  return b;
}

/// The samples of t (its own indices, first..last; none if first > last) in block j, given t's
/// offset on the reference grid; a sample on a block boundary belongs to both blocks.
struct SampleRange {
  std::int64_t first = 0;
  std::int64_t last = -1;
};
SampleRange block_samples(const Blocks& blocks, const Trajectory& t, std::int64_t off,
                          std::int64_t j) noexcept {
  const std::int64_t lo = std::max(blocks.g_lo, off);
  const std::int64_t hi = std::min(blocks.g_hi, off + size_of(t) - 1);
  return {std::max(lo, (blocks.j0 + j) * blocks.size) - off,
          std::min(hi, (blocks.j0 + j + 1) * blocks.size) - off};
}

/// Altitude range of t over block j (t's offset off on the reference grid); empty (lo > hi) if t
/// has no sample there. The cheap first test: layered traffic is mostly clear vertically.
std::pair<double, double> block_altitudes(const Blocks& blocks, const Trajectory& t,
                                          std::int64_t off, std::int64_t j) noexcept {
  const SampleRange r = block_samples(blocks, t, off, j);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::int64_t k = r.first; k <= r.last; ++k) {
    lo = std::min(lo, sample(t, k).alt_m);
    hi = std::max(hi, sample(t, k).alt_m);
  }
  return {lo, hi};
}

/// The bounding box of t over block j (empty if t has no sample there).
BlockBox block_box(const Blocks& blocks, const Trajectory& t, std::int64_t off,
                   std::int64_t j) noexcept {
  const SampleRange r = block_samples(blocks, t, off, j);
  if (r.first > r.last) return {};
  // Running bounds in scalars, so that they stay in registers.
  const TrajectorySample& s0 = sample(t, r.first);
  double x0 = s0.surface[0], x1 = x0, y0 = s0.surface[1], y1 = y0, z0 = s0.surface[2], z1 = z0;
  double h0 = s0.alt_m, h1 = h0;
  for (std::int64_t k = r.first + 1; k <= r.last; ++k) {
    const TrajectorySample& s = sample(t, k);
    x0 = std::min(x0, s.surface[0]);
    x1 = std::max(x1, s.surface[0]);
    y0 = std::min(y0, s.surface[1]);
    y1 = std::max(y1, s.surface[1]);
    z0 = std::min(z0, s.surface[2]);
    z1 = std::max(z1, s.surface[2]);
    h0 = std::min(h0, s.alt_m);
    h1 = std::max(h1, s.alt_m);
  }
  return {{x0, y0, z0}, {x1, y1, z1}, h0, h1};
}

/// Whether a and b have a loss in block j of [t_from_s, t_to_s] (exact test).
bool block_in_loss(const Trajectory& a, const Trajectory& b, const Blocks& blocks, std::int64_t j,
                   double t_from_s, double t_to_s, const SeparationMinima& minima) noexcept {
  return any_loss(a, b, std::max(t_from_s, blocks.start_s(j)),
                  std::min(t_to_s, blocks.start_s(j + 1)), minima);
}

/// Sample range of a set of trajectories on ref's grid (checks the grids).
std::pair<std::int64_t, std::int64_t> sample_span(const Trajectory& ref,
                                                  std::span<const Trajectory* const> set) noexcept {
  std::int64_t lo = std::numeric_limits<std::int64_t>::max();
  std::int64_t hi = std::numeric_limits<std::int64_t>::min();
  for (const Trajectory* t : set) {
    if (t->samples.empty()) continue;
    const std::int64_t off = grid_offset(ref, *t);
    lo = std::min(lo, off);
    hi = std::max(hi, off + size_of(*t) - 1);
  }
  return {lo, hi};
}

}  // namespace

PairSeparation analyze_pair(const Trajectory& a, const Trajectory& b, double t_from_s,
                            double t_to_s, const SeparationMinima& minima) noexcept {
  PairSeparation out;
  const std::optional<PairGrid> grid = pair_grid(a, b, t_from_s, t_to_s);
  if (!grid) return out;
  const double h_m = minima.horizontal_m;
  const double v_m = vertical_threshold_m(minima, a.alt_quantum_m, b.alt_quantum_m);
  enum class First { kNone, kOpen, kClosed } first = First::kNone;
  LossOfSeparation los;
  for_each_segment(*grid, [&](const GridSegment& s) {
    const SegmentClearance clear = clearance(a, b, *grid, s, h_m, v_m);
    if (clear.vertical && clear.horizontal) return false;
    detail::SpanAnalysis r =
        detail::analyze_span(motion(a, b, *grid, s), h_m, v_m, grid->dt_s, s.tau_lo_s, s.tau_hi_s);
    // The box test decides where it applies, so that any_loss gives the same answer.
    r.v_within = r.v_within && !clear.vertical;
    r.h_within = r.h_within && !clear.horizontal;
    r.loss = r.loss && !clear.vertical && !clear.horizontal;
    if (r.v_within) out.min_h_m = std::min(out.min_h_m.value_or(r.min_h_m), r.min_h_m);
    if (r.h_within) out.min_v_m = std::min(out.min_v_m.value_or(r.min_v_m), r.min_v_m);
    if (first == First::kClosed) return false;
    if (!r.loss) {
      if (first == First::kOpen) first = First::kClosed;
      return false;
    }
    const double start = s.t0_s + r.loss_lo_s, end = s.t0_s + r.loss_hi_s;
    if (first == First::kNone) {
      first = First::kOpen;
      los.los_t_s = start;
      los.los_end_t_s = end;
      los.cpa_t_s = s.t0_s + r.cpa_s;
      los.cpa_h_m = r.cpa_h_m;
      los.cpa_v_m = r.cpa_v_m;
      fill_loss_point(los, a, b, *grid, s, r.loss_lo_s);
    } else if (start <= los.los_end_t_s + kMergeGapS) {
      los.los_end_t_s = end;
      if (r.cpa_h_m < los.cpa_h_m - kCpaTieM) {
        los.cpa_t_s = s.t0_s + r.cpa_s;
        los.cpa_h_m = r.cpa_h_m;
        los.cpa_v_m = r.cpa_v_m;
      }
    } else {
      first = First::kClosed;
    }
    return false;
  });
  if (first != First::kNone) out.loss = los;
  return out;
}

bool any_loss(const Trajectory& a, const Trajectory& b, double t_from_s, double t_to_s,
              const SeparationMinima& minima) noexcept {
  const std::optional<PairGrid> grid = pair_grid(a, b, t_from_s, t_to_s);
  if (!grid) return false;
  const double h_m = minima.horizontal_m;
  const double v_m = vertical_threshold_m(minima, a.alt_quantum_m, b.alt_quantum_m);
  if (!(h_m > 0.0) || !(v_m > 0.0)) return false;
  return for_each_segment(*grid, [&](const GridSegment& s) {
    const SegmentClearance clear = clearance(a, b, *grid, s, h_m, v_m);
    if (clear.vertical || clear.horizontal) return false;
    return detail::span_in_loss(motion(a, b, *grid, s), h_m, v_m, grid->dt_s, s.tau_lo_s,
                                s.tau_hi_s);
  });
}

bool any_loss(std::span<const Trajectory* const> subjects,
              std::span<const Trajectory* const> others, double t_from_s, double t_to_s,
              const SeparationMinima& minima) {
  const auto ref_it = std::find_if(subjects.begin(), subjects.end(),
                                   [](const Trajectory* t) { return !t->samples.empty(); });
  if (ref_it == subjects.end()) return false;
  const Trajectory& ref = **ref_it;
  const auto [subjects_lo, subjects_hi] = sample_span(ref, subjects);
  const Blocks blocks = make_blocks(ref, kCheckBlock, t_from_s, t_to_s, subjects_lo, subjects_hi);
  if (blocks.count == 0) return false;
  const auto n_blocks = static_cast<std::size_t>(blocks.count);

  // Subjects' boxes once; then, per block, each pair whose boxes come within the minima exactly.
  std::vector<BlockBox> subject_boxes(subjects.size() * n_blocks);
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    if (subjects[i]->samples.empty()) continue;
    const std::int64_t off = grid_offset(ref, *subjects[i]);
    for (std::int64_t j = 0; j < blocks.count; ++j) {
      subject_boxes[i * n_blocks + static_cast<std::size_t>(j)] =
          block_box(blocks, *subjects[i], off, j);
    }
  }
  const auto box_of = [&](std::size_t i, std::int64_t j) -> const BlockBox& {
    return subject_boxes[i * n_blocks + static_cast<std::size_t>(j)];
  };
  const auto v_threshold = [&](const Trajectory& a, const Trajectory& b) {
    return vertical_threshold_m(minima, a.alt_quantum_m, b.alt_quantum_m);
  };
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    for (std::size_t k = i + 1; k < subjects.size(); ++k) {
      if (subjects[i] == subjects[k]) continue;
      const double v_m = v_threshold(*subjects[i], *subjects[k]);
      for (std::int64_t j = 0; j < blocks.count; ++j) {
        if (box_of(i, j).near(box_of(k, j), minima.horizontal_m, v_m) &&
            block_in_loss(*subjects[i], *subjects[k], blocks, j, t_from_s, t_to_s, minima)) {
          return true;
        }
      }
    }
  }
  for (const Trajectory* other : others) {
    if (other->samples.empty()) continue;
    const std::int64_t off = grid_offset(ref, *other);
    for (std::int64_t j = 0; j < blocks.count; ++j) {
      const auto [alt_lo, alt_hi] = block_altitudes(blocks, *other, off, j);
      bool vertically_near = false;
      for (std::size_t i = 0; i < subjects.size() && !vertically_near; ++i) {
        const double v_m = v_threshold(*subjects[i], *other);
        vertically_near = subjects[i] != other && box_of(i, j).alt_lo_m - alt_hi < v_m &&
                          alt_lo - box_of(i, j).alt_hi_m < v_m;
      }
      if (!vertically_near) continue;
      const BlockBox box = block_box(blocks, *other, off, j);
      for (std::size_t i = 0; i < subjects.size(); ++i) {
        if (subjects[i] != other &&
            box_of(i, j).near(box, minima.horizontal_m, v_threshold(*subjects[i], *other)) &&
            block_in_loss(*subjects[i], *other, blocks, j, t_from_s, t_to_s, minima)) {
          return true;
        }
      }
    }
  }
  return false;
}

bool any_loss_involving(std::span<const Trajectory> traffic, std::span<const std::size_t> subjects,
                        double t_from_s, double t_to_s, const SeparationMinima& minima) {
  std::vector<bool> is_subject(traffic.size(), false);
  std::vector<const Trajectory*> subject_ptrs;
  subject_ptrs.reserve(subjects.size());
  for (const std::size_t i : subjects) {
    if (i >= traffic.size()) index_failure(i, traffic.size());
    if (is_subject[i]) continue;
    is_subject[i] = true;
    subject_ptrs.push_back(&traffic[i]);
  }
  std::vector<const Trajectory*> other_ptrs;
  other_ptrs.reserve(traffic.size() - subject_ptrs.size());
  for (std::size_t i = 0; i < traffic.size(); ++i) {
    if (!is_subject[i]) other_ptrs.push_back(&traffic[i]);
  }
  return any_loss(subject_ptrs, other_ptrs, t_from_s, t_to_s, minima);
}

std::vector<PairConflict> detect_conflicts(std::span<const Trajectory> traffic, double t_from_s,
                                           double t_to_s, const SeparationMinima& minima) {
  std::vector<PairConflict> out;
  std::vector<const Trajectory*> all;
  all.reserve(traffic.size());
  Vec3 centre{};
  for (const Trajectory& t : traffic) {
    all.push_back(&t);
    if (!t.samples.empty()) centre = centre + t.samples.front().surface;
  }
  const auto ref_it =
      std::find_if(all.begin(), all.end(), [](const Trajectory* t) { return !t->samples.empty(); });
  if (ref_it == all.end()) return out;
  const Trajectory& ref = **ref_it;
  const auto [span_lo, span_hi] = sample_span(ref, all);
  const Blocks blocks = make_blocks(ref, kIndexBlock, t_from_s, t_to_s, span_lo, span_hi);
  if (blocks.count == 0) return out;

  const detail::PlaneAxes axes = detail::plane_axes(centre);
  const std::size_t n = traffic.size();
  std::vector<SweptBox> boxes(static_cast<std::size_t>(blocks.count) * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Trajectory& t = traffic[i];
    if (t.samples.empty()) continue;
    const std::int64_t off = grid_offset(ref, t);
    for (std::int64_t j = 0; j < blocks.count; ++j) {
      const SampleRange r = block_samples(blocks, t, off, j);
      SweptBox box;
      for (std::int64_t k = r.first; k <= r.last; ++k) {
        const TrajectorySample& s = sample(t, k);
        box.include(dot(axes.x, s.surface), dot(axes.y, s.surface), s.alt_m);
      }
      box.inflate(0.5 * minima.horizontal_m, 0.5 * minima.vertical_m);
      boxes[static_cast<std::size_t>(j) * n + i] = box;
    }
  }

  for (const IndexPair& p : overlapping_pairs(boxes, n)) {
    // Most candidates never lose separation: the fast check rules them out first.
    if (!any_loss(traffic[p.a], traffic[p.b], t_from_s, t_to_s, minima)) continue;
    const PairSeparation r = analyze_pair(traffic[p.a], traffic[p.b], t_from_s, t_to_s, minima);
    if (r.loss) out.push_back({p.a, p.b, *r.loss, *r.min_h_m, *r.min_v_m});
  }
  return out;
}

}  // namespace atc::simulator
