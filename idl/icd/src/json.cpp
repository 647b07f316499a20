// The JSON form of every ICD message.
#include "atc/icd/json.hpp"

#include <utility>

#include "atc/icd/names.hpp"

namespace atc::icd {

using json = nlohmann::ordered_json;

json to_json(const Track& s) {
  return {{"track_id", s.track_id},
          {"callsign", s.callsign},
          {"icao24", s.icao24},
          {"aircraft_type", s.aircraft_type},
          {"time_ns", s.time_ns},
          {"lat_deg", s.lat_deg},
          {"lon_deg", s.lon_deg},
          {"alt_m", s.alt_m},
          {"alt_quantum_m", s.alt_quantum_m},
          {"gs_mps", s.gs_mps},
          {"track_deg", s.track_deg},
          {"vs_mps", s.vs_mps},
          {"source", idl_name(s.source)}};
}

json to_json(const FlightPlan& s) {
  json route = json::array();
  for (const Waypoint& w : s.route) {
    route.push_back({{"name", w.name}, {"lat_deg", w.lat_deg}, {"lon_deg", w.lon_deg}});
  }
  return {{"callsign", s.callsign},           {"aircraft_type", s.aircraft_type},
          {"route", std::move(route)},        {"active_waypoint", s.active_waypoint},
          {"cleared_alt_m", s.cleared_alt_m}, {"cleared_cas_mps", s.cleared_cas_mps},
          {"offset_m", s.offset_m},           {"time_ns", s.time_ns}};
}

json to_json(const Conflict& s) {
  return {{"conflict_id", s.conflict_id},
          {"track_a", s.track_a},
          {"track_b", s.track_b},
          {"callsign_a", s.callsign_a},
          {"callsign_b", s.callsign_b},
          {"detected_time_ns", s.detected_time_ns},
          {"los_time_ns", s.los_time_ns},
          {"los_end_time_ns", s.los_end_time_ns},
          {"cpa_time_ns", s.cpa_time_ns},
          {"cpa_h_m", s.cpa_h_m},
          {"cpa_v_m", s.cpa_v_m},
          {"los_lat_deg", s.los_lat_deg},
          {"los_lon_deg", s.los_lon_deg},
          {"los_alt_m", s.los_alt_m},
          {"category", idl_name(s.category)},
          {"method", idl_name(s.method)},
          {"state", idl_name(s.state)}};
}

json to_json(const Resolution& s) {
  return {{"track_id", s.track_id},
          {"callsign", s.callsign},
          {"kind", idl_name(s.kind)},
          {"change", s.change},
          {"target", s.target},
          {"waypoint", s.waypoint},
          {"waypoint_index", s.waypoint_index},
          {"q_value", s.q_value},
          {"verified", s.verified},
          {"min_h_sep_m", s.min_h_sep_m},
          {"min_v_sep_m", s.min_v_sep_m},
          {"text", s.text}};
}

json to_json(const Advisory& s) {
  json ranked = json::array();
  for (const Resolution& r : s.ranked) {
    ranked.push_back(to_json(r));
  }
  return {{"conflict_id", s.conflict_id},
          {"track_a", s.track_a},
          {"track_b", s.track_b},
          {"time_ns", s.time_ns},
          {"los_time_ns", s.los_time_ns},
          {"category", idl_name(s.category)},
          {"state", idl_name(s.state)},
          {"basis", idl_name(s.basis)},
          {"unverified", idl_name(s.unverified)},
          {"trigger_track_id", s.trigger_track_id},
          {"trigger_time_ns", s.trigger_time_ns},
          {"ranked", std::move(ranked)},
          {"model_id", s.model_id},
          {"compute_us", s.compute_us}};
}

json to_json(const Clearance& s) {
  return {{"callsign", s.callsign},
          {"track_id", s.track_id},
          {"kind", idl_name(s.kind)},
          {"change", s.change},
          {"target", s.target},
          {"waypoint", s.waypoint},
          {"waypoint_index", s.waypoint_index},
          {"issued_time_ns", s.issued_time_ns},
          {"conflict_id", s.conflict_id},
          {"issued_by", s.issued_by}};
}

json to_json(const ServiceHealth& s) {
  json reasons = json::array();
  for (const ReasonCount& r : s.rejected_by_reason) {
    reasons.push_back({{"reason", r.reason}, {"count", r.count}});
  }
  return {{"instance", s.instance},
          {"time_ns", s.time_ns},
          {"data_time_ns", s.data_time_ns},
          {"processed_through_ns", s.processed_through_ns},
          {"tracks", s.tracks},
          {"conflicts", s.conflicts},
          {"conflicts_unverified", s.conflicts_unverified},
          {"samples_received", s.samples_received},
          {"samples_processed", s.samples_processed},
          {"rejected_samples", s.rejected_samples},
          {"rejected_by_reason", std::move(reasons)},
          {"advisories_published", s.advisories_published},
          {"p50_compute_us", s.p50_compute_us},
          {"p99_compute_us", s.p99_compute_us},
          {"model_id", s.model_id},
          {"state", idl_name(s.state)},
          {"state_reason", s.state_reason}};
}

}  // namespace atc::icd
