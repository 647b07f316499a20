// Bad input over real loopback DDS: atc-advisor rejects faulty track reports for every reason a
// writer can cause, counts them by reason in atm/health, logs each reason, and keeps running.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "atc/dds/bound_check.hpp"
#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "atm.h"
#include "health_watch.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using namespace std::chrono_literals;

constexpr std::int64_t kSecondNs = 1'000'000'000;
constexpr std::int64_t kHourNs = 3600 * kSecondNs;
constexpr std::int64_t kDayNs = 24 * kHourNs;
/// 2018-06-01T08:00:00Z: the data clock of a replay, far behind the wall clock (fine, ICD).
constexpr std::int64_t kStartNs = 1'527'840'000 * kSecondNs;
/// Between two writes: atm/tracks keeps the last sample per key, so the service must have taken
/// a report before the next one of the same track arrives.
constexpr auto kPause = 20ms;
constexpr double kEarthRadiusM = 6'371'000.0;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// An aircraft flying along a parallel (track 90 or 270 degrees) at constant level and speed.
struct Flight {
  std::string track_id;
  std::string callsign;
  std::uint32_t icao24 = 0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;  ///< at kStartNs
  double alt_m = 0.0;
  double gs_mps = 0.0;
  double track_deg = 0.0;
  atm::TrackSource source = atm::SOURCE_ADSB;
};

/// One surveillance report, its strings set through the bound check as a program sets them.
struct Report {
  atm::Track track;
  BoundCheck check;
};

Report report(const Flight& f, std::int64_t time_ns) {
  Report r;
  r.check.set(r.track.track_id(), f.track_id, "Track.track_id");
  r.check.set(r.track.callsign(), f.callsign, "Track.callsign");
  r.check.set(r.track.aircraft_type(), "A320", "Track.aircraft_type");
  r.track.icao24(f.icao24);
  r.track.time_ns(time_ns);
  const double t_s = static_cast<double>(time_ns - kStartNs) * 1e-9;
  const double east_m = f.gs_mps * std::sin(f.track_deg * std::numbers::pi / 180.0) * t_s;
  const double lat_rad = f.lat_deg * std::numbers::pi / 180.0;
  r.track.lat_deg(f.lat_deg);
  r.track.lon_deg(f.lon_deg +
                  east_m / (kEarthRadiusM * std::cos(lat_rad)) * 180.0 / std::numbers::pi);
  r.track.alt_m(f.alt_m);
  r.track.alt_quantum_m(f.source == atm::SOURCE_RADAR ? 30.48 : 7.62);
  r.track.gs_mps(f.gs_mps);
  r.track.track_deg(f.track_deg);
  r.track.vs_mps(0.0);
  r.track.source(f.source);
  return r;
}

/// A faulty report and the reason the service must give for rejecting it.
struct Fault {
  std::string reason;
  Report report;
};

/// The next radar track id ("SAC/SIC/number"): each faulty report has a key of its own, so that
/// none overwrites another before the service has taken it.
std::string radar_track_id(int& number) { return "8/10/" + std::to_string(number++); }

/// A report of a radar track not identified yet (no call sign, no 24-bit address).
Report radar_report(const std::string& track_id, std::int64_t time_ns) {
  const Flight radar{track_id, "", 0, 30.2, 114.3, 9200.0, 230.0, 90.0, atm::SOURCE_RADAR};
  return report(radar, time_ns);
}

/// The faulty reports of one round (0 or 1), in the order they are sent, for a data clock of
/// `clock_ns` (the good flights' newest time, `wall_ns` the wall clock). The checks run in the
/// order empty_id, nan, latlon, altitude, speed, time_backwards, time_ahead, wall_ahead: in
/// round 1 most reports also carry a fault that only a later check would find.
std::vector<Fault> faults(int round, const std::vector<Flight>& good, std::int64_t clock_ns,
                          std::int64_t wall_ns, int& number) {
  const bool second = round == 1;
  std::vector<Fault> out;
  const auto add = [&](const char* reason) -> atm::Track& {
    out.push_back({reason, radar_report(radar_track_id(number), clock_ns)});
    return out.back().report.track;
  };
  if (second) {
    add("nan").lat_deg(kInf);  // also outside [-90, 90]
  } else {
    add("nan").vs_mps(kNan);  // a field no range check looks at
  }
  if (second) {
    atm::Track& t = add("latlon");
    t.lon_deg(-180.5);
    t.alt_m(25'000.0);
  } else {
    add("latlon").lat_deg(90.5);
  }
  // A good flight's own track: the same time as its newest report, or a second before it.
  out.push_back({"time_backwards",
                 report(good.at(static_cast<std::size_t>(round)), clock_ns - round * kSecondNs)});
  if (second) {
    atm::Track& t = add("altitude");
    t.alt_m(-600.0);
    t.gs_mps(500.0);
  } else {
    add("altitude").alt_m(20'100.0);
  }
  if (second) {
    atm::Track& t = add("speed");
    t.gs_mps(-1.0);
    t.time_ns(clock_ns + kHourNs);
  } else {
    add("speed").gs_mps(401.0);
  }
  // 31 s is just over max_ahead_s (30 s, inclusive); wall + 2 days is also over max_wall_ahead_s.
  add("time_ahead").time_ns(second ? wall_ns + 2 * kDayNs : clock_ns + 31 * kSecondNs);
  out.push_back({"empty_id", radar_report("", clock_ns)});
  if (second) out.back().report.track.alt_m(kNan);
  return out;
}

std::map<std::string, std::uint64_t> counts_by_reason(const atm::ServiceHealth& h) {
  std::map<std::string, std::uint64_t> counts;
  for (const atm::ReasonCount& rc : h.rejected_by_reason())
    counts[rc.reason().to_string()] += rc.count();
  return counts;
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// too_long is not sent here: a conforming writer cannot put an over-long string on the wire
// (our Writer refuses it, the generated fixed_string truncates it). too_long_test.cpp sends them
// from a writer that declares the strings unbounded.
TEST(AdvisorInput, EveryRejectionReasonIsCountedAndTheServiceKeepsRunning) {
  const int domain = domain_id(kAdvisorBadInput);
  Participant feed(local_options(domain));
  Writer<atm::Track> tracks(feed);
  Reader<atm::ServiceHealth> health(feed);
  const std::string d = std::to_string(domain);
  Child advisor({ATC_ADVISOR_PATH, "--domain", d, "--profile", "local", "--model", ATC_MODEL_PATH,
                 "--log-level", "info"},
                {"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR});
  ASSERT_TRUE(tracks.wait_for_readers(1, 20s)) << "atc-advisor did not come up";
  // Best effort: a report is dropped until the service's reader has matched this writer too,
  // which its log says (discovery either way round takes its own time).
  bool reader_matched = false;
  for (std::string line; !reader_matched && advisor.read_error_line(line, 20s);)
    reader_matched = line == advisor_matched_line("atm/tracks");
  ASSERT_TRUE(reader_matched) << "the service's atm/tracks reader did not match this writer";

  HealthWatch watch(health);
  const atm::ServiceHealth& last = watch.last();
  // A health sample received: the service has discovered this participant too.
  ASSERT_TRUE(watch.until([](const atm::ServiceHealth&) { return true; })) << "no atm/health";
  ASSERT_EQ(last.samples_received(), 0U) << "someone else feeds domain " << d;

  std::map<std::string, std::uint64_t> sent;  // rejection reason -> faulty reports sent
  std::uint64_t good_sent = 0;
  const auto send = [&](const Report& r) {
    const WriteResult written = tracks.write(r.track, r.check);
    EXPECT_TRUE(written.ok()) << written.message;
    std::this_thread::sleep_for(kPause);
  };
  const auto send_fault = [&](const Fault& f) {
    send(f.report);
    ++sent[f.reason];
  };
  const std::vector<Flight> good{
      {"780A3B", "CCA1234", 0x780A3B, 30.0, 114.0, 8900.0, 230.0, 90.0},
      {"7804C2", "CES5678", 0x7804C2, 30.4, 114.8, 9500.0, 230.0, 270.0}};
  std::int64_t clock_ns = kStartNs;
  const auto fly = [&] {
    for (const Flight& f : good) send(report(f, clock_ns));
    good_sent += good.size();
  };

  // While the picture is empty there is no data clock, so only the wall clock bounds a report.
  const std::int64_t wall_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::system_clock::now().time_since_epoch())
                                   .count();
  int number = 101;
  for (const std::int64_t ahead_ns : {25 * kHourNs, 30 * kDayNs}) {
    Report r = radar_report(radar_track_id(number), clock_ns);
    r.track.time_ns(wall_ns + ahead_ns);
    send_fault({"wall_ahead", r});
  }
  fly();
  ASSERT_TRUE(watch.until([&](const atm::ServiceHealth& h) { return h.tracks() == good.size(); }))
      << "the good flights are not in the picture: " << last.tracks() << " tracks";

  for (int round = 0; round < 2; ++round) {
    clock_ns += kSecondNs;
    fly();
    for (const Fault& f : faults(round, good, clock_ns, wall_ns, number)) send_fault(f);
  }
  std::uint64_t faults_sent = 0;
  for (const auto& [reason, n] : sent) faults_sent += n;

  const std::uint64_t after_faults = good_sent + faults_sent;
  EXPECT_TRUE(watch.until([&](const atm::ServiceHealth& h) {
    return h.samples_received() == after_faults;
  })) << last.samples_received()
      << " samples received of " << after_faults << " sent";
  EXPECT_EQ(counts_by_reason(last), sent);
  EXPECT_EQ(last.rejected_samples(), faults_sent);
  EXPECT_EQ(last.samples_processed(), after_faults);
  EXPECT_EQ(last.tracks(), good.size());
  EXPECT_EQ(last.data_time_ns(), clock_ns);
  ASSERT_FALSE(advisor.poll().has_value()) << "atc-advisor exited: " << advisor.stderr_text();

  // After the bad input: health still comes, and the next good reports are accepted.
  clock_ns += kSecondNs;
  fly();
  EXPECT_TRUE(watch.until([&](const atm::ServiceHealth& h) {
    return h.samples_received() == after_faults + good.size();
  })) << last.samples_received()
      << " samples received of " << after_faults + good.size();
  EXPECT_EQ(last.rejected_samples(), faults_sent);
  EXPECT_EQ(last.tracks(), good.size());
  EXPECT_EQ(last.data_time_ns(), clock_ns);
  EXPECT_EQ(last.state(), atm::HEALTH_RUNNING) << last.state_reason().to_string();
  EXPECT_FALSE(advisor.poll().has_value());

  advisor.signal(SIGTERM);
  const int exit_code = advisor.wait(5s);
  const std::string log = advisor.stderr_text();
  EXPECT_EQ(exit_code, 0) << log;
  // Logged once per reason per minute: one line each in a run this short.
  for (const auto& [reason, n] : sent)
    EXPECT_EQ(occurrences(log, "track samples rejected (" + reason + ")"), 1U) << log;
}

}  // namespace
}  // namespace atc::dds::test
