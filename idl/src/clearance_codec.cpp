// atm/clearances: icd::Clearance to and from the generated atm::Clearance.
#include "codecs.hpp"

namespace atc::dds::detail {
namespace {

static_assert(bound_of<decltype(std::declval<atm::Clearance&>().callsign())>() ==
              icd::kCallsignChars);
static_assert(bound_of<decltype(std::declval<atm::Clearance&>().track_id())>() ==
              icd::kTrackIdChars);
static_assert(bound_of<decltype(std::declval<atm::Clearance&>().waypoint())>() ==
              icd::kWaypointChars);
static_assert(bound_of<decltype(std::declval<atm::Clearance&>().conflict_id())>() ==
              icd::kConflictIdChars);
static_assert(bound_of<decltype(std::declval<atm::Clearance&>().issued_by())>() ==
              icd::kIssuedByChars);
static_assert(static_cast<int>(atm::CMD_RESUME) == static_cast<int>(icd::CommandKind::kResume));

}  // namespace

atm::Clearance to_idl(const icd::Clearance& s, BoundCheck& check) {
  atm::Clearance c;
  check.set(c.callsign(), s.callsign, "Clearance.callsign");
  check.set(c.track_id(), s.track_id, "Clearance.track_id");
  c.kind(static_cast<atm::CommandKind>(s.kind));
  c.change(s.change);
  c.target(s.target);
  check.set(c.waypoint(), s.waypoint, "Clearance.waypoint");
  c.waypoint_index(s.waypoint_index);
  c.issued_time_ns(s.issued_time_ns);
  check.set(c.conflict_id(), s.conflict_id, "Clearance.conflict_id");
  check.set(c.issued_by(), s.issued_by, "Clearance.issued_by");
  return c;
}

icd::Clearance from_idl(const atm::Clearance& c) {
  icd::Clearance s;
  s.callsign = c.callsign().to_string();
  s.track_id = c.track_id().to_string();
  s.kind = same_enumerator<icd::CommandKind, icd::CommandKind::kResume>(c.kind());
  s.change = c.change();
  s.target = c.target();
  s.waypoint = c.waypoint().to_string();
  s.waypoint_index = c.waypoint_index();
  s.issued_time_ns = c.issued_time_ns();
  s.conflict_id = c.conflict_id().to_string();
  s.issued_by = c.issued_by().to_string();
  return s;
}

WriteResult send(WriterCore& core, WriteOp op, const icd::Clearance& sample) {
  return send_converted(core, op, sample);
}

bool take_next(ReaderCore& core, icd::Clearance& sample, SampleMeta& meta) {
  return take_converted<atm::Clearance>(core, sample, meta);
}

}  // namespace atc::dds::detail
