// atc-advisor's one conversion file between the engine's structs and the generated DDS types.
#include "advisor_dds.hpp"

#include <chrono>
#include <cmath>
#include <optional>

#include "atc/common/log.hpp"
#include "atc/dds/bound_check.hpp"
#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "atm.h"
#include "command_kind_idl.hpp"
#include "track_plan_idl.hpp"

namespace atc::service::advisor {

namespace {

std::int64_t data_ns(std::int64_t epoch_ns, double t_s) {
  return epoch_ns + std::llround(t_s * 1e9);
}

atm::Category idl_category(simulator::Category c) {
  switch (c) {
    case simulator::Category::kSame:
      return atm::CATEGORY_SAME;
    case simulator::Category::kReciprocal:
      return atm::CATEGORY_RECIPROCAL;
    case simulator::Category::kCrossing:
      break;
  }
  return atm::CATEGORY_CROSSING;
}

atm::ConflictState idl_state(ConflictState s) {
  switch (s) {
    case ConflictState::kResolving:
      return atm::CONFLICT_RESOLVING;
    case ConflictState::kEnded:
      return atm::CONFLICT_ENDED;
    case ConflictState::kPredicted:
      break;
  }
  return atm::CONFLICT_PREDICTED;
}

atm::Basis idl_basis(Basis b) {
  switch (b) {
    case Basis::kSearch:
      return atm::BASIS_SEARCH;
    case Basis::kUrgent:
      return atm::BASIS_URGENT;
    case Basis::kCluster:
      return atm::BASIS_CLUSTER;
    case Basis::kPending:
      return atm::BASIS_PENDING;
    case Basis::kResume:
      return atm::BASIS_RESUME;
    case Basis::kDqn:
      break;
  }
  return atm::BASIS_DQN;
}

atm::Unverified idl_unverified(Unverified u) {
  switch (u) {
    case Unverified::kSearching:
      return atm::UNVERIFIED_SEARCHING;
    case Unverified::kTooLate:
      return atm::UNVERIFIED_TOO_LATE;
    case Unverified::kNoSeparation:
      return atm::UNVERIFIED_NO_SEPARATION;
    case Unverified::kInstructed:
      return atm::UNVERIFIED_INSTRUCTED;
    case Unverified::kNoIntent:
      return atm::UNVERIFIED_NO_INTENT;
    case Unverified::kNone:
      break;
  }
  return atm::UNVERIFIED_NONE;
}

atm::HealthState idl_health(HealthState s) {
  switch (s) {
    case HealthState::kRunning:
      return atm::HEALTH_RUNNING;
    case HealthState::kDegraded:
      return atm::HEALTH_DEGRADED;
    case HealthState::kStarting:
      break;
  }
  return atm::HEALTH_STARTING;
}

// Logs what a reader refused as too long (ICD: counted and logged), at most once a minute.
class RefusalLog {
 public:
  explicit RefusalLog(const char* what) : what_(what) {}

  void update(std::uint64_t refused, std::chrono::steady_clock::time_point now) {
    if (refused == logged_ || (logged_at_ && now - *logged_at_ < std::chrono::minutes(1))) return;
    common::log_warn("{} {} rejected (too_long)", refused - logged_, what_);
    logged_ = refused;
    logged_at_ = now;
  }

 private:
  const char* what_;
  std::uint64_t logged_ = 0;
  std::optional<std::chrono::steady_clock::time_point> logged_at_;
};

}  // namespace

struct AdvisorDds::Impl {
  dds::Participant participant;
  dds::Reader<atm::Track> tracks;
  dds::Reader<atm::FlightPlan> plans;
  dds::Reader<atm::Clearance> clearances;
  dds::Writer<atm::Conflict> conflicts;
  dds::Writer<atm::Advisory> advisories;
  dds::Writer<atm::ServiceHealth> health;
  std::uint64_t tracks_too_long = 0;  ///< the track reader's count at the last take
  RefusalLog plans_log{"flight plans"};
  RefusalLog clearances_log{"clearances"};

  explicit Impl(const dds::ParticipantOptions& options)
      : participant(options),
        tracks(participant),
        plans(participant),
        clearances(participant),
        conflicts(participant),
        advisories(participant),
        health(participant) {}

  static bool report(const dds::WriteResult& r, const char* what) {
    if (r.ok()) return true;
    common::log_warn("{} not written: {}", what, r.message);
    return false;
  }
};

AdvisorDds::AdvisorDds(const dds::ParticipantOptions& options)
    : impl_(std::make_unique<Impl>(options)) {}
AdvisorDds::~AdvisorDds() = default;

void AdvisorDds::wake() { impl_->tracks.wake(); }

InputLinks AdvisorDds::links() const {
  return {impl_->tracks.matched_writers(), impl_->plans.matched_writers(),
          impl_->clearances.matched_writers()};
}

InputBatch AdvisorDds::take(std::chrono::milliseconds timeout) {
  InputBatch in;
  for (const auto& r : impl_->plans.take(std::chrono::nanoseconds(0))) {
    if (r.meta.valid_data) {
      in.plans.push_back(edge::plan_of(r.data));
    } else if (r.known) {
      in.plans_ended.push_back(r.data.callsign().to_string());
    }
  }
  for (const auto& r : impl_->clearances.take(std::chrono::nanoseconds(0))) {
    const std::string callsign = r.data.callsign().to_string();
    if (!r.meta.valid_data) {
      if (r.known) in.clearances_ended.push_back(callsign);
      continue;
    }
    ClearanceInForce c;
    c.callsign = callsign;
    c.track_id = r.data.track_id().to_string();
    c.kind = edge::kind_of(r.data.kind());
    c.change = r.data.change();
    c.conflict_id = r.data.conflict_id().to_string();
    c.target = r.data.target();
    c.waypoint = r.data.waypoint().to_string();
    in.clearances.emplace_back(std::move(c), r.data.issued_time_ns());
  }
  for (const auto& r : impl_->tracks.take(timeout)) {
    if (r.meta.valid_data) {
      in.tracks.push_back(edge::sample_of(r.data, r.meta.reception_time_ns));
    } else if (r.known) {
      in.tracks_ended.emplace_back(in.tracks.size(), r.data.track_id().to_string());
    }
  }
  const std::uint64_t too_long = impl_->tracks.refused_too_long();
  in.tracks_too_long = too_long - impl_->tracks_too_long;
  impl_->tracks_too_long = too_long;
  const auto now = std::chrono::steady_clock::now();
  impl_->plans_log.update(impl_->plans.refused_too_long(), now);
  impl_->clearances_log.update(impl_->clearances.refused_too_long(), now);
  return in;
}

bool AdvisorDds::publish(const ConflictUpdate& u, std::int64_t epoch_ns) {
  const DetectedConflict& d = u.conflict.detected;
  atm::Conflict c;
  dds::BoundCheck check;
  check.set(c.conflict_id(), d.id, "Conflict.conflict_id");
  check.set(c.track_a(), d.a, "Conflict.track_a");
  check.set(c.track_b(), d.b, "Conflict.track_b");
  check.set(c.callsign_a(), u.callsign_a, "Conflict.callsign_a");
  check.set(c.callsign_b(), u.callsign_b, "Conflict.callsign_b");
  c.detected_time_ns(data_ns(epoch_ns, d.detected_t_s));
  c.los_time_ns(data_ns(epoch_ns, d.loss.los_t_s));
  c.los_end_time_ns(data_ns(epoch_ns, d.loss.los_end_t_s));
  c.cpa_time_ns(data_ns(epoch_ns, d.loss.cpa_t_s));
  c.cpa_h_m(d.loss.cpa_h_m);
  c.cpa_v_m(d.loss.cpa_v_m);
  c.los_lat_deg(d.loss.los_position.lat_deg);
  c.los_lon_deg(d.loss.los_position.lon_deg);
  c.los_alt_m(d.loss.los_alt_m);
  c.category(idl_category(d.loss.category));
  c.method(d.method == DetectionMethod::kState ? atm::METHOD_STATE : atm::METHOD_INTENT);
  c.state(u.ended ? atm::CONFLICT_ENDED : idl_state(u.conflict.state));
  return Impl::report(
      u.ended ? impl_->conflicts.end_instance(c, check) : impl_->conflicts.write(c, check),
      "conflict");
}

bool AdvisorDds::publish(const AdvisoryUpdate& u, std::int64_t epoch_ns,
                         const std::string& model_id, std::uint32_t compute_us) {
  atm::Advisory a;
  dds::BoundCheck check;
  check.set(a.conflict_id(), u.conflict_id, "Advisory.conflict_id");
  check.set(a.track_a(), u.track_a, "Advisory.track_a");
  check.set(a.track_b(), u.track_b, "Advisory.track_b");
  a.time_ns(data_ns(epoch_ns, u.t_s));
  a.los_time_ns(data_ns(epoch_ns, u.los_t_s));
  a.category(idl_category(u.category));
  a.state(u.ended ? atm::CONFLICT_ENDED : idl_state(u.state));
  a.basis(idl_basis(u.basis));
  a.unverified(idl_unverified(u.unverified));
  check.set(a.trigger_track_id(), u.trigger_track_id, "Advisory.trigger_track_id");
  a.trigger_time_ns(u.trigger_time_ns);
  if (check.check_size(u.ranked.size(), 8, "Advisory.ranked")) {
    for (const PublishedResolution& p : u.ranked) {
      const Resolution& r = p.resolution;
      atm::Resolution x;
      check.set(x.track_id(), p.track_id, "Resolution.track_id");
      check.set(x.callsign(), p.callsign, "Resolution.callsign");
      x.kind(edge::idl_kind(r.command.kind));
      x.change(r.command.change);
      x.target(r.target);
      check.set(x.waypoint(), r.waypoint, "Resolution.waypoint");
      x.waypoint_index(static_cast<std::uint16_t>(r.waypoint_index));
      x.q_value(std::isfinite(r.q_value) ? r.q_value : 0.0F);
      x.verified(r.verified);
      // Undefined (never vertically, or never horizontally, close): -1.
      x.min_h_sep_m(r.min_h_m.value_or(-1.0));
      x.min_v_sep_m(r.min_v_m.value_or(-1.0));
      check.set(x.text(), r.text, "Resolution.text");
      a.ranked().push_back(x);
    }
  }
  check.set(a.model_id(), model_id, "Advisory.model_id");
  a.compute_us(compute_us);
  return Impl::report(
      u.ended ? impl_->advisories.end_instance(a, check) : impl_->advisories.write(a, check),
      "advisory");
}

bool AdvisorDds::publish(const HealthReport& h) {
  atm::ServiceHealth s;
  dds::BoundCheck check;
  check.set(s.instance(), h.instance, "ServiceHealth.instance");
  s.time_ns(h.time_ns);
  s.data_time_ns(h.data_time_ns);
  s.processed_through_ns(h.processed_through_ns);
  s.tracks(h.tracks);
  s.conflicts(h.conflicts);
  s.conflicts_unverified(h.conflicts_unverified);
  s.samples_received(h.samples_received);
  s.samples_processed(h.samples_processed);
  s.rejected_samples(h.rejected_samples);
  for (const RejectReason reason : kAllRejectReasons) {
    const std::uint64_t n = h.rejected_by_reason.at(static_cast<std::size_t>(reason));
    if (n == 0) continue;
    atm::ReasonCount rc;
    check.set(rc.reason(), std::string(to_string(reason)), "ReasonCount.reason");
    rc.count(n);
    s.rejected_by_reason().push_back(rc);
  }
  s.advisories_published(h.advisories_published);
  s.p50_compute_us(h.p50_compute_us);
  s.p99_compute_us(h.p99_compute_us);
  check.set(s.model_id(), h.model_id, "ServiceHealth.model_id");
  s.state(idl_health(h.state));
  check.set(s.state_reason(), h.state_reason, "ServiceHealth.state_reason");
  return Impl::report(impl_->health.write(s, check), "health");
}

}  // namespace atc::service::advisor
