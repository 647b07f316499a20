// The traffic side's one conversion file between the model's structs and the generated DDS types.
#include "traffic_dds.hpp"

#include <atomic>
#include <chrono>
#include <optional>
#include <utility>

#include "atc/common/log.hpp"
#include "atc/dds/participant.hpp"
#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "atm.h"

namespace atc::simulator::edge {

struct TrafficDds::Impl {
  dds::Participant participant;
  dds::Writer<atm::Track> tracks;
  dds::Writer<atm::FlightPlan> plans;
  dds::Reader<atm::Clearance> clearances;
  std::optional<dds::Reader<atm::ServiceHealth>> health;  ///< created when pacing asks for it
  std::atomic<std::uint64_t> refused{0};

  Impl(int domain, const std::string& profile)
      : participant(dds::ParticipantOptions{domain, profile, {}}),
        tracks(participant),
        plans(participant),
        clearances(participant) {}

  bool report(const dds::WriteResult& r, const char* what) {
    if (r.ok()) return true;
    ++refused;
    common::log_warn("{} not written: {}", what, r.message);
    return false;
  }

  static atm::Track to_idl(const TrackReport& t, dds::BoundCheck& check) {
    atm::Track s;
    check.set(s.track_id(), t.track_id, "Track.track_id");
    check.set(s.callsign(), t.callsign, "Track.callsign");
    check.set(s.aircraft_type(), t.type, "Track.aircraft_type");
    s.icao24(0);
    s.time_ns(t.time_ns);
    s.lat_deg(t.position.lat_deg);
    s.lon_deg(t.position.lon_deg);
    s.alt_m(t.alt_m);
    s.alt_quantum_m(t.alt_quantum_m);
    s.gs_mps(t.gs_mps);
    s.track_deg(t.track_deg);
    s.vs_mps(t.vs_mps);
    s.source(atm::SOURCE_SIMULATED);
    return s;
  }

  static atm::FlightPlan to_idl(const PlanReport& p, dds::BoundCheck& check) {
    atm::FlightPlan s;
    check.set(s.callsign(), p.callsign, "FlightPlan.callsign");
    check.set(s.aircraft_type(), p.type, "FlightPlan.aircraft_type");
    if (check.check_size(p.route.size(), 128, "FlightPlan.route")) {
      for (std::size_t i = 0; i < p.route.size(); ++i) {
        atm::Waypoint w;
        check.set(w.name(), p.route[i].name, "FlightPlan.route[" + std::to_string(i) + "].name");
        w.lat_deg(p.route[i].position.lat_deg);
        w.lon_deg(p.route[i].position.lon_deg);
        s.route().push_back(w);
      }
    }
    s.active_waypoint(static_cast<std::uint16_t>(p.active_waypoint));
    s.cleared_alt_m(p.cleared_alt_m);
    s.cleared_cas_mps(p.cleared_cas_mps);
    s.offset_m(p.offset_m);
    s.time_ns(p.time_ns);
    return s;
  }

  static CommandKind kind_of(atm::CommandKind k) {
    switch (k) {
      case atm::CMD_CLIMB:
        return CommandKind::kClimb;
      case atm::CMD_DESCEND:
        return CommandKind::kDescend;
      case atm::CMD_SPEED_UP:
        return CommandKind::kSpeedUp;
      case atm::CMD_SLOW_DOWN:
        return CommandKind::kSlowDown;
      case atm::CMD_DIRECT_TO:
        return CommandKind::kDirectTo;
      case atm::CMD_OFFSET_LEFT:
        return CommandKind::kOffsetLeft;
      case atm::CMD_OFFSET_RIGHT:
        return CommandKind::kOffsetRight;
      case atm::CMD_RESUME:
        return CommandKind::kResume;
      case atm::CMD_NONE:
        break;
    }
    return CommandKind::kNone;
  }
};

TrafficDds::TrafficDds(int domain, const std::string& profile)
    : impl_(std::make_unique<Impl>(domain, profile)) {}
TrafficDds::~TrafficDds() = default;

bool TrafficDds::publish(const TrackReport& track) {
  dds::BoundCheck check;
  const atm::Track s = Impl::to_idl(track, check);
  return impl_->report(impl_->tracks.write(s, check), "track");
}

bool TrafficDds::wait_for_readers(std::chrono::milliseconds timeout, std::size_t count) const {
  return impl_->tracks.wait_for_readers(count, timeout) &&
         impl_->plans.wait_for_readers(count, timeout);
}

bool TrafficDds::publish(const PlanReport& plan) {
  dds::BoundCheck check;
  const atm::FlightPlan s = Impl::to_idl(plan, check);
  return impl_->report(impl_->plans.write(s, check), "flight plan");
}

void TrafficDds::end_track(const TrackReport& last) {
  dds::BoundCheck check;
  const atm::Track s = Impl::to_idl(last, check);
  impl_->report(impl_->tracks.dispose_instance(s, check), "track end");
}

void TrafficDds::end_plan(const PlanReport& last) {
  dds::BoundCheck check;
  const atm::FlightPlan s = Impl::to_idl(last, check);
  impl_->report(impl_->plans.dispose_instance(s, check), "flight plan end");
}

std::vector<ClearanceReport> TrafficDds::take_clearances() {
  std::vector<ClearanceReport> out;
  for (const auto& r : impl_->clearances.take(std::chrono::nanoseconds(0))) {
    ClearanceReport c;
    c.callsign = r.data.callsign().to_string();
    c.track_id = r.data.track_id().to_string();
    c.command = {Impl::kind_of(r.data.kind()), r.data.change()};
    c.waypoint = r.data.waypoint().to_string();
    c.issued_time_ns = r.data.issued_time_ns();
    c.conflict_id = r.data.conflict_id().to_string();
    c.issued_by = r.data.issued_by().to_string();
    c.disposed = !r.meta.valid_data;
    if (r.meta.valid_data || r.known) out.push_back(std::move(c));
  }
  return out;
}

std::vector<std::pair<std::string, std::int64_t>> TrafficDds::take_progress(
    std::chrono::nanoseconds timeout) {
  if (!impl_->health) impl_->health.emplace(impl_->participant);
  std::vector<std::pair<std::string, std::int64_t>> out;
  for (const auto& r : impl_->health->take(timeout))
    if (r.meta.valid_data)
      out.emplace_back(r.data.instance().to_string(), r.data.processed_through_ns());
  return out;
}

std::uint64_t TrafficDds::refused() const { return impl_->refused; }

}  // namespace atc::simulator::edge
