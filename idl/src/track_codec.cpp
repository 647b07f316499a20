// atm/tracks: icd::Track to and from the generated atm::Track.
#include <utility>

#include "codecs.hpp"

namespace atc::dds::detail {
namespace {

static_assert(bound_of<decltype(std::declval<atm::Track&>().track_id())>() == icd::kTrackIdChars);
static_assert(bound_of<decltype(std::declval<atm::Track&>().callsign())>() == icd::kCallsignChars);
static_assert(bound_of<decltype(std::declval<atm::Track&>().aircraft_type())>() ==
              icd::kAircraftTypeChars);
static_assert(static_cast<int>(atm::SOURCE_FUSED) == static_cast<int>(icd::TrackSource::kFused));

}  // namespace

atm::Track to_idl(const icd::Track& s, BoundCheck& check) {
  atm::Track t;
  check.set(t.track_id(), s.track_id, "Track.track_id");
  check.set(t.callsign(), s.callsign, "Track.callsign");
  t.icao24(s.icao24);
  check.set(t.aircraft_type(), s.aircraft_type, "Track.aircraft_type");
  t.time_ns(s.time_ns);
  t.lat_deg(s.lat_deg);
  t.lon_deg(s.lon_deg);
  t.alt_m(s.alt_m);
  t.alt_quantum_m(s.alt_quantum_m);
  t.gs_mps(s.gs_mps);
  t.track_deg(s.track_deg);
  t.vs_mps(s.vs_mps);
  t.source(static_cast<atm::TrackSource>(s.source));
  return t;
}

icd::Track from_idl(const atm::Track& t) {
  icd::Track s;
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
  s.source = same_enumerator<icd::TrackSource, icd::TrackSource::kFused>(t.source());
  return s;
}

WriteResult send(WriterCore& core, WriteOp op, const icd::Track& sample) {
  return send_converted(core, op, sample);
}

bool take_next(ReaderCore& core, icd::Track& sample, SampleMeta& meta) {
  return take_converted<atm::Track>(core, sample, meta);
}

}  // namespace atc::dds::detail
