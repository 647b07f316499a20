// Trajectory prediction at an assumed performance: the bounds of --perturb's error.
#include "atc/simulator/trajectory_predictor.hpp"

#include <gtest/gtest.h>

#include "atc/simulator/encounter.hpp"
#include "atc/simulator/scenario_traffic.hpp"
#include "atc/simulator/uncertainty.hpp"

namespace atc::simulator {
namespace {

// A's altitude 60 s after a 900 m climb clearance, predicted at `performance`.
double altitude_after_climb(const PerformanceScaling& performance) {
  const Scenario s = make_encounter({});
  TrafficAircraft a = traffic_of(s.aircraft.at(0), PerformanceTable::builtin());
  a.performance = performance;
  TrajectoryPredictor predictor;
  const std::optional<Trajectory> t =
      predictor.what_if(a, AtcCommand{CommandKind::kClimb, 900.0}, 0.0, {60.0, 5.0});
  EXPECT_TRUE(t.has_value());
  return t ? t->samples.back().alt_m : 0.0;
}

TEST(TrajectoryPredictor, TheSlowestAircraftClimbsLeastAndTheFastestMost) {
  const double nominal = altitude_after_climb({});
  const double slowest = altitude_after_climb(kSlowestPerformance);
  const double fastest = altitude_after_climb(kFastestPerformance);
  EXPECT_GT(nominal, 9200.0 + 100.0);  // climbing, not yet at 10,100 m
  EXPECT_LT(nominal, 10100.0);
  EXPECT_LT(slowest, nominal - 50.0);
  EXPECT_GT(fastest, nominal + 50.0);
}

TEST(TrajectoryPredictor, TheIdentityPerformanceIsTheNominalPrediction) {
  const Scenario s = make_encounter({});
  TrafficAircraft a = traffic_of(s.aircraft.at(0), PerformanceTable::builtin());
  TrajectoryPredictor predictor;
  const std::optional<Trajectory> nominal = predictor.predict(a, 0.0, {120.0, 5.0});
  a.performance = PerformanceScaling{1.0, 1.0, 1.0, 1.0};
  const std::optional<Trajectory> identity = predictor.predict(a, 0.0, {120.0, 5.0});
  ASSERT_TRUE(nominal && identity);
  ASSERT_EQ(nominal->samples.size(), identity->samples.size());
  for (std::size_t k = 0; k < nominal->samples.size(); ++k) {
    EXPECT_EQ(nominal->samples[k].alt_m, identity->samples[k].alt_m);
    EXPECT_EQ(nominal->samples[k].gs_mps, identity->samples[k].gs_mps);
  }
}

TEST(TrajectoryPredictor, OnTheGridSamplesFallOnMultiplesOfTheStep) {
  const Scenario s = make_encounter({});
  const TrafficAircraft a = traffic_of(s.aircraft.at(0), PerformanceTable::builtin());
  TrajectoryPredictor predictor;
  const std::optional<Trajectory> plain = predictor.predict(a, 12.3, {60.0, 5.0});
  const std::optional<Trajectory> grid = predictor.predict(a, 12.3, {60.0, 5.0, true});
  ASSERT_TRUE(plain && grid);
  EXPECT_DOUBLE_EQ(plain->t0_s, 12.3);
  EXPECT_DOUBLE_EQ(grid->t0_s, 15.0);
  EXPECT_DOUBLE_EQ(grid->t_end_s(), 70.0);  // the last multiple of 5 s within 12.3 + 60 s
  // Both fly the same aircraft: at 15 s the grid's first sample lies between the plain ones.
  const double d = distance_m(plain->samples[0].position, grid->samples[0].position);
  EXPECT_NEAR(d, 2.7 * a.state.tas_mps, 0.02 * d);
  const std::optional<Trajectory> exact = predictor.predict(a, 10.0, {60.0, 5.0, true});
  ASSERT_TRUE(exact);
  EXPECT_DOUBLE_EQ(exact->t0_s, 10.0);  // already on the grid
  EXPECT_EQ(exact->samples.size(), 13U);
}

}  // namespace
}  // namespace atc::simulator
