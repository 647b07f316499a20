// atm/conflicts: icd::Conflict to and from the generated atm::Conflict.
#include "codecs.hpp"

namespace atc::dds::detail {
namespace {

static_assert(bound_of<decltype(std::declval<atm::Conflict&>().conflict_id())>() ==
              icd::kConflictIdChars);
static_assert(bound_of<decltype(std::declval<atm::Conflict&>().track_a())>() == icd::kTrackIdChars);
static_assert(bound_of<decltype(std::declval<atm::Conflict&>().callsign_a())>() ==
              icd::kCallsignChars);
static_assert(static_cast<int>(atm::CATEGORY_CROSSING) ==
              static_cast<int>(icd::Category::kCrossing));
static_assert(static_cast<int>(atm::METHOD_STATE) == static_cast<int>(icd::Method::kState));
static_assert(static_cast<int>(atm::CONFLICT_ENDED) ==
              static_cast<int>(icd::ConflictState::kEnded));

}  // namespace

atm::Conflict to_idl(const icd::Conflict& s, BoundCheck& check) {
  atm::Conflict c;
  check.set(c.conflict_id(), s.conflict_id, "Conflict.conflict_id");
  check.set(c.track_a(), s.track_a, "Conflict.track_a");
  check.set(c.track_b(), s.track_b, "Conflict.track_b");
  check.set(c.callsign_a(), s.callsign_a, "Conflict.callsign_a");
  check.set(c.callsign_b(), s.callsign_b, "Conflict.callsign_b");
  c.detected_time_ns(s.detected_time_ns);
  c.los_time_ns(s.los_time_ns);
  c.los_end_time_ns(s.los_end_time_ns);
  c.cpa_time_ns(s.cpa_time_ns);
  c.cpa_h_m(s.cpa_h_m);
  c.cpa_v_m(s.cpa_v_m);
  c.los_lat_deg(s.los_lat_deg);
  c.los_lon_deg(s.los_lon_deg);
  c.los_alt_m(s.los_alt_m);
  c.category(static_cast<atm::Category>(s.category));
  c.method(static_cast<atm::Method>(s.method));
  c.state(static_cast<atm::ConflictState>(s.state));
  return c;
}

icd::Conflict from_idl(const atm::Conflict& c) {
  icd::Conflict s;
  s.conflict_id = c.conflict_id().to_string();
  s.track_a = c.track_a().to_string();
  s.track_b = c.track_b().to_string();
  s.callsign_a = c.callsign_a().to_string();
  s.callsign_b = c.callsign_b().to_string();
  s.detected_time_ns = c.detected_time_ns();
  s.los_time_ns = c.los_time_ns();
  s.los_end_time_ns = c.los_end_time_ns();
  s.cpa_time_ns = c.cpa_time_ns();
  s.cpa_h_m = c.cpa_h_m();
  s.cpa_v_m = c.cpa_v_m();
  s.los_lat_deg = c.los_lat_deg();
  s.los_lon_deg = c.los_lon_deg();
  s.los_alt_m = c.los_alt_m();
  s.category = same_enumerator<icd::Category, icd::Category::kCrossing>(c.category());
  s.method = same_enumerator<icd::Method, icd::Method::kState>(c.method());
  s.state = same_enumerator<icd::ConflictState, icd::ConflictState::kEnded>(c.state());
  return s;
}

WriteResult send(WriterCore& core, WriteOp op, const icd::Conflict& sample) {
  return send_converted(core, op, sample);
}

bool take_next(ReaderCore& core, icd::Conflict& sample, SampleMeta& meta) {
  return take_converted<atm::Conflict>(core, sample, meta);
}

}  // namespace atc::dds::detail
