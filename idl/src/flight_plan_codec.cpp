// atm/flight_plans: icd::FlightPlan to and from the generated atm::FlightPlan.
#include <string>
#include <utility>

#include "codecs.hpp"

namespace atc::dds::detail {
namespace {

static_assert(bound_of<decltype(std::declval<atm::FlightPlan&>().callsign())>() ==
              icd::kCallsignChars);
static_assert(bound_of<decltype(std::declval<atm::FlightPlan&>().aircraft_type())>() ==
              icd::kAircraftTypeChars);
static_assert(bound_of<decltype(std::declval<atm::Waypoint&>().name())>() == icd::kWaypointChars);

}  // namespace

atm::FlightPlan to_idl(const icd::FlightPlan& s, BoundCheck& check) {
  atm::FlightPlan p;
  check.set(p.callsign(), s.callsign, "FlightPlan.callsign");
  check.set(p.aircraft_type(), s.aircraft_type, "FlightPlan.aircraft_type");
  if (check.check_size(s.route.size(), icd::kRouteWaypoints, "FlightPlan.route")) {
    p.route().reserve(s.route.size());
    for (std::size_t i = 0; i < s.route.size(); ++i) {
      atm::Waypoint w;
      check.set(w.name(), s.route[i].name, "FlightPlan.route[" + std::to_string(i) + "].name");
      w.lat_deg(s.route[i].lat_deg);
      w.lon_deg(s.route[i].lon_deg);
      p.route().push_back(std::move(w));
    }
  }
  p.active_waypoint(s.active_waypoint);
  p.cleared_alt_m(s.cleared_alt_m);
  p.cleared_cas_mps(s.cleared_cas_mps);
  p.offset_m(s.offset_m);
  p.time_ns(s.time_ns);
  return p;
}

icd::FlightPlan from_idl(const atm::FlightPlan& p) {
  icd::FlightPlan s;
  s.callsign = p.callsign().to_string();
  s.aircraft_type = p.aircraft_type().to_string();
  s.route.reserve(p.route().size());
  for (const atm::Waypoint& w : p.route())
    s.route.push_back({w.name().to_string(), w.lat_deg(), w.lon_deg()});
  s.active_waypoint = p.active_waypoint();
  s.cleared_alt_m = p.cleared_alt_m();
  s.cleared_cas_mps = p.cleared_cas_mps();
  s.offset_m = p.offset_m();
  s.time_ns = p.time_ns();
  return s;
}

WriteResult send(WriterCore& core, WriteOp op, const icd::FlightPlan& sample) {
  return send_converted(core, op, sample);
}

bool take_next(ReaderCore& core, icd::FlightPlan& sample, SampleMeta& meta) {
  return take_converted<atm::FlightPlan>(core, sample, meta);
}

}  // namespace atc::dds::detail
