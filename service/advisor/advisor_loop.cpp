// atc-advisor's loop: take, process, publish; tick and health on the wall clock.
#include "advisor_loop.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>

#include "advisor_dds.hpp"
#include "atc/common/log.hpp"
#include "atc/dds/error.hpp"
#include "atc/service/advisory_engine.hpp"
#include "atc/service/service_health.hpp"

namespace atc::service::advisor {

namespace {

constexpr auto kTakeTimeout = std::chrono::milliseconds(50);
constexpr std::int64_t kTickNs = 200'000'000;
constexpr std::int64_t kHealthNs = 1'000'000'000;
constexpr std::int64_t kNsPerS = 1'000'000'000;
// The input readers' matches are read at most this often: three status reads, each taking a
// reader's lock that Fast DDS's receive threads also take, kept off the per-sample path.
constexpr std::int64_t kLinksNs = 50'000'000;
constexpr std::int64_t kLogIntervalNs = 60'000'000'000;

std::int64_t wall_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// The participant on an id of its own, from the process id: a service restarted after a crash
// must not take the id its predecessor held, which the other participants keep for its lease
// and on which they took up to 3.4 s to discover the new one (0.4-0.5 s on a new id, measured
// by tests/dds/advisor_restart_test.cpp). Fast DDS's own choice if that fails. A lease of 5 s
// (announced each second), not Fast DDS's 20 s: a crashed service's conflicts and advisories
// leave the displays within 5 s.
std::unique_ptr<AdvisorDds> open_dds(const AdvisorConfig& config) {
  constexpr int kFirstId = 10, kIds = 100;  // ids 10..109 keep the ports in the domain's range
  dds::ParticipantOptions options = dds::participant_options(config.domain, config.profile);
  options.participant_id = kFirstId + static_cast<int>(getpid() % kIds);
  options.lease = std::chrono::seconds(5);
  try {
    return std::make_unique<AdvisorDds>(options);
  } catch (const dds::ConfigError&) {
    options.participant_id = -1;
    return std::make_unique<AdvisorDds>(options);
  }
}

}  // namespace

int run_advisor(const AdvisorConfig& config, const std::optional<policy::Policy>& policy,
                const std::string& model_id, bool fast_time, const std::atomic<bool>& stop) {
  const std::unique_ptr<AdvisorDds> opened = open_dds(config);
  AdvisorDds& dds = *opened;
  EngineSettings settings = EngineSettings::from(config);
  settings.fast_time = fast_time;
  AdvisoryEngine engine(settings, policy ? &*policy : nullptr);
  ComputeTimes times;
  HealthMonitor health(policy.has_value(), config.input_timeout_s,
                       static_cast<std::uint32_t>(config.compute_budget_us));
  std::uint64_t processed = 0, advisories = 0;
  std::map<RejectReason, std::int64_t> logged_ns;  // last log line per rejection reason
  RejectionCounts reported{};
  std::int64_t last_tick_ns = 0, last_health_ns = 0, last_links_ns = 0, last_progress_ns = 0;
  std::int64_t last_tick_data_ns = 0;
  // Progress between the health reports of each second is published at most this often.
  const auto progress_ns =
      static_cast<std::int64_t>(std::llround(config.progress_interval_s * 1e9));
  bool progress_pending = false;     // moved since its last report, not published yet
  icd::ServiceHealth health_report;  // the last one published; its figures renewed each second
  const auto publish_health = [&](std::int64_t now, std::int64_t through) {
    icd::ServiceHealth& h = health_report;
    h.time_ns = now;
    if (engine.picture().data_time_ns()) h.data_time_ns = *engine.picture().data_time_ns();
    h.processed_through_ns = through;
    h.samples_received = engine.picture().received();
    h.samples_processed = processed;
    h.rejected_samples = engine.picture().rejected();
    h.advisories_published = advisories;
    dds.publish(h);
    last_progress_ns = now;
    progress_pending = false;
  };

  const auto publish = [&](const EngineOutput& out) {
    const std::int64_t epoch = engine.epoch_ns().value_or(0);
    for (const icd::Conflict& c : out.conflicts) dds.publish(c);
    for (const AdvisoryUpdate& a : out.advisories) {
      icd::Advisory message = advisory_message(a, epoch);
      message.model_id = model_id;
      const std::int64_t now = wall_now_ns();
      const std::int64_t us = a.trigger.arrival_ns > 0 ? (now - a.trigger.arrival_ns) / 1000 : 0;
      message.compute_us = static_cast<std::uint32_t>(std::max<std::int64_t>(0, us));
      if (dds.publish(message)) ++advisories;
    }
    engine.release_searches();  // the searches this output started, now that it is out
  };
  engine.set_publisher(publish);  // each advisory out as soon as it is made
  const auto log_rejections = [&](std::int64_t now) {
    const RejectionCounts& counts = engine.picture().rejected_by_reason();
    for (const RejectReason reason : kAllRejectReasons) {
      const auto i = static_cast<std::size_t>(reason);
      if (counts.at(i) == reported.at(i)) continue;
      const auto last = logged_ns.find(reason);
      if (last != logged_ns.end() && now - last->second < kLogIntervalNs) continue;
      common::log_warn("{} track samples rejected ({})", counts.at(i) - reported.at(i),
                       to_string(reason));
      reported.at(i) = counts.at(i);
      logged_ns[reason] = now;
    }
  };

  // The feeds as they connect and go. Tracks or plans with no writer left is a warning; the
  // clearances' writer (a controller tool) may come and go.
  InputLinks links;
  const auto log_links = [&] {
    const InputLinks now = dds.links();
    if (now == links) return;
    const auto report = [&](const char* topic, std::size_t before, std::size_t after, bool feed) {
      if (before == after) return;
      const bool lost = feed && after == 0;
      common::log_at(lost ? common::LogLevel::kWarn : common::LogLevel::kInfo,
                     "{}: {} writer{} matched{}", topic, after, after == 1 ? "" : "s",
                     lost ? ", no feed" : "");
    };
    report("atm/tracks", links.tracks, now.tracks, true);
    report("atm/flight_plans", links.plans, now.plans, true);
    report("atm/clearances", links.clearances, now.clearances, false);
    links = now;
  };

  common::log_info("running on domain {}, profile {}, {}", config.domain, config.profile,
                   policy ? "model " + model_id : std::string("no model (search only)"));
  while (!stop.load()) {
    // Progress not yet published is published as soon as its interval allows, not at the next
    // input (which waits on it when the feed is paced by it); while a search is under way its
    // result is looked for as often (the feed waits for it too).
    auto timeout = kTakeTimeout;
    if (engine.searches_under_way())
      timeout = std::min(timeout, std::chrono::duration_cast<std::chrono::milliseconds>(
                                      std::chrono::nanoseconds(progress_ns)));
    if (progress_pending)
      timeout = std::min(
          timeout, std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::nanoseconds(
                       std::max<std::int64_t>(0, last_progress_ns + progress_ns - wall_now_ns()))));
    InputBatch in = dds.take(timeout);
    if (const std::int64_t t = wall_now_ns(); t - last_links_ns >= kLinksNs) {
      log_links();  // before the batch is processed: its time is when the feed came
      last_links_ns = t;
    }
    for (std::uint64_t i = 0; i < in.tracks_too_long; ++i)
      engine.on_rejected_track(RejectReason::kTooLong);
    for (const icd::FlightPlan& p : in.plans)
      if (const std::optional<std::string> refused = engine.on_flight_plan(p); refused)
        common::log_warn("flight plan {} refused: {}", p.callsign, *refused);
    for (const std::string& c : in.plans_ended) engine.on_flight_plan_ended(c);
    for (const icd::Clearance& clearance : in.clearances) publish(engine.on_clearance(clearance));
    for (const std::string& c : in.clearances_ended) engine.on_clearance_ended(c);
    std::size_t ended = 0;  // the ends taken before sample i are handled before it
    const auto end_tracks_before = [&](std::size_t i) {
      for (; ended < in.tracks_ended.size() && in.tracks_ended[ended].first <= i; ++ended)
        publish(engine.on_track_ended(in.tracks_ended[ended].second));
    };
    for (std::size_t i = 0; i < in.tracks.size(); ++i) {
      end_tracks_before(i);
      const TrackSample& s = in.tracks[i];
      publish(engine.on_track(s, wall_now_ns()));
      ++processed;
      const std::int64_t done = wall_now_ns();
      times.add(done, static_cast<std::uint32_t>(
                          std::max<std::int64_t>(0, (done - s.arrival_ns) / 1000)));
    }
    end_tracks_before(in.tracks.size());
    publish(engine.predict_new_plans());  // those whose plan changed and who did not report
    publish(engine.collect_searches(1));  // a search thread's result, as soon as it comes

    const std::int64_t now = wall_now_ns();
    // The tick each 200 ms of wall time, and each data second: in fast time (a replay paced by
    // the service) a wall tick spans many data seconds, in which tracks gone stale would hold the
    // median data clock back and the next samples be refused as too far ahead of it.
    const std::int64_t data_now = engine.picture().data_time_ns().value_or(0);
    if (now - last_tick_ns >= kTickNs || data_now - last_tick_data_ns >= kNsPerS) {
      publish(engine.tick(now));
      log_rejections(now);
      last_tick_ns = now;
      last_tick_data_ns = data_now;
    }
    // Health each second; in between, each time the data time processed through passes a
    // data second, or moves and the progress interval has passed: whoever paces the traffic by
    // it (atc-sim run --paced-by, atc-replay --paced-by) waits for it.
    const std::int64_t through = engine.processed_through_ns(now);
    const bool progressed = through != health_report.processed_through_ns;
    const bool second_passed = through / kNsPerS != health_report.processed_through_ns / kNsPerS;
    if (now - last_health_ns >= kHealthNs) {
      icd::ServiceHealth& h = health_report;
      h.instance = config.instance;
      h.tracks = static_cast<std::uint32_t>(engine.picture().size());
      h.conflicts = static_cast<std::uint32_t>(engine.book().conflicts().size());
      h.conflicts_unverified = static_cast<std::uint32_t>(engine.unverified_conflicts());
      h.rejected_by_reason = reason_counts(engine.picture().rejected_by_reason());
      h.p50_compute_us = times.quantile(0.5, now).value_or(0);
      const std::optional<std::uint32_t> p99 = times.quantile(0.99, now);
      h.p99_compute_us = p99.value_or(0);
      h.model_id = model_id;
      const HealthVerdict v = health.evaluate(now, engine.last_accepted_wall_ns(), p99);
      h.state = v.state;
      h.state_reason = v.reason;
      publish_health(now, through);
      last_health_ns = now;
    } else if (second_passed || (progressed && now - last_progress_ns >= progress_ns)) {
      publish_health(now, through);
    } else if (progressed) {
      progress_pending = true;
    }
  }
  common::log_info("stopped after {} samples, {} advisories", processed, advisories);
  return 0;
}

}  // namespace atc::service::advisor
