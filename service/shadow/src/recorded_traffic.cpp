// A recording's tracks into FlownTracks.
#include "atc/shadow/recorded_traffic.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <variant>

namespace atc::shadow {

RecordedTraffic read_traffic(const recording::RecordingReader& recording,
                             const recording::DataWindow& window) {
  const std::array<const recording::TableSchema*, 1> tables{&recording::table_schema<icd::Track>()};
  recording::RecordingCursor rows = recording.read(tables, window);
  RecordedTraffic out;
  std::map<std::string, FlownTrack> by_id;
  std::vector<std::pair<std::int64_t, std::int64_t>> received_and_data_ns;
  bool first = true;
  while (const std::optional<recording::RecordedSample> row = rows.next()) {
    if (row->disposed) continue;
    const auto& t = std::get<icd::Track>(row->message);
    received_and_data_ns.emplace_back(row->received_ns, t.time_ns);
    if (first) {
      out.epoch_ns = t.time_ns;
      first = false;
    }
    FlownTrack& track = by_id[t.track_id];
    track.id = t.track_id;
    track.alt_quantum_m = std::max(track.alt_quantum_m, t.alt_quantum_m);
    track.samples.push_back(
        {static_cast<double>(t.time_ns - out.epoch_ns) * 1e-9, {t.lat_deg, t.lon_deg}, t.alt_m});
    ++out.track_samples;
  }
  out.tracks.reserve(by_id.size());
  for (auto& [id, track] : by_id) out.tracks.push_back(std::move(track));
  out.clock = DataClock(std::move(received_and_data_ns));
  return out;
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
