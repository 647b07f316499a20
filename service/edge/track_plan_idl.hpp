// The IDL's Track and FlightPlan as the service's plain types, for the service programs' DDS
// conversion files (the only files that include the generated types).
#pragma once

#include <cstdint>

#include "atc/service/track_picture.hpp"
#include "atm.h"

namespace atc::service::edge {

inline TrackSource source_of(atm::TrackSource s) {
  switch (s) {
    case atm::SOURCE_ADSB:
      return TrackSource::kAdsb;
    case atm::SOURCE_RADAR:
      return TrackSource::kRadar;
    case atm::SOURCE_FUSED:
      return TrackSource::kFused;
    case atm::SOURCE_SIMULATED:
      break;
  }
  return TrackSource::kSimulated;
}

/// A track sample as received at `arrival_ns` (this process's clock).
inline TrackSample sample_of(const atm::Track& t, std::int64_t arrival_ns) {
  TrackSample s;
  s.track_id = t.track_id().to_string();
  s.callsign = t.callsign().to_string();
  s.icao24 = t.icao24();
  s.aircraft_type = t.aircraft_type().to_string();
  s.time_ns = t.time_ns();
  s.lat_deg = t.lat_deg();
  s.lon_deg = t.lon_deg();
  s.alt_m = t.alt_m();
  s.alt_quantum_m = t.alt_quantum_m();
  s.gs_mps = t.gs_mps();
  s.track_deg = t.track_deg();
  s.vs_mps = t.vs_mps();
  s.source = source_of(t.source());
  s.arrival_ns = arrival_ns;
  return s;
}

inline FlightPlanData plan_of(const atm::FlightPlan& p) {
  FlightPlanData d;
  d.callsign = p.callsign().to_string();
  d.aircraft_type = p.aircraft_type().to_string();
  for (const atm::Waypoint& w : p.route())
    d.route.push_back({w.name().to_string(), w.lat_deg(), w.lon_deg()});
  d.active_waypoint = p.active_waypoint();
  d.cleared_alt_m = p.cleared_alt_m();
  d.cleared_cas_mps = p.cleared_cas_mps();
  d.offset_m = p.offset_m();
  d.time_ns = p.time_ns();
  return d;
}

}  // namespace atc::service::edge
