// A track's prediction: its plan's intent with a newer clearance, the straight-line fallback,
// and the conformance test.
#include "atc/service/track_prediction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "atc/simulator/atc_command.hpp"
#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/isa.hpp"
#include "atc/simulator/plan_route.hpp"
#include "atc/simulator/scenario.hpp"
#include "atc/simulator/scenario_flight.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::service {
namespace {

constexpr std::int64_t kT0 = 1'750'000'000'000'000'000;  // a data time, ns
constexpr std::int64_t kWall = kT0;

TrackSample sample(std::int64_t t_ns, simulator::LatLon at, double alt_m = 9200.0) {
  TrackSample s;
  s.track_id = s.callsign = "CCA1234";
  s.aircraft_type = "A320";
  s.time_ns = t_ns;
  s.lat_deg = at.lat_deg;
  s.lon_deg = at.lon_deg;
  s.alt_m = alt_m;
  s.gs_mps = 230.0;
  s.track_deg = 90.0;
  return s;
}

icd::FlightPlan plan() {
  icd::FlightPlan p;
  p.callsign = "CCA1234";
  p.aircraft_type = "A320";
  p.route = {{"WEST", 30.0, 113.0}, {"EAST", 30.0, 116.0}};
  p.active_waypoint = 1;
  p.cleared_alt_m = 9200.0;
  p.time_ns = kT0;
  return p;
}

TEST(TrackPrediction, TheIntentIsThePlansWithANewerClearanceOnTop) {
  TrackPicture picture;
  const TrackState& track = picture.offer(sample(kT0, {30.0, 114.0}), kWall).track();
  const simulator::AircraftPerformance& a320 = picture.performance_of(track).performance;
  const std::optional<simulator::TrafficAircraft> a =
      intent_aircraft(track.sample, plan(), nullptr, false, a320);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->id, "CCA1234");
  EXPECT_DOUBLE_EQ(a->state.alt_m, 9200.0);
  EXPECT_DOUBLE_EQ(a->state.tas_mps, 230.0);
  EXPECT_DOUBLE_EQ(a->state.mass_kg, a320.typical_mass_kg);
  ASSERT_EQ(a->intent.route.size(), 2U);
  EXPECT_EQ(a->intent.route[1].name, "EAST");
  EXPECT_DOUBLE_EQ(a->intent.cleared_alt_m, 9200.0);

  ClearanceInForce climb{"CCA1234", "CCA1234", simulator::CommandKind::kClimb, 600.0, "", 10.0,
                         0.0,       ""};
  const std::optional<simulator::TrafficAircraft> cleared =
      intent_aircraft(track.sample, plan(), &climb, false, a320);
  ASSERT_TRUE(cleared);
  EXPECT_DOUBLE_EQ(cleared->intent.cleared_alt_m, 9800.0);

  ClearanceInForce too_high = climb;
  too_high.change = 6000.0;  // 15,200 m: above the band and the A320's ceiling
  std::string refusal;
  EXPECT_FALSE(intent_aircraft(track.sample, plan(), &too_high, false, a320, &refusal));
  EXPECT_FALSE(refusal.empty());
}

// A plan newer than the clearance already flies it (atc-sim publishes the plan with the commands
// in force): it is not applied twice, and the level before it is the filed level a resume
// returns to.
TEST(TrackPrediction, APlanThatHoldsTheClearanceGivesTheFiledLevelBeforeIt) {
  TrackPicture picture;
  const TrackState& track = picture.offer(sample(kT0, {30.0, 114.0}), kWall).track();
  const simulator::AircraftPerformance& a320 = picture.performance_of(track).performance;
  icd::FlightPlan held = plan();
  held.cleared_alt_m = 8900.0;  // descended by 300 m
  ClearanceInForce descend{"CCA1234", "CCA1234", simulator::CommandKind::kDescend, -300.0, "", 0.0,
                           0.0,       ""};
  const std::optional<simulator::TrafficAircraft> a =
      intent_aircraft(track.sample, held, &descend, true, a320);
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->intent.cleared_alt_m, 8900.0);
  EXPECT_DOUBLE_EQ(a->intent.filed_alt_m, 9200.0);

  ClearanceInForce slow{"CCA1234", "CCA1234", simulator::CommandKind::kSlowDown, -10.0, "", 0.0,
                        0.0,       ""};
  const std::optional<simulator::TrafficAircraft> b =
      intent_aircraft(track.sample, held, &slow, true, a320);
  ASSERT_TRUE(b);
  EXPECT_DOUBLE_EQ(b->intent.filed_alt_m, 8900.0) << "a speed change leaves the level alone";
  // Known from the plan first seen with no clearance: the speed change replaced the descent, and
  // a resume returns to 9200 m, as the pilot's does.
  const std::optional<simulator::TrafficAircraft> c =
      intent_aircraft(track.sample, held, &slow, true, a320, nullptr, 9200.0);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->intent.filed_alt_m, 9200.0);
  EXPECT_DOUBLE_EQ(c->intent.cleared_alt_m, 8900.0);
}

TEST(TrackPrediction, TheStraightLineHoldsTrackAndClimbOnTheGrid) {
  TrackPicture picture;
  TrackSample s = sample(kT0, {30.0, 114.0});
  s.vs_mps = 5.0;
  const TrackState& track = picture.offer(s, kWall).track();
  const simulator::Trajectory t = straight_line(track, 12.5, 120.0, 5.0);
  EXPECT_DOUBLE_EQ(t.t0_s, 15.0);
  EXPECT_DOUBLE_EQ(t.t_end_s(), 130.0);
  const simulator::TrajectorySample& last = t.samples.back();
  EXPECT_NEAR(simulator::distance_m({30.0, 114.0}, last.position), 230.0 * 117.5, 1.0);
  EXPECT_NEAR(simulator::bearing_deg({30.0, 114.0}, last.position), 90.0, 0.5);
  EXPECT_NEAR(last.alt_m, 9200.0 + 5.0 * 117.5, 1e-6);
}

// A level aircraft reported in 25 ft steps every 10 s: its filter's vertical rate is that of the
// steps, the reported rate (in the dead band) 0, and the straight line keeps it level.
TEST(TrackPrediction, AStraightLineKeepsALevelAircraftReportedInQuantaLevel) {
  PictureSettings settings;
  settings.vertical_rate_dead_band_mps = 0.762;
  settings.filter_max_gap_s = 15.0;
  TrackPicture picture(settings);
  const double level_m = 11582.4;  // FL380
  const double steps_m[] = {0.0, 7.62, 0.0, 7.62, 7.62, 0.0, 7.62, 7.62};
  const TrackState* track = nullptr;
  for (int k = 0; k < 8; ++k) {
    TrackSample s =
        sample(kT0 + k * 10'000'000'000LL, simulator::destination({30.0, 114.0}, 90.0, 2300.0 * k),
               level_m + steps_m[k]);
    s.vs_mps = k % 2 == 0 ? 0.33 : -0.33;  // +-64 ft/min, the feed's step
    track = &picture.offer(s, kWall + k * 10'000'000'000LL).track();
  }
  ASSERT_GT(std::abs(track->filter.velocity_enu_mps()[2]), 0.02)
      << "the filter's rate is the quanta's (0.045 m/s here: 27 m in 10 minutes)";
  const simulator::Trajectory line = straight_line(*track, 70.0, 600.0, 5.0);
  EXPECT_NEAR(line.samples.back().alt_m, line.samples.front().alt_m, 1e-9);
  EXPECT_DOUBLE_EQ(line.samples.back().vs_mps, 0.0);
}

// On the OpenSky 10 s grid a sample's position can be seconds older than its time (the
// resampling keeps the last position heard); its reported ground speed and track are the
// aircraft's own. The filter's velocity, from the positions, turns with the stale fix.
TEST(TrackPrediction, AStraightLineWithTheReportedVelocityIgnoresAStalePosition) {
  PictureSettings settings;
  settings.filter_max_gap_s = 15.0;
  TrackPicture picture(settings);
  const simulator::LatLon start{30.0, 114.0};
  const TrackState* track = nullptr;
  for (int k = 0; k < 6; ++k) {
    // The last fix is where the aircraft was 4 s before its time: 920 m short along track.
    const double along_m = 2300.0 * k - (k == 5 ? 920.0 : 0.0);
    const TrackSample s =
        sample(kT0 + k * 10'000'000'000LL, simulator::destination(start, 90.0, along_m));
    track = &picture.offer(s, kWall + k * 10'000'000'000LL).track();
  }
  const double t_s = 50.0;
  const simulator::LatLon truth = simulator::destination(start, 90.0, 2300.0 * 5 + 230.0 * 600.0);
  const simulator::Trajectory filtered =
      straight_line(*track, t_s, 600.0, 5.0, {}, StateVelocity::kFilter);
  const simulator::Trajectory reported = straight_line(*track, t_s, 600.0, 5.0);
  ASSERT_DOUBLE_EQ(filtered.t_end_s(), 650.0);
  ASSERT_DOUBLE_EQ(reported.t_end_s(), 650.0);
  EXPECT_GT(simulator::distance_m(filtered.samples.back().position, truth), 10'000.0)
      << "the filter's ground speed fell with the stale fix";
  // The position is the filter's (a little short of the truth); the velocity the aircraft's.
  EXPECT_LT(simulator::distance_m(reported.samples.back().position, truth), 1'000.0);
  EXPECT_DOUBLE_EQ(reported.samples.back().track_deg, 90.0);
}

TEST(TrackPrediction, AStateClimbLevelsOffAtTheBandsEdgeAndAClimbAboveItGoesOn) {
  const simulator::LevelBand band{6000.0, 12000.0};
  EXPECT_EQ(state_level_limit(9000.0, 5.0, band), 12000.0);
  EXPECT_EQ(state_level_limit(9000.0, -5.0, band), 6000.0);
  EXPECT_EQ(state_level_limit(9000.0, 0.0, band), std::nullopt);
  EXPECT_EQ(state_level_limit(12500.0, 5.0, band), std::nullopt) << "above the band: goes on";
  EXPECT_EQ(state_level_limit(4000.0, -5.0, band), std::nullopt) << "below the band: goes on";

  TrackPicture picture;
  TrackSample s = sample(kT0, {30.0, 114.0}, 11800.0);
  s.vs_mps = 5.0;
  const TrackState& track = picture.offer(s, kWall).track();
  const simulator::Trajectory t = straight_line(track, 0.0, 120.0, 5.0, band);
  EXPECT_NEAR(t.samples.at(8).alt_m, 11800.0 + 5.0 * 40.0, 1e-6);  // climbing at 40 s
  EXPECT_DOUBLE_EQ(t.samples.back().alt_m, 12000.0);
  EXPECT_DOUBLE_EQ(t.samples.back().vs_mps, 0.0);
}

// A level aircraft without a plan, flown on the intent assumed from its state by the
// total-energy model, stays on its straight line: what the what-if world verifies a command
// against is the detection's own prediction, until the command.
TEST(TrackPrediction, TheAssumedIntentFliesTheStraightLineAndHoldsTheLevel) {
  const simulator::AircraftPerformance& a320 = *simulator::PerformanceTable::builtin().find("A320");
  TrackPicture picture;
  const TrackState& track = picture.offer(sample(kT0, {30.0, 114.0}, 10668.0), kWall).track();
  const simulator::TrafficAircraft a = assumed_intent_aircraft(track.sample, a320, {}, 720.0);
  EXPECT_DOUBLE_EQ(a.intent.cleared_alt_m, 10668.0);
  EXPECT_DOUBLE_EQ(a.intent.filed_alt_m, 10668.0);
  EXPECT_NEAR(a.intent.cleared_cas_mps, simulator::tas_to_cas(230.0, 10668.0), 1e-9);
  ASSERT_EQ(a.intent.route.size(), 2U);
  EXPECT_GT(simulator::distance_m(a.intent.route[0].position, a.intent.route[1].position),
            400.0 * 720.0);
  simulator::TrajectoryPredictor predictor;
  const std::optional<simulator::Trajectory> flown = predictor.predict(a, 0.0, {720.0, 5.0, true});
  ASSERT_TRUE(flown);
  const simulator::Trajectory line = straight_line(track, 0.0, 720.0, 5.0);
  ASSERT_EQ(flown->samples.size(), line.samples.size());
  double worst_h_m = 0.0, worst_v_m = 0.0;
  for (std::size_t k = 0; k < line.samples.size(); ++k) {
    worst_h_m = std::max(
        worst_h_m, simulator::distance_m(flown->samples[k].position, line.samples[k].position));
    worst_v_m = std::max(worst_v_m, std::abs(flown->samples[k].alt_m - line.samples[k].alt_m));
  }
  // The model flies its ground speed at its altitude, the straight line along the ellipsoid: at
  // 10,668 m it falls behind by h / (R + h), 0.17 % of the distance (278 m of 165.6 km).
  EXPECT_LT(worst_h_m, 0.002 * 230.0 * 720.0) << "over 720 s";
  EXPECT_LT(worst_v_m, 1.0);
  // No direct-to: the route has no fix after the one it flies to.
  const simulator::CommandOutcome direct =
      simulator::apply_command({simulator::CommandKind::kDirectTo, 0.0}, a.intent, a.state, a320);
  EXPECT_FALSE(direct.accepted());
}

TEST(TrackPrediction, AClimbingAircraftWithoutAPlanIsAssumedClearedToTheBandsTop) {
  const simulator::AircraftPerformance& a320 = *simulator::PerformanceTable::builtin().find("A320");
  TrackSample s = sample(kT0, {30.0, 114.0}, 9000.0);
  s.vs_mps = 8.0;
  EXPECT_DOUBLE_EQ(assumed_intent_aircraft(s, a320, {6000.0, 11000.0}, 720.0).intent.cleared_alt_m,
                   11000.0);
  s.vs_mps = kLevelRateMps - 0.1;  // levelling off: held where it is
  EXPECT_DOUBLE_EQ(assumed_intent_aircraft(s, a320, {6000.0, 11000.0}, 720.0).intent.cleared_alt_m,
                   9000.0);
  s.vs_mps = -8.0;
  s.alt_m = 5000.0;  // descending below the band: where its rate takes it at the horizon
  EXPECT_DOUBLE_EQ(assumed_intent_aircraft(s, a320, {6000.0, 11000.0}, 300.0).intent.cleared_alt_m,
                   2600.0);
}

TEST(TrackPrediction, ASampleOnItsPredictionConformsAndOneOffItDoesNot) {
  TrackPicture picture;
  const TrackState& first = picture.offer(sample(kT0, {30.0, 114.0}), kWall).track();
  const simulator::Trajectory line = straight_line(first, 0.0, 720.0, 5.0);
  // 7 s later, where the line says, and then 2 km north of it.
  const simulator::LatLon on = simulator::destination({30.0, 114.0}, 90.0, 230.0 * 7.0);
  const TrackState& later =
      picture.offer(sample(kT0 + 7'000'000'000, on), kWall + 7'000'000'000).track();
  EXPECT_TRUE(conforms(line, later, 7.0, 500.0, 60.0));
  EXPECT_FALSE(conforms(line, later, 800.0, 500.0, 60.0));  // beyond the prediction

  TrackPicture other;
  other.offer(sample(kT0, {30.0, 114.0}), kWall);
  const TrackState& off =
      other
          .offer(sample(kT0 + 7'000'000'000, simulator::destination(on, 0.0, 2000.0)),
                 kWall + 7'000'000'000)
          .track();
  EXPECT_FALSE(conforms(line, off, 7.0, 500.0, 60.0));

  TrackPicture higher;
  higher.offer(sample(kT0, {30.0, 114.0}), kWall);
  const TrackState& up =
      higher.offer(sample(kT0 + 7'000'000'000, on, 9300.0), kWall + 7'000'000'000).track();
  EXPECT_FALSE(conforms(line, up, 7.0, 500.0, 60.0));  // 100 m above it (smoothed: over 60 m)
  EXPECT_TRUE(conforms(line, up, 7.0, 500.0, 150.0));
}

// A direct-to and then an offset, flown by atc-sim's pilot, are predicted from the plan atc-sim
// publishes as they are flown: the plan shows the direct leg from its turn point. Without it the
// service predicted the offset from the skipped waypoint's leg, 11 km off in 300 s (both-levels
// set, g4001_000133: the conflict came back after each clearance, and its loss was not
// resolved).
TEST(TrackPrediction, ADirectToAndAnOffsetArePredictedFromThePlanAsFlown) {
  // Eastbound to WPB, where the route turns 45 degrees left: direct WPC cuts the corner.
  simulator::Scenario scenario;
  simulator::AircraftInit a;
  a.callsign = "CCA1234";
  a.type = "A320";
  a.position = {30.0, 112.5};
  a.alt_m = a.cleared_alt_m = 9200.0;
  a.tas_mps = 230.0;
  a.heading_deg = simulator::bearing_deg(a.position, {30.0, 113.0});
  a.route = {{"WPA", {30.0, 112.0}},
             {"WPB", {30.0, 113.0}},
             {"WPC", {30.6, 113.6}},
             {"WPD", {31.2, 114.2}}};
  scenario.aircraft.push_back(a);
  simulator::ScenarioFlight flight(scenario, simulator::PerformanceTable::builtin());
  flight.obey_at(0, 0.0, {simulator::CommandKind::kDirectTo, 0.0});
  flight.obey_at(0, 30.0, {simulator::CommandKind::kOffsetRight, 11112.0});
  constexpr double kNowS = 60.0;
  flight.fly_to(0, kNowS);
  const simulator::FlightIntegrator& pilot = flight.integrator(0);
  ASSERT_TRUE(pilot.intent().direct_from.has_value());

  icd::FlightPlan published;  // as atc-sim's plan_of makes it
  published.callsign = flight.callsign(0);
  published.aircraft_type = flight.type(0);
  const simulator::PlanRoute shown = simulator::plan_route(pilot.intent());
  for (const simulator::Waypoint& w : shown.route)
    published.route.push_back({w.name, w.position.lat_deg, w.position.lon_deg});
  published.active_waypoint = static_cast<std::uint16_t>(shown.active_waypoint);
  published.cleared_alt_m = pilot.intent().cleared_alt_m;
  published.offset_m = pilot.intent().offset_m;
  published.time_ns = kT0 + 30'000'000'000;
  ASSERT_EQ(published.route.at(published.active_waypoint - 1U).name, "T-P");

  TrackSample track;
  track.track_id = track.callsign = flight.callsign(0);
  track.aircraft_type = flight.type(0);
  track.time_ns = kT0 + 60'000'000'000;
  track.lat_deg = pilot.state().position.lat_deg;
  track.lon_deg = pilot.state().position.lon_deg;
  track.alt_m = pilot.state().alt_m;
  track.gs_mps = pilot.state().tas_mps;
  track.track_deg = pilot.state().heading_deg;
  const ClearanceInForce offset{published.callsign,
                                published.callsign,
                                simulator::CommandKind::kOffsetRight,
                                11112.0,
                                "",
                                30.0,
                                0.0,
                                ""};
  const std::optional<simulator::TrafficAircraft> seen =
      intent_aircraft(track, published, &offset, true, pilot.performance());
  ASSERT_TRUE(seen);
  ASSERT_TRUE(seen->intent.direct_from.has_value());
  EXPECT_LT(simulator::distance_m(*seen->intent.direct_from, *pilot.intent().direct_from), 1e-3);
  EXPECT_EQ(seen->intent.active_waypoint, pilot.intent().active_waypoint);
  EXPECT_EQ(seen->intent.route.size(), pilot.intent().route.size());

  simulator::TrajectoryPredictor predictor(simulator::kVerificationTolerances);
  const std::optional<simulator::Trajectory> predicted =
      predictor.predict(*seen, kNowS, {300.0, 1.0});
  ASSERT_TRUE(predicted);
  double h_max = 0.0;
  for (const double after : {60.0, 120.0, 300.0}) {
    flight.fly_to(0, kNowS + after);
    const simulator::TrajectorySample& p =
        predicted->samples.at(static_cast<std::size_t>(std::lround(after / predicted->dt_s)));
    h_max =
        std::max(h_max, simulator::distance_m(p.position, flight.integrator(0).state().position));
  }
  EXPECT_LT(h_max, 50.0) << "the predicted and the flown position at 60, 120 or 300 s";
}

// atc-sim publishes a plan when a leg ends too: one newer than a clearance, from before the pilot
// acted on it, does not hold it (a descent was then predicted not flown, and its conflict came
// back 1 s after it resolved, until the pilot's own plan came: both-levels set, g4001_000011).
TEST(TrackPrediction, APlanHoldsAClearanceOnlyOnceItShowsIt) {
  using simulator::CommandKind;
  const icd::FlightPlan before = plan();  // at 9200 m, published at 12 s (a leg's end)
  const ClearanceInForce descend{"CCA1234", "CCA1234", CommandKind::kDescend, -600.0, "", 10.0,
                                 8600.0,    ""};
  EXPECT_FALSE(plan_holds(before, 12.0, descend, 9200.0)) << "the pilot had not acted yet";
  icd::FlightPlan after = before;
  after.cleared_alt_m = 8600.0;
  EXPECT_TRUE(plan_holds(after, 15.0, descend, 9200.0));
  EXPECT_FALSE(plan_holds(after, 9.0, descend, 9200.0)) << "older than the clearance";

  ClearanceInForce faster{"CCA1234", "CCA1234", CommandKind::kSpeedUp, 5.0, "", 10.0, 140.0, ""};
  after = before;
  after.cleared_cas_mps = 140.4;  // the pilot's schedule CAS a moment later
  EXPECT_FALSE(plan_holds(before, 15.0, faster, 9200.0));
  EXPECT_TRUE(plan_holds(after, 15.0, faster, 9200.0));

  const ClearanceInForce offset{"CCA1234", "CCA1234", CommandKind::kOffsetRight, 11112.0, "", 10.0,
                                0.0,       ""};
  after = before;
  after.offset_m = 11112.0;
  EXPECT_FALSE(plan_holds(before, 15.0, offset, 9200.0));
  EXPECT_TRUE(plan_holds(after, 15.0, offset, 9200.0));

  icd::FlightPlan three = before;
  three.route.push_back({"NEXT", 30.5, 117.0});
  const ClearanceInForce direct{"CCA1234", "CCA1234", CommandKind::kDirectTo, 0.0, "", 10.0,
                                0.0,       "NEXT"};
  after = three;
  after.route.insert(after.route.begin() + 2, {"T-P", 30.0, 114.5});
  after.active_waypoint = 3;
  EXPECT_FALSE(plan_holds(three, 15.0, direct, 9200.0));
  EXPECT_TRUE(plan_holds(after, 15.0, direct, 9200.0));

  const ClearanceInForce resume{"CCA1234", "CCA1234", CommandKind::kResume, 0.0, "", 20.0, 0.0, ""};
  icd::FlightPlan descended = before;
  descended.cleared_alt_m = 8600.0;
  EXPECT_FALSE(plan_holds(descended, 25.0, resume, 9200.0)) << "still at the cleared level";
  EXPECT_TRUE(plan_holds(before, 25.0, resume, 9200.0));
  EXPECT_FALSE(plan_holds(after, 25.0, resume, 9200.0)) << "still direct";
}

}  // namespace
}  // namespace atc::service
