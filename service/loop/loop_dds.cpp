// atc-loop's reading of the topics: the ICD samples as its own summaries, and their record.
#include "loop_dds.hpp"

#include <fstream>
#include <stdexcept>

#include "atc/dds/participant.hpp"
#include "atc/dds/reader.hpp"
#include "atc/icd/json.hpp"

namespace atc::service::loop {

namespace {

constexpr std::size_t kHistoryDepth = 32;
constexpr std::size_t kMaxTracksPerTake = 16384;

std::ofstream open_record(const std::string& dir, const std::string& name) {
  if (dir.empty()) return {};
  std::ofstream out(dir + "/" + name, std::ios::app);
  if (!out) throw std::runtime_error("cannot write " + dir + "/" + name);
  return out;
}

}  // namespace

struct LoopDds::Impl {
  dds::Participant participant;
  dds::Reader<icd::Conflict> conflicts;
  dds::Reader<icd::Advisory> advisories;
  dds::Reader<icd::Clearance> clearances;
  dds::Reader<icd::Track> tracks;
  dds::Reader<icd::FlightPlan> plans;
  std::ofstream conflicts_out, advisories_out, clearances_out;

  Impl(int domain, const std::string& profile, const std::string& record_dir)
      : participant(dds::ParticipantOptions{domain, profile, {}}),
        conflicts(participant, kHistoryDepth),
        advisories(participant, kHistoryDepth),
        clearances(participant, kHistoryDepth),
        tracks(participant),
        plans(participant),
        conflicts_out(open_record(record_dir, "conflicts.jsonl")),
        advisories_out(open_record(record_dir, "advisories.jsonl")),
        clearances_out(open_record(record_dir, "clearances.jsonl")) {}

  template <class T>
  static void record(std::ofstream& out, const T& sample) {
    if (out.is_open()) out << icd::to_json(sample).dump() << '\n';
  }
};

LoopDds::LoopDds(int domain, const std::string& profile, const std::string& record_dir)
    : impl_(std::make_unique<Impl>(domain, profile, record_dir)) {}
LoopDds::~LoopDds() = default;

bool LoopDds::wait_for_writers(std::chrono::milliseconds timeout) const {
  return impl_->conflicts.wait_for_writers(1, timeout) &&
         impl_->advisories.wait_for_writers(1, timeout) &&
         impl_->clearances.wait_for_writers(1, timeout);
}

LoopHeard LoopDds::take(std::chrono::milliseconds timeout) {
  LoopHeard heard;
  for (const auto& r : impl_->advisories.take(timeout)) {
    if (!r.meta.valid_data && !r.known) continue;
    const icd::Advisory& a = r.data;
    if (r.meta.valid_data) Impl::record(impl_->advisories_out, a);
    AdvisorySeen s;
    s.heard.conflict_id = a.conflict_id;
    s.heard.resume = a.basis == icd::Basis::kResume;
    s.heard.ended = !r.meta.valid_data || a.state == icd::ConflictState::kEnded;
    if (!a.ranked.empty()) {
      const icd::Resolution& first = a.ranked.front();
      s.heard.first = FirstResolution{first.track_id, {first.kind, first.change}, first.verified};
    }
    s.time_ns = a.time_ns;
    s.los_time_ns = a.los_time_ns;
    heard.advisories.push_back(std::move(s));
  }
  for (const auto& r : impl_->conflicts.take(std::chrono::nanoseconds(0))) {
    if (!r.meta.valid_data && !r.known) continue;
    if (r.meta.valid_data) Impl::record(impl_->conflicts_out, r.data);
    heard.conflicts.push_back({r.data.conflict_id, r.data.detected_time_ns, r.data.los_time_ns,
                               !r.meta.valid_data || r.data.state == icd::ConflictState::kEnded});
  }
  for (const auto& r : impl_->clearances.take(std::chrono::nanoseconds(0))) {
    if (!r.meta.valid_data) continue;  // a clearance ended is not a clearance given
    Impl::record(impl_->clearances_out, r.data);
    heard.clearances.push_back({r.data.callsign,
                                r.data.track_id,
                                r.data.conflict_id,
                                {r.data.kind, r.data.change},
                                r.data.issued_time_ns});
  }
  for (const auto& r : impl_->tracks.take(std::chrono::nanoseconds(0), kMaxTracksPerTake)) {
    if (!r.meta.valid_data) continue;
    heard.tracks.push_back({r.data, r.meta.reception_time_ns});
  }
  for (const auto& r : impl_->plans.take(std::chrono::nanoseconds(0))) {
    if (!r.meta.valid_data) continue;
    heard.plans.push_back(r.data);
  }
  return heard;
}

}  // namespace atc::service::loop
