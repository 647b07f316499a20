// The reward against PAPER_NOTES' checks: 1.40 for a 300 m change solving in minute 1, and the
// preference order the parameters imply.
#include "atc/trainer/reward.hpp"

#include <gtest/gtest.h>

namespace atc::trainer {
namespace {

using simulator::AtcCommand;
using simulator::CommandKind;
using simulator::kt_to_mps;
using simulator::nm_to_m;

/// Table 4 with every command paid in its own period (PAPER_NOTES read literally).
RewardParameters every_period() {
  RewardParameters p;
  p.every_period_commands = true;
  return p;
}

double command_points(const AtcCommand& c) {
  return period_points(every_period(), c, std::nullopt, PeriodOutcome::kContinue, 1);
}

TEST(Reward, ThreeHundredMetresSolvingInTheFirstMinuteEarnsOnePointFour) {
  const RewardParameters p;
  const double points =
      period_points(p, {CommandKind::kClimb, 300.0}, std::nullopt, PeriodOutcome::kSuccess, 1);
  EXPECT_NEAR(points / p.scale, 1.40, 1e-12);
  // Success later earns less; failure costs p_fail.
  EXPECT_NEAR(period_points(p, {CommandKind::kNone, 0.0}, std::nullopt, PeriodOutcome::kSuccess, 5),
              20.0, 1e-12);
  EXPECT_NEAR(period_points(p, {CommandKind::kNone, 0.0}, std::nullopt, PeriodOutcome::kFailure, 3),
              -100.0, 1e-12);
}

TEST(Reward, PerCommandValuesFollowThePaperNotesOrder) {
  // 300 m (40) > 600 m = 10 kt (30) > offset (25) > 900 m (20) > direct (15) > 20 kt = 1200 m
  // (10) > 1500 m (0) > 30 kt (-10).
  EXPECT_NEAR(command_points({CommandKind::kDescend, -300.0}), 40.0, 1e-9);
  EXPECT_NEAR(command_points({CommandKind::kClimb, 600.0}), 30.0, 1e-9);
  EXPECT_NEAR(command_points({CommandKind::kSlowDown, -kt_to_mps(10.0)}), 30.0, 1e-9);
  EXPECT_NEAR(command_points({CommandKind::kOffsetLeft, -nm_to_m(6.0)}), 25.0, 1e-9);
  EXPECT_NEAR(command_points({CommandKind::kClimb, 900.0}), 20.0, 1e-9);
  EXPECT_NEAR(command_points({CommandKind::kDirectTo, 0.0}), 15.0, 1e-9);
  EXPECT_NEAR(command_points({CommandKind::kSpeedUp, kt_to_mps(20.0)}), 10.0, 1e-9);
  EXPECT_NEAR(command_points({CommandKind::kDescend, -1200.0}), 10.0, 1e-9);
  EXPECT_NEAR(command_points({CommandKind::kClimb, 1500.0}), 0.0, 1e-9);
  EXPECT_NEAR(command_points({CommandKind::kSpeedUp, kt_to_mps(30.0)}), -10.0, 1e-9);
  EXPECT_NEAR(command_points({CommandKind::kNone, 0.0}), 0.0, 1e-12);
}

TEST(Reward, ChangingAnEarlierCommandOfTheSameKindCostsItsDifference) {
  const RewardParameters p = every_period();
  // 600 m up after 300 m up: r2 30, r5 -(300 / 1200) x 10 = -2.5.
  EXPECT_NEAR(period_points(p, {CommandKind::kClimb, 600.0}, AtcCommand{CommandKind::kClimb, 300.0},
                            PeriodOutcome::kContinue, 2),
              27.5, 1e-9);
  // Reversing a climb of 300 m with a descent of 300 m: r5 -(600 / 1200) x 10 = -5.
  EXPECT_NEAR(period_points(p, {CommandKind::kDescend, -300.0},
                            AtcCommand{CommandKind::kClimb, 300.0}, PeriodOutcome::kContinue, 2),
              35.0, 1e-9);
  // 20 kt slower after 10 kt faster: r3 10, r6 -(30 kt / 20 kt) x 10 = -15.
  EXPECT_NEAR(period_points(p, {CommandKind::kSlowDown, -kt_to_mps(20.0)},
                            AtcCommand{CommandKind::kSpeedUp, kt_to_mps(10.0)},
                            PeriodOutcome::kContinue, 2),
              -5.0, 1e-9);
  // A different kind before: no change term.
  EXPECT_NEAR(period_points(p, {CommandKind::kClimb, 300.0},
                            AtcCommand{CommandKind::kSpeedUp, kt_to_mps(10.0)},
                            PeriodOutcome::kContinue, 2),
              40.0, 1e-9);
}

TEST(Reward, ByDefaultOnlyTheCommandOfTheLastPeriodEarnsPoints) {
  const RewardParameters p;  // command_reward = "final_period"
  EXPECT_EQ(period_points(p, {CommandKind::kSpeedUp, kt_to_mps(10.0)}, std::nullopt,
                          PeriodOutcome::kContinue, 1),
            0.0);
  // The same command ending the episode: its r3 with r1 or r7.
  EXPECT_NEAR(period_points(p, {CommandKind::kSpeedUp, kt_to_mps(10.0)}, std::nullopt,
                            PeriodOutcome::kSuccess, 2),
              30.0 + 80.0, 1e-9);
  EXPECT_NEAR(period_points(p, {CommandKind::kSpeedUp, kt_to_mps(30.0)}, std::nullopt,
                            PeriodOutcome::kFailure, 5),
              -10.0 - 100.0, 1e-9);
  // Read literally, four useless 10 kt commands and a 300 m change in minute 5 earn more than
  // the 300 m change in minute 1 (1.40): the exploit the default closes.
  const RewardParameters literal = every_period();
  const AtcCommand faster{CommandKind::kSpeedUp, kt_to_mps(10.0)};
  double farmed = period_points(literal, faster, std::nullopt, PeriodOutcome::kContinue, 1);
  for (int minute = 2; minute <= 4; ++minute)
    farmed += period_points(literal, faster, faster, PeriodOutcome::kContinue, minute);
  farmed +=
      period_points(literal, {CommandKind::kClimb, 300.0}, faster, PeriodOutcome::kSuccess, 5);
  EXPECT_NEAR(farmed / literal.scale, 1.80, 1e-9);
}

}  // namespace
}  // namespace atc::trainer
