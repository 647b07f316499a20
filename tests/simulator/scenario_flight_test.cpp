// A scenario flown as atc-sim flies it: sample times, the pseudo-pilot's clearances, the
// perturbation stream, and agreement with the integrator flown alone.
#include "atc/simulator/scenario_flight.hpp"

#include <gtest/gtest.h>

#include "atc/simulator/encounter.hpp"
#include "atc/simulator/scenario_traffic.hpp"

namespace atc::simulator {
namespace {

const PerformanceTable& table() { return PerformanceTable::builtin(); }

TEST(ScenarioFlight, SamplesAreSpreadEvenlyOverEachSecond) {
  const ScenarioFlight flight(make_encounter({}), table());
  ASSERT_EQ(flight.size(), 2U);
  EXPECT_DOUBLE_EQ(flight.sample_time_s(7.0, 0), 7.0);
  EXPECT_DOUBLE_EQ(flight.sample_time_s(7.0, 1), 7.5);
  EXPECT_EQ(flight.index_of(flight.callsign(1)), 1U);
  EXPECT_EQ(flight.index_of("NOBODY"), flight.size());
}

TEST(ScenarioFlight, WithoutClearancesItFliesAsTheIntegratorAlone) {
  const Scenario s = make_encounter({});
  ScenarioFlight flight(s, table());
  const TrafficAircraft a = traffic_of(s.aircraft[0], table());
  FlightIntegrator alone(*a.perf);
  alone.reset(0.0, a.state, a.intent);
  FlightStep step;
  for (double t = 1.0; t <= 60.0; t += 1.0) step = flight.fly_to(0, t);
  ASSERT_EQ(alone.advance_to(60.0), IntegrationStatus::kOk);
  EXPECT_DOUBLE_EQ(step.state.position.lat_deg, alone.state().position.lat_deg);
  EXPECT_DOUBLE_EQ(step.state.position.lon_deg, alone.state().position.lon_deg);
  EXPECT_DOUBLE_EQ(step.state.alt_m, alone.state().alt_m);
}

TEST(ScenarioFlight, ThePilotActsAtTheTimeGivenAndAPastOneAtOnce) {
  ScenarioFlight flight(make_encounter({}), table());
  const double level_m = flight.integrator(0).intent().cleared_alt_m;
  flight.obey_at(0, 5.0, {CommandKind::kClimb, 600.0});
  std::vector<PilotAction> actions;
  EXPECT_FALSE(flight.fly_to(0, 4.0, &actions).plan_changed);
  EXPECT_TRUE(actions.empty());
  const FlightStep step = flight.fly_to(0, 6.0, &actions);
  EXPECT_TRUE(step.plan_changed);
  ASSERT_EQ(actions.size(), 1U);
  EXPECT_TRUE(actions[0].outcome.accepted());
  EXPECT_DOUBLE_EQ(actions[0].t_s, 5.0);
  EXPECT_DOUBLE_EQ(flight.integrator(0).intent().cleared_alt_m, level_m + 600.0);
  // Due before the aircraft's time: acted on where it is.
  flight.obey_at(0, 2.0, {CommandKind::kDescend, -600.0});
  actions.clear();
  flight.fly_to(0, 8.0, &actions);
  ASSERT_EQ(actions.size(), 1U);
  EXPECT_DOUBLE_EQ(actions[0].t_s, 6.0);
  EXPECT_DOUBLE_EQ(flight.integrator(0).intent().cleared_alt_m, level_m);
}

TEST(ScenarioFlight, ARefusedClearanceLeavesThePlanAsItWas) {
  ScenarioFlight flight(make_encounter({}), table());
  const double level_m = flight.integrator(1).intent().cleared_alt_m;
  flight.obey_at(1, 1.0, {CommandKind::kClimb, 30000.0});  // far above any ceiling
  std::vector<PilotAction> actions;
  EXPECT_FALSE(flight.fly_to(1, 2.0, &actions).plan_changed);
  ASSERT_EQ(actions.size(), 1U);
  EXPECT_FALSE(actions[0].outcome.accepted());
  EXPECT_FALSE(actions[0].outcome.refusal.empty());
  EXPECT_DOUBLE_EQ(flight.integrator(1).intent().cleared_alt_m, level_m);
}

TEST(ScenarioFlight, TheSameStreamGivesTheSamePerturbedAircraft) {
  const Scenario s = make_encounter({});
  Rng one(derive_seed(11, "performance-perturbation"));
  Rng two(derive_seed(11, "performance-perturbation"));
  ScenarioFlight a(s, table(), &one), b(s, table(), &two), nominal(s, table());
  const double mass_kg = nominal.integrator(0).state().mass_kg;
  EXPECT_NE(a.integrator(0).state().mass_kg, mass_kg);
  EXPECT_NEAR(a.integrator(0).state().mass_kg, mass_kg, 0.1 * mass_kg + 1e-9);
  EXPECT_DOUBLE_EQ(a.integrator(0).state().mass_kg, b.integrator(0).state().mass_kg);
  EXPECT_DOUBLE_EQ(a.fly_to(1, 30.0).state.alt_m, b.fly_to(1, 30.0).state.alt_m);
}

TEST(ScenarioFlight, AScenariosStreamFollowsFromTheRunSeedAndItsIdAlone) {
  // atc-sim run and atc-loop draw each scenario's errors from its own stream, so that a scenario
  // flown alone meets the errors it met in its set.
  const Scenario s = make_encounter({});
  Rng in_set(scenario_seed(11, "performance-perturbation", "g11_000001"));
  Rng alone(scenario_seed(11, "performance-perturbation", "g11_000001"));
  Rng other(scenario_seed(11, "performance-perturbation", "g11_000000"));
  ScenarioFlight a(s, table(), &in_set), b(s, table(), &alone), c(s, table(), &other);
  EXPECT_DOUBLE_EQ(a.integrator(0).state().mass_kg, b.integrator(0).state().mass_kg);
  EXPECT_NE(a.integrator(0).state().mass_kg, c.integrator(0).state().mass_kg);
  EXPECT_NE(scenario_seed(11, "performance-perturbation", "g11_000001"),
            scenario_seed(11, "surveillance-noise", "g11_000001"));
  EXPECT_NE(scenario_seed(11, "surveillance-noise", "g11_000001"),
            scenario_seed(12, "surveillance-noise", "g11_000001"));
}

}  // namespace
}  // namespace atc::simulator
