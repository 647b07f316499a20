// atc-controller's DDS edge (the ICD samples as the scheduler's views and orders), and its loop
// on the program's own thread.
#include "controller_dds.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "atc/common/log.hpp"
#include "atc/dds/bound_check.hpp"
#include "atc/dds/error.hpp"
#include "atc/dds/participant.hpp"
#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "atc/icd/limits.hpp"
#include "atc/service/clearance_scheduler.hpp"

namespace atc::service::controller {

namespace {

constexpr auto kTakeTimeout = std::chrono::milliseconds(100);
constexpr std::size_t kMaxTracksPerTake = 16384;
constexpr std::int64_t kNsPerSecond = 1'000'000'000;
/// ICD: a time more than this ahead of the wall clock is not data time.
constexpr std::int64_t kMaxWallAhead_ns = kNsPerSecond * 3600 * 24;
constexpr std::int64_t kLogInterval_ns = 60 * kNsPerSecond;

std::int64_t wall_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

/// What one pass over the readers brought.
struct Input {
  /// In arrival order; a disposed advisory (or one whose writer is gone) comes as state kEnded.
  std::vector<icd::Advisory> advisories;
  std::vector<std::pair<std::string, std::int64_t>> ended_plans;  ///< call sign, last time_ns
  std::optional<std::int64_t> newest_ns;  ///< the newest data time seen (bounded by the wall)
  /// The paced-with service's newest processed_through_ns, if a health sample of it came.
  std::optional<std::int64_t> service_through_ns;
};

/// The participant, the three readers and the clearance writer.
class ControllerDds {
 public:
  ControllerDds(int domain_id, const std::string& profile, std::string pace_with)
      : participant_(dds::ParticipantOptions{domain_id, profile, {}}),
        advisories_(participant_),
        plans_(participant_),
        tracks_(participant_),
        clearances_(participant_),
        pace_with_(std::move(pace_with)) {
    if (!pace_with_.empty()) {
      health_in_.emplace(participant_);
      health_out_.emplace(participant_);
    }
  }

  /// Everything waiting; blocks up to `timeout` for advisories when none is waiting (for the
  /// paced-with service's health when pacing: its progress is what the controller acts on).
  Input take(std::chrono::nanoseconds timeout) {
    Input in;
    if (health_in_) {
      for (const auto& r : health_in_->take(timeout))
        if (r.meta.valid_data && r.data.instance == pace_with_)
          in.service_through_ns =
              std::max(in.service_through_ns.value_or(0), r.data.processed_through_ns);
      timeout = std::chrono::nanoseconds(0);
    }
    for (auto& r : advisories_.take(timeout)) {
      if (r.meta.valid_data) {
        note_time(in, r.data.time_ns);
        in.advisories.push_back(std::move(r.data));
      } else if (r.known) {  // disposed, or its writer gone: the advisory is over
        r.data.state = icd::ConflictState::kEnded;
        in.advisories.push_back(std::move(r.data));
      }
    }
    note_refused();
    for (const auto& r : plans_.take(std::chrono::nanoseconds(0))) {
      if (r.meta.valid_data) {
        note_time(in, r.data.time_ns);
      } else if (r.known) {  // disposed, or its writer gone: the aircraft is no longer planned
        in.ended_plans.emplace_back(r.data.callsign, r.data.time_ns);
      }
    }
    for (const auto& r : tracks_.take(std::chrono::nanoseconds(0), kMaxTracksPerTake)) {
      if (r.meta.valid_data) note_time(in, r.data.time_ns);
    }
    return in;
  }

  bool publish(const ClearanceOrder& c) {
    return report(clearances_.write(c), "clearance", c.callsign);
  }

  /// The controller's own atm/health (pacing only): its clock, and the data time through which
  /// it has acted.
  void publish_progress(const std::string& instance, std::int64_t clock_ns,
                        std::int64_t through_ns) {
    icd::ServiceHealth h;
    h.instance = instance;
    h.time_ns = wall_now_ns();
    h.data_time_ns = clock_ns;
    h.processed_through_ns = through_ns;
    h.state = icd::HealthState::kRunning;
    report(health_out_->write(h), "health", instance);
  }

  bool end(const ClearanceOrder& c) {
    return report(clearances_.end_instance(c), "clearance end", c.callsign);
  }

 private:
  void note_time(Input& in, std::int64_t time_ns) {
    const std::int64_t wall_ns = wall_now_ns();
    if (time_ns > wall_ns + kMaxWallAhead_ns) {
      ++wall_ahead_;
      if (wall_ns - last_wall_ahead_log_ns_ >= kLogInterval_ns) {
        last_wall_ahead_log_ns_ = wall_ns;
        common::log_warn("ignoring data times more than 24 h ahead of the wall clock ({} so far)",
                         wall_ahead_);
      }
      return;
    }
    in.newest_ns = std::max(in.newest_ns.value_or(time_ns), time_ns);
  }

  // Advisories the reader refused (a string or sequence over its IDL bound: never acted on
  // truncated), said at most once a log interval.
  void note_refused() {
    const std::uint64_t refused = advisories_.refused_too_long();
    if (refused == refused_logged_) return;
    const std::int64_t wall_ns = wall_now_ns();
    if (wall_ns - last_refused_log_ns_ < kLogInterval_ns) return;
    common::log_warn("advisories refused, a string or sequence over its IDL bound: {} ({} so far)",
                     refused - refused_logged_, refused);
    refused_logged_ = refused;
    last_refused_log_ns_ = wall_ns;
  }

  static bool report(const dds::WriteResult& r, const char* what, const std::string& callsign) {
    if (r.ok()) return true;
    common::log_warn("{} for {} not written: {}", what, callsign, r.message);
    return false;
  }

  dds::Participant participant_;
  dds::Reader<icd::Advisory> advisories_;
  dds::Reader<icd::FlightPlan> plans_;
  dds::Reader<icd::Track> tracks_;
  dds::Writer<icd::Clearance> clearances_;
  std::string pace_with_;
  std::optional<dds::Reader<icd::ServiceHealth>> health_in_;
  std::optional<dds::Writer<icd::ServiceHealth>> health_out_;
  std::uint64_t wall_ahead_ = 0;
  std::int64_t last_wall_ahead_log_ns_ = -kLogInterval_ns;
  std::uint64_t refused_logged_ = 0;
  std::int64_t last_refused_log_ns_ = -kLogInterval_ns;
};

void check_issued_by(const std::string& issued_by) {
  dds::BoundCheck check;
  if (issued_by.size() > icd::kIssuedByChars)
    check.add("--issued-by", icd::kIssuedByChars, issued_by.size());
  if (!check.ok()) throw dds::ConfigError(check.message());
}

}  // namespace

void run_controller(const ControllerOptions& options, const std::atomic<bool>& stop,
                    std::ostream& out) {
  check_issued_by(options.issued_by);
  ClearanceScheduler scheduler(options.delay_s, options.issued_by);
  ControllerDds dds(options.domain_id, options.profile, options.pace_with);
  common::log_info(
      "domain {}, profile {}: clearing the first verified resolution of each advisory {} data s "
      "after it, as {}",
      options.domain_id, options.profile, options.delay_s, options.issued_by);

  std::int64_t clock_ns = 0, service_through_ns = 0, reported_ns = 0, reported_wall_ns = 0;
  std::size_t given = 0, ended = 0;
  while (!stop.load()) {
    const Input in = dds.take(kTakeTimeout);
    if (in.newest_ns) clock_ns = std::max(clock_ns, *in.newest_ns);
    if (in.service_through_ns)
      service_through_ns = std::max(service_through_ns, *in.service_through_ns);
    for (const icd::Advisory& a : in.advisories) scheduler.on_advisory(a);
    for (const auto& [callsign, end_ns] : in.ended_plans) {
      if (const std::optional<ClearanceOrder> c = scheduler.on_flight_plan_ended(callsign, end_ns);
          c && dds.end(*c)) {
        ++ended;
        out << ended_line(*c, clock_ns) << std::endl;
      }
    }
    // In step with the service, the controller acts no further than the service has come: an
    // advisory changed at a data time the service has not reached yet would have come in time.
    const std::int64_t act_ns =
        options.pace_with.empty() ? clock_ns : std::min(clock_ns, service_through_ns);
    for (const ClearanceOrder& c : scheduler.advance(act_ns)) {
      if (!dds.publish(c)) continue;
      ++given;
      out << cleared_line(c) << std::endl;
    }
    // Acted on everything the service has done, as far as the data has come.
    if (!options.pace_with.empty()) {
      // Best effort: repeated each second, so that a lost sample stalls no one for long.
      const std::int64_t wall_ns = wall_now_ns();
      if (act_ns != reported_ns || wall_ns - reported_wall_ns >= kNsPerSecond) {
        dds.publish_progress(options.issued_by, clock_ns, act_ns);
        reported_ns = act_ns;
        reported_wall_ns = wall_ns;
      }
    }
  }
  common::log_info("{} clearances given, {} ended; those in force stay in force", given, ended);
}

}  // namespace atc::service::controller
