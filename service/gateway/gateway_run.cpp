// atc-gateway's run: one thread per source (SBS-1 lines or ASTERIX datagrams), one writer of
// atm/tracks shared by them.
#include "gateway_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"
#include "atc/common/playback_pacer.hpp"
#include "atc/common/quantile.hpp"
#include "atc/common/wall_clock.hpp"
#include "atc/dds/participant.hpp"
#include "atc/dds/progress_pacer.hpp"
#include "atc/dds/writer.hpp"
#include "atc/icd/limits.hpp"
#include "atc/surveillance/asterix_feed.hpp"
#include "atc/surveillance/opensky_file.hpp"
#include "atc/surveillance/pcap_reader.hpp"
#include "atc/surveillance/report_drop.hpp"
#include "atc/surveillance/sample_interval.hpp"
#include "atc/surveillance/sbs_feed.hpp"
#include "atc/surveillance/track_fusion.hpp"

namespace atc::gateway {
namespace {

using Clock = std::chrono::steady_clock;
using surveillance::Drop;

constexpr std::chrono::seconds kLogEvery{60};  ///< at most one log line per source and reason
constexpr std::chrono::seconds kReaderWait{10};
/// A live sample further than this ahead of the wall clock is refused (time_ahead).
constexpr double kMaxAheadS = 30.0;
/// A live source's data age percentiles are over its last this many samples.
constexpr std::size_t kAgesKept = 100'000;

// The one writer of atm/tracks, at most one sample per track per interval.
class Publisher {
 public:
  Publisher(const GatewayOptions& o, const std::atomic<bool>& stop)
      : participant_(dds::participant_options(o.domain, o.profile)),
        tracks_(participant_),
        interval_(o.min_interval_s),
        fusion_(o.fusion_window_s),
        pacer_(participant_, {o.paced_by, o.pace_margin_s, dds::kRejectionStallS},
               [&stop] { return stop.load(); }) {}

  /// --paced-by: waits until a file source's sample of `time_ns` may go (false: stopped).
  bool pace(std::int64_t time_ns) {
    if (!pacer_.active()) return true;
    const std::lock_guard lock(pace_mutex_);
    return pacer_.wait_until(time_ns);
  }
  /// --paced-by: waits, at the end, until the paced programs have processed every sample.
  void wait_processed() {
    if (!pacer_.active()) return;
    const std::int64_t newest = newest_ns();
    const std::lock_guard lock(pace_mutex_);
    if (newest > 0) pacer_.wait_processed(newest);
  }
  /// --paced-by: waits until each paced program has been heard (false: stopped first).
  bool wait_for_pacers() {
    const std::lock_guard lock(pace_mutex_);
    return !pacer_.active() || pacer_.wait_for_all();
  }
  std::uint64_t pace_stalls() const {
    const std::lock_guard lock(pace_mutex_);
    return pacer_.stalls();
  }

  /// Whether `t`, from sensor `sensor` (sensor_of), was written: fused with the other sources'
  /// samples of its address (false: a more accurate source leads, or not newer), then thinned to
  /// the interval, or refused by the writer.
  bool publish(const icd::Track& t, std::uint64_t sensor, surveillance::SourceAccuracy accuracy) {
    const std::lock_guard lock(mutex_);
    const std::optional<icd::Track> fused = fusion_.admit(t, sensor, accuracy);
    if (!fused || !interval_.admit(*fused)) return false;
    if (const dds::WriteResult r = tracks_.write(*fused); !r) {
      common::log_warn("atm/tracks: {} not written: {}", t.track_id, r.message);
      return false;
    }
    published_ids_.insert(t.track_id);
    newest_ns_ = std::max(newest_ns_, t.time_ns);
    if (pacer_.active()) {
      const std::lock_guard pace_lock(pace_mutex_);
      pacer_.sent(fused->time_ns);
    }
    return true;
  }
  /// Sensor `sensor` ended a track: its instance is ended (disposed and unregistered) if it was
  /// published and no other sensor reports it.
  void end(const std::string& track_id, std::uint64_t sensor) {
    const std::lock_guard lock(mutex_);
    if (!fusion_.end(track_id, sensor) || published_ids_.count(track_id) == 0) return;
    icd::Track key;
    key.track_id = track_id;
    if (const dds::WriteResult r = tracks_.dispose_instance(key); !r)
      common::log_warn("atm/tracks: {} not ended: {}", track_id, r.message);
    interval_.forget(track_id);
  }
  std::int64_t newest_ns() const {
    const std::lock_guard lock(mutex_);
    return newest_ns_;
  }
  const dds::Participant& participant() const { return participant_; }
  bool wait_for_readers(std::size_t n) const { return tracks_.wait_for_readers(n, kReaderWait); }
  std::size_t tracks() const {
    const std::lock_guard lock(mutex_);
    return published_ids_.size();
  }

 private:
  dds::Participant participant_;
  dds::Writer<icd::Track> tracks_;
  mutable std::mutex mutex_;
  surveillance::SampleInterval interval_;
  surveillance::TrackFusion fusion_;
  std::set<std::string> published_ids_;
  std::int64_t newest_ns_ = 0;
  mutable std::mutex pace_mutex_;  ///< the pacer's; never held while mutex_ is wanted
  dds::ProgressPacer pacer_;
};

// How accurate the positions of an ASTERIX category are (docs/ICD.md, "fusion").
surveillance::SourceAccuracy accuracy_of(std::uint8_t category) {
  switch (category) {
    case 21:
      return surveillance::SourceAccuracy::kAdsb;
    case 62:
      return surveillance::SourceAccuracy::kSystemTrack;
    default:
      return surveillance::SourceAccuracy::kRadarPlot;
  }
}

// The fusion's number of a sensor: the source, and within an ASTERIX source the category and
// SAC/SIC of the radar, station or system that reported.
std::uint64_t sensor_of(std::size_t source, std::optional<surveillance::ReportOrigin> origin) {
  const std::uint64_t within = origin ? (std::uint64_t{origin->category} << 16) |
                                            (std::uint64_t{origin->sac} << 8) | origin->sic
                                      : 0;
  return (static_cast<std::uint64_t>(source) << 24) | within;
}

// What a source brought, whatever its format.
struct SourceCounts {
  std::uint64_t records = 0;  ///< SBS-1 lines; ASTERIX records (duplicates included)
  std::uint64_t reports = 0;  ///< MSG lines decoded; ASTERIX target reports
  std::uint64_t samples = 0;  ///< made, before the interval
  surveillance::DropCounts drops;
};

// One source's run and what it brought.
struct SourceRun {
  SourceSpec spec;
  std::size_t index = 0;  ///< its place among the sources
  /// Guards what the health thread reads: the feed's counts, `late`, `published`, `last_input`.
  mutable std::mutex mutex;
  std::unique_ptr<surveillance::SbsFeed> sbs;          ///< an SBS-1 source's
  std::unique_ptr<surveillance::AsterixFeed> asterix;  ///< an ASTERIX source's
  std::unique_ptr<surveillance::OpenSkyFile> opensky;  ///< an OpenSky file, read whole
  std::optional<Clock::time_point> last_input;         ///< when its last line or datagram came
  surveillance::DropCounts late;  ///< SBS-1 live samples refused for their time
  std::uint64_t published = 0;
  std::vector<double> data_age_s;  ///< reception minus data time, the last kAgesKept
  std::size_t ages_seen = 0;
  std::map<Drop, Clock::time_point> logged;
  surveillance::AsterixOutput output;  ///< an ASTERIX datagram's, reused

  SourceCounts counts() const {
    SourceCounts c;
    if (sbs) {
      c.records = sbs->counts().lines;
      c.reports = sbs->counts().messages;
      c.samples = sbs->counts().samples;
      c.drops = sbs->counts().drops;
    } else if (asterix) {
      c.records = asterix->counts().records;
      c.reports = asterix->counts().reports;
      c.samples = asterix->counts().samples;
      c.drops = asterix->counts().drops;
    } else {
      c.records = opensky->rows;
      c.reports = opensky->rows;
      c.samples = opensky->samples.size();
      c.drops = opensky->drops;
    }
    for (std::size_t k = 0; k < surveillance::kDropKinds; ++k)
      c.drops.by_reason.at(k) += late.by_reason.at(k);
    return c;
  }

  void note_drop(Drop why, const std::string& detail) {
    const Clock::time_point now = Clock::now();
    const auto last = logged.find(why);
    if (last != logged.end() && now - last->second < kLogEvery) return;
    logged[why] = now;
    common::log_warn("{}: {}: {} (counted; logged at most once a minute)", spec.text,
                     surveillance::drop_name(why), detail);
  }

  void keep_age(double age_s) {
    if (data_age_s.size() < kAgesKept) {
      data_age_s.push_back(age_s);
    } else {
      data_age_s[ages_seen % kAgesKept] = age_s;
    }
    ++ages_seen;
  }

  /// The sample line makes, if any (a live line received at `received_ns`).
  std::optional<icd::Track> sample_of(const std::string& line,
                                      std::optional<std::int64_t> received_ns) {
    const std::lock_guard lock(mutex);
    last_input = Clock::now();
    std::optional<icd::Track> t = sbs->on_line(line, received_ns);
    if (sbs->last_line().kind == surveillance::SbsLineKind::kDropped)
      note_drop(sbs->last_line().drop, "line " + std::to_string(sbs->counts().lines) + ", field " +
                                           std::to_string(sbs->last_line().field));
    if (!t || !received_ns) return t;
    const double age_s = static_cast<double>(*received_ns - t->time_ns) * 1e-9;
    if (-age_s > kMaxAheadS) {
      late.add(Drop::kTimeAhead);
      note_drop(Drop::kTimeAhead, fmt::format("{} {:.1f} s ahead of the wall clock (is "
                                              "--sbs-timezone the receiver's?)",
                                              t->track_id, -age_s));
      return std::nullopt;
    }
    keep_age(age_s);
    return t;
  }

  /// An ASTERIX datagram received at `received_ns`: its samples and ended tracks in `output`.
  void datagram(std::span<const std::uint8_t> bytes, std::int64_t received_ns) {
    const std::lock_guard lock(mutex);
    last_input = Clock::now();
    output.clear();
    const surveillance::DropCounts before = asterix->counts().drops;
    asterix->on_datagram(bytes, received_ns, output);
    for (const double a : asterix->take_data_ages()) keep_age(a);
    const surveillance::DropCounts& after = asterix->counts().drops;
    for (std::size_t k = 0; k < surveillance::kDropKinds; ++k)
      if (after.by_reason.at(k) != before.by_reason.at(k)) {
        const auto why = static_cast<Drop>(k);
        note_drop(why, why == Drop::kMalformed || why == Drop::kUnknownCategory
                           ? asterix->last_error()
                           : "datagram " + std::to_string(asterix->counts().datagrams));
      }
  }

  /// An SBS-1 sample (its source is one ADS-B receiver), or an ASTERIX one of `origin`.
  void publish(const icd::Track& t, Publisher& out,
               std::optional<surveillance::ReportOrigin> origin = std::nullopt) {
    const bool written =
        out.publish(t, sensor_of(index, origin),
                    origin ? accuracy_of(origin->category) : surveillance::SourceAccuracy::kAdsb);
    const std::lock_guard lock(mutex);
    if (written) ++published;
  }

  /// The last datagram's samples published and its ended tracks ended, in that order.
  void publish_output(Publisher& out) {
    for (std::size_t i = 0; i < output.samples.size(); ++i)
      publish(output.samples[i], out, output.origins[i]);
    for (std::size_t i = 0; i < output.ended.size(); ++i)
      out.end(output.ended[i], sensor_of(index, output.ended_origins[i]));
  }
};

// A file played on the data time of its samples at the rate (the first at once), or at once.
void play_file(SourceRun& run, const GatewayOptions& o, Publisher& out,
               const std::atomic<bool>& stop) {
  FileLines lines(run.spec.path);
  common::PlaybackPacer pacer(o.rate, o.fast);
  std::string line;
  while (!stop.load() && lines.next(line)) {
    const std::optional<icd::Track> t = run.sample_of(line, std::nullopt);
    if (!t) continue;
    if (!pacer.wait_until_due(t->time_ns, stop) || !out.pace(t->time_ns)) break;
    run.publish(*t, out);
  }
}

// An OpenSky file's samples (read whole, in data time order) played on their times at the rate,
// or at once.
void play_opensky(SourceRun& run, const GatewayOptions& o, Publisher& out,
                  const std::atomic<bool>& stop) {
  common::PlaybackPacer pacer(o.rate, o.fast);
  for (const icd::Track& t : run.opensky->samples) {
    if (!pacer.wait_until_due(t.time_ns, stop) || !out.pace(t.time_ns)) break;
    run.publish(t, out);
  }
}

// A live feed until `stop`, each line timed by its own date and time, else by its reception.
void follow_tcp(SourceRun& run, Publisher& out, const std::atomic<bool>& stop) {
  TcpLines lines(run.spec.host, run.spec.port, stop);
  std::string line;
  while (lines.next(line))
    if (const std::optional<icd::Track> t = run.sample_of(line, common::wall_clock_ns()))
      run.publish(*t, out);
}

// A capture played on its timestamps at the rate (the first at once), or at once; each datagram
// received at its timestamp (the date its times of day are joined to).
void play_pcap(SourceRun& run, const GatewayOptions& o, Publisher& out,
               const std::atomic<bool>& stop) {
  std::ifstream file(run.spec.path, std::ios::binary);
  surveillance::PcapReader capture(file, run.spec.path);
  common::PlaybackPacer pacer(o.rate, o.fast);
  while (!stop.load()) {
    const std::optional<surveillance::UdpDatagram> d = capture.next();
    if (!d) break;
    const std::uint16_t port = run.spec.settings.pcap_port;
    if (port != 0 && d->destination_port != port) continue;
    if (!pacer.wait_until_due(d->time_ns, stop) || !out.pace(d->time_ns)) break;
    run.datagram(d->payload, d->time_ns);
    run.publish_output(out);
  }
  const surveillance::PcapCounts& c = capture.counts();
  common::log_info("{}: {} packets, {} UDP datagrams, {} other, {} fragments, {} truncated",
                   run.spec.text, c.packets, c.datagrams, c.other, c.fragments, c.truncated);
}

// A live ASTERIX feed until `stop`, each datagram received at the wall clock.
void follow_udp(SourceRun& run, Publisher& out, const std::atomic<bool>& stop) {
  UdpDatagrams datagrams(run.spec.host, run.spec.port, run.spec.settings.multicast_interface, stop);
  common::log_info("{}: listening", run.spec.text);
  std::vector<std::uint8_t> bytes;
  while (datagrams.next(bytes)) {
    run.datagram(bytes, common::wall_clock_ns());
    run.publish_output(out);
  }
}

// The gateway's atm/health once a second until `done`: samples received (reports decoded) and
// processed (published), refusals by reason (the 16 most frequent), degraded while a live source
// has been silent for the feed timeout (the reason names it).
void report_health(const GatewayOptions& o, const std::vector<SourceRun>& runs,
                   const Publisher& out, const std::atomic<bool>& done) {
  dds::Writer<icd::ServiceHealth> writer(out.participant());
  const auto timeout = std::chrono::duration<double>(o.feed_timeout_s);
  const Clock::time_point started = Clock::now();
  std::string logged_reason;
  while (!done.load()) {
    icd::ServiceHealth h;
    h.instance = o.instance;
    h.time_ns = common::wall_clock_ns();
    h.data_time_ns = h.processed_through_ns = out.newest_ns();
    h.tracks = static_cast<std::uint32_t>(out.tracks());
    surveillance::DropCounts drops;
    std::string silent;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const SourceRun& run = runs[i];
      const std::lock_guard lock(run.mutex);
      const SourceCounts c = run.counts();
      h.samples_received += c.reports;
      h.samples_processed += run.published;
      for (std::size_t k = 0; k < surveillance::kDropKinds; ++k)
        drops.by_reason.at(k) += c.drops.by_reason.at(k);
      if (run.spec.live() && silent.empty() &&
          Clock::now() - run.last_input.value_or(started) > timeout) {
        silent = fmt::format("no input for {:g} s from {}", o.feed_timeout_s, run.spec.text);
        if (silent.size() > icd::kStateReasonChars)
          silent = fmt::format("no input for {:g} s from source {}", o.feed_timeout_s, i + 1);
      }
    }
    h.rejected_samples = drops.total();
    for (std::size_t k = 0; k < surveillance::kDropKinds; ++k)
      if (drops.by_reason.at(k) != 0)
        h.rejected_by_reason.push_back(
            {std::string(surveillance::drop_name(static_cast<Drop>(k))), drops.by_reason.at(k)});
    std::sort(
        h.rejected_by_reason.begin(), h.rejected_by_reason.end(),
        [](const icd::ReasonCount& a, const icd::ReasonCount& b) { return a.count > b.count; });
    if (h.rejected_by_reason.size() > icd::kReasonCounts)
      h.rejected_by_reason.resize(icd::kReasonCounts);
    h.state = !silent.empty()           ? icd::HealthState::kDegraded
              : h.samples_processed > 0 ? icd::HealthState::kRunning
                                        : icd::HealthState::kStarting;
    h.state_reason = silent;
    if (silent != logged_reason) {
      if (!silent.empty()) common::log_warn("degraded: {}", silent);
      if (silent.empty()) common::log_info("running: every live source is heard");
      logged_reason = silent;
    }
    if (const dds::WriteResult r = writer.write(h); !r)
      common::log_warn("atm/health: not written: {}", r.message);
    for (int i = 0; i < 10 && !done.load(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

nlohmann::json dropped_json(const surveillance::DropCounts& drops) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t i = 0; i < surveillance::kDropKinds; ++i)
    if (const std::uint64_t n = drops.by_reason.at(i); n != 0)
      out[std::string(surveillance::drop_name(static_cast<Drop>(i)))] = n;
  return out;
}

}  // namespace

std::string run_gateway(const GatewayOptions& o, const std::atomic<bool>& stop) {
  const Clock::time_point started = Clock::now();
  std::vector<SourceRun> runs(o.sources.size());
  // A duplicate filter per redundancy group: records are told apart by their bytes, SAC/SIC
  // included, so only the copies a dual feed sends twice match.
  std::map<std::string, std::shared_ptr<surveillance::DuplicateFilter>> groups;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    SourceRun& run = runs[i];
    run.spec = o.sources[i];
    run.index = i;
    const SourceSettings& s = run.spec.settings;
    if (run.spec.asterix()) {
      surveillance::AsterixFeedSettings settings;
      settings.editions = s.editions;
      settings.sensors = s.sensors;
      settings.systems = s.systems;
      settings.alt_quantum_m = s.alt_quantum_m;
      settings.max_data_age_s = s.max_data_age_s;
      if (run.spec.kind == SourceSpec::Kind::kAsterixUdp) settings.date_ns = o.date_ns;
      std::shared_ptr<surveillance::DuplicateFilter>& group = groups[s.group];
      if (!group || s.group.empty())
        group = std::make_shared<surveillance::DuplicateFilter>(o.duplicate_window_s);
      run.asterix = std::make_unique<surveillance::AsterixFeed>(settings, group);
    } else if (run.spec.kind == SourceSpec::Kind::kOpenSkyFile) {
      run.opensky = std::make_unique<surveillance::OpenSkyFile>(
          surveillance::read_opensky(run.spec.path, s.alt_quantum_m));
      const surveillance::OpenSkyFile& f = *run.opensky;
      common::log_info("{}: {} rows ({}), {} samples, {} refused{}", run.spec.text, f.rows,
                       f.format, f.samples.size(), f.drops.total(),
                       f.first_refusal.empty() ? "" : " (the first: " + f.first_refusal + ")");
    } else {
      run.sbs = std::make_unique<surveillance::SbsFeed>(
          s.sbs_timezone, surveillance::SbsTrackerSettings{s.max_velocity_age_s, s.alt_quantum_m});
    }
    // A file that cannot be read is an input error before anything is published.
    if (run.spec.kind == SourceSpec::Kind::kSbsFile) (void)FileLines(run.spec.path);
    if (run.spec.kind == SourceSpec::Kind::kPcapFile) {
      std::ifstream file(run.spec.path, std::ios::binary);
      if (!file) throw common::InputError({run.spec.path, 0, ""}, "cannot open the file");
      surveillance::PcapReader check(file, run.spec.path);
    }
  }
  Publisher out(o, stop);
  out.wait_for_pacers();
  if (o.wait_readers > 0) {
    if (!out.wait_for_readers(o.wait_readers))
      common::log_warn("atm/tracks: fewer than {} readers after {} s; playing anyway",
                       o.wait_readers, kReaderWait.count());
    std::this_thread::sleep_for(dds::kDiscoverySettle);
  }
  std::vector<std::exception_ptr> failed(runs.size());
  std::atomic<bool> sources_done{false};
  std::jthread health([&] { report_health(o, runs, out, sources_done); });
  {
    std::vector<std::jthread> threads;
    for (std::size_t i = 0; i < runs.size(); ++i)
      threads.emplace_back([&run = runs[i], &failure = failed[i], &o, &out, &stop] {
        try {
          switch (run.spec.kind) {
            case SourceSpec::Kind::kSbsFile:
              play_file(run, o, out, stop);
              break;
            case SourceSpec::Kind::kSbsTcp:
              follow_tcp(run, out, stop);
              break;
            case SourceSpec::Kind::kPcapFile:
              play_pcap(run, o, out, stop);
              break;
            case SourceSpec::Kind::kAsterixUdp:
              follow_udp(run, out, stop);
              break;
            case SourceSpec::Kind::kOpenSkyFile:
              play_opensky(run, o, out, stop);
              break;
          }
        } catch (...) {
          failure = std::current_exception();
        }
      });
  }
  out.wait_processed();
  sources_done = true;
  health.join();
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
  nlohmann::json summary;
  nlohmann::json sources = nlohmann::json::array();
  std::uint64_t records = 0, reports = 0, published = 0;
  surveillance::DropCounts all;
  for (const SourceRun& run : runs) {
    const SourceCounts c = run.counts();
    nlohmann::json s{{"source", run.spec.text},    {"records", c.records},
                     {"reports", c.reports},       {"samples", c.samples},
                     {"published", run.published}, {"rejected", dropped_json(c.drops)}};
    if (run.sbs) {
      s["other_lines"] = run.sbs->counts().other;
      s["aircraft"] = run.sbs->aircraft();
    } else if (run.opensky) {
      s["format"] = run.opensky->format;
    } else {
      const surveillance::AsterixCounts& a = run.asterix->counts();
      s["datagrams"] = a.datagrams;
      s["blocks"] = a.blocks;
      s["service_blocks"] = a.service_blocks;
      s["ended"] = a.ended;
    }
    const std::optional<double> p50 = common::nearest_rank(run.data_age_s, 0.5);
    const std::optional<double> p99 = common::nearest_rank(run.data_age_s, 0.99);
    s["data_age_s_p50"] = p50 ? nlohmann::json(*p50) : nlohmann::json(nullptr);
    s["data_age_s_p99"] = p99 ? nlohmann::json(*p99) : nlohmann::json(nullptr);
    if (p50) common::log_info("{}: data age p50 {:.2f} s, p99 {:.2f} s", run.spec.text, *p50, *p99);
    sources.push_back(std::move(s));
    records += c.records;
    reports += c.reports;
    published += run.published;
    for (std::size_t i = 0; i < surveillance::kDropKinds; ++i)
      all.by_reason.at(i) += c.drops.by_reason.at(i);
  }
  summary["records"] = records;
  summary["reports"] = reports;
  summary["tracks"] = out.tracks();
  summary["published"] = published;
  summary["rejected"] = dropped_json(all);
  summary["pace_stalls"] = out.pace_stalls();
  summary["sources"] = std::move(sources);
  summary["wall_s"] = std::chrono::duration<double>(Clock::now() - started).count();
  return summary.dump();
}

}  // namespace atc::gateway
