// Time-shifted copies planned on a recording's tracks, and the `shifted` table that lists them.
#include "atc/shadow/time_shift.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "atc/common/contract.hpp"
#include "atc/recording/recording_edit.hpp"
#include "atc/recording/recording_error.hpp"
#include "atc/simulator/category.hpp"
#include "atc/simulator/random.hpp"
#include "atc/simulator/units.hpp"

namespace atc::shadow {
namespace {

// The Vec3 arithmetic lives in atc::simulator, which argument-dependent lookup does not search.
using simulator::operator-;
using simulator::operator*;

constexpr double kGridStepS = 1.0;   // the evaluation's grid (losses_of(), closest_approach())
constexpr double kShiftTolS = 1e-3;  // the bisection's end: under 1 m at any closing speed
constexpr double kScanHalfS = 5.0;   // the search for the closest pass around the estimate
constexpr double kScanStepS = 0.1;
constexpr double kMaxWidenS = 1200.0;  // the bracket of the target is searched this far at most
// The data times of the original's run as t_s round-trip to the nanosecond; this much more on
// either end takes in its first and last rows and nothing beyond them (over max_gap_s away).
constexpr std::int64_t kRunSlackNs = 1'000'000;

/// Samples [first, last] of one track, held within the level band of the first, without a gap.
struct LevelStretch {
  std::size_t track = 0;
  std::size_t first = 0, last = 0;
  double level_m = 0.0;  ///< mean altitude
  double lat_lo = 0.0, lat_hi = 0.0, lon_lo = 0.0, lon_hi = 0.0;
};

bool bridged(const std::vector<FlownSample>& s, std::size_t i, double max_gap_s) {
  return s[i].t_s - s[i - 1].t_s <= max_gap_s;
}

/// Every track's level stretches at least `min_s` long. Two reports of one level may differ by
/// the track's quantum more than the altitudes did (half a quantum each way): a 25 ft report
/// flickering about its level stays level.
std::vector<LevelStretch> level_stretches(const RecordedTraffic& traffic, double level_band_m,
                                          double max_gap_s, double min_s) {
  std::vector<LevelStretch> out;
  for (std::size_t k = 0; k < traffic.tracks.size(); ++k) {
    const std::vector<FlownSample>& s = traffic.tracks[k].samples;
    const double band_m = level_band_m + traffic.tracks[k].alt_quantum_m;
    for (std::size_t first = 0, next = 0; first < s.size(); first = next) {
      next = first + 1;
      // A non-finite altitude fails the comparison and ends the stretch.
      while (next < s.size() && bridged(s, next, max_gap_s) &&
             std::abs(s[next].alt_m - s[first].alt_m) <= band_m)
        ++next;
      if (!(s[next - 1].t_s - s[first].t_s >= min_s)) continue;
      LevelStretch l{k, first, next - 1, 0.0, 90.0, -90.0, 180.0, -180.0};
      for (std::size_t i = first; i < next; ++i) {
        l.level_m += s[i].alt_m / static_cast<double>(next - first);
        l.lat_lo = std::min(l.lat_lo, s[i].position.lat_deg);
        l.lat_hi = std::max(l.lat_hi, s[i].position.lat_deg);
        l.lon_lo = std::min(l.lon_lo, s[i].position.lon_deg);
        l.lon_hi = std::max(l.lon_hi, s[i].position.lon_deg);
      }
      out.push_back(l);
    }
  }
  return out;
}

/// A stretch as a track of its own, its times moved by shift_s.
FlownTrack part_of(const FlownTrack& track, const LevelStretch& l, double shift_s) {
  FlownTrack part{track.id, track.alt_quantum_m, {}};
  part.samples.assign(track.samples.begin() + static_cast<std::ptrdiff_t>(l.first),
                      track.samples.begin() + static_cast<std::ptrdiff_t>(l.last) + 1);
  for (FlownSample& s : part.samples) s.t_s += shift_s;
  return part;
}

/// Where the ground paths of two stretches cross, by straight segments in a local plane.
struct PathCrossing {
  double t_x_s = 0.0, t_y_s = 0.0;  ///< when each passes the crossing
  simulator::Vec3 v_x, v_y;         ///< their ground velocities there (east, north, 0), m/s
};

/// The first crossing (in X's order) of the paths of x and y with the tracks in the crossing
/// category; nullopt if none.
std::optional<PathCrossing> first_crossing(const std::vector<FlownSample>& x,
                                           const LevelStretch& lx,
                                           const std::vector<FlownSample>& y,
                                           const LevelStretch& ly) {
  const simulator::LocalFrame frame(y[(ly.first + ly.last) / 2].position);
  const auto plane = [&](const std::vector<FlownSample>& s, const LevelStretch& l) {
    std::vector<simulator::Vec3> p;
    for (std::size_t i = l.first; i <= l.last; ++i) {
      simulator::Vec3 e = frame.to_enu(s[i].position, 0.0);
      e[2] = 0.0;
      p.push_back(e);
    }
    return p;
  };
  const std::vector<simulator::Vec3> px = plane(x, lx), py = plane(y, ly);
  for (std::size_t i = 0; i + 1 < px.size(); ++i) {
    const double dtx = x[lx.first + i + 1].t_s - x[lx.first + i].t_s;
    if (!(dtx > 0.0)) continue;  // a repeated sample
    const simulator::Vec3 r = px[i + 1] - px[i];
    for (std::size_t j = 0; j + 1 < py.size(); ++j) {
      const double dty = y[ly.first + j + 1].t_s - y[ly.first + j].t_s;
      if (!(dty > 0.0)) continue;
      const simulator::Vec3 s = py[j + 1] - py[j];
      const double denom = simulator::cross(r, s)[2];
      if (denom == 0.0) continue;  // parallel
      const simulator::Vec3 qp = py[j] - px[i];
      const double u = simulator::cross(qp, s)[2] / denom;
      const double v = simulator::cross(qp, r)[2] / denom;
      // Half-open segments: a crossing at a shared sample is found once.
      if (!(u >= 0.0 && u < 1.0 && v >= 0.0 && v < 1.0)) continue;
      const simulator::Vec3 vx = r * (1.0 / dtx), vy = s * (1.0 / dty);
      const double course_x = simulator::rad_to_deg(std::atan2(vx[0], vx[1]));
      const double course_y = simulator::rad_to_deg(std::atan2(vy[0], vy[1]));
      if (simulator::categorize(course_x, course_y) != simulator::Category::kCrossing) continue;
      return PathCrossing{x[lx.first + i].t_s + u * dtx, y[ly.first + j].t_s + v * dty, vx, vy};
    }
  }
  return std::nullopt;
}

/// Whether [from_s, to_s] lies within the stretch's samples (moved by shift_s).
bool covers(const std::vector<FlownSample>& s, const LevelStretch& l, double shift_s, double from_s,
            double to_s) {
  return s[l.first].t_s + shift_s <= from_s && to_s <= s[l.last].t_s + shift_s;
}

/// The copy of X (stretch lx) that meets Y (stretch ly) at `target_m`, passing on `side` (+1:
/// later than the simultaneous pass), or nullopt.
std::optional<ShiftedCopy> plan_one(const RecordedTraffic& traffic, const LevelStretch& lx,
                                    const LevelStretch& ly, double target_m, double side,
                                    const TimeShiftSettings& settings) {
  const FlownTrack& x = traffic.tracks[lx.track];
  const FlownTrack& y = traffic.tracks[ly.track];
  const std::optional<PathCrossing> c = first_crossing(x.samples, lx, y.samples, ly);
  if (!c) return std::nullopt;

  // Straight lines through the crossing P: at t_y + s the copy shifted by (t_y - t_x) + tau is
  // at P + v_x (s - tau), Y at P + v_y s; they miss by |tau| |v_x x v_y| / |v_x - v_y|.
  const double h_m = settings.minima.horizontal_m;
  const simulator::Vec3 rel = c->v_x - c->v_y;
  const double closing = simulator::norm(rel);
  const double tau = side * target_m * closing / std::abs(simulator::cross(c->v_x, c->v_y)[2]);
  const double t_cpa = c->t_y_s + tau * simulator::dot(c->v_x, rel) / (closing * closing);
  const double t_loss = t_cpa - std::sqrt(h_m * h_m - target_m * target_m) / closing;
  const double shift0 = c->t_y_s - c->t_x_s;
  const double from_s = t_loss - settings.seen_before_s, to_s = t_cpa + settings.level_after_s;
  if (!covers(y.samples, ly, 0.0, from_s, to_s) ||
      !covers(x.samples, lx, shift0 + tau, from_s, to_s))
    return std::nullopt;

  // The shift refined on the ground truth itself: the closest approach is continuous in it.
  const FlownTrack met = part_of(y, ly, 0.0);
  const auto cpa_at = [&](double shift_s) {
    return closest_approach(part_of(x, lx, shift_s), met, settings.minima, kGridStepS,
                            settings.max_gap_s)
        .min_h_m.value_or(std::numeric_limits<double>::infinity());
  };
  double near = shift0, near_m = cpa_at(shift0);
  if (near_m > target_m) {  // a small target: the closest pass first
    for (double d = -kScanHalfS; d <= kScanHalfS + 1e-9; d += kScanStepS)
      if (const double m = cpa_at(shift0 + d); m < near_m) {
        near = shift0 + d;
        near_m = m;
      }
  }
  double shift = near;
  if (near_m < target_m) {
    double far = near + (std::abs(tau) > 0.5 ? 2.0 * tau : side);
    while (cpa_at(far) < target_m) {
      if (std::abs(far - near) > kMaxWidenS) return std::nullopt;
      far = near + 2.0 * (far - near);
    }
    while (std::abs(far - near) > kShiftTolS) {
      const double mid = 0.5 * (near + far);
      (cpa_at(mid) < target_m ? near : far) = mid;
    }
    shift = 0.5 * (near + far);
  }

  // What the evaluation will see with the shift as written (whole nanoseconds).
  const auto shift_ns = static_cast<std::int64_t>(std::llround(shift * 1e9));
  const double shift_s = static_cast<double>(shift_ns) * 1e-9;
  const std::vector<Loss> losses =
      losses_of({part_of(x, lx, shift_s), met}, settings.minima, kGridStepS, settings.max_gap_s);
  if (losses.size() != 1) return std::nullopt;
  const Loss& loss = losses.front();
  const double cpa_s = 0.5 * (loss.begin_s + loss.end_s);
  const double tolerance_m = 0.5 * kGridStepS * simulator::norm(c->v_y) + 1.0;
  if (std::abs(loss.min_h_m - target_m) > tolerance_m ||
      !covers(y.samples, ly, 0.0, loss.begin_s - settings.seen_before_s,
              cpa_s + settings.level_after_s) ||
      !covers(x.samples, lx, shift_s, loss.begin_s - settings.seen_before_s,
              cpa_s + settings.level_after_s))
    return std::nullopt;

  // The copy is the original's whole run without a gap around its stretch.
  std::size_t run_first = lx.first, run_last = lx.last;
  while (run_first > 0 && bridged(x.samples, run_first, settings.max_gap_s)) --run_first;
  while (run_last + 1 < x.samples.size() && bridged(x.samples, run_last + 1, settings.max_gap_s))
    ++run_last;
  const auto ns = [&](double t_s) {
    return traffic.epoch_ns + static_cast<std::int64_t>(std::llround(t_s * 1e9));
  };
  ShiftedCopy copy;
  copy.original_id = x.id;
  copy.original_from_ns = ns(x.samples[run_first].t_s) - kRunSlackNs;
  copy.original_to_ns = ns(x.samples[run_last].t_s) + kRunSlackNs;
  copy.met_id = y.id;
  copy.shift_ns = shift_ns;
  copy.target_cpa_m = target_m;
  copy.cpa_m = loss.min_h_m;
  copy.loss_time_ns = ns(loss.begin_s);
  copy.cpa_time_ns = ns(cpa_s);
  copy.level_m = ly.level_m;
  copy.crossing_deg = std::abs(simulator::wrap_180(
      simulator::rad_to_deg(std::atan2(c->v_x[0], c->v_x[1]) - std::atan2(c->v_y[0], c->v_y[1]))));
  copy.seed = settings.seed;
  return copy;
}

/// The `shifted` table: one column per field of ShiftedCopy, in its order (row_of(), copy_of()).
const recording::ExtraTable& shifted_table() {
  using recording::ColumnKind;
  static const recording::ExtraTable table{"shifted",
                                           {{"copy_track_id", ColumnKind::kText},
                                            {"callsign", ColumnKind::kText},
                                            {"original_track_id", ColumnKind::kText},
                                            {"original_from_ns", ColumnKind::kInteger},
                                            {"original_to_ns", ColumnKind::kInteger},
                                            {"met_track_id", ColumnKind::kText},
                                            {"shift_ns", ColumnKind::kInteger},
                                            {"target_cpa_m", ColumnKind::kReal},
                                            {"cpa_m", ColumnKind::kReal},
                                            {"loss_time_ns", ColumnKind::kInteger},
                                            {"cpa_time_ns", ColumnKind::kInteger},
                                            {"level_m", ColumnKind::kReal},
                                            {"crossing_deg", ColumnKind::kReal},
                                            {"shift_seed", ColumnKind::kInteger}}};
  return table;
}

// The seed is stored as the INTEGER of the same 64 bits.
recording::ExtraRow row_of(const ShiftedCopy& c) {
  return {c.copy_id,        c.callsign,
          c.original_id,    c.original_from_ns,
          c.original_to_ns, c.met_id,
          c.shift_ns,       c.target_cpa_m,
          c.cpa_m,          c.loss_time_ns,
          c.cpa_time_ns,    c.level_m,
          c.crossing_deg,   static_cast<std::int64_t>(c.seed)};
}

ShiftedCopy copy_of(const recording::ExtraRow& r) {
  const auto text = [&](std::size_t i) { return std::get<std::string>(r[i]); };
  const auto integer = [&](std::size_t i) { return std::get<std::int64_t>(r[i]); };
  const auto real = [&](std::size_t i) { return std::get<double>(r[i]); };
  return {text(0),     text(1),
          text(2),     integer(3),
          integer(4),  text(5),
          integer(6),  real(7),
          real(8),     integer(9),
          integer(10), real(11),
          real(12),    static_cast<std::uint64_t>(integer(13))};
}

std::string numbered(const char* prefix, std::size_t number) {
  if (number < 1 || number > kMaxShiftedCopies)
    common::contract_failure("atc::shadow time shift", "a copy number out of 1..9999");
  char text[16];
  std::snprintf(text, sizeof text, "%s%04zu", prefix, number);
  return text;
}

}  // namespace

std::string shifted_track_id(std::size_t number, const std::string& original_id) {
  return (numbered("shift", number) + "/" + original_id).substr(0, 24);
}

std::string shifted_callsign(std::size_t number) { return numbered("SHFT", number); }

std::vector<ShiftedCopy> plan_time_shift(const RecordedTraffic& traffic,
                                         const TimeShiftSettings& settings) {
  if (settings.copies > kMaxShiftedCopies)
    common::contract_failure("plan_time_shift", "more copies than kMaxShiftedCopies");
  std::vector<ShiftedCopy> plan;
  if (settings.copies == 0) return plan;
  const std::vector<LevelStretch> stretches =
      level_stretches(traffic, settings.level_band_m, settings.max_gap_s,
                      settings.seen_before_s + settings.level_after_s);

  // Every ordered pair (copy of the first, met by the second) of two flights' stretches at the
  // same level whose boxes overlap; by level, then in the order of the stretches.
  std::vector<std::size_t> by_level(stretches.size());
  for (std::size_t i = 0; i < by_level.size(); ++i) by_level[i] = i;
  std::stable_sort(by_level.begin(), by_level.end(), [&](std::size_t a, std::size_t b) {
    return stretches[a].level_m < stretches[b].level_m;
  });
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < by_level.size(); ++i) {
    const LevelStretch& a = stretches[by_level[i]];
    for (std::size_t j = i + 1; j < by_level.size(); ++j) {
      const LevelStretch& b = stretches[by_level[j]];
      if (b.level_m - a.level_m > settings.level_band_m) break;
      if (a.track == b.track || a.lat_hi < b.lat_lo || b.lat_hi < a.lat_lo || a.lon_hi < b.lon_lo ||
          b.lon_hi < a.lon_lo)
        continue;
      pairs.emplace_back(by_level[i], by_level[j]);
      pairs.emplace_back(by_level[j], by_level[i]);
    }
  }

  simulator::Rng rng(settings.seed);
  for (std::size_t i = pairs.size(); i > 1; --i)  // Fisher-Yates, portable (std::shuffle is not)
    std::swap(pairs[i - 1], pairs[static_cast<std::size_t>(
                                simulator::uniform_int(rng, 0, static_cast<std::int64_t>(i) - 1))]);
  // A stretch copied once and met once: two copies of one stretch minutes apart would fly the
  // same path in loss of each other, and a flight met twice at once would be two conflicts in one.
  std::vector<bool> copied(stretches.size(), false), met(stretches.size(), false);
  std::size_t next = 0;
  while (plan.size() < settings.copies && next < pairs.size()) {
    // Each copy's target and side drawn once, whatever the pairs that fail it: the targets of
    // the copies planned are uniform.
    const double target_m = simulator::uniform(rng, 0.0, 0.5 * settings.minima.horizontal_m);
    const double side = simulator::uniform_int(rng, 0, 1) == 0 ? -1.0 : 1.0;
    for (; next < pairs.size(); ++next) {
      const auto [x, y] = pairs[next];
      if (copied[x] || met[y]) continue;
      std::optional<ShiftedCopy> copy =
          plan_one(traffic, stretches[x], stretches[y], target_m, side, settings);
      if (!copy) continue;
      const std::size_t number = plan.size() + 1;
      copy->copy_id = shifted_track_id(number, copy->original_id);
      copy->callsign = shifted_callsign(number);
      plan.push_back(std::move(*copy));
      copied[x] = met[y] = true;
      ++next;
      break;
    }
  }
  return plan;
}

std::vector<ShiftedCopy> add_time_shifted_copies(const std::string& path,
                                                 const TimeShiftSettings& settings,
                                                 const recording::DataWindow& window) {
  if (read_shifted_copies(path))
    throw recording::RecordingError(common::InputLocation{path, 0, shifted_table().name},
                                    "has time-shifted copies already");
  std::vector<ShiftedCopy> plan;
  {
    const recording::RecordingReader reader(path);
    plan = plan_time_shift(read_traffic(reader, window), settings);
  }
  recording::RecordingEditor edit(path);
  edit.create_table(shifted_table());
  for (const ShiftedCopy& c : plan) {
    edit.append_track_copy({c.original_id,
                            {c.original_from_ns, c.original_to_ns},
                            c.shift_ns,
                            c.copy_id,
                            c.callsign,
                            0});
    edit.append_row(shifted_table(), row_of(c));
  }
  edit.commit();
  return plan;
}

std::optional<std::vector<ShiftedCopy>> read_shifted_copies(const std::string& path) {
  const std::optional<std::vector<recording::ExtraRow>> rows =
      recording::read_extra_table(path, shifted_table());
  if (!rows) return std::nullopt;
  std::vector<ShiftedCopy> copies;
  copies.reserve(rows->size());
  for (const recording::ExtraRow& r : *rows) copies.push_back(copy_of(r));
  return copies;
}

bool copy_shifted_table(const std::string& from, const std::string& to) {
  const std::optional<std::vector<recording::ExtraRow>> rows =
      recording::read_extra_table(from, shifted_table());
  if (!rows) return false;
  recording::RecordingEditor edit(to);
  edit.create_table(shifted_table());
  for (const recording::ExtraRow& r : *rows) edit.append_row(shifted_table(), r);
  edit.commit();
  return true;
}

}  // namespace atc::shadow
