// atc-latency's run: the traffic published over DDS, each advisory timed from its trigger
// sample, the report.
#include "latency_run.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "atc/common/domain.hpp"
#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"
#include "atc/dds/traffic.hpp"
#include "latency_dds.hpp"
#include "latency_record.hpp"
#include "load_traffic.hpp"

namespace atc::service::latency {

namespace {

// The report's name of the service's state.
std::string health_state_name(icd::HealthState s) {
  switch (s) {
    case icd::HealthState::kRunning:
      return "running";
    case icd::HealthState::kDegraded:
      return "degraded";
    case icd::HealthState::kStarting:
      break;
  }
  return "starting";
}

constexpr auto kServiceTimeout = std::chrono::seconds(30);
constexpr std::int64_t kNsPerS = 1'000'000'000;

std::int64_t wall_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

/// What the listening thread gathers while the traffic runs.
class Listener {
 public:
  explicit Listener(LatencyDds& dds) : dds_(dds), thread_([this] { run(); }) {}
  ~Listener() { stop(); }
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;

  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  std::optional<icd::ServiceHealth> health() const {
    const std::lock_guard lock(mutex_);
    return health_;
  }
  /// After stop().
  const std::vector<ReceivedAdvisory>& advisories() const { return advisories_; }

 private:
  void run() {
    while (!stop_) {
      std::vector<ReceivedAdvisory> batch = dds_.take_advisories(std::chrono::milliseconds(20));
      advisories_.insert(advisories_.end(), std::make_move_iterator(batch.begin()),
                         std::make_move_iterator(batch.end()));
      if (std::optional<icd::ServiceHealth> h = dds_.take_health()) {
        const std::lock_guard lock(mutex_);
        health_ = std::move(h);
      }
    }
  }

  LatencyDds& dds_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  std::optional<icd::ServiceHealth> health_;
  std::vector<ReceivedAdvisory> advisories_;
  std::thread thread_;
};

/// Waits up to `timeout` for a health sample sent at or after `after_wall_ns`.
std::optional<icd::ServiceHealth> health_after(const Listener& listener, std::int64_t after_wall_ns,
                                               std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    std::optional<icd::ServiceHealth> h = listener.health();
    if (h && h->time_ns >= after_wall_ns) return h;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return std::nullopt;
}

/// The counted advisories, one CSV row each (times in ns on this process's monotonic clock).
void write_measured(std::ostream& out, const std::vector<MeasuredAdvisory>& measured) {
  out << "conflict_id,trigger_track_id,trigger_time_ns,sent_ns,received_ns,latency_us,compute_us\n";
  const auto field = [](const std::string& v) {  // RFC 4180: quoted when it holds , " or \n
    if (v.find_first_of(",\"\n") == std::string::npos) return v;
    std::string q = "\"";
    for (const char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + '"';
  };
  for (const MeasuredAdvisory& m : measured)
    out << field(m.conflict_id) << ',' << field(m.trigger_track_id) << ',' << m.trigger_time_ns
        << ',' << m.sent_ns << ',' << m.received_ns << ',' << (m.received_ns - m.sent_ns) / 1000
        << ',' << m.compute_us << '\n';
}

}  // namespace

std::string usage_error(const LatencyOptions& o) {
  if (o.aircraft < 2) return "--aircraft: at least 2 aircraft are needed";
  if (!std::isfinite(o.update_hz) || o.update_hz <= 0.0 || o.update_hz > 10.0)
    return "--update-hz: must be a number in (0, 10]";
  if (!std::isfinite(o.duration_s) || o.duration_s <= 0.0)
    return "--duration: must be a number of seconds > 0";
  if (!std::isfinite(o.warmup_s) || o.warmup_s < 0.0)
    return "--warmup: must be a number of seconds >= 0";
  if (o.profile != "local" && o.profile != "local-udp" && o.profile != "local-shm")
    return "--profile: " + o.profile +
           " is not local, local-udp or local-shm (this test stays on the machine)";
  if (o.attach && (!o.model.empty() || !o.config.empty()))
    return "--model and --config are for the service atc-latency starts, not with --attach";
  return {};
}

int run_latency(const LatencyOptions& o, const std::atomic<bool>& stop) {
  std::ofstream csv;
  if (!o.out.empty()) {
    csv.open(o.out);
    if (!csv) throw atc::common::InputError("--out " + o.out + ": cannot be written");
  }
  const int domain = o.attach || o.domain ? atc::common::resolve_domain(o.domain)
                                          : static_cast<int>(120 + getpid() % 100);
  LoadSettings settings;
  settings.aircraft = o.aircraft;
  settings.update_hz = o.update_hz;
  settings.first_replacement_s = o.warmup_s;
  settings.seed = o.seed;
  LoadTraffic traffic(settings);
  const LoadLayout& layout = traffic.layout();
  common::log_info(
      "{} aircraft ({} planted pairs, {} of them clusters of three, replaced every {:.1f} s; {} "
      "background) in a {:.0f} km box, {} Hz, {} s warm-up + {} s measured, domain {}, profile {}",
      o.aircraft, layout.planted_pairs, layout.clusters, layout.pair_life_s, layout.background,
      layout.box_m / 1000.0, o.update_hz, o.warmup_s, o.duration_s, domain, o.profile);

  std::unique_ptr<AdvisorProcess> advisor;
  if (!o.attach) {
    std::vector<std::string> argv{o.advisor,   "--domain", std::to_string(domain),
                                  "--profile", o.profile,  "--log-level",
                                  "warn"};
    if (!o.model.empty()) argv.insert(argv.end(), {"--model", o.model});
    if (!o.config.empty()) argv.insert(argv.end(), {"--config", o.config});
    advisor = std::make_unique<AdvisorProcess>(argv);
  }
  LatencyDds listening(domain, o.profile);
  atc::dds::TrafficDds publishing(domain, o.profile);
  if (!listening.wait_for_service(kServiceTimeout) ||
      !publishing.wait_for_readers(kServiceTimeout)) {
    common::log_error("no atc-advisor on domain {} within {} s", domain, kServiceTimeout.count());
    return 1;
  }
  Listener listener(listening);
  const std::optional<icd::ServiceHealth> before =
      health_after(listener, 0, std::chrono::milliseconds(3000));
  if (!before) {
    common::log_error("no atm/health from the service within 3 s");
    return 1;
  }

  // Data time = this machine's wall clock from the start; the plans first, then the reports.
  const std::int64_t epoch_ns = wall_now_ns() + kNsPerS;
  for (const atc::icd::FlightPlan& p : traffic.initial_plans(epoch_ns)) publishing.publish(p);
  const auto start = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  const double end_s = o.warmup_s + o.duration_s;
  const std::int64_t measured_from_ns = epoch_ns + std::llround(o.warmup_s * 1e9);
  PublishLog log;
  std::int64_t max_lag_ns = 0;
  double next_progress_s = 10.0;
  for (std::uint64_t cycle = 0; !stop; ++cycle) {
    if (traffic.slot_time_s(cycle, 0) >= end_s) break;
    for (std::size_t slot = 0; slot < traffic.slots() && !stop; ++slot) {
      const double t = traffic.slot_time_s(cycle, slot);
      if (t >= end_s) break;
      const auto due = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(t));
      std::this_thread::sleep_until(due);
      max_lag_ns =
          std::max<std::int64_t>(max_lag_ns, std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                 std::chrono::steady_clock::now() - due)
                                                 .count());
      SlotOutput out = traffic.step(slot, t, epoch_ns);
      for (const auto& r : out.ended_tracks) publishing.end_track(r);
      for (const auto& p : out.ended_plans) publishing.end_plan(p);
      for (const auto& p : out.new_plans) publishing.publish(p);
      if (out.track) {
        const std::int64_t sent = monotonic_ns();
        if (publishing.publish(*out.track)) log.add(out.track->track_id, out.track->time_ns, sent);
      }
    }
    if (traffic.slot_time_s(cycle + 1, 0) >= next_progress_s) {
      common::log_info("{:.0f} of {:.0f} s, {} samples published", next_progress_s, end_s,
                       log.size());
      next_progress_s += 10.0;
    }
  }
  const std::optional<icd::ServiceHealth> after =
      health_after(listener, wall_now_ns() + kNsPerS, std::chrono::milliseconds(5000));
  listener.stop();
  const int advisor_exit = advisor ? advisor->stop(std::chrono::milliseconds(5000)) : 0;
  if (!after) {
    common::log_error("no atm/health from the service after the run");
    return 1;
  }

  const LatencyFigures f = analyse(log, listener.advisories(), measured_from_ns);
  const auto received =
      static_cast<std::int64_t>(after->samples_received - before->samples_received);
  const std::int64_t lost = static_cast<std::int64_t>(log.size()) - received;
  common::log_info(
      "{} samples published, {} lost; {} advisories: p50 {:.0f} us, p99 {:.0f} us, max {:.0f} us; "
      "{} republications; {} excluded, {} in the warm-up",
      log.size(), lost, f.latency.count, f.latency.p50_us, f.latency.p99_us, f.latency.max_us,
      f.republication.count, f.excluded, f.warmup);
  if (f.latency.count < 200)
    common::log_warn(
        "only {} advisories were measured (200 make a run; a 60 s run plants about 240 conflicts)",
        f.latency.count);
  if (advisor_exit != 0) common::log_error("atc-advisor exited with {}", advisor_exit);
  if (csv.is_open()) {
    write_measured(csv, f.measured);
    csv.close();
    if (csv.fail()) {
      common::log_error("--out {}: writing failed", o.out);
      return 1;
    }
  }
  if (o.json) {
    const nlohmann::json j{{"aircraft", o.aircraft},
                           {"update_hz", o.update_hz},
                           {"duration_s", o.duration_s},
                           {"warmup_s", o.warmup_s},
                           {"profile", o.profile},
                           {"box_km", layout.box_m / 1000.0},
                           {"planted_pairs", traffic.pairs_planted()},
                           {"planted_clusters", layout.clusters},
                           {"published", log.size()},
                           {"refused", publishing.refused()},
                           {"samples_received", received},
                           {"lost_samples", lost},
                           {"advisories", f.latency.count},
                           {"p50_us", f.latency.p50_us},
                           {"p99_us", f.latency.p99_us},
                           {"max_us", f.latency.max_us},
                           {"excluded", f.excluded},
                           {"warmup_advisories", f.warmup},
                           {"republications", f.republication.count},
                           {"republication_p50_us", f.republication.p50_us},
                           {"republication_p99_us", f.republication.p99_us},
                           {"republication_max_us", f.republication.max_us},
                           {"ended", f.ended},
                           {"first_verified", f.first_verified},
                           {"verified_not_first", f.verified_not_first},
                           {"compute_p50_us", f.compute.p50_us},
                           {"compute_p99_us", f.compute.p99_us},
                           {"service_p50_compute_us", after->p50_compute_us},
                           {"service_p99_compute_us", after->p99_compute_us},
                           {"service_state", health_state_name(after->state)},
                           {"service_state_reason", after->state_reason},
                           {"publish_lag_max_us", static_cast<double>(max_lag_ns) / 1000.0},
                           {"advisor_exit", advisor_exit}};
    std::printf("%s\n", j.dump().c_str());
  }
  return advisor_exit == 0 ? 0 : 1;
}

}  // namespace atc::service::latency
