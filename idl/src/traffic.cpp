// The traffic side of the DDS contract.
#include "atc/dds/traffic.hpp"

#include <atomic>

#include "atc/common/log.hpp"
#include "atc/dds/participant.hpp"
#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"

namespace atc::dds {

struct TrafficDds::Impl {
  Participant participant;
  Writer<icd::Track> tracks;
  Writer<icd::FlightPlan> plans;
  Reader<icd::Clearance> clearances;
  std::atomic<std::uint64_t> refused{0};

  Impl(int domain, const std::string& profile)
      : participant(ParticipantOptions{domain, profile, {}}),
        tracks(participant),
        plans(participant),
        clearances(participant) {}

  bool report(const WriteResult& r, const char* what) {
    if (r.ok()) return true;
    ++refused;
    common::log_warn("{} not written: {}", what, r.message);
    return false;
  }
};

TrafficDds::TrafficDds(int domain, const std::string& profile)
    : impl_(std::make_unique<Impl>(domain, profile)) {}
TrafficDds::~TrafficDds() = default;

bool TrafficDds::publish(const icd::Track& track) {
  return impl_->report(impl_->tracks.write(track), "track");
}

bool TrafficDds::publish(const icd::FlightPlan& plan) {
  return impl_->report(impl_->plans.write(plan), "flight plan");
}

bool TrafficDds::wait_for_readers(std::chrono::milliseconds timeout, std::size_t count) const {
  return impl_->tracks.wait_for_readers(count, timeout) &&
         impl_->plans.wait_for_readers(count, timeout);
}

void TrafficDds::end_track(const icd::Track& last) {
  impl_->report(impl_->tracks.dispose_instance(last), "track end");
}

void TrafficDds::end_plan(const icd::FlightPlan& last) {
  impl_->report(impl_->plans.dispose_instance(last), "flight plan end");
}

std::vector<icd::Clearance> TrafficDds::take_clearances() {
  std::vector<icd::Clearance> out;
  for (auto& r : impl_->clearances.take(std::chrono::nanoseconds(0)))
    if (r.meta.valid_data) out.push_back(std::move(r.data));
  return out;
}

const Participant& TrafficDds::participant() const { return impl_->participant; }

std::uint64_t TrafficDds::refused() const { return impl_->refused; }

}  // namespace atc::dds
