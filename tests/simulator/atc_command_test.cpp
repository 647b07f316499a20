// Each ATC command flown by the guided model: levels, speeds, offsets, direct-to, resume, refusals;
// and its events (level-off, leg switch) met by fast-time sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "atc/simulator/flight_integrator.hpp"
#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/isa.hpp"
#include "atc/simulator/units.hpp"

namespace atc::simulator {
namespace {

FlightIntent east_route(double alt_m) {
  FlightIntent intent;
  intent.route = {{"WPA", {30.0, 110.0}}, {"WPB", {30.0, 116.0}}, {"WPC", {34.0, 116.0}}};
  intent.active_waypoint = 1;
  intent.filed_alt_m = alt_m;
  intent.cleared_alt_m = alt_m;
  return intent;
}

FlightIntegrator flying(const AircraftPerformance& perf, double alt_m, LatLon at = {30.0, 111.0}) {
  const FlightIntent intent = east_route(alt_m);
  FlightIntegrator fi(perf);
  AircraftState s;
  s.position = at;
  s.alt_m = alt_m;
  s.heading_deg = bearing_deg(at, intent.route[1].position);
  s.tas_mps = target_tas_mps(intent, perf, alt_m);
  s.mass_kg = perf.typical_mass_kg;
  fi.reset(0.0, s, intent);
  return fi;
}

// Flies in 1 s steps until `done` or t_max; returns the time it became true.
template <typename Done>
double fly_until(FlightIntegrator& fi, double t_max, Done done) {
  for (double t = fi.t_s() + 1.0; t <= t_max; t += 1.0) {
    EXPECT_EQ(fi.advance_to(t), IntegrationStatus::kOk);
    if (done(fi)) return t;
  }
  return -1.0;
}

double cross_track(const FlightIntegrator& fi) {
  const auto& r = fi.intent().route;
  return cross_track_m(r[0].position, r[1].position, fi.state().position);
}

// Level changes take change / (WRAP mean rate) within 15 %, plus a capture allowance of 2 s
// (the model changes rate at once and captures the level exactly by a root event).
TEST(AtcCommand, LevelChangesAtTheTypesMeanRate) {
  constexpr double kAllowance_s = 2.0;
  for (const AircraftPerformance& perf : PerformanceTable::builtin().types()) {
    for (const double change : {600.0, -900.0}) {
      // Above every type's crossover altitude (the E190's is highest, 10,090 m) Mach is held and
      // the constant-Mach rates apply; climbs start near FL330, where the climb thrust is
      // calibrated (higher up the excess thrust caps the rate below the WRAP mean, as it should).
      const double start = change > 0 ? 10100.0 : 10700.0;
      FlightIntegrator fi = flying(perf, start);
      const double rate = change > 0 ? perf.climb_rate_mach_mps : perf.descent_rate_mach_mps;
      ASSERT_TRUE(
          fi.apply({change > 0 ? CommandKind::kClimb : CommandKind::kDescend, change}).accepted())
          << perf.icao_type;
      const double target = start + change;
      const double t = fly_until(fi, 600.0, [&](const FlightIntegrator& f) {
        return f.vertical_mode() == VerticalMode::kLevel;
      });
      const double expected = std::abs(change) / rate;
      EXPECT_GT(t, 0.85 * expected) << perf.icao_type << " " << change;
      EXPECT_LT(t, 1.15 * expected + kAllowance_s) << perf.icao_type << " " << change;
      EXPECT_DOUBLE_EQ(fi.state().alt_m, target) << perf.icao_type;
      EXPECT_EQ(fi.level_off_events(), 1);
    }
  }
}

TEST(AtcCommand, SpeedChangeReachesAndHoldsTheNewCas) {
  const AircraftPerformance& perf = *PerformanceTable::builtin().find("B738");
  FlightIntegrator fi = flying(perf, 8900.0);
  const double cas0 = current_cas_target_mps(fi.intent(), perf, 8900.0);
  ASSERT_TRUE(fi.apply({CommandKind::kSlowDown, -kt_to_mps(20.0)}).accepted());
  EXPECT_NEAR(fi.intent().cleared_cas_mps, cas0 - kt_to_mps(20.0), 1e-9);
  ASSERT_EQ(fi.advance_to(180.0), IntegrationStatus::kOk);
  const double cas = tas_to_cas(fi.state().tas_mps, fi.state().alt_m);
  EXPECT_NEAR(mps_to_kt(cas), mps_to_kt(cas0) - 20.0, 1.0);  // within 1 kt (AIM: pilots hold 10 kt)
  ASSERT_EQ(fi.advance_to(400.0), IntegrationStatus::kOk);
  EXPECT_NEAR(mps_to_kt(tas_to_cas(fi.state().tas_mps, fi.state().alt_m)), mps_to_kt(cas0) - 20.0,
              0.1);
}

TEST(AtcCommand, LateralOffsetOfSixNauticalMiles) {
  const AircraftPerformance& perf = *PerformanceTable::builtin().find("A320");
  for (const CommandKind kind : {CommandKind::kOffsetRight, CommandKind::kOffsetLeft}) {
    FlightIntegrator fi = flying(perf, 9800.0);
    const double offset = (kind == CommandKind::kOffsetRight ? 1.0 : -1.0) * nm_to_m(6.0);
    ASSERT_TRUE(fi.apply({kind, offset}).accepted());
    // Joined with a 30 degree intercept: the track never departs more than 30 degrees from the leg.
    double max_angle = 0.0;
    for (double t = 1.0; t <= 500.0; t += 1.0) {
      ASSERT_EQ(fi.advance_to(t), IntegrationStatus::kOk);
      max_angle = std::max(max_angle, std::abs(wrap_180(fi.state().heading_deg - 90.0)));
    }
    EXPECT_LT(max_angle, 31.0);
    EXPECT_GT(max_angle, 25.0);
    EXPECT_NEAR(m_to_nm(cross_track(fi)), m_to_nm(offset), 0.1);
  }
}

TEST(AtcCommand, DirectToSkipsTheActiveWaypoint) {
  const AircraftPerformance& perf = *PerformanceTable::builtin().find("A320");
  FlightIntegrator fi = flying(perf, 9800.0, {30.0, 113.0});
  ASSERT_TRUE(fi.apply({CommandKind::kDirectTo, 0.0}).accepted());
  EXPECT_EQ(fi.intent().active_waypoint, 2u);
  ASSERT_EQ(fi.advance_to(300.0), IntegrationStatus::kOk);
  const LatLon wpc = fi.intent().route[2].position;
  EXPECT_NEAR(wrap_180(fi.state().heading_deg - bearing_deg(fi.state().position, wpc)), 0.0, 0.5);
  // There is nothing after the last waypoint to go direct to.
  const CommandOutcome again = fi.apply({CommandKind::kDirectTo, 0.0});
  EXPECT_FALSE(again.accepted());
  EXPECT_NE(again.refusal.find("no waypoint"), std::string::npos);
}

TEST(AtcCommand, ResumeReturnsToRouteLevelAndSpeed) {
  const AircraftPerformance& perf = *PerformanceTable::builtin().find("A321");
  FlightIntegrator fi = flying(perf, 9800.0);
  const double schedule_cas = current_cas_target_mps(fi.intent(), perf, 9800.0);
  ASSERT_TRUE(fi.apply({CommandKind::kOffsetLeft, -nm_to_m(6.0)}).accepted());
  ASSERT_TRUE(fi.apply({CommandKind::kClimb, 600.0}).accepted());
  ASSERT_TRUE(fi.apply({CommandKind::kSlowDown, -kt_to_mps(10.0)}).accepted());
  ASSERT_EQ(fi.advance_to(400.0), IntegrationStatus::kOk);
  EXPECT_NEAR(fi.state().alt_m, 10400.0, 1e-6);
  EXPECT_GT(std::abs(cross_track(fi)), nm_to_m(5.5));
  ASSERT_TRUE(fi.apply({CommandKind::kResume, 0.0}).accepted());
  ASSERT_EQ(fi.advance_to(1000.0), IntegrationStatus::kOk);
  EXPECT_LT(m_to_nm(std::abs(cross_track(fi))), 0.1);
  EXPECT_DOUBLE_EQ(fi.state().alt_m, 9800.0);
  EXPECT_NEAR(mps_to_kt(tas_to_cas(fi.state().tas_mps, fi.state().alt_m)), mps_to_kt(schedule_cas),
              1.0);
}

TEST(AtcCommand, FlyByTurnAtTheWaypointWithinBankLimits) {
  const AircraftPerformance& perf = *PerformanceTable::builtin().find("A320");
  FlightIntegrator fi =
      flying(perf, 9800.0, {30.0, 115.0});  // 96 km before the 90 degree turn at WPB
  double max_bank = 0.0;
  for (double t = 1.0; t <= 900.0; t += 1.0) {
    ASSERT_EQ(fi.advance_to(t), IntegrationStatus::kOk);
    max_bank = std::max(max_bank, std::abs(fi.controls().bank_rad));
  }
  EXPECT_EQ(fi.waypoint_events(), 1);
  EXPECT_EQ(fi.intent().active_waypoint, 2u);
  EXPECT_LE(max_bank, deg_to_rad(25.0) + 1e-12);
  EXPECT_GT(max_bank, deg_to_rad(20.0));
  const auto& r = fi.intent().route;
  EXPECT_LT(std::abs(cross_track_m(r[1].position, r[2].position, fi.state().position)), 50.0);
  EXPECT_NEAR(fi.state().heading_deg, 0.0 + bearing_deg(fi.state().position, r[2].position), 0.5);
}

TEST(AtcCommand, OutsideTheEnvelopeIsRefusedWithAReason) {
  const AircraftPerformance& perf = *PerformanceTable::builtin().find("E190");
  FlightIntegrator fi = flying(perf, 11900.0);
  const CommandOutcome high = fi.apply({CommandKind::kClimb, 900.0});
  EXPECT_FALSE(high.accepted());
  EXPECT_NE(high.refusal.find("ceiling"), std::string::npos) << high.refusal;
  const CommandOutcome fast = fi.apply({CommandKind::kSpeedUp, kt_to_mps(30.0)});
  EXPECT_FALSE(fast.accepted());
  EXPECT_NE(fast.refusal.find("M_MO"), std::string::npos) << fast.refusal;
  const CommandOutcome sign = fi.apply({CommandKind::kDescend, 300.0});
  EXPECT_FALSE(sign.accepted());
  EXPECT_NE(sign.refusal.find("negative"), std::string::npos) << sign.refusal;
  EXPECT_DOUBLE_EQ(fi.intent().cleared_alt_m, 11900.0);  // refused commands change nothing
}

// A climb (its level-off) and a fly-by turn (the leg switch): the events fast-time prediction
// meets.
FlightIntegrator climbing_into_a_turn(const AircraftPerformance& perf) {
  FlightIntegrator fi = flying(perf, 9800.0, {30.0, 115.0});  // 96 km before the turn at WPB
  EXPECT_TRUE(fi.apply({CommandKind::kClimb, 600.0}).accepted());
  return fi;
}

struct Sampled {
  double t_s;
  AircraftState state;
  double vs_mps;
};

void expect_same(const AircraftState& a, const AircraftState& b, double t_s) {
  EXPECT_LT(distance_m(a.position, b.position), 1e-3) << t_s;
  EXPECT_NEAR(a.alt_m, b.alt_m, 1e-3) << t_s;
  EXPECT_NEAR(a.tas_mps, b.tas_mps, 1e-6) << t_s;
  EXPECT_NEAR(a.heading_deg, b.heading_deg, 1e-6) << t_s;
}

TEST(FlightIntegrator, SamplingFromTheInterpolantGivesTheStatesOfAdvancingToEachTime) {
  const AircraftPerformance& perf = *PerformanceTable::builtin().find("A320");
  FlightIntegrator stepped = climbing_into_a_turn(perf);
  FlightIntegrator sampled = climbing_into_a_turn(perf);
  std::vector<Sampled> out;
  ASSERT_EQ(sampled.sample_at(0.0, 5.0, 181,
                              [&](double t, const AircraftState& s, double vs) {
                                out.push_back({t, s, vs});
                              }),
            IntegrationStatus::kOk);
  ASSERT_EQ(out.size(), 181U);
  bool climbed = false;
  for (const Sampled& at : out) {
    ASSERT_EQ(stepped.advance_to(at.t_s), IntegrationStatus::kOk);
    EXPECT_DOUBLE_EQ(at.t_s, stepped.t_s());
    expect_same(at.state, stepped.state(), at.t_s);
    EXPECT_NEAR(at.vs_mps, stepped.vertical_speed_mps(), 1e-6) << at.t_s;
    climbed = climbed || at.vs_mps > 5.0;
  }
  EXPECT_TRUE(climbed);
  EXPECT_EQ(sampled.level_off_events(), 1);  // both events came inside the sampled span
  EXPECT_EQ(sampled.waypoint_events(), 1);
  EXPECT_DOUBLE_EQ(sampled.t_s(), 900.0);  // and it stands at the last time, as advance_to
  expect_same(sampled.state(), stepped.state(), 900.0);
}

TEST(FlightIntegrator, AnEventJustAfterTheLastSampledTimeIsFlownByTheNextAdvance) {
  const AircraftPerformance& perf = *PerformanceTable::builtin().find("A320");
  FlightIntegrator reference = climbing_into_a_turn(perf);
  ASSERT_EQ(reference.advance_to(900.0), IntegrationStatus::kOk);
  // Sampling stops at every second of the climb: CVODE's last step often passes the level-off.
  int ended_before_level_off = 0;
  for (double t_last = 30.0; t_last <= 120.0; t_last += 1.0) {
    FlightIntegrator fi = climbing_into_a_turn(perf);
    ASSERT_EQ(fi.sample_at(0.0, t_last / 10.0, 11, [](double, const AircraftState&, double) {}),
              IntegrationStatus::kOk);
    ended_before_level_off += fi.level_off_events() == 0 ? 1 : 0;
    ASSERT_EQ(fi.advance_to(900.0), IntegrationStatus::kOk);
    EXPECT_EQ(fi.level_off_events(), 1) << t_last;
    EXPECT_EQ(fi.waypoint_events(), 1) << t_last;
    EXPECT_LT(distance_m(fi.state().position, reference.state().position), 1.0) << t_last;
    EXPECT_DOUBLE_EQ(fi.state().alt_m, 10400.0) << t_last;
  }
  EXPECT_GT(ended_before_level_off, 0);
}

}  // namespace
}  // namespace atc::simulator
