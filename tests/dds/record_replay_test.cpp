// atc-record and atc-replay as child processes on loopback domains: every sample written to the
// ICD topics (tracks, a flight plan, an advisory and their ends) is a row of the recording, and
// comes back on another domain on its data clock, in data time order, disposes included; a
// window of data time; a recorder killed with SIGKILL leaves a recording that opens and holds
// what it had committed; bad files and options exit 2 naming what is wrong.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "atc/recording/recording_reader.hpp"
#include "atc/recording/recording_writer.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using namespace std::chrono_literals;

const std::vector<std::string> kEnv{"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR};
constexpr std::int64_t kT0 = 1'533'110'400'000'000'000;  // 2018-08-01T08:00:00Z
constexpr std::int64_t kS = 1'000'000'000;

class RecordReplay : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("atc-record-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Waits until the recorder's reader of each topic logs its writer matched: with the writer's
  // own match, nothing it sends is missed (either side may see the match first).
  static void wait_for_matches(Child& recorder, std::vector<std::string> topics) {
    std::string line;
    const auto deadline = std::chrono::steady_clock::now() + 15s;
    while (!topics.empty() && std::chrono::steady_clock::now() < deadline &&
           recorder.read_error_line(line, 1s)) {
      std::erase_if(topics, [&](const std::string& t) {
        return line.find(t + ": 1 writer matched") != std::string::npos;
      });
    }
    ASSERT_TRUE(topics.empty()) << "no match logged for " << topics.front();
  }

  static nlohmann::json last_json_line(Child& child) {
    std::string line, last;
    while (child.read_line(line, 200ms)) last = line;
    return nlohmann::json::parse(last);
  }

  std::filesystem::path dir_;
};

icd::Track track(const std::string& id, std::int64_t t_ns) {
  return {id,
          "CS" + id,
          0x400000U + static_cast<std::uint32_t>(id.back()),
          "A320",
          t_ns,
          45.0 + static_cast<double>(t_ns - kT0) / kS * 0.01,
          16.0,
          10972.8,
          7.62,
          230.0,
          90.0,
          0.0,
          icd::TrackSource::kAdsb};
}

// "AC1@3" for AC1's sample at kT0 + 3 s: what a failure prints.
std::vector<std::string> names_of(const std::vector<icd::Track>& tracks) {
  std::vector<std::string> out;
  out.reserve(tracks.size());
  for (const icd::Track& t : tracks)
    out.push_back(t.track_id + "@" + std::to_string(static_cast<double>(t.time_ns - kT0) / kS));
  return out;
}

icd::FlightPlan plan() {
  return {"CSAC1", "A320", {{"ABC", 45.0, 16.0}, {"DEF", 45.0, 17.0}}, 1, 10972.8, 0.0, 0.0, kT0};
}

icd::Advisory advisory(icd::ConflictState state) {
  icd::Advisory a;
  a.conflict_id = "AC1~AC2";
  a.track_a = "AC1";
  a.track_b = "AC2";
  a.time_ns = kT0 + 4 * kS;
  a.los_time_ns = kT0 + 300 * kS;
  a.state = state;
  a.ranked.push_back({"AC1", "CSAC1", icd::CommandKind::kClimb, 609.6, 11582.4, "", 0, 0.5F, true,
                      12000.0, 400.0, "CSAC1 climb to FL380"});
  a.model_id = "0123456789ab";
  return a;
}

TEST_F(RecordReplay, EverySampleIsARowAndComesBackOnItsDataClock) {
  const std::string file = path("traffic.db");
  std::vector<icd::Track> written;
  {
    const int domain = domain_id(kRecord);
    Participant p(local_options(domain));
    Writer<icd::Track> tracks(p);
    Writer<icd::FlightPlan> plans(p);
    Writer<icd::Advisory> advisories(p);
    Child recorder({ATC_RECORD_PATH, "--out", file, "--domain", std::to_string(domain), "--profile",
                    "local", "--json"},
                   kEnv);
    ASSERT_TRUE(tracks.wait_for_readers(1, 10s));
    ASSERT_TRUE(plans.wait_for_readers(1, 10s));
    ASSERT_TRUE(advisories.wait_for_readers(1, 10s));
    ASSERT_NO_FATAL_FAILURE(
        wait_for_matches(recorder, {"atm/tracks", "atm/flight_plans", "atm/advisories"}));
    ASSERT_TRUE(plans.write(plan()).ok());
    for (int i = 0; i < 10; ++i) {
      for (const std::string id : {"AC1", "AC2", "AC3"}) {
        written.push_back(track(id, kT0 + i * kS));
        ASSERT_TRUE(tracks.write(written.back()).ok());
        std::this_thread::sleep_for(5ms);
      }
      if (i == 4) {
        ASSERT_TRUE(advisories.write(advisory(icd::ConflictState::kPredicted)).ok());
      }
    }
    ASSERT_TRUE(advisories.end_instance(advisory(icd::ConflictState::kEnded)).ok());
    ASSERT_TRUE(tracks.dispose_instance(track("AC2", 0)).ok());
    std::this_thread::sleep_for(1500ms);  // three commits
    recorder.signal(SIGINT);
    ASSERT_EQ(recorder.wait(10s), 0) << recorder.stderr_text();
    const nlohmann::json summary = last_json_line(recorder);
    const nlohmann::json& t = summary.at("topics");
    EXPECT_EQ(t.at("atm/tracks").at("rows"), 31) << summary.dump();  // 30 samples, 1 dispose
    EXPECT_EQ(t.at("atm/tracks").at("received"), 31) << summary.dump();
    // The unregisters after the disposes of AC2 and of the advisory.
    EXPECT_EQ(summary.at("unknown_state_changes"), 2) << summary.dump();
    EXPECT_EQ(t.at("atm/flight_plans").at("rows"), 1) << summary.dump();
    // The advisory, its ended sample, its dispose (the unregister after it is of an instance
    // already ended: counted, not a row).
    EXPECT_EQ(t.at("atm/advisories").at("rows"), 3) << summary.dump();
    EXPECT_EQ(t.at("atm/health").at("rows"), 0) << summary.dump();
    EXPECT_GT(summary.at("file_bytes"), 0);
  }

  // The file as the ICD says: plain rows, in data time order.
  {
    const recording::RecordingReader r(file);
    EXPECT_EQ(r.run().program, "atc-record");
    EXPECT_EQ(r.run().model_id, "0123456789ab");
    EXPECT_EQ(r.run().topics.size(), 6U);
    const std::vector<const recording::TableSchema*> tables{&recording::table_schema<icd::Track>()};
    recording::RecordingCursor rows = r.read(tables, {});
    std::vector<icd::Track> got;
    int disposed = 0;
    while (const auto row = rows.next()) {
      if (row->disposed) {
        ++disposed;
        EXPECT_EQ(std::get<icd::Track>(row->message), track("AC2", kT0 + 9 * kS));
      } else {
        got.push_back(std::get<icd::Track>(row->message));
      }
    }
    EXPECT_EQ(names_of(got), names_of(written));
    EXPECT_EQ(got, written);
    EXPECT_EQ(disposed, 1);
  }

  // Played to another domain at 4 times real time.
  const int domain = domain_id(kReplay);
  Participant q(local_options(domain));
  // Readers that keep every change: a replay writes an instance's last sample and its dispose
  // (or an advisory, its end and dispose, of one data time) one right after the other.
  Reader<icd::Track> tracks(q, detail::kMaxHistoryDepth);
  Reader<icd::FlightPlan> plans(q, detail::kMaxHistoryDepth);
  Reader<icd::Advisory> advisories(q, detail::kMaxHistoryDepth);
  Child replay({ATC_REPLAY_PATH, file, "--domain", std::to_string(domain), "--profile", "local",
                "--rate", "4", "--wait-readers", "1", "--topics",
                "atm/tracks,atm/flight_plans,atm/advisories", "--json"},
               kEnv);
  std::vector<icd::Track> heard;
  std::vector<std::string> ended_tracks;
  std::vector<icd::ConflictState> advisory_states;
  bool advisory_disposed = false;
  std::vector<icd::FlightPlan> heard_plans;
  const auto take_all = [&] {
    for (const auto& r : tracks.take(1ms)) {
      if (r.meta.valid_data)
        heard.push_back(r.data);
      else if (r.meta.state == InstanceState::kDisposed && r.known)  // not the unregister after
        ended_tracks.push_back(r.data.track_id);
    }
    for (const auto& r : plans.take(0ms))
      if (r.meta.valid_data) heard_plans.push_back(r.data);
    for (const auto& r : advisories.take(0ms)) {
      if (r.meta.valid_data) advisory_states.push_back(r.data.state);
      if (r.meta.state == InstanceState::kDisposed) advisory_disposed = true;
    }
  };
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (!replay.poll() && std::chrono::steady_clock::now() < deadline) take_all();
  ASSERT_EQ(replay.wait(10s), 0) << replay.stderr_text();
  std::this_thread::sleep_for(200ms);
  take_all();
  EXPECT_EQ(names_of(heard), names_of(written));
  EXPECT_EQ(heard, written);
  EXPECT_EQ(ended_tracks, std::vector<std::string>{"AC2"});
  EXPECT_EQ(heard_plans, std::vector<icd::FlightPlan>{plan()});
  EXPECT_EQ(advisory_states, (std::vector<icd::ConflictState>{icd::ConflictState::kPredicted,
                                                              icd::ConflictState::kEnded}));
  EXPECT_TRUE(advisory_disposed);
  const nlohmann::json summary = last_json_line(replay);
  EXPECT_EQ(summary.at("topics").at("atm/tracks").at("written"), 30) << summary.dump();
  EXPECT_EQ(summary.at("topics").at("atm/tracks").at("disposed"), 1) << summary.dump();
  EXPECT_EQ(summary.at("first_data_time_ns"), kT0);
  EXPECT_EQ(summary.at("last_data_time_ns"), kT0 + 9 * kS);
  // 9 s of data at 4 times real time.
  EXPECT_GE(summary.at("wall_s").get<double>(), 9.0 / 4.0) << summary.dump();

  // A window of data time, as fast as it goes.
  Child window(
      {ATC_REPLAY_PATH, file, "--domain", std::to_string(domain), "--profile", "local", "--fast",
       "--from", "2018-08-01T08:00:03Z", "--to", "2018-08-01T08:00:05Z", "--json"},
      kEnv);
  ASSERT_EQ(window.wait(20s), 0) << window.stderr_text();
  const nlohmann::json windowed = last_json_line(window);
  EXPECT_EQ(windowed.at("topics").at("atm/tracks").at("written"), 9) << windowed.dump();
  EXPECT_EQ(windowed.at("first_data_time_ns"), kT0 + 3 * kS);
  EXPECT_EQ(windowed.at("last_data_time_ns"), kT0 + 5 * kS);
}

// Paced by a consumer whose reader keeps one sample per instance, as atc-advisor's does: a
// track's last sample and its dispose, of one data time, are not sent together (the dispose
// would take the sample's place unread, the consumer's progress never reach it, and the replay
// stall on the gap after it: 38 times in the Swiss day with 200 time-shifted copies).
TEST_F(RecordReplay, PacedAReadersLastSampleComesBeforeItsDispose) {
  const std::string file = path("paced.db");
  {
    recording::RecordingWriter w(file, {"test", "0", "", "{}", {"atm/tracks"}, kT0});
    const std::int64_t third = kS / 3;
    for (const std::int64_t t : {0, 1, 2}) {
      w.append(track("AC1", kT0 + t * kS), kT0 + t * kS, false);
      w.append(track("AC2", kT0 + t * kS + third), kT0 + t * kS + third, false);
    }
    w.append(track("AC2", kT0 + 2 * kS + third), kT0 + 2 * kS + third + 1, true);
    for (const std::int64_t t : {10, 11}) w.append(track("AC1", kT0 + t * kS), kT0 + t * kS, false);
    w.commit(kT0 + 12 * kS);
  }
  const int domain = domain_id(kReplayPaced);
  Participant p(local_options(domain));
  Reader<icd::Track> tracks(p);  // one sample per instance
  Writer<icd::ServiceHealth> health(p);
  icd::ServiceHealth progress;
  progress.instance = "consumer";
  progress.state = icd::HealthState::kRunning;
  ASSERT_TRUE(health.write(progress).ok());
  Child replay(
      {ATC_REPLAY_PATH, file, "--domain", std::to_string(domain), "--profile", "local", "--fast",
       "--paced-by", "consumer", "--topics", "atm/tracks", "--wait-readers", "1", "--json"},
      kEnv);
  std::vector<icd::Track> heard;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (!replay.poll() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(50ms);  // a consumer busy between its takes
    for (const auto& r : tracks.take(0ms))
      if (r.meta.valid_data) {
        heard.push_back(r.data);
        progress.processed_through_ns = std::max(progress.processed_through_ns, r.data.time_ns);
      }
    ASSERT_TRUE(health.write(progress).ok());
  }
  ASSERT_EQ(replay.wait(10s), 0) << replay.stderr_text();
  EXPECT_NE(std::find_if(heard.begin(), heard.end(),
                         [](const icd::Track& t) {
                           return t.track_id == "AC2" && t.time_ns == kT0 + 2 * kS + kS / 3;
                         }),
            heard.end())
      << "AC2's last sample was not taken: " << testing::PrintToString(names_of(heard));
  const nlohmann::json summary = last_json_line(replay);
  EXPECT_EQ(summary.at("pace_stalls"), 0) << summary.dump();
  EXPECT_EQ(summary.at("topics").at("atm/tracks").at("disposed"), 1) << summary.dump();
}

TEST_F(RecordReplay, ARecorderKilledMidwayLeavesWhatItHadCommitted) {
  const std::string file = path("killed.db");
  const int domain = domain_id(kRecordKilled);
  Participant p(local_options(domain));
  Writer<icd::Track> tracks(p);
  Child recorder({ATC_RECORD_PATH, "--out", file, "--domain", std::to_string(domain), "--profile",
                  "local", "--topics", "atm/tracks"},
                 kEnv);
  ASSERT_TRUE(tracks.wait_for_readers(1, 10s));
  ASSERT_NO_FATAL_FAILURE(wait_for_matches(recorder, {"atm/tracks"}));
  int written = 0;
  for (; written < 200; ++written) {
    ASSERT_TRUE(tracks.write(track("AC1", kT0 + written * kS / 10)).ok());
    std::this_thread::sleep_for(10ms);
  }
  recorder.signal(SIGKILL);
  EXPECT_EQ(recorder.wait(10s), -1);
  const recording::RecordingReader r(file);
  EXPECT_EQ(r.run().topics, std::vector<std::string>{"atm/tracks"});
  const std::uint64_t rows = r.count(recording::table_schema<icd::Track>(), {});
  // Two seconds of samples, committed every half second: the first second and more is there.
  EXPECT_GT(rows, 100U);
  EXPECT_LE(rows, 200U);
  // ... as the first samples written, none skipped.
  const std::vector<const recording::TableSchema*> tables{&recording::table_schema<icd::Track>()};
  recording::RecordingCursor cursor = r.read(tables, {});
  std::int64_t expected_ns = kT0;
  while (const auto row = cursor.next()) {
    EXPECT_EQ(std::get<icd::Track>(row->message).time_ns, expected_ns);
    expected_ns += kS / 10;
  }
}

TEST_F(RecordReplay, BadFilesAndOptionsExit2NamingWhatIsWrong) {
  const auto refused = [](const std::vector<std::string>& argv, const std::string& expected) {
    Child c(argv, kEnv);
    EXPECT_EQ(c.wait(20s), 2) << argv[1];
    const std::string err = c.stderr_text();
    EXPECT_NE(err.find(expected), std::string::npos) << err;
  };
  const std::string text = path("notes.txt");
  std::ofstream(text) << "not a recording, only a few words of text in a file of its own\n";
  refused({ATC_REPLAY_PATH, text}, text + ": is not an SQLite database");
  refused({ATC_REPLAY_PATH, path("absent.db")}, path("absent.db") + ": no such file");
  refused({ATC_RECORD_PATH, "--out", text},
          text + ": exists: a recording is written to a new file");
  refused({ATC_RECORD_PATH, "--out", path("new.db"), "--topics", "atm/tracks,atm/radar"},
          "--topics: \"atm/radar\" is not a topic");
  EXPECT_FALSE(std::filesystem::exists(path("new.db")));
  refused({ATC_REPLAY_PATH, text, "--from", "2018-08-01 08:00"},
          "--from \"2018-08-01 08:00\": not an ISO 8601 UTC time");
  refused({ATC_REPLAY_PATH, text, "--from", "2018-08-01T09:00:00Z", "--to", "2018-08-01T08:00:00Z"},
          "--from 2018-08-01T09:00:00Z is after --to 2018-08-01T08:00:00Z");
  refused({ATC_REPLAY_PATH, text, "--rate", "2", "--fast"}, "excludes");
}

}  // namespace
}  // namespace atc::dds::test
