// The SQLite recording: its tables as docs/ICD.md names them, every message read back as
// written, in data time order and windows, what survives a kill -9, and files that are not
// recordings refused with a message naming what is wrong.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "atc/recording/recording_error.hpp"
#include "atc/recording/recording_reader.hpp"
#include "atc/recording/recording_schema.hpp"
#include "atc/recording/recording_writer.hpp"

namespace atc::recording {
namespace {

constexpr std::int64_t kT0 = 1'533'110'400'000'000'000;  // 2018-08-01T08:00:00Z
constexpr std::int64_t kS = 1'000'000'000;

class Recording : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("atc-recording-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static RunInfo run() {
    return {"atc-record", "1.2.3", "abcdef", R"({"topics":["atm/tracks"]})", {"atm/tracks"}, kT0};
  }
  // Runs SQL on a recording as another tool would.
  static void tamper(const std::string& file, const std::string& sql) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    char* error = nullptr;
    const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
    EXPECT_EQ(rc, SQLITE_OK) << (error != nullptr ? error : "");
    sqlite3_free(error);
    sqlite3_close(db);
  }
  static std::string refusal(const std::string& file) {
    try {
      const RecordingReader reader(file);
      RecordingCursor rows = reader.read(all_tables(), {});
      while (rows.next()) {
      }
    } catch (const RecordingError& e) {
      return e.what();
    }
    return "no error";
  }

  std::filesystem::path dir_;
};

icd::Track track(const std::string& id, std::int64_t t_ns, double lat_deg) {
  return {id,
          "EIN12",
          0x4CA123,
          "A320",
          t_ns,
          lat_deg,
          -6.25,
          10972.8,
          7.62,
          231.5,
          271.25,
          -5.12,
          icd::TrackSource::kAdsb};
}

icd::FlightPlan plan(std::int64_t t_ns) {
  return {"EIN12", "A320", {{"DUB", 53.4, -6.2}, {"BOMBI", 53.9, -3.1}}, 1, 11277.6, 0.0,
          0.0,     t_ns};
}

icd::Advisory advisory(std::int64_t t_ns) {
  icd::Advisory a;
  a.conflict_id = "4CA123~4CA124";
  a.track_a = "4CA123";
  a.track_b = "4CA124";
  a.time_ns = t_ns;
  a.los_time_ns = t_ns + 300 * kS;
  a.basis = icd::Basis::kSearch;
  a.ranked.push_back({"4CA123", "EIN12", icd::CommandKind::kClimb, 609.6, 11582.4, "", 0, 0.5F,
                      true, 12000.0, 400.0, "EIN12 climb to FL380"});
  a.model_id = "0123456789ab";
  a.compute_us = 812;
  return a;
}

icd::ServiceHealth health(std::int64_t t_ns) {
  icd::ServiceHealth h;
  h.instance = "atc-advisor@test";
  h.time_ns = t_ns + 5;
  h.data_time_ns = t_ns;
  h.rejected_by_reason = {{"stale", 2}};
  h.state = icd::HealthState::kRunning;
  return h;
}

TEST_F(Recording, TablesAreTheIcdsWithTheIdlFieldNamesInOrder) {
  ASSERT_EQ(all_tables().size(), std::variant_size_v<Message>);
  EXPECT_EQ(all_tables()[0], &table_schema<icd::Track>());
  EXPECT_EQ(all_tables()[1], &table_schema<icd::FlightPlan>());
  EXPECT_EQ(all_tables()[2], &table_schema<icd::Clearance>());
  EXPECT_EQ(all_tables()[3], &table_schema<icd::Conflict>());
  EXPECT_EQ(all_tables()[4], &table_schema<icd::Advisory>());
  EXPECT_EQ(all_tables()[5], &table_schema<icd::ServiceHealth>());
  std::string names;
  for (const Column& c : table_schema<icd::Track>().fields) names += c.name + " ";
  EXPECT_EQ(names,
            "track_id callsign icao24 aircraft_type time_ns lat_deg lon_deg alt_m alt_quantum_m "
            "gs_mps track_deg vs_mps source ");
  EXPECT_EQ(table_schema<icd::Conflict>().data_time, "detected_time_ns");
  EXPECT_EQ(table_schema<icd::Clearance>().data_time, "issued_time_ns");
  EXPECT_EQ(find_table("atm/flight_plans"), &table_schema<icd::FlightPlan>());
  EXPECT_EQ(find_table("health"), &table_schema<icd::ServiceHealth>());
  EXPECT_EQ(find_table("atm/radar"), nullptr);
  const auto kind_of = [](const TableSchema& t, const std::string& name) {
    for (const Column& c : t.fields)
      if (c.name == name) return c.kind;
    ADD_FAILURE() << "no column " << name;
    return ColumnKind::kText;
  };
  EXPECT_EQ(kind_of(table_schema<icd::Track>(), "icao24"), ColumnKind::kInteger);
  EXPECT_EQ(kind_of(table_schema<icd::Track>(), "alt_m"), ColumnKind::kReal);
  EXPECT_EQ(kind_of(table_schema<icd::Track>(), "source"), ColumnKind::kText);
  EXPECT_EQ(kind_of(table_schema<icd::FlightPlan>(), "route"), ColumnKind::kJson);
  EXPECT_EQ(kind_of(table_schema<icd::Advisory>(), "ranked"), ColumnKind::kJson);
}

// data_time_of (atc-record's progress) reads the column each table is ordered and indexed by.
TEST_F(Recording, AMessagesDataTimeIsItsTablesDataTimeColumn) {
  icd::Clearance clearance;
  clearance.issued_time_ns = kT0 + 4 * kS;
  icd::Conflict conflict;
  conflict.detected_time_ns = kT0 + 2 * kS;
  const std::vector<Message> messages{track("4CA123", kT0 + 3 * kS, 53.3),
                                      plan(kT0 + kS),
                                      clearance,
                                      conflict,
                                      advisory(kT0 + 5 * kS),
                                      health(kT0 + 6 * kS)};
  for (const Message& m : messages) {
    const TableSchema& table =
        *std::visit([](const auto& x) { return &table_schema<std::decay_t<decltype(x)>>(); }, m);
    EXPECT_EQ(data_time_of(m), row_of(m).at(std::string(table.data_time)).get<std::int64_t>())
        << table.table;
  }
}

TEST_F(Recording, EveryMessageReadsBackAsWrittenInDataTimeOrder) {
  const std::string file = path("r.db");
  icd::Clearance clearance{
      "EIN12", "4CA123",     icd::CommandKind::kClimb, 609.6,           11582.4, "",
      0,       kT0 + 4 * kS, "4CA123~4CA124",          "atc-controller"};
  icd::Conflict conflict;
  conflict.conflict_id = "4CA123~4CA124";
  conflict.detected_time_ns = kT0 + 2 * kS;
  conflict.state = icd::ConflictState::kEnded;
  {
    RecordingWriter w(file, run());
    // Appended out of data time order, across tables.
    w.append(track("4CA123", kT0 + 3 * kS, 53.3), kT0 + 10, false);
    w.append(track("4CA123", kT0 + 1 * kS, 53.1), kT0 + 11, false);
    w.append(plan(kT0), kT0 + 12, false);
    w.append(advisory(kT0 + 2 * kS), kT0 + 13, false);
    w.append(conflict, kT0 + 14, false);
    w.append(conflict, kT0 + 15, true);
    w.append(clearance, kT0 + 16, false);
    w.append(health(kT0 + 3 * kS), kT0 + 17, false);
    w.commit(kT0 + 20);
    EXPECT_EQ(w.rows_committed(table_schema<icd::Track>()), 2U);
    EXPECT_EQ(w.rows_committed(table_schema<icd::Conflict>()), 2U);
  }
  const RecordingReader r(file);
  EXPECT_EQ(r.run().program, "atc-record");
  EXPECT_EQ(r.run().revision, "abcdef");
  EXPECT_EQ(r.run().topics, std::vector<std::string>{"atm/tracks"});
  EXPECT_EQ(r.run().model_id, "0123456789ab");
  EXPECT_EQ(r.run().start_ns, kT0);
  EXPECT_EQ(r.run().end_ns, kT0 + 20);
  RecordingCursor rows = r.read(all_tables(), {});
  std::vector<RecordedSample> got;
  while (std::optional<RecordedSample> s = rows.next()) got.push_back(std::move(*s));
  ASSERT_EQ(got.size(), 8U);
  EXPECT_EQ(std::get<icd::FlightPlan>(got[0].message), plan(kT0));
  EXPECT_EQ(std::get<icd::Track>(got[1].message), track("4CA123", kT0 + 1 * kS, 53.1));
  EXPECT_EQ(got[1].received_ns, kT0 + 11);
  // Three rows at kT0 + 2 s: in the order received.
  EXPECT_EQ(std::get<icd::Advisory>(got[2].message), advisory(kT0 + 2 * kS));
  EXPECT_EQ(std::get<icd::Conflict>(got[3].message), conflict);
  EXPECT_FALSE(got[3].disposed);
  EXPECT_EQ(std::get<icd::Conflict>(got[4].message), conflict);
  EXPECT_TRUE(got[4].disposed);
  EXPECT_EQ(std::get<icd::Track>(got[5].message), track("4CA123", kT0 + 3 * kS, 53.3));
  EXPECT_EQ(std::get<icd::ServiceHealth>(got[6].message), health(kT0 + 3 * kS));
  EXPECT_EQ(std::get<icd::Clearance>(got[7].message), clearance);
  EXPECT_EQ(got[7].data_time_ns, kT0 + 4 * kS);
}

TEST_F(Recording, AWindowKeepsTheRowsBetweenItsEnds) {
  const std::string file = path("w.db");
  {
    RecordingWriter w(file, run());
    for (int i = 0; i < 10; ++i) w.append(track("A", kT0 + i * kS, 50.0 + i), kT0 + i, false);
    w.commit(kT0);
  }
  const RecordingReader r(file);
  const DataWindow window{kT0 + 3 * kS, kT0 + 6 * kS};
  EXPECT_EQ(r.count(table_schema<icd::Track>(), window), 4U);
  EXPECT_EQ(r.count(table_schema<icd::Track>(), {kT0 + 8 * kS, std::nullopt}), 2U);
  EXPECT_EQ(r.count(table_schema<icd::FlightPlan>(), {}), 0U);
  const std::vector<const TableSchema*> tracks{&table_schema<icd::Track>()};
  RecordingCursor rows = r.read(tracks, window);
  std::vector<double> lats;
  while (std::optional<RecordedSample> s = rows.next())
    lats.push_back(std::get<icd::Track>(s->message).lat_deg);
  EXPECT_EQ(lats, (std::vector<double>{53.0, 54.0, 55.0, 56.0}));
}

TEST_F(Recording, AKilledRecorderLeavesEverythingUpToItsLastCommit) {
  const std::string file = path("killed.db");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    RecordingWriter w(file, run());
    for (int i = 0; i < 100; ++i) w.append(track("A", kT0 + i * kS, 50.0), kT0 + i, false);
    w.commit(kT0 + 100);
    for (int i = 100; i < 150; ++i) w.append(track("A", kT0 + i * kS, 50.0), kT0 + i, false);
    ::kill(::getpid(), SIGKILL);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  const RecordingReader r(file);
  EXPECT_EQ(r.count(table_schema<icd::Track>(), {}), 100U);
  EXPECT_EQ(r.run().end_ns, kT0 + 100);
}

TEST_F(Recording, AnExistingFileIsNeverWrittenOver) {
  const std::string file = path("taken.db");
  std::ofstream(file) << "precious";
  try {
    RecordingWriter w(file, run());
    ADD_FAILURE() << "an existing file was opened for recording";
  } catch (const RecordingError& e) {
    EXPECT_EQ(std::string(e.what()), file + ": exists: a recording is written to a new file");
  }
  std::ifstream in(file);
  std::string text;
  in >> text;
  EXPECT_EQ(text, "precious");
}

TEST_F(Recording, FilesThatAreNotRecordingsAreRefusedNamingWhatIsWrong) {
  EXPECT_EQ(refusal(path("absent.db")), path("absent.db") + ": no such file");
  const std::string text = path("text.db");
  std::ofstream(text) << "this is not a database, it is a text of some length to be sure\n";
  EXPECT_NE(refusal(text).find(text + ": is not an SQLite database"), std::string::npos)
      << refusal(text);
  const std::string other = path("other.db");
  tamper(other, "CREATE TABLE t (x INTEGER); PRAGMA user_version = 7;");
  EXPECT_EQ(refusal(other), other + ": is not a recording of format 1 (its user_version is 7)");

  const auto made = [&](const std::string& name) {
    std::string file = path(name);
    RecordingWriter w(file, run());
    w.append(track("A", kT0, 50.0), kT0, false);
    w.append(plan(kT0), kT0, false);
    w.commit(kT0);
    return file;
  };
  const std::string no_column = made("no_column.db");
  tamper(no_column, "ALTER TABLE tracks DROP COLUMN vs_mps");
  EXPECT_EQ(refusal(no_column), no_column + ": tracks: no column vs_mps");
  const std::string no_table = made("no_table.db");
  tamper(no_table, "DROP TABLE health");
  EXPECT_EQ(refusal(no_table), no_table + ": no table health");
  const std::string bad_enum = made("bad_enum.db");
  tamper(bad_enum, "UPDATE tracks SET source = 'SOURCE_MLAT'");
  EXPECT_EQ(refusal(bad_enum),
            bad_enum + ": tracks rowid 1: source: \"SOURCE_MLAT\" is not a name of TrackSource");
  const std::string bad_json = made("bad_json.db");
  tamper(bad_json, "UPDATE flight_plans SET route = '[{\"name\": '");
  EXPECT_NE(refusal(bad_json).find(bad_json + ": flight_plans rowid 1: route: is not JSON"),
            std::string::npos)
      << refusal(bad_json);
  const std::string no_run = made("no_run.db");
  tamper(no_run, "DELETE FROM run");
  EXPECT_EQ(refusal(no_run), no_run + ": run: has no row");
}

TEST_F(Recording, AUserQueriesItWithPlainSql) {
  const std::string file = path("q.db");
  {
    RecordingWriter w(file, run());
    w.append(track("4CA123", kT0, 53.5), kT0 + 7, false);
    w.append(track("4CA123", kT0, 53.5), kT0 + 8, true);
    w.commit(kT0);
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db,
                               "SELECT track_id, lat_deg, source, disposed FROM tracks "
                               "ORDER BY received_ns",
                               -1, &s, nullptr),
            SQLITE_OK);
  ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(s, 0)), "4CA123");
  EXPECT_DOUBLE_EQ(sqlite3_column_double(s, 1), 53.5);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(s, 2)), "SOURCE_ADSB");
  EXPECT_EQ(sqlite3_column_int(s, 3), 0);
  ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(s, 3), 1);
  EXPECT_EQ(sqlite3_step(s), SQLITE_DONE);
  sqlite3_finalize(s);
  sqlite3_close(db);
}

}  // namespace
}  // namespace atc::recording
