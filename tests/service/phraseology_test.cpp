// Instructions as a controller says them, metric and feet.
#include "atc/service/phraseology.hpp"

#include <gtest/gtest.h>

#include "atc/simulator/units.hpp"

namespace atc::service {
namespace {

using simulator::AtcCommand;
using simulator::CommandKind;

TEST(Phraseology, MetricLevelsAreSaidInMetres) {
  EXPECT_EQ(
      instruction_text("CCA1234", {CommandKind::kClimb, 300.0}, 9800.0, "", LevelSystem::kMetric),
      "CCA1234 climb to 9800 m");
  EXPECT_EQ(instruction_text("CES5678", {CommandKind::kDescend, -600.0}, 8900.0, "",
                             LevelSystem::kMetric),
            "CES5678 descend to 8900 m");
}

TEST(Phraseology, FeetLevelsAreFlightLevels) {
  EXPECT_EQ(instruction_text("BAW12", {CommandKind::kClimb, simulator::ft_to_m(1000.0)},
                             simulator::fl_to_m(340.0), "", LevelSystem::kFeet),
            "BAW12 climb to FL340");
  EXPECT_EQ(instruction_text("BAW12", {CommandKind::kDescend, simulator::ft_to_m(-2000.0)},
                             simulator::fl_to_m(90.0), "", LevelSystem::kFeet),
            "BAW12 descend to FL090");
}

TEST(Phraseology, SpeedHeadingAndResume) {
  const double kt10 = simulator::kt_to_mps(10.0);
  EXPECT_EQ(
      instruction_text("CES5678", {CommandKind::kSlowDown, -kt10}, 0.0, "", LevelSystem::kMetric),
      "CES5678 reduce speed by 10 knots");
  EXPECT_EQ(instruction_text("CES5678", {CommandKind::kSpeedUp, 2.0 * kt10}, 0.0, "",
                             LevelSystem::kMetric),
            "CES5678 increase speed by 20 knots");
  EXPECT_EQ(
      instruction_text("CSN123", {CommandKind::kDirectTo, 0.0}, 0.0, "PIKAS", LevelSystem::kMetric),
      "CSN123 proceed direct PIKAS");
  EXPECT_EQ(instruction_text("CHH88", {CommandKind::kOffsetRight, simulator::nm_to_m(6.0)}, 0.0, "",
                             LevelSystem::kMetric),
            "CHH88 offset 6 miles right of route");
  EXPECT_EQ(instruction_text("CHH88", {CommandKind::kOffsetLeft, -simulator::nm_to_m(6.0)}, 0.0, "",
                             LevelSystem::kMetric),
            "CHH88 offset 6 miles left of route");
  EXPECT_EQ(instruction_text("CCA1234", {CommandKind::kResume, 0.0}, 0.0, "", LevelSystem::kMetric),
            "CCA1234 resume own navigation");
}

TEST(Phraseology, FeetDeploymentsFlyThousandFootSteps) {
  const AtcCommand metric{CommandKind::kClimb, 600.0};
  EXPECT_DOUBLE_EQ(flown_command(metric, LevelSystem::kMetric).change, 600.0);
  EXPECT_DOUBLE_EQ(flown_command(metric, LevelSystem::kFeet).change, simulator::ft_to_m(2000.0));
  const AtcCommand down{CommandKind::kDescend, -300.0};
  EXPECT_DOUBLE_EQ(flown_command(down, LevelSystem::kFeet).change, simulator::ft_to_m(-1000.0));
  const AtcCommand speed{CommandKind::kSpeedUp, 5.0};
  EXPECT_DOUBLE_EQ(flown_command(speed, LevelSystem::kFeet).change, 5.0);
}

}  // namespace
}  // namespace atc::service
