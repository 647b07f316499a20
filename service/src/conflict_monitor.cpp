// Event-driven conflict detection: a spatial hash of predicted regions, analyze_pair per
// candidate, the conflicts kept per pair.
#include "atc/service/conflict_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace atc::service {

using simulator::Trajectory;

namespace {

constexpr std::int64_t kCellBias = std::int64_t{1} << 20;  // cell coordinates +-1M

bool materially_changed(const DetectedConflict& before, const DetectedConflict& now) {
  return before.method != now.method || before.loss.category != now.loss.category ||
         std::abs(before.loss.los_t_s - now.loss.los_t_s) > 5.0 ||
         std::abs(before.loss.cpa_h_m - now.loss.cpa_h_m) > 500.0 ||
         std::abs(before.loss.cpa_v_m - now.loss.cpa_v_m) > 50.0;
}

}  // namespace

std::string conflict_id(const std::string& x, const std::string& y) {
  return x < y ? x + "~" + y : y + "~" + x;
}

ConflictMonitor::ConflictMonitor(MonitorSettings settings) : settings_(settings) {}

SweptRegion ConflictMonitor::region_of(const Trajectory& t, double t_from_s, double t_to_s,
                                       double margin_h_m, double margin_v_m) const {
  return SweptRegion::of(t, t_from_s, t_to_s, settings_.minima.horizontal_m / 2.0 + margin_h_m,
                         settings_.minima.vertical_m / 2.0 + margin_v_m);
}

std::vector<ConflictMonitor::CellKey> ConflictMonitor::cells_of(const SweptRegion& r) const {
  std::vector<CellKey> out;
  if (r.empty) return out;
  std::array<std::int64_t, 3> lo{}, hi{};
  for (std::size_t i = 0; i < 3; ++i) {
    lo[i] = static_cast<std::int64_t>(std::floor(r.min[i] / settings_.cell_m));
    hi[i] = static_cast<std::int64_t>(std::floor(r.max[i] / settings_.cell_m));
  }
  for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
    for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
      for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
        out.push_back(((x + kCellBias) << 42) | ((y + kCellBias) << 21) | (z + kCellBias));
  return out;
}

void ConflictMonitor::unregister(std::uint32_t slot) {
  Entry& e = *entries_[slot];
  for (const CellKey c : e.cells) {
    auto it = cells_.find(c);
    if (it == cells_.end()) continue;
    std::vector<std::uint32_t>& v = it->second;
    v.erase(std::remove(v.begin(), v.end(), slot), v.end());
    if (v.empty()) cells_.erase(it);
  }
  e.cells.clear();
}

std::vector<std::uint32_t> ConflictMonitor::candidates(const SweptRegion& r,
                                                       std::uint32_t self) const {
  std::vector<std::uint32_t> out;
  for (const CellKey c : cells_of(r)) {
    const auto it = cells_.find(c);
    if (it == cells_.end()) continue;
    for (const std::uint32_t s : it->second)
      if (s != self && entries_[s]->region.overlaps(r)) out.push_back(s);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<ConflictEvent> ConflictMonitor::update(const std::string& id, Trajectory prediction,
                                                   DetectionMethod method, double t_now_s) {
  if (prediction.samples.empty())
    throw std::invalid_argument("ConflictMonitor: empty prediction of " + id);
  if (!grid_dt_s_) grid_dt_s_ = prediction.dt_s;
  const double steps = prediction.t0_s / *grid_dt_s_;
  if (std::abs(prediction.dt_s - *grid_dt_s_) > 1e-9 * *grid_dt_s_ ||
      std::abs(steps - std::round(steps)) > 1e-6)
    throw std::invalid_argument("ConflictMonitor: the prediction of " + id +
                                " is off the shared time grid");

  std::uint32_t slot = 0;
  const auto found = slots_.find(id);
  if (found != slots_.end()) {
    slot = found->second;
    unregister(slot);
  } else {
    if (free_.empty()) {
      slot = static_cast<std::uint32_t>(entries_.size());
      entries_.emplace_back();
    } else {
      slot = free_.back();
      free_.pop_back();
    }
    slots_.emplace(id, slot);
    entries_[slot] = Entry{};
    entries_[slot]->id = id;
  }
  const double t_to_s = t_now_s + settings_.detect_horizon_s;
  Entry& self = *entries_[slot];
  self.prediction = std::make_shared<const Trajectory>(std::move(prediction));
  self.method = method;
  // Registered with the whole prediction's region (what-ifs are checked beyond the detection
  // horizon), looked up with the detection horizon's.
  self.region = region_of(*self.prediction, t_now_s, self.prediction->t_end_s());
  self.cells = cells_of(self.region);
  for (const CellKey c : self.cells) cells_[c].push_back(slot);

  std::vector<ConflictEvent> events;
  std::vector<std::string> still;  // the conflict ids predicted now
  for (const std::uint32_t other : candidates(region_of(*self.prediction, t_now_s, t_to_s), slot)) {
    const Entry& o = *entries_[other];
    const simulator::PairSeparation s =
        simulator::analyze_pair(*self.prediction, *o.prediction, t_now_s, t_to_s, settings_.minima);
    if (!s.loss) continue;
    DetectedConflict c;
    c.id = conflict_id(id, o.id);
    c.a = std::min(id, o.id);
    c.b = std::max(id, o.id);
    c.loss = *s.loss;
    c.min_h_m = s.min_h_m.value_or(c.loss.cpa_h_m);
    c.min_v_m = s.min_v_m.value_or(c.loss.cpa_v_m);
    c.method = method == DetectionMethod::kState || o.method == DetectionMethod::kState
                   ? DetectionMethod::kState
                   : DetectionMethod::kIntent;
    c.detected_t_s = t_now_s;
    still.push_back(c.id);
    const auto known = conflicts_.find(c.id);
    if (known == conflicts_.end()) {
      events.push_back({ConflictChange::kAppeared, c});
      conflicts_.emplace(c.id, std::move(c));
      continue;
    }
    c.detected_t_s = known->second.detected_t_s;
    const bool changed = materially_changed(known->second, c);
    known->second = c;
    if (changed) events.push_back({ConflictChange::kChanged, std::move(c)});
  }
  for (auto it = conflicts_.begin(); it != conflicts_.end();) {
    const bool involved = it->second.a == id || it->second.b == id;
    if (involved && std::find(still.begin(), still.end(), it->first) == still.end()) {
      events.push_back({ConflictChange::kCleared, it->second});
      it = conflicts_.erase(it);
    } else {
      ++it;
    }
  }
  return events;
}

std::vector<ConflictEvent> ConflictMonitor::remove(const std::string& id) {
  std::vector<ConflictEvent> events;
  const auto found = slots_.find(id);
  if (found == slots_.end()) return events;
  unregister(found->second);
  entries_[found->second].reset();
  free_.push_back(found->second);
  slots_.erase(found);
  for (auto it = conflicts_.begin(); it != conflicts_.end();) {
    if (it->second.a == id || it->second.b == id) {
      events.push_back({ConflictChange::kCleared, it->second});
      it = conflicts_.erase(it);
    } else {
      ++it;
    }
  }
  return events;
}

const Trajectory* ConflictMonitor::prediction_of(const std::string& id) const {
  const auto found = slots_.find(id);
  return found == slots_.end() ? nullptr : entries_[found->second]->prediction.get();
}

std::shared_ptr<const Trajectory> ConflictMonitor::shared_prediction_of(
    const std::string& id) const {
  const auto found = slots_.find(id);
  return found == slots_.end() ? nullptr : entries_[found->second]->prediction;
}

std::vector<const Trajectory*> ConflictMonitor::near(const Trajectory& subject, double t_from_s,
                                                     double t_to_s,
                                                     const std::vector<std::string>& exclude,
                                                     double margin_h_m, double margin_v_m) const {
  const SweptRegion r = region_of(subject, t_from_s, t_to_s, margin_h_m, margin_v_m);
  std::vector<const Trajectory*> out;
  for (const std::uint32_t s : candidates(r, static_cast<std::uint32_t>(entries_.size()))) {
    const Entry& e = *entries_[s];
    if (std::find(exclude.begin(), exclude.end(), e.id) == exclude.end())
      out.push_back(e.prediction.get());
  }
  return out;
}

}  // namespace atc::service
