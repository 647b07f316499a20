// The point-mass model integrated by CVODE against closed forms, and each ATC command's effect.
#include <gtest/gtest.h>

#include <cmath>

#include "atc/simulator/flight_integrator.hpp"
#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/isa.hpp"
#include "atc/simulator/point_mass_model.hpp"
#include "atc/simulator/units.hpp"

namespace atc::simulator {
namespace {

const AircraftPerformance& a320() { return *PerformanceTable::builtin().find("A320"); }

// An eastbound route through (30N, 114E) with a long straight leg.
FlightIntent straight_route(double alt_m) {
  FlightIntent intent;
  intent.route = {{"WPA", {30.0, 112.0}}, {"WPB", {30.0, 118.0}}};
  intent.active_waypoint = 1;
  intent.filed_alt_m = alt_m;
  intent.cleared_alt_m = alt_m;
  return intent;
}

AircraftState on_route(double alt_m, const FlightIntent& intent, const AircraftPerformance& perf) {
  AircraftState s;
  s.position = {30.0, 113.0};
  s.alt_m = alt_m;
  s.heading_deg = bearing_deg(s.position, intent.route[1].position);
  s.tas_mps = target_tas_mps(intent, perf, alt_m);
  s.mass_kg = perf.typical_mass_kg;
  return s;
}

TEST(PointMass, LevelUnacceleratedFlightAlongAMeridian) {
  FlightIntegrator fi(a320());
  AircraftState s{{20.0, 110.0}, 10000.0, 230.0, 0.0, 60000.0};
  fi.reset(0.0, s, straight_route(10000.0));
  fi.set_open_loop(OpenLoopControls{});
  ASSERT_EQ(fi.advance_to(600.0), IntegrationStatus::kOk);
  const AircraftState e = fi.state();
  // A meridian is a geodesic; flown at height h, the ground covers V t M / (M + h).
  const double lat = deg_to_rad(20.6), w = std::sqrt(1 - kWgs84E2 * std::sin(lat) * std::sin(lat));
  const double meridian_radius = kWgs84A * (1 - kWgs84E2) / (w * w * w);
  EXPECT_NEAR(distance_m(s.position, e.position),
              230.0 * 600.0 * meridian_radius / (meridian_radius + 10000.0), 0.5);
  EXPECT_NEAR(e.position.lon_deg, 110.0, 1e-9);
  EXPECT_NEAR(e.alt_m, 10000.0, 1e-6);
  EXPECT_NEAR(e.tas_mps, 230.0, 1e-6);
  // Mass falls by the cruise fuel flow (T = D at level, constant speed), within 1 %.
  const EnergyBalance eb = energy_balance(10000.0, 230.0, 60000.0, {}, a320());
  EXPECT_NEAR(60000.0 - e.mass_kg, eb.fuel_flow_kgps * 600.0, 0.01 * eb.fuel_flow_kgps * 600.0);
}

TEST(PointMass, ConstantBankTurnRadiusAndRate) {
  // 450 KTAS, 25 degrees of bank: R = 6.33 NM, 1.132 deg/s (VALIDATION_flight_model.md section 4).
  const double v = kt_to_mps(450.0), bank = deg_to_rad(25.0);
  FlightIntegrator fi(a320());
  const AircraftState s{{30.0, 114.0}, 10000.0, v, 0.0, 60000.0};
  fi.reset(0.0, s, straight_route(10000.0));
  fi.set_open_loop(OpenLoopControls{bank, 0.0, 0.0});
  const double rate_deg_s = rad_to_deg(kG0 * std::tan(bank) / v);
  EXPECT_NEAR(rate_deg_s, 1.132, 0.001);
  const double half_turn_s = 180.0 / rate_deg_s;
  ASSERT_EQ(fi.advance_to(half_turn_s), IntegrationStatus::kOk);
  // Meridians converge over the 23 km the turn moves east: the true heading differs from 180
  // degrees by about that convergence (0.12 degrees at 30N).
  EXPECT_NEAR(fi.state().heading_deg, 180.0, 0.2);
  // After half a circle the aircraft is one diameter east of the start (flown at 10 km, the
  // ground diameter is smaller by R_earth / (R_earth + h)).
  const double radius = v * v / (kG0 * std::tan(bank));
  EXPECT_NEAR(m_to_nm(radius), 6.33, 0.01);
  const double ground_diameter = 2.0 * radius * kMeanEarthRadius / (kMeanEarthRadius + 10000.0);
  EXPECT_NEAR(distance_m(s.position, fi.state().position), ground_diameter, 1e-4 * ground_diameter);
  EXPECT_NEAR(bearing_deg(s.position, fi.state().position), 90.0, 0.1);
}

TEST(PointMass, ConstantRateClimb) {
  FlightIntegrator fi(a320());
  fi.reset(0.0, {{30.0, 114.0}, 8000.0, 220.0, 90.0, 60000.0}, straight_route(8000.0));
  fi.set_open_loop(OpenLoopControls{0.0, 5.0, 0.0});
  ASSERT_EQ(fi.advance_to(200.0), IntegrationStatus::kOk);
  EXPECT_NEAR(fi.state().alt_m, 9000.0, 1e-3);
  EXPECT_NEAR(fi.state().tas_mps, 220.0, 1e-6);
}

// (T - D) V / m integrated along a guided climb with a speed change equals the change of specific
// energy g0 h + V^2 / 2 (the total-energy balance), to 1e-3 relative.
TEST(PointMass, EnergyBalanceResidualOfAGuidedClimb) {
  const AircraftPerformance& perf = a320();
  FlightIntent intent = straight_route(8900.0);
  FlightIntegrator fi(perf);
  fi.reset(0.0, on_route(8900.0, intent, perf), intent);
  ASSERT_TRUE(fi.apply({CommandKind::kClimb, 900.0}).accepted());
  ASSERT_TRUE(fi.apply({CommandKind::kSlowDown, -kt_to_mps(20.0)}).accepted());
  const auto specific_power = [&] {
    const AircraftState s = fi.state();
    const EnergyBalance e = energy_balance(s.alt_m, s.tas_mps, s.mass_kg, fi.controls(), perf);
    return (e.thrust_n - e.drag_n) * s.tas_mps / s.mass_kg;
  };
  const AircraftState s0 = fi.state();
  double work = 0.0, previous = specific_power();
  constexpr double kDt = 0.05;
  for (double t = kDt; t <= 150.0 + 1e-9; t += kDt) {
    ASSERT_EQ(fi.advance_to(t), IntegrationStatus::kOk);
    const double now = specific_power();
    work += 0.5 * (previous + now) * kDt;
    previous = now;
  }
  const AircraftState s1 = fi.state();
  const double de =
      kG0 * (s1.alt_m - s0.alt_m) + 0.5 * (s1.tas_mps * s1.tas_mps - s0.tas_mps * s0.tas_mps);
  ASSERT_GT(std::abs(de), 1000.0);
  EXPECT_NEAR(work / de, 1.0, 1e-3);
}

}  // namespace
}  // namespace atc::simulator
