// atm/health: icd::ServiceHealth to and from the generated atm::ServiceHealth.
#include <string>

#include "codecs.hpp"

namespace atc::dds::detail {
namespace {

static_assert(bound_of<decltype(std::declval<atm::ServiceHealth&>().instance())>() ==
              icd::kInstanceChars);
static_assert(bound_of<decltype(std::declval<atm::ServiceHealth&>().model_id())>() ==
              icd::kModelIdChars);
static_assert(bound_of<decltype(std::declval<atm::ServiceHealth&>().state_reason())>() ==
              icd::kStateReasonChars);
static_assert(bound_of<decltype(std::declval<atm::ReasonCount&>().reason())>() ==
              icd::kReasonChars);
static_assert(static_cast<int>(atm::HEALTH_DEGRADED) ==
              static_cast<int>(icd::HealthState::kDegraded));

}  // namespace

atm::ServiceHealth to_idl(const icd::ServiceHealth& s, BoundCheck& check) {
  atm::ServiceHealth h;
  check.set(h.instance(), s.instance, "ServiceHealth.instance");
  h.time_ns(s.time_ns);
  h.data_time_ns(s.data_time_ns);
  h.processed_through_ns(s.processed_through_ns);
  h.tracks(s.tracks);
  h.conflicts(s.conflicts);
  h.conflicts_unverified(s.conflicts_unverified);
  h.samples_received(s.samples_received);
  h.samples_processed(s.samples_processed);
  h.rejected_samples(s.rejected_samples);
  if (check.check_size(s.rejected_by_reason.size(), icd::kReasonCounts,
                       "ServiceHealth.rejected_by_reason")) {
    for (std::size_t i = 0; i < s.rejected_by_reason.size(); ++i) {
      atm::ReasonCount r;
      check.set(r.reason(), s.rejected_by_reason[i].reason,
                "ServiceHealth.rejected_by_reason[" + std::to_string(i) + "].reason");
      r.count(s.rejected_by_reason[i].count);
      h.rejected_by_reason().push_back(r);
    }
  }
  h.advisories_published(s.advisories_published);
  h.p50_compute_us(s.p50_compute_us);
  h.p99_compute_us(s.p99_compute_us);
  check.set(h.model_id(), s.model_id, "ServiceHealth.model_id");
  h.state(static_cast<atm::HealthState>(s.state));
  check.set(h.state_reason(), s.state_reason, "ServiceHealth.state_reason");
  return h;
}

icd::ServiceHealth from_idl(const atm::ServiceHealth& h) {
  icd::ServiceHealth s;
  s.instance = h.instance().to_string();
  s.time_ns = h.time_ns();
  s.data_time_ns = h.data_time_ns();
  s.processed_through_ns = h.processed_through_ns();
  s.tracks = h.tracks();
  s.conflicts = h.conflicts();
  s.conflicts_unverified = h.conflicts_unverified();
  s.samples_received = h.samples_received();
  s.samples_processed = h.samples_processed();
  s.rejected_samples = h.rejected_samples();
  for (const atm::ReasonCount& r : h.rejected_by_reason())
    s.rejected_by_reason.push_back({r.reason().to_string(), r.count()});
  s.advisories_published = h.advisories_published();
  s.p50_compute_us = h.p50_compute_us();
  s.p99_compute_us = h.p99_compute_us();
  s.model_id = h.model_id().to_string();
  s.state = same_enumerator<icd::HealthState, icd::HealthState::kDegraded>(h.state());
  s.state_reason = h.state_reason().to_string();
  return s;
}

WriteResult send(WriterCore& core, WriteOp op, const icd::ServiceHealth& sample) {
  return send_converted(core, op, sample);
}

bool take_next(ReaderCore& core, icd::ServiceHealth& sample, SampleMeta& meta) {
  return take_converted<atm::ServiceHealth>(core, sample, meta);
}

}  // namespace atc::dds::detail
