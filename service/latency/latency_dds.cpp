// atc-latency's one conversion file between the generated DDS types and its own structs.
#include "latency_dds.hpp"

#include <algorithm>

#include "atc/dds/participant.hpp"
#include "atc/dds/reader.hpp"
#include "atm.h"

namespace atc::service::latency {

namespace {

std::string health_state_name(atm::HealthState s) {
  switch (s) {
    case atm::HEALTH_RUNNING:
      return "running";
    case atm::HEALTH_DEGRADED:
      return "degraded";
    case atm::HEALTH_STARTING:
      break;
  }
  return "starting";
}

}  // namespace

struct LatencyDds::Impl {
  dds::Participant participant;
  dds::Reader<atm::Advisory> advisories;
  dds::Reader<atm::ServiceHealth> health;

  Impl(int domain, const std::string& profile)
      : participant(dds::ParticipantOptions{domain, profile, {}}),
        advisories(participant),
        health(participant) {}
};

LatencyDds::LatencyDds(int domain, const std::string& profile)
    : impl_(std::make_unique<Impl>(domain, profile)) {}
LatencyDds::~LatencyDds() = default;

std::vector<AdvisoryHeard> LatencyDds::take_advisories(std::chrono::milliseconds timeout) {
  std::vector<AdvisoryHeard> out;
  const auto taken = impl_->advisories.take(timeout);
  const std::int64_t now = monotonic_ns();
  for (const auto& r : taken) {
    if (!r.meta.valid_data) continue;  // a dispose or a writer gone: no advice
    const atm::Advisory& a = r.data;
    AdvisoryHeard h;
    h.conflict_id = a.conflict_id().to_string();
    h.trigger_track_id = a.trigger_track_id().to_string();
    h.trigger_time_ns = a.trigger_time_ns();
    h.received_ns = now;
    h.compute_us = a.compute_us();
    h.ended = a.state() == atm::CONFLICT_ENDED;
    h.first_verified = !a.ranked().empty() && a.ranked().front().verified();
    h.any_verified = std::any_of(a.ranked().begin(), a.ranked().end(),
                                 [](const atm::Resolution& x) { return x.verified(); });
    out.push_back(std::move(h));
  }
  return out;
}

std::optional<HealthHeard> LatencyDds::take_health() {
  std::optional<HealthHeard> newest;
  for (const auto& r : impl_->health.take(std::chrono::nanoseconds(0))) {
    if (!r.meta.valid_data) continue;
    const atm::ServiceHealth& s = r.data;
    if (newest && newest->time_ns > s.time_ns()) continue;
    newest =
        HealthHeard{s.time_ns(),        s.samples_received(),         s.p50_compute_us(),
                    s.p99_compute_us(), health_state_name(s.state()), s.state_reason().to_string()};
  }
  return newest;
}

bool LatencyDds::wait_for_service(std::chrono::milliseconds timeout) const {
  return impl_->advisories.wait_for_writers(1, timeout) &&
         impl_->health.wait_for_writers(1, timeout);
}

}  // namespace atc::service::latency
