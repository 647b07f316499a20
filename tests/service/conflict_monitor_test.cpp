// Event-driven detection: conflicts appear, change and clear with each aircraft's prediction,
// and the spatial hash finds what an all-pairs detection finds.
#include "atc/service/conflict_monitor.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <utility>

#include "atc/simulator/encounter.hpp"
#include "atc/simulator/scenario_generator.hpp"
#include "atc/simulator/scenario_traffic.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::service {
namespace {

using simulator::Trajectory;

std::vector<Trajectory> predicted(const simulator::Scenario& s, double t_s = 0.0) {
  const std::vector<simulator::TrafficAircraft> traffic =
      simulator::traffic_of(s, simulator::PerformanceTable::builtin());
  return simulator::TrajectoryPredictor().predict_all(traffic, t_s, {720.0, 5.0, true});
}

TEST(ConflictMonitor, AHeadOnConflictAppearsWithTheSecondAircraftAndClearsWithAClimb) {
  const simulator::Scenario s = simulator::make_encounter({});
  const std::vector<Trajectory> t = predicted(s);
  ConflictMonitor monitor(MonitorSettings{});
  EXPECT_TRUE(monitor.update("encounterA", t[0], DetectionMethod::kIntent, 0.0).empty());
  const std::vector<ConflictEvent> appeared =
      monitor.update("encounterB", t[1], DetectionMethod::kIntent, 0.0);
  ASSERT_EQ(appeared.size(), 1U);
  EXPECT_EQ(appeared[0].change, ConflictChange::kAppeared);
  const DetectedConflict& c = appeared[0].conflict;
  EXPECT_EQ(c.id, "encounterA~encounterB");
  EXPECT_EQ(c.a, "encounterA");
  EXPECT_NEAR(c.loss.los_t_s, s.conflict->t_los_s, 5.0);
  EXPECT_EQ(c.loss.category, simulator::Category::kReciprocal);
  EXPECT_EQ(monitor.conflicts().size(), 1U);

  // The same prediction again changes nothing; a straight-line one is a material change.
  EXPECT_TRUE(monitor.update("encounterB", t[1], DetectionMethod::kIntent, 0.0).empty());
  const std::vector<ConflictEvent> changed =
      monitor.update("encounterB", t[1], DetectionMethod::kState, 0.0);
  ASSERT_EQ(changed.size(), 1U);
  EXPECT_EQ(changed[0].change, ConflictChange::kChanged);
  EXPECT_EQ(changed[0].conflict.method, DetectionMethod::kState);

  // A climbs 300 m: the conflict clears.
  const simulator::TrafficAircraft a =
      simulator::traffic_of(s.aircraft[0], simulator::PerformanceTable::builtin());
  const std::optional<Trajectory> climb = simulator::TrajectoryPredictor().what_if(
      a, {simulator::CommandKind::kClimb, 300.0}, 0.0, {720.0, 5.0, true});
  ASSERT_TRUE(climb);
  const std::vector<ConflictEvent> cleared =
      monitor.update("encounterA", *climb, DetectionMethod::kIntent, 0.0);
  ASSERT_EQ(cleared.size(), 1U);
  EXPECT_EQ(cleared[0].change, ConflictChange::kCleared);
  EXPECT_TRUE(monitor.conflicts().empty());
}

TEST(ConflictMonitor, ARemovedAircraftsConflictsClear) {
  const std::vector<Trajectory> t = predicted(simulator::make_encounter({}));
  ConflictMonitor monitor(MonitorSettings{});
  monitor.update("encounterA", t[0], DetectionMethod::kIntent, 0.0);
  monitor.update("encounterB", t[1], DetectionMethod::kIntent, 0.0);
  const std::vector<ConflictEvent> events = monitor.remove("encounterA");
  ASSERT_EQ(events.size(), 1U);
  EXPECT_EQ(events[0].change, ConflictChange::kCleared);
  EXPECT_EQ(monitor.aircraft(), 1U);
  EXPECT_EQ(monitor.prediction_of("encounterA"), nullptr);
  EXPECT_TRUE(monitor.remove("nobody").empty());
}

// Every conflict detect_conflicts finds over the whole traffic, the monitor finds by updates one
// aircraft at a time, whatever the cell size of its hash.
TEST(ConflictMonitor, FindsWhatAnAllPairsDetectionFinds) {
  simulator::ScenarioGenerator generator(31);
  for (std::size_t scenario = 0; scenario < 3; ++scenario) {
    const simulator::Scenario s = generator.generate(scenario);
    const std::vector<Trajectory> t = predicted(s);
    std::set<std::string> expected;
    for (const simulator::PairConflict& p : simulator::detect_conflicts(t, 0.0, 600.0))
      expected.insert(conflict_id(t[p.a].id, t[p.b].id));
    ASSERT_FALSE(expected.empty()) << s.id;
    for (const double cell_m : {20e3, 100e3, 1000e3}) {
      ConflictMonitor monitor(MonitorSettings{600.0, {}, cell_m});
      for (const Trajectory& x : t) monitor.update(x.id, x, DetectionMethod::kIntent, 0.0);
      std::set<std::string> found;
      for (const auto& [id, c] : monitor.conflicts()) found.insert(id);
      EXPECT_EQ(found, expected) << s.id << " cells of " << cell_m << " m";
    }
  }
}

TEST(ConflictMonitor, NearGivesTheNeighboursOfAWhatIf) {
  const std::vector<Trajectory> t = predicted(simulator::make_encounter({}));
  ConflictMonitor monitor(MonitorSettings{});
  monitor.update("encounterA", t[0], DetectionMethod::kIntent, 0.0);
  monitor.update("encounterB", t[1], DetectionMethod::kIntent, 0.0);
  const std::vector<const Trajectory*> near = monitor.near(t[0], 0.0, 600.0, {"encounterA"});
  ASSERT_EQ(near.size(), 1U);
  EXPECT_EQ(near[0]->id, "encounterB");
  EXPECT_TRUE(monitor.near(t[0], 0.0, 600.0, {"encounterA", "encounterB"}).empty());
}

TEST(ConflictMonitor, APredictionOffTheSharedGridIsRefused) {
  const simulator::Scenario s = simulator::make_encounter({});
  const simulator::TrafficAircraft a =
      simulator::traffic_of(s.aircraft[0], simulator::PerformanceTable::builtin());
  const std::optional<Trajectory> off =
      simulator::TrajectoryPredictor().predict(a, 2.5, {720.0, 5.0, false});
  ASSERT_TRUE(off);
  ConflictMonitor monitor(MonitorSettings{});
  const std::vector<Trajectory> t = predicted(s);
  monitor.update("encounterA", t[0], DetectionMethod::kIntent, 0.0);
  EXPECT_THROW(monitor.update("encounterX", *off, DetectionMethod::kIntent, 2.5),
               std::invalid_argument);
  EXPECT_THROW(monitor.update("encounterY", Trajectory{}, DetectionMethod::kIntent, 0.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace atc::service
