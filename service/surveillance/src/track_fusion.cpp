// Samples of one Mode S address from several sources fused into one track.
#include "atc/surveillance/track_fusion.hpp"

#include <algorithm>

namespace atc::surveillance {

std::optional<icd::Track> TrackFusion::admit(const icd::Track& t, std::uint64_t sensor,
                                             SourceAccuracy accuracy) {
  if (t.icao24 == 0) return t;
  if (++since_forget_ == 4096) forget_silent(newest_ns_);
  newest_ns_ = std::max(newest_ns_, t.time_ns);
  Fused& f = tracks_[t.track_id];
  auto mine = std::find_if(f.sources.begin(), f.sources.end(),
                           [sensor](const Contribution& c) { return c.sensor == sensor; });
  if (mine == f.sources.end()) {
    f.sources.push_back({sensor, accuracy, t.time_ns, t.callsign});
    mine = f.sources.end() - 1;
  } else {
    mine->time_ns = std::max(mine->time_ns, t.time_ns);
    mine->accuracy = accuracy;
    if (!t.callsign.empty()) mine->callsign = t.callsign;
  }
  // The sources heard within the window of this sample; the most accurate of them leads.
  std::size_t fresh = 0;
  bool leads = true;
  std::string callsign = t.callsign;
  for (const Contribution& c : f.sources) {
    if (t.time_ns - c.time_ns > window_ns_) continue;
    ++fresh;
    if (c.sensor != sensor && c.accuracy < accuracy) leads = false;
    if (callsign.empty()) callsign = c.callsign;
  }
  if (!leads || t.time_ns <= f.published_ns) return std::nullopt;
  f.published_ns = t.time_ns;
  icd::Track out = t;
  out.callsign = callsign;
  if (fresh > 1) out.source = icd::TrackSource::kFused;
  return out;
}

bool TrackFusion::end(const std::string& track_id, std::uint64_t sensor) {
  const auto at = tracks_.find(track_id);
  if (at == tracks_.end()) return true;
  std::erase_if(at->second.sources, [sensor](const Contribution& c) { return c.sensor == sensor; });
  // Another sensor that reported it within the window goes on.
  for (const Contribution& c : at->second.sources)
    if (at->second.published_ns - c.time_ns <= window_ns_) return false;
  tracks_.erase(at);
  return true;
}

void TrackFusion::forget_silent(std::int64_t now_ns) {
  since_forget_ = 0;
  std::erase_if(tracks_,
                [&](const auto& e) { return now_ns - e.second.published_ns > forget_after_ns_; });
}

}  // namespace atc::surveillance
