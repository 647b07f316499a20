// atc-advisor's DDS edge: the engine's inputs and outputs as ICD samples.
#include "advisor_dds.hpp"

#include <chrono>
#include <optional>
#include <string>
#include <utility>

#include "atc/common/log.hpp"
#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"

namespace atc::service::advisor {

namespace {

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
  dds::Reader<icd::Track> tracks;
  dds::Reader<icd::FlightPlan> plans;
  dds::Reader<icd::Clearance> clearances;
  dds::Writer<icd::Conflict> conflicts;
  dds::Writer<icd::Advisory> advisories;
  dds::Writer<icd::ServiceHealth> health;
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
      in.plans.push_back(r.data);
    } else if (r.known) {
      in.plans_ended.push_back(r.data.callsign);
    }
  }
  for (auto& r : impl_->clearances.take(std::chrono::nanoseconds(0))) {
    if (!r.meta.valid_data) {
      if (r.known) in.clearances_ended.push_back(r.data.callsign);
      continue;
    }
    in.clearances.push_back(std::move(r.data));
  }
  for (const auto& r : impl_->tracks.take(timeout)) {
    if (r.meta.valid_data) {
      in.tracks.push_back({r.data, r.meta.reception_time_ns});
    } else if (r.known) {
      in.tracks_ended.emplace_back(in.tracks.size(), r.data.track_id);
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

bool AdvisorDds::publish(const icd::Conflict& conflict) {
  return Impl::report(conflict.state == icd::ConflictState::kEnded
                          ? impl_->conflicts.end_instance(conflict)
                          : impl_->conflicts.write(conflict),
                      "conflict");
}

bool AdvisorDds::publish(const icd::Advisory& advisory) {
  return Impl::report(advisory.state == icd::ConflictState::kEnded
                          ? impl_->advisories.end_instance(advisory)
                          : impl_->advisories.write(advisory),
                      "advisory");
}

bool AdvisorDds::publish(const icd::ServiceHealth& health) {
  return Impl::report(impl_->health.write(health), "health");
}

}  // namespace atc::service::advisor
