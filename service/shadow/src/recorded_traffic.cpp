// A recording's tracks into FlownTracks.
#include "atc/shadow/recorded_traffic.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <variant>

namespace atc::shadow {

RecordedTraffic read_traffic(const recording::RecordingReader& recording,
                             const recording::DataWindow& window,
                             const std::set<std::string>& copy_ids) {
  const std::array<const recording::TableSchema*, 1> tables{&recording::table_schema<icd::Track>()};
  recording::RecordingCursor rows = recording.read(tables, window);
  RecordedTraffic out;
  std::map<std::string, std::pair<FlownTrack, std::vector<simulator::StateVector>>> by_id;
  // A copy's samples may come before the first real one, which sets the epoch: timed after.
  std::map<std::string, std::vector<icd::Track>> copy_rows;
  std::vector<std::pair<std::int64_t, std::int64_t>> received_and_data_ns;
  bool first = true;
  while (std::optional<recording::RecordedSample> row = rows.next()) {
    if (row->disposed) continue;
    auto& t = std::get<icd::Track>(row->message);
    received_and_data_ns.emplace_back(row->received_ns, t.time_ns);
    if (copy_ids.contains(t.track_id)) {
      const std::string id = t.track_id;
      copy_rows[id].push_back(std::move(t));
      continue;
    }
    if (first) {
      out.epoch_ns = t.time_ns;
      first = false;
    }
    auto& [track, states] = by_id[t.track_id];
    track.id = t.track_id;
    track.alt_quantum_m = std::max(track.alt_quantum_m, t.alt_quantum_m);
    const double t_s = static_cast<double>(t.time_ns - out.epoch_ns) * 1e-9;
    track.samples.push_back({t_s, {t.lat_deg, t.lon_deg}, t.alt_m});
    states.push_back(
        {t_s, {t.lat_deg, t.lon_deg}, t.alt_m, t.alt_quantum_m, t.gs_mps, t.track_deg, t.vs_mps});
    ++out.track_samples;
  }
  out.tracks.reserve(by_id.size());
  out.states.reserve(by_id.size());
  out.manoeuvres.reserve(by_id.size());
  for (auto& [id, track_and_states] : by_id) {
    out.tracks.push_back(std::move(track_and_states.first));
    out.states.push_back(std::move(track_and_states.second));
    out.manoeuvres.push_back(manoeuvres_of(out.states.back()));
  }
  for (const auto& [id, copy] : copy_rows) {
    FlownTrack& track = out.copies.emplace_back(FlownTrack{id, 0.0, {}});
    for (const icd::Track& t : copy) {
      track.alt_quantum_m = std::max(track.alt_quantum_m, t.alt_quantum_m);
      track.samples.push_back(
          {static_cast<double>(t.time_ns - out.epoch_ns) * 1e-9, {t.lat_deg, t.lon_deg}, t.alt_m});
    }
  }
  out.clock = DataClock(std::move(received_and_data_ns));
  return out;
}

const simulator::StateVector* last_at_or_before(const std::vector<simulator::StateVector>& states,
                                                double t_s) {
  const auto after =
      std::upper_bound(states.begin(), states.end(), t_s,
                       [](double t, const simulator::StateVector& s) { return t < s.t_s; });
  return after == states.begin() ? nullptr : &*std::prev(after);
}

std::optional<std::size_t> track_index(const RecordedTraffic& traffic, const std::string& id) {
  const auto at = std::lower_bound(
      traffic.tracks.begin(), traffic.tracks.end(), id,
      [](const FlownTrack& t, const std::string& wanted) { return t.id < wanted; });
  if (at == traffic.tracks.end() || at->id != id) return std::nullopt;
  return static_cast<std::size_t>(at - traffic.tracks.begin());
}

double flight_hours(const std::vector<FlownTrack>& tracks, double max_gap_s) {
  double seconds = 0.0;
  for (const FlownTrack& t : tracks)
    for (std::size_t i = 1; i < t.samples.size(); ++i) {
      const double dt = t.samples[i].t_s - t.samples[i - 1].t_s;
      if (dt > 0.0 && dt <= max_gap_s) seconds += dt;
    }
  return seconds / 3600.0;
}

}  // namespace atc::shadow
