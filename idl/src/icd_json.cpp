// The JSON form of every ICD sample: field names as in atm.idl, enums by their IDL names,
// 64-bit integers as JSON integers (atc-echo's lines, atc-loop's records).
#include "atc/dds/icd_json.hpp"

#include <string>

#include "atm.h"

namespace atc::dds {
namespace {

using json = nlohmann::ordered_json;

std::string str(const auto& fixed) { return std::string(fixed.c_str()); }

const char* name(atm::TrackSource v) {
  switch (v) {
    case atm::SOURCE_SIMULATED:
      return "SOURCE_SIMULATED";
    case atm::SOURCE_ADSB:
      return "SOURCE_ADSB";
    case atm::SOURCE_RADAR:
      return "SOURCE_RADAR";
    case atm::SOURCE_FUSED:
      return "SOURCE_FUSED";
  }
  return "UNKNOWN";
}
const char* name(atm::Category v) {
  switch (v) {
    case atm::CATEGORY_SAME:
      return "CATEGORY_SAME";
    case atm::CATEGORY_RECIPROCAL:
      return "CATEGORY_RECIPROCAL";
    case atm::CATEGORY_CROSSING:
      return "CATEGORY_CROSSING";
  }
  return "UNKNOWN";
}
const char* name(atm::Method v) {
  switch (v) {
    case atm::METHOD_INTENT:
      return "METHOD_INTENT";
    case atm::METHOD_STATE:
      return "METHOD_STATE";
  }
  return "UNKNOWN";
}
const char* name(atm::ConflictState v) {
  switch (v) {
    case atm::CONFLICT_PREDICTED:
      return "CONFLICT_PREDICTED";
    case atm::CONFLICT_RESOLVING:
      return "CONFLICT_RESOLVING";
    case atm::CONFLICT_ENDED:
      return "CONFLICT_ENDED";
  }
  return "UNKNOWN";
}
const char* name(atm::CommandKind v) {
  switch (v) {
    case atm::CMD_NONE:
      return "CMD_NONE";
    case atm::CMD_CLIMB:
      return "CMD_CLIMB";
    case atm::CMD_DESCEND:
      return "CMD_DESCEND";
    case atm::CMD_SPEED_UP:
      return "CMD_SPEED_UP";
    case atm::CMD_SLOW_DOWN:
      return "CMD_SLOW_DOWN";
    case atm::CMD_DIRECT_TO:
      return "CMD_DIRECT_TO";
    case atm::CMD_OFFSET_LEFT:
      return "CMD_OFFSET_LEFT";
    case atm::CMD_OFFSET_RIGHT:
      return "CMD_OFFSET_RIGHT";
    case atm::CMD_RESUME:
      return "CMD_RESUME";
  }
  return "UNKNOWN";
}
const char* name(atm::Basis v) {
  switch (v) {
    case atm::BASIS_DQN:
      return "BASIS_DQN";
    case atm::BASIS_SEARCH:
      return "BASIS_SEARCH";
    case atm::BASIS_URGENT:
      return "BASIS_URGENT";
    case atm::BASIS_CLUSTER:
      return "BASIS_CLUSTER";
    case atm::BASIS_PENDING:
      return "BASIS_PENDING";
    case atm::BASIS_RESUME:
      return "BASIS_RESUME";
  }
  return "UNKNOWN";
}
const char* name(atm::Unverified v) {
  switch (v) {
    case atm::UNVERIFIED_NONE:
      return "UNVERIFIED_NONE";
    case atm::UNVERIFIED_SEARCHING:
      return "UNVERIFIED_SEARCHING";
    case atm::UNVERIFIED_TOO_LATE:
      return "UNVERIFIED_TOO_LATE";
    case atm::UNVERIFIED_NO_SEPARATION:
      return "UNVERIFIED_NO_SEPARATION";
    case atm::UNVERIFIED_INSTRUCTED:
      return "UNVERIFIED_INSTRUCTED";
    case atm::UNVERIFIED_NO_INTENT:
      return "UNVERIFIED_NO_INTENT";
  }
  return "UNKNOWN";
}
const char* name(atm::HealthState v) {
  switch (v) {
    case atm::HEALTH_STARTING:
      return "HEALTH_STARTING";
    case atm::HEALTH_RUNNING:
      return "HEALTH_RUNNING";
    case atm::HEALTH_DEGRADED:
      return "HEALTH_DEGRADED";
  }
  return "UNKNOWN";
}

}  // namespace

json to_json(const atm::Track& s) {
  return {{"track_id", str(s.track_id())},
          {"callsign", str(s.callsign())},
          {"icao24", s.icao24()},
          {"aircraft_type", str(s.aircraft_type())},
          {"time_ns", s.time_ns()},
          {"lat_deg", s.lat_deg()},
          {"lon_deg", s.lon_deg()},
          {"alt_m", s.alt_m()},
          {"alt_quantum_m", s.alt_quantum_m()},
          {"gs_mps", s.gs_mps()},
          {"track_deg", s.track_deg()},
          {"vs_mps", s.vs_mps()},
          {"source", name(s.source())}};
}

json to_json(const atm::FlightPlan& s) {
  json route = json::array();
  for (const atm::Waypoint& w : s.route()) {
    route.push_back({{"name", str(w.name())}, {"lat_deg", w.lat_deg()}, {"lon_deg", w.lon_deg()}});
  }
  return {{"callsign", str(s.callsign())},      {"aircraft_type", str(s.aircraft_type())},
          {"route", std::move(route)},          {"active_waypoint", s.active_waypoint()},
          {"cleared_alt_m", s.cleared_alt_m()}, {"cleared_cas_mps", s.cleared_cas_mps()},
          {"offset_m", s.offset_m()},           {"time_ns", s.time_ns()}};
}

json to_json(const atm::Conflict& s) {
  return {{"conflict_id", str(s.conflict_id())},
          {"track_a", str(s.track_a())},
          {"track_b", str(s.track_b())},
          {"callsign_a", str(s.callsign_a())},
          {"callsign_b", str(s.callsign_b())},
          {"detected_time_ns", s.detected_time_ns()},
          {"los_time_ns", s.los_time_ns()},
          {"los_end_time_ns", s.los_end_time_ns()},
          {"cpa_time_ns", s.cpa_time_ns()},
          {"cpa_h_m", s.cpa_h_m()},
          {"cpa_v_m", s.cpa_v_m()},
          {"los_lat_deg", s.los_lat_deg()},
          {"los_lon_deg", s.los_lon_deg()},
          {"los_alt_m", s.los_alt_m()},
          {"category", name(s.category())},
          {"method", name(s.method())},
          {"state", name(s.state())}};
}

json to_json(const atm::Resolution& s) {
  return {{"track_id", str(s.track_id())},
          {"callsign", str(s.callsign())},
          {"kind", name(s.kind())},
          {"change", s.change()},
          {"target", s.target()},
          {"waypoint", str(s.waypoint())},
          {"waypoint_index", s.waypoint_index()},
          {"q_value", s.q_value()},
          {"verified", s.verified()},
          {"min_h_sep_m", s.min_h_sep_m()},
          {"min_v_sep_m", s.min_v_sep_m()},
          {"text", str(s.text())}};
}

json to_json(const atm::Advisory& s) {
  json ranked = json::array();
  for (const atm::Resolution& r : s.ranked()) {
    ranked.push_back(to_json(r));
  }
  return {{"conflict_id", str(s.conflict_id())},
          {"track_a", str(s.track_a())},
          {"track_b", str(s.track_b())},
          {"time_ns", s.time_ns()},
          {"los_time_ns", s.los_time_ns()},
          {"category", name(s.category())},
          {"state", name(s.state())},
          {"basis", name(s.basis())},
          {"unverified", name(s.unverified())},
          {"trigger_track_id", str(s.trigger_track_id())},
          {"trigger_time_ns", s.trigger_time_ns()},
          {"ranked", std::move(ranked)},
          {"model_id", str(s.model_id())},
          {"compute_us", s.compute_us()}};
}

json to_json(const atm::Clearance& s) {
  return {{"callsign", str(s.callsign())},
          {"track_id", str(s.track_id())},
          {"kind", name(s.kind())},
          {"change", s.change()},
          {"target", s.target()},
          {"waypoint", str(s.waypoint())},
          {"waypoint_index", s.waypoint_index()},
          {"issued_time_ns", s.issued_time_ns()},
          {"conflict_id", str(s.conflict_id())},
          {"issued_by", str(s.issued_by())}};
}

json to_json(const atm::ServiceHealth& s) {
  json reasons = json::array();
  for (const atm::ReasonCount& r : s.rejected_by_reason()) {
    reasons.push_back({{"reason", str(r.reason())}, {"count", r.count()}});
  }
  return {{"instance", str(s.instance())},
          {"time_ns", s.time_ns()},
          {"data_time_ns", s.data_time_ns()},
          {"processed_through_ns", s.processed_through_ns()},
          {"tracks", s.tracks()},
          {"conflicts", s.conflicts()},
          {"conflicts_unverified", s.conflicts_unverified()},
          {"samples_received", s.samples_received()},
          {"samples_processed", s.samples_processed()},
          {"rejected_samples", s.rejected_samples()},
          {"rejected_by_reason", std::move(reasons)},
          {"advisories_published", s.advisories_published()},
          {"p50_compute_us", s.p50_compute_us()},
          {"p99_compute_us", s.p99_compute_us()},
          {"model_id", str(s.model_id())},
          {"state", name(s.state())},
          {"state_reason", str(s.state_reason())}};
}

}  // namespace atc::dds
