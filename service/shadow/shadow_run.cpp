// atc-shadow run's stages, each a real program (atc-gateway, atc-record, atc-replay,
// atc-advisor) on the run's private domain, and the counts that show nothing was lost.
#include "shadow_run.hpp"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "atc/common/child_process.hpp"
#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"
#include "atc/icd/utc_time.hpp"
#include "atc/recording/recording_reader.hpp"
#include "atc/recording/recording_schema.hpp"
#include "atc/shadow/time_shift.hpp"

namespace atc::shadow {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using common::ChildProcess;

constexpr const char* kSurveillanceRecorder = "atc-shadow-surveillance";
constexpr const char* kRecorder = "atc-shadow-recorder";
constexpr const char* kAdvisor = "atc-shadow-advisor";
/// Samples of one track come at most once a data second (the gateway's minimum interval): a
/// margin under it leaves at most one unread in a reader's keep-last-1 history. Near it, most
/// steps pass a data second, at which the advisor reports its progress at once (between
/// seconds, 20 ms apart at most: a feed of sub-second times, SBS-1's or the copies', would
/// otherwise go at 25 data seconds per second).
constexpr const char* kPaceMargin = "0.9";
/// The programs a feed is paced by report their progress to the millisecond: it waits on each
/// step of it, and the default (20 ms) makes a feed of sub-second times go at 50 steps a second.
constexpr const char* kProgressInterval = "0.001";
constexpr auto kStopGrace = std::chrono::seconds(20);

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The last non-empty line of a log, to say why a program failed.
std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

// Everything a child wrote on its standard output (read once it has exited).
std::string read_stdout(const ChildProcess& p) {
  std::string out;
  char buffer[4096];
  ssize_t n = 0;
  while ((n = ::read(p.stdout_fd(), buffer, sizeof buffer)) > 0)
    out.append(buffer, static_cast<std::size_t>(n));
  return out;
}

// The --json summary: the last line of a child's standard output.
nlohmann::json summary_of(const ChildProcess& p, const fs::path& log) {
  const std::string out = read_stdout(p);
  const std::size_t end = out.find_last_not_of('\n');
  const std::size_t begin = end == std::string::npos ? 0 : out.rfind('\n', end);
  const std::string line =
      end == std::string::npos ? "" : out.substr(begin == std::string::npos ? 0 : begin + 1);
  try {
    return nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception&) {
    throw std::runtime_error(p.name() + " printed no summary (its log: " + log.string() + ")");
  }
}

// A program that exited by itself: an input error (code 2) says what it found.
void check_exit(const ChildProcess& p, int code, const fs::path& log) {
  if (code == 0) return;
  const std::string why = p.name() + " exited with code " + std::to_string(code) + ": " +
                          last_line(log) + " (its log: " + log.string() + ")";
  if (code == 2) throw common::InputError(why);
  throw std::runtime_error(why);
}

// Waits for a program to exit by itself (checking `others` are still up, and `stop`).
int wait_for(ChildProcess& p, const std::vector<ChildProcess*>& others,
             const std::atomic<bool>& stop, const fs::path& dir) {
  while (true) {
    if (const std::optional<int> code = p.wait(std::chrono::milliseconds(200))) return *code;
    for (ChildProcess* o : others)
      if (const std::optional<int> code = o->poll())
        throw std::runtime_error(o->name() + " exited with code " + std::to_string(*code) +
                                 " while " + p.name() + " ran (logs in " + dir.string() + ")");
    if (stop.load()) throw std::runtime_error("stopped");
  }
}

// Stops a recorder and returns its summary.
nlohmann::json stop_recorder(ChildProcess& recorder, const fs::path& log) {
  // SIGTERM is its way to end: it commits the rest and prints its summary.
  check_exit(recorder, recorder.stop(kStopGrace), log);
  return summary_of(recorder, log);
}

struct TrackRows {
  std::uint64_t samples = 0, ends = 0;
};
TrackRows track_rows(const std::string& path) {
  const recording::RecordingReader reader(path);
  const recording::TableSchema* tables[] = {&recording::table_schema<icd::Track>()};
  recording::RecordingCursor rows = reader.read(tables, {});
  TrackRows n;
  while (const std::optional<recording::RecordedSample> row = rows.next())
    ++(row->disposed ? n.ends : n.samples);
  return n;
}

std::vector<std::string> dds_args(const ShadowRunOptions& o) {
  return {"--domain", std::to_string(o.domain), "--profile", o.profile};
}

void append(std::vector<std::string>& to, const std::vector<std::string>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

// atc-record into `path` as `instance`, reporting its progress for the feed paced by it.
std::vector<std::string> recorder_command(const ShadowRunOptions& o, const std::string& path,
                                          const char* instance) {
  std::vector<std::string> record{
      o.bin_dir + "/atc-record", "--out",           path,    "--instance", instance,
      "--progress-interval",     kProgressInterval, "--json"};
  append(record, dds_args(o));
  return record;
}

}  // namespace

nlohmann::ordered_json run_shadow(const ShadowRunOptions& o, const std::atomic<bool>& stop) {
  const Clock::time_point started = Clock::now();
  const fs::path dir(o.out_dir);
  fs::create_directories(dir);
  const std::string surveillance_db = (dir / "surveillance.db").string();
  const std::string recording_db = (dir / "recording.db").string();
  for (const std::string& f : {surveillance_db, recording_db})
    if (fs::exists(f)) throw common::InputError({f, 0, {}}, "exists: give a new --out directory");
  nlohmann::ordered_json run;

  // 1. The gateway's tracks of the sources, recorded as fast as the recorder takes them.
  common::log_info("the sources through atc-gateway into {}", surveillance_db);
  {
    const Clock::time_point t0 = Clock::now();
    const fs::path record_log = dir / "atc-record-surveillance.log";
    std::vector<std::string> record = recorder_command(o, surveillance_db, kSurveillanceRecorder);
    append(record, {"--topics", "atm/tracks"});
    ChildProcess recorder(record, {false, true, record_log.string()});
    const fs::path gateway_log = dir / "atc-gateway.log";
    std::vector<std::string> gateway{o.bin_dir + "/atc-gateway",
                                     "--fast",
                                     "--paced-by",
                                     kSurveillanceRecorder,
                                     "--pace-margin",
                                     kPaceMargin,
                                     "--wait-readers",
                                     "1",
                                     "--json"};
    append(gateway, dds_args(o));
    if (!o.gateway_config.empty()) append(gateway, {"--config", o.gateway_config});
    if (!o.sbs_timezone.empty()) append(gateway, {"--sbs-timezone", o.sbs_timezone});
    append(gateway, o.sources);
    ChildProcess gw(gateway, {false, true, gateway_log.string()});
    check_exit(gw, wait_for(gw, {&recorder}, stop, dir), gateway_log);
    const nlohmann::json published = summary_of(gw, gateway_log);
    const nlohmann::json recorded = stop_recorder(recorder, record_log);
    const TrackRows rows = track_rows(surveillance_db);
    const std::uint64_t samples = published.at("published").get<std::uint64_t>();
    if (rows.samples != samples)
      throw std::runtime_error("the gateway published " + std::to_string(samples) +
                               " samples and " + surveillance_db + " holds " +
                               std::to_string(rows.samples) + " (logs in " + dir.string() + ")");
    run["surveillance"] = {{"published", samples},
                           {"ended", rows.ends},
                           {"tracks", published.at("tracks")},
                           {"rejected", published.at("rejected")},
                           {"pace_stalls", published.at("pace_stalls")},
                           {"recorded", recorded.at("topics")},
                           {"wall_s", seconds_since(t0)}};
    common::log_info("{} samples of {} tracks recorded in {:.1f} s", samples,
                     published.at("tracks").get<std::uint64_t>(), seconds_since(t0));
  }

  // 2. Time-shifted copies join the real tracks.
  if (o.time_shift > 0) {
    TimeShiftSettings settings;
    settings.copies = o.time_shift;
    settings.seed = o.shift_seed;
    settings.minima = o.minima;
    const std::vector<ShiftedCopy> copies =
        add_time_shifted_copies(surveillance_db, settings,
                                {o.from ? icd::parse_utc(*o.from) : std::nullopt,
                                 o.to ? icd::parse_utc(*o.to) : std::nullopt});
    run["time_shift"] = {
        {"asked", o.time_shift}, {"planned", copies.size()}, {"seed", o.shift_seed}};
    common::log_info("{} of {} time-shifted copies planned (seed {})", copies.size(), o.time_shift,
                     o.shift_seed);
  }

  // 3. Replayed into atc-advisor, paced by it, every topic recorded.
  {
    const Clock::time_point t0 = Clock::now();
    const fs::path advisor_log = dir / "atc-advisor.log";
    // Replayed at any rate, a silence of the whole feed is seen in data time (--fast-time).
    std::vector<std::string> advisor{o.bin_dir + "/atc-advisor", "--instance",      kAdvisor,
                                     "--progress-interval",      kProgressInterval, "--fast-time"};
    append(advisor, dds_args(o));
    if (!o.advisor_config.empty()) append(advisor, {"--config", o.advisor_config});
    if (o.model) {
      if (o.model->empty())
        advisor.emplace_back("--no-model");
      else
        append(advisor, {"--model", *o.model});
    }
    ChildProcess adv(advisor, {false, false, advisor_log.string()});
    const fs::path record_log = dir / "atc-record.log";
    ChildProcess recorder(recorder_command(o, recording_db, kRecorder),
                          {false, true, record_log.string()});
    const fs::path replay_log = dir / "atc-replay.log";
    std::vector<std::string> replay{o.bin_dir + "/atc-replay", surveillance_db, "--topics",
                                    "atm/tracks", "--paced-by", kAdvisor,
                                    // The recorder keeps up too: every sample replayed is a row.
                                    "--paced-by", kRecorder, "--pace-margin", kPaceMargin,
                                    "--wait-readers", "2", "--json"};
    append(replay, dds_args(o));
    if (o.rate)
      append(replay, {"--rate", std::to_string(*o.rate)});
    else
      replay.emplace_back("--fast");
    if (o.from) append(replay, {"--from", *o.from});
    if (o.to) append(replay, {"--to", *o.to});
    common::log_info("replaying into atc-advisor ({}), recording {}",
                     o.rate ? "at " + std::to_string(*o.rate) + " times real time"
                            : std::string("as fast as it keeps up"),
                     recording_db);
    ChildProcess rp(replay, {false, true, replay_log.string()});
    check_exit(rp, wait_for(rp, {&adv, &recorder}, stop, dir), replay_log);
    const nlohmann::json replayed = summary_of(rp, replay_log);
    // The advisor has processed every sample (the replay waited for it); what it published on
    // them reaches the recorder a moment later.
    std::this_thread::sleep_for(std::chrono::seconds(1));
    check_exit(adv, adv.stop(kStopGrace), advisor_log);
    std::this_thread::sleep_for(std::chrono::seconds(1));
    const nlohmann::json recorded = stop_recorder(recorder, record_log);
    const nlohmann::json& tracks = replayed.at("topics").at("atm/tracks");
    const std::uint64_t written = tracks.at("written").get<std::uint64_t>();
    const std::uint64_t disposed = tracks.at("disposed").get<std::uint64_t>();
    const TrackRows rows = track_rows(recording_db);
    // Ends: the replay's disposes, and the tracks still alive at the window's end, unregistered
    // when its writer goes.
    if (rows.samples != written || rows.ends < disposed)
      throw std::runtime_error("the replay wrote " + std::to_string(written) +
                               " track samples and " + std::to_string(disposed) + " ends, and " +
                               recording_db + " holds " + std::to_string(rows.samples) + " and " +
                               std::to_string(rows.ends) + " (logs in " + dir.string() + ")");
    run["advisor"] = {{"replayed", tracks},
                      {"pace_stalls", replayed.at("pace_stalls")},
                      {"recorded", recorded.at("topics")},
                      {"wall_s", seconds_since(t0)}};
    common::log_info("{} track samples through atc-advisor in {:.1f} s", written,
                     seconds_since(t0));
  }
  if (o.time_shift > 0) copy_shifted_table(surveillance_db, recording_db);
  run["wall_s"] = seconds_since(started);
  return run;
}

}  // namespace atc::shadow
