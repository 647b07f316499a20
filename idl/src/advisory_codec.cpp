// atm/advisories: icd::Advisory (with its ranked icd::Resolution) to and from the generated
// atm::Advisory.
#include <string>
#include <utility>

#include "codecs.hpp"

namespace atc::dds::detail {
namespace {

static_assert(bound_of<decltype(std::declval<atm::Advisory&>().conflict_id())>() ==
              icd::kConflictIdChars);
static_assert(bound_of<decltype(std::declval<atm::Advisory&>().trigger_track_id())>() ==
              icd::kTrackIdChars);
static_assert(bound_of<decltype(std::declval<atm::Advisory&>().model_id())>() ==
              icd::kModelIdChars);
static_assert(bound_of<decltype(std::declval<atm::Resolution&>().text())>() ==
              icd::kResolutionTextChars);
static_assert(bound_of<decltype(std::declval<atm::Resolution&>().waypoint())>() ==
              icd::kWaypointChars);
static_assert(static_cast<int>(atm::BASIS_RESUME) == static_cast<int>(icd::Basis::kResume));
static_assert(static_cast<int>(atm::UNVERIFIED_NO_INTENT) ==
              static_cast<int>(icd::Unverified::kNoIntent));

}  // namespace

atm::Resolution to_idl(const icd::Resolution& s, BoundCheck& check, std::size_t index) {
  const std::string where = "Advisory.ranked[" + std::to_string(index) + "].";
  atm::Resolution r;
  check.set(r.track_id(), s.track_id, where + "track_id");
  check.set(r.callsign(), s.callsign, where + "callsign");
  r.kind(static_cast<atm::CommandKind>(s.kind));
  r.change(s.change);
  r.target(s.target);
  check.set(r.waypoint(), s.waypoint, where + "waypoint");
  r.waypoint_index(s.waypoint_index);
  r.q_value(s.q_value);
  r.verified(s.verified);
  r.min_h_sep_m(s.min_h_sep_m);
  r.min_v_sep_m(s.min_v_sep_m);
  check.set(r.text(), s.text, where + "text");
  return r;
}

icd::Resolution from_idl(const atm::Resolution& r) {
  icd::Resolution s;
  s.track_id = r.track_id().to_string();
  s.callsign = r.callsign().to_string();
  s.kind = same_enumerator<icd::CommandKind, icd::CommandKind::kResume>(r.kind());
  s.change = r.change();
  s.target = r.target();
  s.waypoint = r.waypoint().to_string();
  s.waypoint_index = r.waypoint_index();
  s.q_value = r.q_value();
  s.verified = r.verified();
  s.min_h_sep_m = r.min_h_sep_m();
  s.min_v_sep_m = r.min_v_sep_m();
  s.text = r.text().to_string();
  return s;
}

atm::Advisory to_idl(const icd::Advisory& s, BoundCheck& check) {
  atm::Advisory a;
  check.set(a.conflict_id(), s.conflict_id, "Advisory.conflict_id");
  check.set(a.track_a(), s.track_a, "Advisory.track_a");
  check.set(a.track_b(), s.track_b, "Advisory.track_b");
  a.time_ns(s.time_ns);
  a.los_time_ns(s.los_time_ns);
  a.category(static_cast<atm::Category>(s.category));
  a.state(static_cast<atm::ConflictState>(s.state));
  a.basis(static_cast<atm::Basis>(s.basis));
  a.unverified(static_cast<atm::Unverified>(s.unverified));
  check.set(a.trigger_track_id(), s.trigger_track_id, "Advisory.trigger_track_id");
  a.trigger_time_ns(s.trigger_time_ns);
  if (check.check_size(s.ranked.size(), icd::kRankedResolutions, "Advisory.ranked")) {
    a.ranked().reserve(s.ranked.size());
    for (std::size_t i = 0; i < s.ranked.size(); ++i)
      a.ranked().push_back(to_idl(s.ranked[i], check, i));
  }
  check.set(a.model_id(), s.model_id, "Advisory.model_id");
  a.compute_us(s.compute_us);
  return a;
}

icd::Advisory from_idl(const atm::Advisory& a) {
  icd::Advisory s;
  s.conflict_id = a.conflict_id().to_string();
  s.track_a = a.track_a().to_string();
  s.track_b = a.track_b().to_string();
  s.time_ns = a.time_ns();
  s.los_time_ns = a.los_time_ns();
  s.category = same_enumerator<icd::Category, icd::Category::kCrossing>(a.category());
  s.state = same_enumerator<icd::ConflictState, icd::ConflictState::kEnded>(a.state());
  s.basis = same_enumerator<icd::Basis, icd::Basis::kResume>(a.basis());
  s.unverified = same_enumerator<icd::Unverified, icd::Unverified::kNoIntent>(a.unverified());
  s.trigger_track_id = a.trigger_track_id().to_string();
  s.trigger_time_ns = a.trigger_time_ns();
  s.ranked.reserve(a.ranked().size());
  for (const atm::Resolution& r : a.ranked()) s.ranked.push_back(from_idl(r));
  s.model_id = a.model_id().to_string();
  s.compute_us = a.compute_us();
  return s;
}

WriteResult send(WriterCore& core, WriteOp op, const icd::Advisory& sample) {
  return send_converted(core, op, sample);
}

bool take_next(ReaderCore& core, icd::Advisory& sample, SampleMeta& meta) {
  return take_converted<atm::Advisory>(core, sample, meta);
}

}  // namespace atc::dds::detail
