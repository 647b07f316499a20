// atc-latency's listening side: the advisories heard, and the newest health sample.
#include "latency_dds.hpp"

#include <algorithm>
#include <utility>

#include "atc/dds/participant.hpp"
#include "atc/dds/reader.hpp"

namespace atc::service::latency {

struct LatencyDds::Impl {
  dds::Participant participant;
  dds::Reader<icd::Advisory> advisories;
  dds::Reader<icd::ServiceHealth> health;

  Impl(int domain, const std::string& profile)
      : participant(dds::ParticipantOptions{domain, profile, {}}),
        advisories(participant),
        health(participant) {}
};

LatencyDds::LatencyDds(int domain, const std::string& profile)
    : impl_(std::make_unique<Impl>(domain, profile)) {}
LatencyDds::~LatencyDds() = default;

std::vector<ReceivedAdvisory> LatencyDds::take_advisories(std::chrono::milliseconds timeout) {
  std::vector<ReceivedAdvisory> out;
  const auto taken = impl_->advisories.take(timeout);
  const std::int64_t now = monotonic_ns();
  for (const auto& r : taken) {
    if (!r.meta.valid_data) continue;  // a dispose or a writer gone: no advice
    const icd::Advisory& a = r.data;
    ReceivedAdvisory h;
    h.conflict_id = a.conflict_id;
    h.trigger_track_id = a.trigger_track_id;
    h.trigger_time_ns = a.trigger_time_ns;
    h.received_ns = now;
    h.compute_us = a.compute_us;
    h.ended = a.state == icd::ConflictState::kEnded;
    h.first_verified = !a.ranked.empty() && a.ranked.front().verified;
    h.any_verified = std::any_of(a.ranked.begin(), a.ranked.end(),
                                 [](const icd::Resolution& x) { return x.verified; });
    out.push_back(std::move(h));
  }
  return out;
}

std::optional<icd::ServiceHealth> LatencyDds::take_health() {
  std::optional<icd::ServiceHealth> newest;
  for (auto& r : impl_->health.take(std::chrono::nanoseconds(0))) {
    if (!r.meta.valid_data) continue;
    if (newest && newest->time_ns > r.data.time_ns) continue;
    newest = std::move(r.data);
  }
  return newest;
}

bool LatencyDds::wait_for_service(std::chrono::milliseconds timeout) const {
  return impl_->advisories.wait_for_writers(1, timeout) &&
         impl_->health.wait_for_writers(1, timeout);
}

}  // namespace atc::service::latency
