// Sample values of every ICD type for the DDS tests (filled through BoundCheck like a program).
#pragma once

#include <string>

#include "atc/dds/bound_check.hpp"
#include "atm.h"

namespace atc::dds::test {

inline atm::Track make_track(const std::string& id, double lat_deg = 30.5) {
  BoundCheck check;
  atm::Track t;
  check.set(t.track_id(), id, "Track.track_id");
  check.set(t.callsign(), "CCA1234", "Track.callsign");
  check.set(t.aircraft_type(), "A320", "Track.aircraft_type");
  t.icao24(0x4CA7A8);
  t.time_ns(1'527'840'000'123'456'789);
  t.lat_deg(lat_deg);
  t.lon_deg(114.25);
  t.alt_m(8900.0);
  t.alt_quantum_m(7.62);
  t.gs_mps(230.5);
  t.track_deg(87.0);
  t.vs_mps(-2.5);
  t.source(atm::SOURCE_SIMULATED);
  return t;
}

inline atm::FlightPlan make_flight_plan(const std::string& callsign) {
  BoundCheck check;
  atm::FlightPlan p;
  check.set(p.callsign(), callsign, "FlightPlan.callsign");
  check.set(p.aircraft_type(), "B738", "FlightPlan.aircraft_type");
  for (int i = 0; i < 3; ++i) {
    atm::Waypoint w;
    check.set(w.name(), "P" + std::to_string(i), "FlightPlan.route.name");
    w.lat_deg(30.0 + i);
    w.lon_deg(113.0 + i);
    p.route().push_back(w);
  }
  p.active_waypoint(1);
  p.cleared_alt_m(9800.0);
  p.cleared_cas_mps(0.0);
  p.offset_m(-1852.0);
  p.time_ns(1'527'840'000'000'000'001);
  return p;
}

inline atm::Clearance make_clearance(const std::string& callsign) {
  BoundCheck check;
  atm::Clearance c;
  check.set(c.callsign(), callsign, "Clearance.callsign");
  check.set(c.track_id(), callsign, "Clearance.track_id");
  c.kind(atm::CMD_CLIMB);
  c.change(600.0);
  c.target(9500.0);
  c.waypoint_index(0);
  c.issued_time_ns(1'527'840'100'000'000'000);
  check.set(c.conflict_id(), "CCA1234~CES5678", "Clearance.conflict_id");
  check.set(c.issued_by(), "atc-controller", "Clearance.issued_by");
  return c;
}

inline atm::Conflict make_conflict(const std::string& id, atm::ConflictState state) {
  BoundCheck check;
  atm::Conflict c;
  check.set(c.conflict_id(), id, "Conflict.conflict_id");
  check.set(c.track_a(), "CCA1234", "Conflict.track_a");
  check.set(c.track_b(), "CES5678", "Conflict.track_b");
  check.set(c.callsign_a(), "CCA1234", "Conflict.callsign_a");
  check.set(c.callsign_b(), "CES5678", "Conflict.callsign_b");
  c.detected_time_ns(1'527'840'000'000'000'000);
  c.los_time_ns(1'527'840'300'000'000'000);
  c.los_end_time_ns(1'527'840'360'000'000'000);
  c.cpa_time_ns(1'527'840'330'000'000'000);
  c.cpa_h_m(2500.0);
  c.cpa_v_m(0.0);
  c.category(atm::CATEGORY_CROSSING);
  c.method(atm::METHOD_INTENT);
  c.state(state);
  return c;
}

inline atm::Advisory make_advisory(const std::string& id) {
  BoundCheck check;
  atm::Advisory a;
  check.set(a.conflict_id(), id, "Advisory.conflict_id");
  check.set(a.track_a(), "CCA1234", "Advisory.track_a");
  check.set(a.track_b(), "CES5678", "Advisory.track_b");
  a.time_ns(1'527'840'001'000'000'000);
  a.los_time_ns(1'527'840'300'000'000'000);
  a.category(atm::CATEGORY_CROSSING);
  a.state(atm::CONFLICT_PREDICTED);
  a.basis(atm::BASIS_DQN);
  a.unverified(atm::UNVERIFIED_NONE);
  atm::Resolution r;
  check.set(r.track_id(), "CCA1234", "Resolution.track_id");
  check.set(r.callsign(), "CCA1234", "Resolution.callsign");
  r.kind(atm::CMD_CLIMB);
  r.change(600.0);
  r.target(9500.0);
  r.q_value(1.25F);
  r.verified(true);
  check.set(r.text(), "CCA1234 climb to 9500 m", "Resolution.text");
  a.ranked().push_back(r);
  check.set(a.model_id(), "0123456789ab", "Advisory.model_id");
  a.compute_us(420);
  return a;
}

inline atm::ServiceHealth make_health(const std::string& instance) {
  BoundCheck check;
  atm::ServiceHealth h;
  check.set(h.instance(), instance, "ServiceHealth.instance");
  h.time_ns(1'700'000'000'000'000'000);
  h.data_time_ns(1'527'840'000'000'000'000);
  // Every field set, so that a reader that walks the fields in another order refuses it.
  h.processed_through_ns(1'527'839'999'500'000'000);
  h.tracks(30);
  h.conflicts(2);
  h.conflicts_unverified(1);
  h.samples_received(18'446'744'073'709'551'000ULL);
  h.samples_processed(18'446'744'073'709'550'000ULL);
  h.rejected_samples(3);
  atm::ReasonCount rc;
  check.set(rc.reason(), "too_long", "ReasonCount.reason");
  rc.count(3);
  h.rejected_by_reason().push_back(rc);
  h.state(atm::HEALTH_DEGRADED);
  check.set(h.state_reason(), "no model", "ServiceHealth.state_reason");
  return h;
}

}  // namespace atc::dds::test
