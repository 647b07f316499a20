// Losses of separation on a time grid, by the ICD's separation test.
#include "atc/shadow/ground_truth.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <tuple>

namespace atc::shadow {
namespace {

// The Vec3 arithmetic lives in atc::simulator, which argument-dependent lookup does not search.
using simulator::operator+;
using simulator::operator-;
using simulator::operator*;

/// One aircraft on the grid: where it is at each instant k * step_s, k = k_lo, k_lo + 1, ...
struct GridTrack {
  std::int64_t k_lo = 0;
  std::vector<simulator::Ecef> surface;  ///< ground point (ECEF at height 0), m
  std::vector<double> alt_m;
  std::int64_t k_end() const { return k_lo + static_cast<std::int64_t>(alt_m.size()); }
};

bool finite(const FlownSample& s) {
  return std::isfinite(s.t_s) && std::isfinite(s.position.lat_deg) &&
         std::isfinite(s.position.lon_deg) && std::isfinite(s.alt_m);
}

/// The samples that are finite and later than the previous one kept.
std::vector<FlownSample> usable_samples(const std::vector<FlownSample>& samples) {
  std::vector<FlownSample> kept;
  kept.reserve(samples.size());
  for (const FlownSample& s : samples) {
    if (!finite(s) || (!kept.empty() && !(s.t_s > kept.back().t_s))) continue;
    kept.push_back(s);
  }
  return kept;
}

/// The smallest k with k * step_s >= t_s (robust to the rounding of t_s / step_s).
std::int64_t first_instant(double t_s, double step_s) {
  auto k = static_cast<std::int64_t>(std::ceil(t_s / step_s));
  while (static_cast<double>(k - 1) * step_s >= t_s) --k;
  while (static_cast<double>(k) * step_s < t_s) ++k;
  return k;
}

/// The largest k with k * step_s <= t_s.
std::int64_t last_instant(double t_s, double step_s) {
  auto k = static_cast<std::int64_t>(std::floor(t_s / step_s));
  while (static_cast<double>(k + 1) * step_s <= t_s) ++k;
  while (static_cast<double>(k) * step_s > t_s) --k;
  return k;
}

/// An instant with no position (inside a gap): every comparison with it is false.
constexpr double kNowhere = std::numeric_limits<double>::quiet_NaN();

GridTrack on_grid(const FlownTrack& track, double step_s, double max_gap_s) {
  GridTrack grid;
  const std::vector<FlownSample> samples = usable_samples(track.samples);
  if (samples.empty()) return grid;
  grid.k_lo = first_instant(samples.front().t_s, step_s);
  const std::int64_t k_hi = last_instant(samples.back().t_s, step_s);
  std::vector<simulator::Ecef> ground(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    ground[i] = simulator::to_ecef(samples[i].position, 0.0);
  }
  std::size_t j = 0;  // the last sample at or before the instant
  for (std::int64_t k = grid.k_lo; k <= k_hi; ++k) {
    const double t_s = static_cast<double>(k) * step_s;
    while (j + 1 < samples.size() && samples[j + 1].t_s <= t_s) ++j;
    if (samples[j].t_s == t_s) {
      grid.surface.push_back(ground[j]);
      grid.alt_m.push_back(samples[j].alt_m);
      continue;
    }
    // samples[j].t_s < t_s < samples[j + 1].t_s: t_s is within the track's span.
    if (samples[j + 1].t_s - samples[j].t_s > max_gap_s) {
      grid.surface.push_back({kNowhere, kNowhere, kNowhere});
      grid.alt_m.push_back(kNowhere);
      continue;
    }
    const double f = (t_s - samples[j].t_s) / (samples[j + 1].t_s - samples[j].t_s);
    grid.surface.push_back(ground[j] + (ground[j + 1] - ground[j]) * f);
    grid.alt_m.push_back(samples[j].alt_m + (samples[j + 1].alt_m - samples[j].alt_m) * f);
  }
  return grid;
}

std::string pair_id(const std::string& a, const std::string& b) {
  return a < b ? a + "~" + b : b + "~" + a;
}

/// Appends the losses of one pair, in time order.
void add_pair_losses(const GridTrack& a, const GridTrack& b, const std::string& pair, double h_m,
                     double v_m, double step_s, std::vector<Loss>& out) {
  const std::int64_t k_lo = std::max(a.k_lo, b.k_lo);
  const std::int64_t k_end = std::min(a.k_end(), b.k_end());
  bool open = false;
  for (std::int64_t k = k_lo; k < k_end; ++k) {
    const auto ia = static_cast<std::size_t>(k - a.k_lo);
    const auto ib = static_cast<std::size_t>(k - b.k_lo);
    const double h = simulator::norm(a.surface[ia] - b.surface[ib]);
    const double v = std::abs(a.alt_m[ia] - b.alt_m[ib]);
    const bool in_loss = h < h_m - kOnThresholdM && v < v_m - kOnThresholdM;
    if (!in_loss) {
      open = false;
      continue;
    }
    const double t_s = static_cast<double>(k) * step_s;
    if (!open) {
      out.push_back({pair, t_s, t_s, h, v});
      open = true;
      continue;
    }
    Loss& loss = out.back();
    loss.end_s = t_s;
    loss.min_h_m = std::min(loss.min_h_m, h);
    loss.min_v_m = std::min(loss.min_v_m, v);
  }
}

}  // namespace

std::vector<Loss> losses_of(const std::vector<FlownTrack>& tracks,
                            const simulator::SeparationMinima& minima, double step_s,
                            double max_gap_s) {
  std::vector<Loss> out;
  if (!(step_s > 0.0) || !std::isfinite(step_s)) return out;
  std::vector<GridTrack> grid;
  grid.reserve(tracks.size());
  for (const FlownTrack& t : tracks) grid.push_back(on_grid(t, step_s, max_gap_s));
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    for (std::size_t j = i + 1; j < tracks.size(); ++j) {
      const double v_m =
          simulator::vertical_threshold_m(minima, tracks[i].alt_quantum_m, tracks[j].alt_quantum_m);
      add_pair_losses(grid[i], grid[j], pair_id(tracks[i].id, tracks[j].id), minima.horizontal_m,
                      v_m, step_s, out);
    }
  }
  std::sort(out.begin(), out.end(), [](const Loss& x, const Loss& y) {
    return std::tie(x.begin_s, x.pair) < std::tie(y.begin_s, y.pair);
  });
  return out;
}

PairApproach closest_approach(const FlownTrack& a, const FlownTrack& b,
                              const simulator::SeparationMinima& minima, double step_s,
                              double max_gap_s) {
  PairApproach out;
  if (!(step_s > 0.0) || !std::isfinite(step_s)) return out;
  const GridTrack ga = on_grid(a, step_s, max_gap_s), gb = on_grid(b, step_s, max_gap_s);
  const double v_m = simulator::vertical_threshold_m(minima, a.alt_quantum_m, b.alt_quantum_m);
  const std::int64_t k_end = std::min(ga.k_end(), gb.k_end());
  for (std::int64_t k = std::max(ga.k_lo, gb.k_lo); k < k_end; ++k) {
    const auto ia = static_cast<std::size_t>(k - ga.k_lo);
    const auto ib = static_cast<std::size_t>(k - gb.k_lo);
    const double h = simulator::norm(ga.surface[ia] - gb.surface[ib]);
    const double v = std::abs(ga.alt_m[ia] - gb.alt_m[ib]);
    if (v < v_m - kOnThresholdM) out.min_h_m = std::min(out.min_h_m.value_or(h), h);
    if (h < minima.horizontal_m - kOnThresholdM) out.min_v_m = std::min(out.min_v_m.value_or(v), v);
  }
  return out;
}

std::vector<LevelPair> adjacent_level_pairs(const std::vector<FlownTrack>& tracks,
                                            const simulator::SeparationMinima& minima,
                                            double near_m, double level_for_s, double step_s,
                                            double max_gap_s) {
  std::vector<LevelPair> out;
  if (!(step_s > 0.0) || !std::isfinite(step_s)) return out;
  std::vector<GridTrack> grid;
  std::vector<std::vector<bool>> level(tracks.size());
  grid.reserve(tracks.size());
  const auto window = static_cast<std::size_t>(std::max(0.0, std::ceil(level_for_s / step_s)));
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    grid.push_back(on_grid(tracks[i], step_s, max_gap_s));
    const std::vector<double>& alt = grid.back().alt_m;
    const double band_m = std::max(tracks[i].alt_quantum_m, 0.01);
    level[i].assign(alt.size(), false);
    for (std::size_t k = window; k < alt.size(); ++k) {
      bool seen = std::isfinite(alt[k]);  // an instant in a gap is not level, nor one after it
      double lo = alt[k], hi = alt[k];
      for (std::size_t j = k - window; j < k && seen; ++j) {
        seen = std::isfinite(alt[j]);
        lo = std::min(lo, alt[j]);
        hi = std::max(hi, alt[j]);
      }
      level[i][k] = seen && hi - lo <= band_m;
    }
  }
  const double v_lo = 0.5 * minima.vertical_m, v_hi = 1.5 * minima.vertical_m;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    for (std::size_t j = i + 1; j < tracks.size(); ++j) {
      const GridTrack& a = grid[i];
      const GridTrack& b = grid[j];
      std::optional<LevelPair> pair;
      for (std::int64_t k = std::max(a.k_lo, b.k_lo); k < std::min(a.k_end(), b.k_end()); ++k) {
        const auto ia = static_cast<std::size_t>(k - a.k_lo);
        const auto ib = static_cast<std::size_t>(k - b.k_lo);
        if (!level[i][ia] || !level[j][ib]) continue;
        const double v = std::abs(a.alt_m[ia] - b.alt_m[ib]);
        if (!(v >= v_lo && v <= v_hi) || (pair && v >= pair->dh_m)) continue;
        const double h = simulator::norm(a.surface[ia] - b.surface[ib]);
        if (!(h < near_m)) continue;
        pair =
            LevelPair{pair_id(tracks[i].id, tracks[j].id), static_cast<double>(k) * step_s, v, h};
      }
      if (pair) out.push_back(std::move(*pair));
    }
  }
  std::sort(out.begin(), out.end(),
            [](const LevelPair& x, const LevelPair& y) { return x.pair < y.pair; });
  return out;
}

}  // namespace atc::shadow
