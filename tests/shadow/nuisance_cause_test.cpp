// The cause of a nuisance alert, each of the four, on hand-made traffic: the pair's samples at
// detection and the turns seen in the alert's window.
#include "atc/shadow/nuisance_cause.hpp"

#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

namespace atc::shadow {
namespace {

const simulator::SeparationMinima kEurope{9260.0, 304.8, 30.48};
constexpr double kDeadBandMps = 0.762;

// Two aircraft, A and B, sampled every 10 s from 0 to 600 s at the given altitudes and rates.
RecordedTraffic pair(double alt_a_m, double vs_a_mps, double alt_b_m, double vs_b_mps) {
  RecordedTraffic t;
  for (const auto& [id, alt, vs] : {std::tuple{"A", alt_a_m, vs_a_mps}, {"B", alt_b_m, vs_b_mps}}) {
    t.tracks.push_back({id, 7.62, {}});
    t.states.emplace_back();
    t.manoeuvres.emplace_back();
    for (double s = 0.0; s <= 600.0; s += 10.0) {
      t.tracks.back().samples.push_back({s, {47.0, 8.0}, alt});
      t.states.back().push_back({s, {47.0, 8.0}, alt, 7.62, 230.0, 90.0, vs});
    }
  }
  return t;
}

Alert alert_of_the_pair() {
  Alert a;
  a.conflict_id = "A~B";
  a.track_a = "A";
  a.track_b = "B";
  a.detected_s = 100.0;
  a.predicted_loss_s = 300.0;
  a.last_los_end_s = 360.0;
  return a;
}

TEST(NuisanceCause, AClimbAtDetectionComesFirst) {
  RecordedTraffic t = pair(11277.6, 7.5, 11582.4, 0.0);
  t.manoeuvres[1].push_back({ManoeuvreKind::kTurn, 150.0, 170.0, 30.0});
  EXPECT_EQ(nuisance_cause(alert_of_the_pair(), t, kEurope, kDeadBandMps),
            NuisanceCause::kVerticalRate);
  // A rate inside the dead band was taken as level.
  EXPECT_NE(
      nuisance_cause(alert_of_the_pair(), pair(11277.6, 0.5, 11582.4, 0.0), kEurope, kDeadBandMps),
      NuisanceCause::kVerticalRate);
}

TEST(NuisanceCause, ATurnInTheWindowThenAdjacentLevelsThenTheStraightLine) {
  RecordedTraffic t = pair(11582.4, 0.0, 11582.4, 0.0);
  EXPECT_EQ(nuisance_cause(alert_of_the_pair(), t, kEurope, kDeadBandMps),
            NuisanceCause::kStraightLine);
  // A turn begun before detection and seen after it is in progress at detection: a turn.
  t.manoeuvres[0].push_back({ManoeuvreKind::kTurn, 90.0, 110.0, -25.0});
  EXPECT_EQ(nuisance_cause(alert_of_the_pair(), t, kEurope, kDeadBandMps), NuisanceCause::kTurn);
  // One seen before detection (the line already followed it), or after the window, is not.
  t.manoeuvres[0].front() = {ManoeuvreKind::kTurn, 40.0, 60.0, -25.0};
  t.manoeuvres[1].push_back({ManoeuvreKind::kTurn, 500.0, 520.0, 25.0});
  t.manoeuvres[1].push_back({ManoeuvreKind::kSpeedChange, 150.0, 170.0, 8.0});
  EXPECT_EQ(nuisance_cause(alert_of_the_pair(), t, kEurope, kDeadBandMps),
            NuisanceCause::kStraightLine);
  // Level on adjacent levels read 950 ft apart.
  EXPECT_EQ(
      nuisance_cause(alert_of_the_pair(), pair(11582.4, 0.0, 11292.8, 0.0), kEurope, kDeadBandMps),
      NuisanceCause::kAdjacentLevels);
  EXPECT_EQ(to_string(NuisanceCause::kAdjacentLevels), "adjacent_levels");
}

}  // namespace
}  // namespace atc::shadow
