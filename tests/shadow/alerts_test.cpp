// Alerts from a hand-made recording whose answers are known: each conflict id one alert from its
// first publication to its ENDED one, raised again within 60 s the same alert, its ENDED timed
// by the recording's data clock; a hit, a valid alert (a climb removed the loss), a relevant
// one, a nuisance; a late alert's loss missed.
#include "atc/shadow/alerts.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atc/recording/recording_writer.hpp"
#include "atc/shadow/recorded_traffic.hpp"
#include "atc/shadow/report_files.hpp"
#include "atc/shadow/shadow_report.hpp"
#include "atc/simulator/geodesy.hpp"
#include "recorded_conflicts.hpp"

namespace atc::shadow {
namespace {

constexpr std::int64_t kS = 1'000'000'000;
constexpr std::int64_t kT0 = 1'533'099'600 * kS;  // 2018-08-01T05:00:00Z
constexpr std::int64_t kLag = kS / 10;            // the recorder hears a sample 0.1 s late
constexpr double kLevelM = 11'000.0;
constexpr simulator::LatLon kOrigin{47.0, 8.0};

// A track flying from `start` on `course_deg` at 200 m/s, sampled every 4 s from 0 to 600 s,
// level, or climbing at 5 m/s from `climb_from_s`.
void fly(recording::RecordingWriter& w, const std::string& id, simulator::LatLon start,
         double course_deg, double climb_from_s = 1e9) {
  for (int t = 0; t <= 600; t += 4) {
    icd::Track s;
    s.track_id = id;
    s.time_ns = kT0 + t * kS;
    const simulator::LatLon p = simulator::destination(start, course_deg, 200.0 * t);
    s.lat_deg = p.lat_deg;
    s.lon_deg = p.lon_deg;
    const bool climbing = t > climb_from_s;
    s.alt_m = kLevelM + (climbing ? 5.0 * (t - climb_from_s) : 0.0);
    s.vs_mps = climbing ? 5.0 : 0.0;
    s.alt_quantum_m = 7.62;
    s.gs_mps = 200.0;
    s.track_deg = course_deg;
    w.append(s, s.time_ns + kLag, false);
  }
}

void publish(recording::RecordingWriter& w, const std::string& a, const std::string& b,
             double detected_s, double los_s, double los_end_s, icd::ConflictState state,
             double at_s) {
  ::atc::test::append_conflict(w, kT0, kLag, a, b, detected_s, los_s, los_end_s, state, at_s);
}

class AlertsOfARecording : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = std::filesystem::temp_directory_path() /
            ("atc-shadow-alerts-" + std::to_string(::getpid()) + ".db");
    std::filesystem::remove(path_);
    recording::RecordingWriter w(path_, {"test", "0", "", "{}", {}, kT0});
    // AAA and BBB head-on, 120 km apart: in loss (under 10 km) from 276 s to 324 s.
    fly(w, "AAA", kOrigin, 90.0);
    fly(w, "BBB", simulator::destination(kOrigin, 90.0, 120'000.0), 270.0);
    // CCC and DDD on parallel tracks 12 km apart: within 15 km all along, never in loss.
    fly(w, "CCC", simulator::destination(kOrigin, 0.0, 50'000.0), 90.0);
    fly(w, "DDD", simulator::destination(kOrigin, 0.0, 62'000.0), 90.0);
    // GGG and HHH head-on 100 km south, but GGG climbs from 200 s: 380 m above HHH by 276 s.
    fly(w, "GGG", simulator::destination(kOrigin, 180.0, 50'000.0), 90.0, 200.0);
    fly(w, "HHH",
        simulator::destination(simulator::destination(kOrigin, 180.0, 50'000.0), 90.0, 120'000.0),
        270.0);
    // EEE and FFF far apart.
    fly(w, "EEE", simulator::destination(kOrigin, 180.0, 100'000.0), 90.0);
    fly(w, "FFF", simulator::destination(kOrigin, 180.0, 200'000.0), 90.0);
    using enum icd::ConflictState;
    // AAA~BBB: detected 60 s before its loss only (late), ended after it.
    publish(w, "AAA", "BBB", 216.0, 276.0, 324.0, kPredicted, 216.0);
    publish(w, "AAA", "BBB", 216.0, 277.0, 323.0, kPredicted, 220.0);
    publish(w, "AAA", "BBB", 216.0, 277.0, 323.0, kEnded, 330.0);
    // CCC~DDD: raised, ended, raised again 40 s later (the same alert), ended.
    publish(w, "CCC", "DDD", 100.0, 400.0, 420.0, kPredicted, 100.0);
    publish(w, "CCC", "DDD", 100.0, 400.0, 420.0, kEnded, 150.0);
    publish(w, "CCC", "DDD", 190.0, 410.0, 430.0, kPredicted, 190.0);
    publish(w, "CCC", "DDD", 190.0, 410.0, 430.0, kEnded, 200.0);
    // GGG~HHH: detected before GGG's climb, which removed the loss.
    publish(w, "GGG", "HHH", 150.0, 276.0, 324.0, kPredicted, 150.0);
    publish(w, "GGG", "HHH", 150.0, 276.0, 324.0, kEnded, 240.0);
    // EEE~FFF: raised twice, 100 s apart: two alerts; the second never ends.
    publish(w, "EEE", "FFF", 10.0, 300.0, 310.0, kPredicted, 10.0);
    publish(w, "EEE", "FFF", 10.0, 300.0, 310.0, kEnded, 20.0);
    publish(w, "EEE", "FFF", 120.0, 400.0, 410.0, kPredicted, 120.0);
    // The advice for GGG~HHH: GGG to climb, verified (GGG did climb, at 200 s).
    icd::Advisory advice;
    advice.conflict_id = "GGG~HHH";
    advice.track_a = "GGG";
    advice.track_b = "HHH";
    advice.time_ns = kT0 + 150 * kS;
    advice.compute_us = 2400;
    advice.model_id = "0123456789ab";
    icd::Resolution climb;
    climb.track_id = "GGG";
    climb.kind = icd::CommandKind::kClimb;
    climb.change = 300.0;
    climb.verified = true;
    advice.ranked.push_back(climb);
    w.append(advice, advice.time_ns + kLag, false);
    // The advice for AAA~BBB: BBB to descend, not verified (neither aircraft manoeuvred),
    // computed from the picture of 206 s (one update older than the sample that raised the
    // conflict at 216 s), then republished slower at 220 s.
    advice.conflict_id = "AAA~BBB";
    advice.track_a = "AAA";
    advice.track_b = "BBB";
    advice.time_ns = kT0 + 206 * kS;
    advice.compute_us = 1800;
    advice.ranked.front().track_id = "BBB";
    advice.ranked.front().kind = icd::CommandKind::kDescend;
    advice.ranked.front().verified = false;
    w.append(advice, kT0 + 216 * kS + kLag, false);
    advice.time_ns = kT0 + 220 * kS;
    advice.compute_us = 9000;
    w.append(advice, advice.time_ns + kLag, false);
    // The advice for each of EEE~FFF's two alerts: the second's from the picture of 115 s.
    advice.conflict_id = "EEE~FFF";
    advice.track_a = "EEE";
    advice.track_b = "FFF";
    advice.ranked.front().track_id = "EEE";
    advice.time_ns = kT0 + 10 * kS;
    advice.compute_us = 700;
    w.append(advice, advice.time_ns + kLag, false);
    advice.time_ns = kT0 + 115 * kS;
    advice.compute_us = 1200;
    w.append(advice, kT0 + 120 * kS + kLag, false);
    icd::ServiceHealth health;
    health.instance = "advisor";
    health.rejected_samples = 3;
    health.rejected_by_reason = {{"time_backwards", 3}};
    w.append(health, kT0 + 600 * kS, false);
    w.commit(kT0 + 700 * kS);
  }
  void TearDown() override {
    for (const char* tail : {"", "-wal", "-shm"}) std::filesystem::remove(path_ + tail);
  }
  std::string path_;
};

TEST_F(AlertsOfARecording, EachConflictIsOneAlertTimedOnTheDataClock) {
  const recording::RecordingReader reader(path_);
  const RecordedTraffic traffic = read_traffic(reader);
  ASSERT_EQ(traffic.epoch_ns, kT0);
  EXPECT_EQ(traffic.clock.at(kT0 + 330 * kS + kLag), kT0 + 328 * kS) << "the newest track then";
  EXPECT_FALSE(traffic.clock.at(kT0).has_value()) << "before the first track";
  const std::vector<Alert> alerts = read_alerts(reader, traffic.clock, traffic.epoch_ns);
  ASSERT_EQ(alerts.size(), 5U);
  const Alert& efff = alerts[0];
  EXPECT_EQ(efff.conflict_id, "EEE~FFF");
  EXPECT_DOUBLE_EQ(efff.detected_s, 10.0);
  EXPECT_DOUBLE_EQ(efff.ended_s, 20.0);
  const Alert& cd = alerts[1];
  EXPECT_EQ(cd.conflict_id, "CCC~DDD");
  EXPECT_EQ(cd.raised, 2) << "raised again 40 s after its end";
  EXPECT_DOUBLE_EQ(cd.detected_s, 100.0);
  EXPECT_DOUBLE_EQ(cd.ended_s, 200.0);
  EXPECT_DOUBLE_EQ(cd.last_los_end_s, 430.0);
  EXPECT_EQ(alerts[2].conflict_id, "EEE~FFF");
  EXPECT_FALSE(alerts[2].ended);
  EXPECT_EQ(alerts[3].conflict_id, "GGG~HHH");
  const Alert& ab = alerts[4];
  EXPECT_EQ(ab.conflict_id, "AAA~BBB");
  EXPECT_DOUBLE_EQ(ab.detected_s, 216.0);
  EXPECT_DOUBLE_EQ(ab.predicted_loss_s, 276.0);
  EXPECT_DOUBLE_EQ(ab.last_los_end_s, 323.0);
  EXPECT_DOUBLE_EQ(ab.ended_s, 328.0);
}

TEST_F(AlertsOfARecording, AHitAValidARelevantAndANuisanceAlertAndALateAlertsLossMissed) {
  const recording::RecordingReader reader(path_);
  const RecordedTraffic traffic = read_traffic(reader);
  const std::vector<Alert> alerts = read_alerts(reader, traffic.clock, traffic.epoch_ns);
  const simulator::SeparationMinima minima;
  const std::vector<Loss> losses = losses_of(traffic.tracks, minima, 1.0, kMaxGapS);
  ASSERT_EQ(losses.size(), 1U) << "GGG's climb removed its loss";
  EXPECT_EQ(losses[0].pair, "AAA~BBB");
  EXPECT_DOUBLE_EQ(losses[0].begin_s, 276.0);
  const auto outcome = [&](const Alert& a) { return outcome_of(a, losses, traffic, minima); };
  EXPECT_EQ(outcome(alerts[4]), AlertOutcome::kHit);
  EXPECT_EQ(outcome(alerts[3]), AlertOutcome::kValid) << "straight on from 200 s: a loss at 276 s";
  EXPECT_EQ(outcome(alerts[1]), AlertOutcome::kRelevant) << "12 km apart: within 15 km";
  EXPECT_EQ(outcome(alerts[0]), AlertOutcome::kNuisance);
  EXPECT_EQ(to_string(AlertOutcome::kValid), "valid");
  Alert stranger = alerts[0];
  stranger.track_a = "ZZZ";
  EXPECT_EQ(outcome(stranger), AlertOutcome::kNuisance) << "an aircraft not in the tracks";
  EXPECT_TRUE(missed(losses[0], alerts)) << "detected 60 s before the loss, not 120";
  EXPECT_FALSE(missed(losses[0], alerts, 60.0));
  Alert early = alerts[4];
  early.detected_s = 150.0;
  EXPECT_FALSE(missed(losses[0], {early}));
  early.ended = true;
  early.ended_s = 151.0;
  EXPECT_TRUE(missed(losses[0], {early})) << "ended before the warning was due";
}

TEST_F(AlertsOfARecording, SingleUpdateAlertsAndTheManoeuvresAfterDetection) {
  const recording::RecordingReader reader(path_);
  const RecordedTraffic traffic = read_traffic(reader);
  const std::vector<Alert> alerts = read_alerts(reader, traffic.clock, traffic.epoch_ns);
  EXPECT_FALSE(single_update(alerts[0], traffic)) << "EEE reported at 12 s, before its end";
  Alert brief = alerts[0];
  brief.detected_s = 12.5;
  brief.ended_s = 15.9;
  EXPECT_TRUE(single_update(brief, traffic)) << "ended before the samples of 16 s";
  EXPECT_FALSE(single_update(alerts[2], traffic)) << "never ended";
  const std::vector<AlertManoeuvre> seen = manoeuvres_after(alerts[3], traffic);
  ASSERT_EQ(seen.size(), 1U);
  EXPECT_EQ(seen[0].track_id, "GGG");
  EXPECT_EQ(seen[0].manoeuvre.kind, ManoeuvreKind::kLevelChange);
  EXPECT_DOUBLE_EQ(seen[0].manoeuvre.seen_s, 232.0) << "160 m above its level";
  EXPECT_TRUE(manoeuvres_after(alerts[3], traffic, 60.0).empty()) << "seen 82 s after";
}

TEST_F(AlertsOfARecording, TheReportAddsUp) {
  const recording::RecordingReader reader(path_);
  const ShadowReport r = evaluate(reader, ReportSettings{});
  EXPECT_EQ(r.flights, 8U);
  EXPECT_EQ(r.track_samples, 8U * 151U);
  EXPECT_NEAR(r.flight_hours, 8 * 600.0 / 3600.0, 1e-9);
  ASSERT_EQ(r.actual_losses.size(), 1U);
  ASSERT_EQ(r.alerts.size(), 5U);
  EXPECT_EQ(r.count(AlertOutcome::kHit) + r.count(AlertOutcome::kValid) +
                r.count(AlertOutcome::kRelevant) + r.count(AlertOutcome::kNuisance),
            r.alerts.size());
  EXPECT_EQ(r.count(AlertOutcome::kNuisance), 2U) << "EEE~FFF twice";
  EXPECT_EQ(r.missed_losses, 1U) << "AAA~BBB's, detected 60 s before";
  EXPECT_EQ(r.alerts_with_manoeuvre(), 1U);
  EXPECT_EQ(r.advisories, 4U) << "GGG~HHH's, AAA~BBB's and both of EEE~FFF's alerts";
  EXPECT_EQ(r.advised_agrees, 1U) << "GGG advised to climb, and climbed";
  EXPECT_DOUBLE_EQ(r.verified_first_share, 0.25);
  // Each alert's first publication: 700, 1200, 1800 and 2400 us (not AAA~BBB's republication).
  EXPECT_EQ(r.compute_us_p50, 1200.0);
  EXPECT_EQ(r.compute_us_p99, 2400.0);
  EXPECT_EQ(r.model_id, "0123456789ab");
  EXPECT_EQ(r.rejected_samples, 3U);
  EXPECT_EQ(r.rejected_by_reason.at("time_backwards"), 3U);
  // Lead times: 290, 300, 280, 126, 60 s; durations of the four that ended: 10, 100, 90, 112.
  EXPECT_NEAR(r.lead_time_s_p50.value_or(0.0), 280.0, 1e-6);
  EXPECT_NEAR(r.alert_duration_s_p50.value_or(0.0), 90.0, 1e-6);
}

TEST_F(AlertsOfARecording, TheReportFilesHoldTheIcdsKeysAndARowPerAlert) {
  const recording::RecordingReader reader(path_);
  const ReportSettings settings{};
  const RecordedTraffic traffic = read_traffic(reader);
  const ShadowReport r = evaluate(reader, traffic, settings, std::nullopt);
  const std::filesystem::path dir = path_ + ".report";
  write_report_files(dir, r, traffic, settings, {path_, "abc123", 1.5});
  EXPECT_TRUE(std::filesystem::exists(dir / "report.html"));
  std::ifstream json_file(dir / "report.json");
  const nlohmann::json j = nlohmann::json::parse(json_file);
  for (const char* key : {"flights",
                          "track_samples",
                          "flight_hours",
                          "actual_losses",
                          "alerts",
                          "alerts_hit",
                          "alerts_valid",
                          "alerts_relevant",
                          "alerts_nuisance",
                          "alerts_single_update",
                          "missed_losses",
                          "lead_time_s_p50",
                          "alert_duration_s_p50",
                          "alerts_per_flight_hour",
                          "alerts_with_manoeuvre",
                          "advisories",
                          "advised_agrees",
                          "verified_first_share",
                          "compute_us_p50",
                          "compute_us_p99",
                          "rejected_samples",
                          "wall_s",
                          "model_id",
                          "revision",
                          "minima"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.at("alerts"), 5);
  EXPECT_EQ(j.at("alerts_hit").get<int>() + j.at("alerts_valid").get<int>() +
                j.at("alerts_relevant").get<int>() + j.at("alerts_nuisance").get<int>(),
            5);
  EXPECT_EQ(j.at("from"), "2018-08-01T05:00:00Z");
  EXPECT_EQ(j.at("minima").at("altimetry_tolerance_m"), 0.0);
  EXPECT_EQ(j.at("revision"), "abc123");
  std::ifstream csv(dir / "alerts.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 6U) << "a header and five alerts";
  EXPECT_EQ(
      lines[4],
      "GGG~HHH,GGG,HHH,2018-08-01T05:02:30Z,2018-08-01T05:04:36Z,2018-08-01T05:04:00Z,valid,0,"
      "16841.2,380.0,GGG:level_change@2018-08-01T05:03:52Z,GGG,CMD_CLIMB,1,1,")
      << "closest: 16.8 km when last within 292 m vertically (258 s), 380 m above at 276 s";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace atc::shadow
