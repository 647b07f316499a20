// The action table: Table 1's commands in the paper's output order, and the feasibility mask.
#include "atc/policy/action_table.hpp"

#include <gtest/gtest.h>

#include <map>

#include "atc/simulator/guidance.hpp"
#include "atc/simulator/units.hpp"

namespace atc::policy {
namespace {

using simulator::AtcCommand;
using simulator::CommandKind;

simulator::TrafficAircraft aircraft(const char* type, double alt_m, std::size_t active = 1) {
  simulator::TrafficAircraft t;
  t.id = type;
  t.perf = simulator::PerformanceTable::builtin().find(type);
  t.intent.route = {{"P1", {30.0, 110.0}}, {"P2", {30.0, 112.0}}, {"P3", {30.5, 114.0}}};
  t.intent.active_waypoint = active;
  t.intent.filed_alt_m = t.intent.cleared_alt_m = alt_m;
  t.state = {{30.0, 111.0},
             alt_m,
             simulator::target_tas_mps(t.intent, *t.perf, alt_m),
             90.0,
             t.perf->typical_mass_kg};
  return t;
}

TEST(ActionTable, PaperTableHasTwentyCommandsPerAircraftAInFront) {
  const ActionTable table = ActionTable::paper();
  ASSERT_EQ(table.size(), 40u);
  std::map<CommandKind, int> kinds;
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_EQ(table.action(i).member, PairMember::kA);
    EXPECT_EQ(table.action(i + 20).member, PairMember::kB);
    EXPECT_EQ(table.action(i).command.kind, table.action(i + 20).command.kind);
    ++kinds[table.action(i).command.kind];
  }
  EXPECT_EQ(table.action(0).command.kind, CommandKind::kNone);
  EXPECT_EQ(kinds[CommandKind::kClimb], 5);
  EXPECT_EQ(kinds[CommandKind::kDescend], 5);
  EXPECT_EQ(kinds[CommandKind::kSpeedUp], 3);
  EXPECT_EQ(kinds[CommandKind::kSlowDown], 3);
  EXPECT_EQ(kinds[CommandKind::kDirectTo], 1);
  EXPECT_EQ(kinds[CommandKind::kOffsetLeft] + kinds[CommandKind::kOffsetRight], 2);
  // Values: 300..1500 m, 10..30 kt of CAS, 6 NM.
  EXPECT_EQ(table.index_of(PairMember::kB, {CommandKind::kClimb, 1500.0}), 25u);
  EXPECT_EQ(table.index_of(PairMember::kA, {CommandKind::kSlowDown, -simulator::kt_to_mps(30.0)}),
            16u);
  EXPECT_EQ(table.index_of(PairMember::kA, {CommandKind::kOffsetRight, simulator::nm_to_m(6.0)}),
            19u);
  EXPECT_EQ(table.index_of(PairMember::kA, {CommandKind::kClimb, 450.0}), table.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    const PolicyAction a = table.action(i);
    EXPECT_EQ(table.index_of(a.member, a.command), i);
  }
  EXPECT_THROW((void)table.action(40), std::out_of_range);
}

TEST(ActionTable, OtherTablesAreConfigurableButChecked) {
  const ActionTable small("levels-only", {{CommandKind::kNone, 0.0}, {CommandKind::kClimb, 600.0}});
  EXPECT_EQ(small.size(), 4u);
  EXPECT_THROW(ActionTable("no-none-first", {{CommandKind::kClimb, 600.0}}), std::invalid_argument);
  EXPECT_THROW(ActionTable("duplicate", {{CommandKind::kNone, 0.0},
                                         {CommandKind::kClimb, 600.0},
                                         {CommandKind::kClimb, 600.0}}),
               std::invalid_argument);
}

TEST(ActionTable, MaskFollowsTheBandTheCeilingTheEnvelopeAndTheRoute) {
  const ActionTable table = ActionTable::paper();
  // A near the top of the band, B near its bottom on its last leg.
  const simulator::TrafficAircraft a = aircraft("A320", 11900.0);
  const simulator::TrafficAircraft b = aircraft("B738", 6300.0, 2);
  const std::vector<bool> mask = table.feasible(a, b);
  ASSERT_EQ(mask.size(), 40u);
  EXPECT_TRUE(mask[0]);
  EXPECT_TRUE(mask[20]);
  for (int k = 1; k <= 5; ++k) {
    EXPECT_FALSE(mask[table.index_of(PairMember::kA, {CommandKind::kClimb, 300.0 * k})]) << k;
    EXPECT_TRUE(mask[table.index_of(PairMember::kA, {CommandKind::kDescend, -300.0 * k})]) << k;
    EXPECT_TRUE(mask[table.index_of(PairMember::kB, {CommandKind::kClimb, 300.0 * k})]) << k;
    EXPECT_EQ(mask[table.index_of(PairMember::kB, {CommandKind::kDescend, -300.0 * k})], k == 1)
        << k;
  }
  EXPECT_TRUE(mask[table.index_of(PairMember::kA, {CommandKind::kDirectTo, 0.0})]);
  EXPECT_FALSE(mask[table.index_of(PairMember::kB, {CommandKind::kDirectTo, 0.0})]);  // last leg
  // At M0.78 the A320 cannot go 30 kt faster below its M_MO of 0.82; it can slow down.
  EXPECT_FALSE(
      mask[table.index_of(PairMember::kA, {CommandKind::kSpeedUp, simulator::kt_to_mps(30.0)})]);
  EXPECT_TRUE(
      mask[table.index_of(PairMember::kA, {CommandKind::kSlowDown, -simulator::kt_to_mps(30.0)})]);
  EXPECT_TRUE(
      mask[table.index_of(PairMember::kB, {CommandKind::kOffsetLeft, -simulator::nm_to_m(6.0)})]);
}

}  // namespace
}  // namespace atc::policy
