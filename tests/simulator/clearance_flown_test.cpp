// What the service's predictor says a cleared aircraft does, against how the pseudo-pilot flies
// the clearance: each kind, 60, 120 and 300 s after it is acted on, from the same true state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "atc/simulator/encounter.hpp"
#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/scenario_flight.hpp"
#include "atc/simulator/trajectory_predictor.hpp"
#include "atc/simulator/units.hpp"

namespace atc::simulator {
namespace {

struct Case {
  std::string name;
  AtcCommand command;
  std::vector<AtcCommand> before;  ///< cleared at the start (an offset before its resume)
};

// The predictor at the service's tolerances and the pilot differ only by the integration's
// tolerances and by where the pilot's step meets the clearance: metres, never a mismatch of
// semantics (a level, a rate, an offset's geometry, a direct-to's leg, a resume). A mismatch
// shows as hundreds of metres (an offset's 11 km, a 30 kt speed change's 4.6 km in 300 s).
TEST(ClearanceFlown, ThePredictorFliesEachClearanceAsThePilotDoes) {
  const Scenario scenario = make_encounter({});
  const PerformanceTable& table = PerformanceTable::builtin();
  const std::vector<Case> cases{
      {"climb 600 m", {CommandKind::kClimb, 600.0}, {}},
      {"descend 600 m", {CommandKind::kDescend, -600.0}, {}},
      {"speed up 10 kt", {CommandKind::kSpeedUp, kt_to_mps(10.0)}, {}},
      {"slow down 30 kt", {CommandKind::kSlowDown, -kt_to_mps(30.0)}, {}},
      {"offset left 6 NM", {CommandKind::kOffsetLeft, -nm_to_m(6.0)}, {}},
      {"offset right 6 NM", {CommandKind::kOffsetRight, nm_to_m(6.0)}, {}},
      {"direct to", {CommandKind::kDirectTo, 0.0}, {}},
      {"resume after an offset and a climb",
       {CommandKind::kResume, 0.0},
       {{CommandKind::kOffsetLeft, -nm_to_m(6.0)}, {CommandKind::kClimb, 600.0}}},
  };
  constexpr double kActS = 120.0;
  TrajectoryPredictor predictor(kVerificationTolerances);
  for (const Case& c : cases) {
    ScenarioFlight flight(scenario, table);
    for (const AtcCommand& earlier : c.before) flight.obey_at(0, 0.0, earlier);
    flight.fly_to(0, kActS);
    const FlightIntegrator& pilot = flight.integrator(0);
    TrafficAircraft aircraft;
    aircraft.id = flight.callsign(0);
    aircraft.perf = &pilot.performance();
    aircraft.state = pilot.state();
    aircraft.intent = pilot.intent();
    const std::optional<Trajectory> predicted =
        predictor.what_if_at(aircraft, c.command, kActS, kActS, {300.0, 1.0, false});
    ASSERT_TRUE(predicted.has_value()) << c.name;
    flight.obey_at(0, kActS, c.command);
    double h_max = 0.0, v_max = 0.0, moved = 0.0;
    for (const double after : {60.0, 120.0, 300.0}) {
      flight.fly_to(0, kActS + after);
      const AircraftState flown = flight.integrator(0).state();
      const TrajectorySample& p =
          predicted->samples.at(static_cast<std::size_t>(std::lround(after / predicted->dt_s)));
      ASSERT_NEAR(p.t_s, kActS + after, 1e-6) << c.name;
      h_max = std::max(h_max, distance_m(p.position, flown.position));
      v_max = std::max(v_max, std::abs(p.alt_m - flown.alt_m));
      moved = std::max(moved, distance_m(aircraft.state.position, flown.position));
    }
    RecordProperty(c.name, std::to_string(h_max) + " m, " + std::to_string(v_max) + " m");
    EXPECT_GT(moved, 30000.0) << c.name << ": it flew on";
    EXPECT_LT(h_max, 50.0) << c.name << ": horizontally, at 60, 120 or 300 s";
    EXPECT_LT(v_max, 5.0) << c.name << ": vertically, at 60, 120 or 300 s";
  }
}

}  // namespace
}  // namespace atc::simulator
