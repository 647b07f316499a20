// atc-shadow run on an hour of the OpenSky Switzerland day (../shared/realdata), with the Europe
// example and 20 time-shifted copies: the real programs on a private loopback domain, the
// recording holding every sample the gateway published, and the report's invariants.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "atc/common/child_process.hpp"
#include "atc/recording/recording_reader.hpp"
#include "atc/recording/recording_schema.hpp"
#include "atc/shadow/recorded_traffic.hpp"
#include "atc/shadow/shadow_report.hpp"
#include "atc/shadow/time_shift.hpp"
#include "atc/simulator/units.hpp"

namespace atc::shadow {
namespace {

namespace fs = std::filesystem;

const std::string kSwissDay =
    std::string(ATC_SHARED_DIR) + "/realdata/opensky_switzerland_2018/switzerland.json.gz";
const std::string kEurope = std::string(ATC_PROJECT_DIR) + "/deploy/config/advisor-europe.toml";

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The sample of `track` at or just before t_s.
const simulator::StateVector* state_at(const RecordedTraffic& traffic, const std::string& id,
                                       double t_s) {
  const std::optional<std::size_t> i = track_index(traffic, id);
  if (!i) return nullptr;
  const simulator::StateVector* at = nullptr;
  for (const simulator::StateVector& s : traffic.states[*i])
    if (s.t_s <= t_s) at = &s;
  return at;
}

TEST(ShadowRun, AnHourOfTheSwissDayKeepsEverySampleAndAddsUp) {
  if (!fs::exists(kSwissDay))
    GTEST_SKIP() << kSwissDay << " is absent: the real-data run is skipped";
  const fs::path dir = fs::temp_directory_path() / ("atc-shadow-run-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  common::ChildProcess run(
      {ATC_SHADOW_PROGRAM, "run", "opensky:" + kSwissDay, "--out", (dir / "out").string(),
       "--config", kEurope, "--from", "2018-08-01T12:00:00Z", "--to", "2018-08-01T13:00:00Z",
       "--time-shift", "20", "--shift-seed", "1", "--domain", std::to_string(ATC_SHADOW_DOMAIN),
       "--json"},
      {false, false, (dir / "atc-shadow.log").string()});
  const std::optional<int> code = run.wait(std::chrono::minutes(5));
  ASSERT_TRUE(code.has_value()) << "not done in 5 minutes (" << dir << ")";
  ASSERT_EQ(*code, 0) << "see " << dir / "atc-shadow.log";
  const fs::path out = dir / "out";

  // Every sample the gateway published is in its recording, and every one replayed in the
  // service's: atc-shadow checks both, and they are checked here again from the files.
  const nlohmann::json stages = read_json(out / "run.json");
  const recording::RecordingReader surveillance((out / "surveillance.db").string());
  const recording::RecordingReader recorded((out / "recording.db").string());
  const auto& tracks = recording::table_schema<icd::Track>();
  const std::uint64_t copied = stages.at("time_shift").at("planned").get<std::uint64_t>();
  EXPECT_GT(copied, 0U);
  const std::optional<std::vector<ShiftedCopy>> copies =
      read_shifted_copies((out / "surveillance.db").string());
  ASSERT_TRUE(copies.has_value());
  EXPECT_EQ(copies->size(), copied);
  const nlohmann::json& replayed = stages.at("advisor").at("replayed");
  std::uint64_t samples_recorded = 0;
  {
    const recording::TableSchema* t[] = {&tracks};
    recording::RecordingCursor rows = recorded.read(t, {});
    while (const auto row = rows.next())
      if (!row->disposed) ++samples_recorded;
  }
  EXPECT_EQ(samples_recorded, replayed.at("written").get<std::uint64_t>());
  const std::uint64_t published = stages.at("surveillance").at("published").get<std::uint64_t>();
  const std::uint64_t ended = stages.at("surveillance").at("ended").get<std::uint64_t>();
  EXPECT_GT(published, 100'000U) << "the whole day goes through the gateway";
  std::uint64_t copy_rows = 0;
  {
    const recording::TableSchema* t[] = {&tracks};
    recording::RecordingCursor rows = surveillance.read(t, {});
    std::set<std::string> ids;
    for (const ShiftedCopy& c : *copies) ids.insert(c.copy_id);
    while (const auto row = rows.next())
      if (ids.contains(std::get<icd::Track>(row->message).track_id)) ++copy_rows;
  }
  EXPECT_EQ(surveillance.count(tracks, {}), published + ended + copy_rows);

  // The report adds up, and says what it was judged by.
  const nlohmann::json report = read_json(out / "report.json");
  EXPECT_EQ(report.at("alerts").get<std::uint64_t>(),
            report.at("alerts_hit").get<std::uint64_t>() +
                report.at("alerts_valid").get<std::uint64_t>() +
                report.at("alerts_relevant").get<std::uint64_t>() +
                report.at("alerts_nuisance").get<std::uint64_t>());
  EXPECT_GT(report.at("alerts").get<std::uint64_t>(), 0U);
  EXPECT_EQ(report.at("actual_losses").get<std::uint64_t>(), 0U)
      << "no adjacent-level pair is a loss with the Europe example's tolerance";
  EXPECT_DOUBLE_EQ(report.at("minima").at("horizontal_m").get<double>(), 9260.0);
  EXPECT_GT(report.at("shifted_conflicts").get<std::uint64_t>(), 0U);
  EXPECT_TRUE(fs::exists(out / "report.html"));
  EXPECT_TRUE(fs::exists(out / "shifted.csv"));

  // No alert of a loss in progress at detection between aircraft level on adjacent levels.
  const auto shifted = read_shifted_copies((out / "recording.db").string());
  const RecordedTraffic traffic = read_traffic(recorded, {}, copy_ids_of(shifted));
  ReportSettings settings;
  settings.minima = {9260.0, 304.8, 30.48};
  const ShadowReport judged = evaluate(recorded, traffic, settings, shifted);
  std::size_t current = 0;
  for (const JudgedAlert& j : judged.alerts) {
    if (j.alert.predicted_loss_s > j.alert.detected_s) continue;
    ++current;
    const simulator::StateVector* a = state_at(traffic, j.alert.track_a, j.alert.detected_s);
    const simulator::StateVector* b = state_at(traffic, j.alert.track_b, j.alert.detected_s);
    ASSERT_TRUE(a != nullptr && b != nullptr) << j.alert.conflict_id;
    const bool level = std::abs(a->vs_mps) < 0.762 && std::abs(b->vs_mps) < 0.762;
    const double dh_ft = std::abs(a->alt_m - b->alt_m) / simulator::kFeetToMetres;
    EXPECT_FALSE(level && dh_ft > 800.0 && dh_ft < 1200.0)
        << j.alert.conflict_id << ": level " << dh_ft << " ft apart, alerted as a loss in progress";
  }
  std::cout << "current-loss alerts: " << current << " of " << judged.alerts.size() << '\n';
  fs::remove_all(dir);
}

}  // namespace
}  // namespace atc::shadow
