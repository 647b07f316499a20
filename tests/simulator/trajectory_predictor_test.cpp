// Trajectory prediction: at an assumed performance (the bounds of --perturb's error), on the
// shared grid, and the accuracy of the service's what-ifs.
#include "atc/simulator/trajectory_predictor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "atc/simulator/encounter.hpp"
#include "atc/simulator/flight_integrator.hpp"
#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/guidance.hpp"
#include "atc/simulator/scenario_file.hpp"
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

// The service's what-ifs against a 1e-10 reference: the designed conflicts, both aircraft, five
// commands, to 5 min after the loss (measured: 46 m and 13 m at most).
TEST(TrajectoryPredictor, WhatIfsAtTheVerificationTolerancesStayNearATightReference) {
  constexpr IntegratorTolerances kReference{.relative = 1e-10,
                                            .position_rad = 1e-12,
                                            .altitude_m = 1e-6,
                                            .tas_mps = 1e-8,
                                            .heading_rad = 1e-10,
                                            .mass_kg = 1e-6};
  const std::vector<AtcCommand> commands{{CommandKind::kClimb, 600.0},
                                         {CommandKind::kDescend, 600.0},
                                         {CommandKind::kSlowDown, -10.0},
                                         {CommandKind::kOffsetRight, 9260.0},
                                         {CommandKind::kDirectTo, 0.0}};
  const PerformanceTable& table = PerformanceTable::builtin();
  TrajectoryPredictor reference(kReference);
  TrajectoryPredictor verification(kVerificationTolerances);
  double horizontal_m = 0.0, vertical_m = 0.0;
  std::size_t compared = 0;
  for (const Scenario& s : read_scenarios(ATC_TEST_DATA_DIR "/designed_100.jsonl",
                                          [&](std::string_view t) { return table.contains(t); })) {
    const PredictionSettings settings{s.conflict.value().t_los_s + 300.0, 5.0, true};
    for (const TrafficAircraft& a : traffic_of(s, table)) {
      if (a.id != s.conflict->a && a.id != s.conflict->b) continue;
      for (const AtcCommand& c : commands) {
        const std::optional<Trajectory> exact = reference.what_if(a, c, 0.0, settings);
        const std::optional<Trajectory> fast = verification.what_if(a, c, 0.0, settings);
        ASSERT_EQ(exact.has_value(), fast.has_value()) << s.id << " " << a.id;
        if (!exact) continue;  // refused (no waypoint to go direct to, a level out of the band)
        ASSERT_EQ(exact->samples.size(), fast->samples.size());
        for (std::size_t k = 0; k < exact->samples.size(); ++k) {
          const TrajectorySample &e = exact->samples[k], &f = fast->samples[k];
          horizontal_m = std::max(horizontal_m, distance_m(e.position, f.position));
          vertical_m = std::max(vertical_m, std::abs(e.alt_m - f.alt_m));
        }
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 700U);
  EXPECT_LT(horizontal_m, 60.0);
  EXPECT_LT(vertical_m, 20.0);
}

TEST(TrajectoryPredictor, ACommandGivenLaterFliesTheIntentUntilThen) {
  const Scenario s = make_encounter({});
  const TrafficAircraft a = traffic_of(s.aircraft.at(0), PerformanceTable::builtin());
  const AtcCommand climb{CommandKind::kClimb, 600.0};
  const PredictionSettings settings{180.0, 5.0, true};
  TrajectoryPredictor predictor;
  const std::optional<Trajectory> plain = predictor.predict(a, 2.0, settings);
  const std::optional<Trajectory> now = predictor.what_if(a, climb, 2.0, settings);
  const std::optional<Trajectory> at_once = predictor.what_if_at(a, climb, 2.0, 2.0, settings);
  const std::optional<Trajectory> later = predictor.what_if_at(a, climb, 2.0, 62.0, settings);
  ASSERT_TRUE(plain && now && at_once && later);
  ASSERT_EQ(later->samples.size(), plain->samples.size());
  EXPECT_DOUBLE_EQ(later->t0_s, plain->t0_s);
  // Given at once, it is what_if; given at 62 s, the samples to 60 s are the plain intent's.
  EXPECT_DOUBLE_EQ(at_once->samples.back().alt_m, now->samples.back().alt_m);
  for (std::size_t k = 0; k < later->samples.size(); ++k) {
    const double t = later->t0_s + later->dt_s * static_cast<double>(k);
    if (t < 62.0) {
      EXPECT_NEAR(later->samples[k].alt_m, plain->samples[k].alt_m, 1e-6) << t;
    }
  }
  // Then it climbs, a minute behind the climb given at once, to the same level.
  const auto at = [](const Trajectory& tr, double t) {
    return tr.samples.at(static_cast<std::size_t>(std::llround((t - tr.t0_s) / tr.dt_s))).alt_m;
  };
  EXPECT_GT(at(*later, 90.0), at(*plain, 90.0) + 50.0);
  EXPECT_LT(at(*later, 90.0), at(*now, 90.0) - 50.0);
  EXPECT_NEAR(at(*later, 180.0), 9200.0 + 600.0, 1.0);
  // A command refused in the state it meets then is refused.
  std::string refusal;
  EXPECT_FALSE(
      predictor.what_if_at(a, {CommandKind::kClimb, 30000.0}, 2.0, 62.0, settings, &refusal));
  EXPECT_FALSE(refusal.empty());
}

// The service predicts from a track that may be a moment newer than the flight plan it holds: the
// aircraft already past the fly-by point where it switched legs, the plan's TO waypoint the old
// one. The prediction turns there as the flight did (it flew the old leg on for ever, 8.8 km
// instead of 4.0 km at the closest point of a held-out conflict, g1001_000053).
TEST(TrajectoryPredictor, APredictionFromPastAFlyByPointTurnsAsTheFlightDid) {
  const AircraftPerformance& perf = *PerformanceTable::builtin().find("A320");
  FlightIntent intent;
  intent.route = {{"WPA", {30.0, 112.0}}, {"WPB", {30.0, 113.0}}, {"WPC", {30.6, 113.6}}};
  intent.active_waypoint = 1;
  intent.filed_alt_m = intent.cleared_alt_m = 9000.0;
  AircraftState start;
  start.position = {30.0, 112.5};
  start.alt_m = 9000.0;
  start.heading_deg = bearing_deg(start.position, intent.route[1].position);
  start.tas_mps = target_tas_mps(intent, perf, start.alt_m);
  start.mass_kg = perf.typical_mass_kg;
  FlightIntegrator flight(perf);
  flight.reset(0.0, start, intent);
  double t = 0.0;
  while (flight.intent().active_waypoint == 1 && t < 600.0)
    ASSERT_EQ(flight.advance_to(t += 1.0), IntegrationStatus::kOk);
  ASSERT_EQ(flight.intent().active_waypoint, 2U) << "the flight switched legs";
  ASSERT_EQ(flight.advance_to(t += 2.0), IntegrationStatus::kOk);  // the track, 2 s past it

  TrafficAircraft seen;
  seen.id = "A";
  seen.perf = &perf;
  seen.state = flight.state();
  seen.intent = intent;  // the plan from before the switch: TO WPB
  TrajectoryPredictor predictor(kVerificationTolerances);
  const std::optional<Trajectory> predicted = predictor.predict(seen, t, {300.0, 1.0});
  ASSERT_TRUE(predicted.has_value());
  double h_max = 0.0;
  for (const double after : {60.0, 120.0, 300.0}) {
    ASSERT_EQ(flight.advance_to(t + after), IntegrationStatus::kOk);
    const TrajectorySample& p =
        predicted->samples.at(static_cast<std::size_t>(std::lround(after / predicted->dt_s)));
    h_max = std::max(h_max, distance_m(p.position, flight.state().position));
  }
  EXPECT_LT(h_max, 50.0) << "the predicted and the flown position at 60, 120 or 300 s";
}

}  // namespace
}  // namespace atc::simulator
