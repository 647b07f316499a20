// SBS-1 messages into track samples, one aircraft at a time.
#include "atc/surveillance/sbs_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "atc/simulator/units.hpp"

namespace atc::surveillance {

std::string sbs_track_id(std::uint32_t address, bool non_icao) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  std::string id(non_icao ? "nonicao/000000" : "000000");
  for (std::size_t i = 0; i < 6; ++i) id[id.size() - 1 - i] = kDigits[(address >> (4 * i)) & 0xFU];
  return id;
}

void SbsTracker::forget_silent() {
  since_forget_ = 0;
  const auto before_ns = newest_ns_ - static_cast<std::int64_t>(settings_.forget_after_s * 1e9);
  std::erase_if(aircraft_,
                [before_ns](const auto& entry) { return entry.second.heard_ns < before_ns; });
}

std::optional<icd::Track> SbsTracker::on_message(const SbsMessage& m,
                                                 std::optional<std::int64_t> time_ns,
                                                 DropCounts& drops) {
  if (++since_forget_ == 4096) forget_silent();
  const std::uint64_t key = m.address | (m.non_icao ? std::uint64_t{1} << 24 : 0);
  Aircraft& a = aircraft_[key];
  if (time_ns) {
    a.heard_ns = std::max(a.heard_ns, *time_ns);
    newest_ns_ = std::max(newest_ns_, *time_ns);
  }
  if (m.type == 1 && !m.callsign.empty()) a.callsign = m.callsign;
  if (m.type == 4 && m.gs_kt && m.track_deg && m.vr_fpm && time_ns)
    a.velocity = Velocity{*m.gs_kt, *m.track_deg, *m.vr_fpm, *time_ns};
  const bool position = m.lat_deg && m.lon_deg && (m.type == 2 || m.type == 3);
  if (!position) return std::nullopt;
  if (m.type == 2 || m.on_ground.value_or(false)) {
    drops.add(Drop::kOnGround);
    return std::nullopt;
  }
  if (!time_ns) {
    drops.add(Drop::kNoTime);
    return std::nullopt;
  }
  if (!m.alt_ft) {
    drops.add(Drop::kNoAltitude);
    return std::nullopt;
  }
  if (a.last_position_ns && *time_ns < *a.last_position_ns) {
    drops.add(Drop::kTimeBackwards);
    return std::nullopt;
  }
  // A position repeated (the same line sent again) is no new position.
  if (a.last_position_ns && *time_ns == *a.last_position_ns && *m.lat_deg == a.last_lat_deg &&
      *m.lon_deg == a.last_lon_deg)
    return std::nullopt;
  const double max_age_ns = settings_.max_velocity_age_s * 1e9;
  if (!a.velocity || std::abs(static_cast<double>(*time_ns - a.velocity->time_ns)) > max_age_ns) {
    drops.add(Drop::kNoVelocity);
    return std::nullopt;
  }
  a.last_position_ns = *time_ns;
  a.last_lat_deg = *m.lat_deg;
  a.last_lon_deg = *m.lon_deg;
  icd::Track t;
  t.track_id = sbs_track_id(m.address, m.non_icao);
  t.callsign = a.callsign;
  t.icao24 = m.non_icao ? 0 : m.address;
  t.time_ns = *time_ns;
  t.lat_deg = *m.lat_deg;
  t.lon_deg = *m.lon_deg;
  t.alt_m = simulator::ft_to_m(*m.alt_ft);
  t.alt_quantum_m = settings_.alt_quantum_m;
  t.gs_mps = simulator::kt_to_mps(a.velocity->gs_kt);
  t.track_deg = std::fmod(a.velocity->track_deg, 360.0);
  t.vs_mps = simulator::fpm_to_mps(a.velocity->vr_fpm);
  t.source = icd::TrackSource::kAdsb;
  return t;
}

}  // namespace atc::surveillance
