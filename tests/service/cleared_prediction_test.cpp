// atc-loop's check of the service's prediction of a cleared aircraft against where it flew.
#include "cleared_prediction.hpp"

#include <gtest/gtest.h>

#include "atc/service/track_prediction.hpp"
#include "atc/simulator/performance.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::service::loop {
namespace {

constexpr std::int64_t kStartNs = 1'750'000'000'000'000'000;
constexpr std::int64_t kSecondNs = 1'000'000'000;

// An A320 eastbound at 9200 m, its sample at 10 s, cleared to climb 300 m at 10.5 s.
ClearedAircraft cleared_climb() {
  ClearedAircraft a;
  a.sample.track_id = a.sample.callsign = "CCA1234";
  a.sample.aircraft_type = "A320";
  a.sample.time_ns = kStartNs + 10 * kSecondNs;
  a.sample.lat_deg = 30.0;
  a.sample.lon_deg = 114.0;
  a.sample.alt_m = 9200.0;
  a.sample.gs_mps = 230.0;
  a.sample.track_deg = 90.0;
  a.plan.callsign = "CCA1234";
  a.plan.aircraft_type = "A320";
  a.plan.route = {{"WEST", 30.0, 113.0}, {"EAST", 30.0, 118.0}};
  a.plan.active_waypoint = 1;
  a.plan.cleared_alt_m = 9200.0;
  a.plan.time_ns = kStartNs;
  a.clearance = {"CCA1234", "CCA1234", simulator::CommandKind::kClimb, 300.0, "", 10.5, 9500.0, ""};
  a.filed_alt_m = 9200.0;
  return a;
}

// The aircraft as the service would predict it (the clearance flown from act_s, by default its
// pilot's reaction after it was issued), at each second, as a flown track shifted up by `dv_m`.
FlownTrack flown_as_predicted(const ClearedAircraft& a, double dv_m, double until_s,
                              std::optional<double> act_s = std::nullopt) {
  const simulator::AircraftPerformance& a320 = *simulator::PerformanceTable::builtin().find("A320");
  simulator::TrajectoryPredictor predictor;
  const std::optional<simulator::Trajectory> p = cleared_flight(
      predictor, a.sample, a.plan, a.clearance, a320, a.filed_alt_m, 10.0,
      act_s.value_or(a.clearance.issued_t_s + a.pilot_reaction_s), {until_s, 1.0, false});
  EXPECT_TRUE(p.has_value());
  if (!p) return {};
  FlownTrack f;
  f.id = "CCA1234";
  for (std::size_t k = 0; k < p->samples.size(); ++k)
    f.samples.push_back(
        {p->t0_s + static_cast<double>(k), p->samples[k].position, p->samples[k].alt_m + dv_m});
  return f;
}

TEST(ClearedPrediction, AFlightAsPredictedHasNoErrorAndAShiftedOneItsShift) {
  const ClearedAircraft a = cleared_climb();
  const std::vector<PredictionError> none =
      prediction_errors(a, flown_as_predicted(a, 0.0, 400.0), kStartNs);
  ASSERT_EQ(none.size(), 3U);
  for (const PredictionError& e : none) {
    // The two grids (5 s and 1 s) interpolated, the climb begun between two 5 s samples.
    EXPECT_LT(e.h_m, 5.0) << e.horizon_s;
    EXPECT_LT(std::abs(e.v_m), 2.0) << e.horizon_s;
    EXPECT_DOUBLE_EQ(e.issued_s, 10.5);
  }
  EXPECT_DOUBLE_EQ(none[2].horizon_s, 300.0);
  const std::vector<PredictionError> low =
      prediction_errors(a, flown_as_predicted(a, -50.0, 400.0), kStartNs);
  ASSERT_EQ(low.size(), 3U);
  EXPECT_NEAR(low[1].v_m, 50.0, 1.0);  // predicted 50 m above where it flew

  const nlohmann::ordered_json j = summarize_errors(low);
  EXPECT_EQ(j["120"]["n"], 1U);
  EXPECT_NEAR(j["120"]["v_p50_m"].get<double>(), 50.0, 1.0);
}

// The service predicts the clearance flown its pilot's reaction after it was issued; so is it
// measured (applied at once, a long climb is predicted 5 s of climb above the flight at 60 s).
TEST(ClearedPrediction, TheClearanceIsFlownThePilotsReactionAfterIt) {
  ClearedAircraft a = cleared_climb();
  a.clearance.change = 1500.0;
  const FlownTrack flown = flown_as_predicted(a, 0.0, 400.0, a.clearance.issued_t_s + 5.0);
  a.pilot_reaction_s = 5.0;
  const std::vector<PredictionError> reacted = prediction_errors(a, flown, kStartNs);
  ASSERT_EQ(reacted.size(), 3U);
  EXPECT_LT(std::abs(reacted[0].v_m), 1.0);
  a.pilot_reaction_s = 0.0;
  const std::vector<PredictionError> at_once = prediction_errors(a, flown, kStartNs);
  ASSERT_EQ(at_once.size(), 3U);
  EXPECT_GT(at_once[0].v_m, 15.0) << "predicted above the flight at 60 s";
}

TEST(ClearedPrediction, HorizonsBeyondTheFlightAreNotMeasured) {
  const ClearedAircraft a = cleared_climb();
  const std::vector<PredictionError> e =
      prediction_errors(a, flown_as_predicted(a, 0.0, 150.0), kStartNs);
  ASSERT_EQ(e.size(), 2U);  // 60 and 120 s; the flight ends before 310 s
  EXPECT_EQ(summarize_errors(e)["300"]["n"], 0U);
}

TEST(ClearedPrediction, HorizonsAfterTheNextClearanceAreNotMeasured) {
  ClearedAircraft a = cleared_climb();
  a.superseded_s = 200.0;  // cleared again at 200 s: 70.5 and 130.5 s are measured, not 310.5
  EXPECT_EQ(prediction_errors(a, flown_as_predicted(cleared_climb(), 0.0, 400.0), kStartNs).size(),
            2U);
}

TEST(ClearedPrediction, AClearanceTheServiceCannotFlyIsSaidSo) {
  ClearedAircraft a = cleared_climb();
  a.clearance.change = 5000.0;  // above the A320's ceiling
  std::string refusal;
  EXPECT_TRUE(
      prediction_errors(a, flown_as_predicted(cleared_climb(), 0.0, 400.0), kStartNs, &refusal)
          .empty());
  EXPECT_FALSE(refusal.empty());
}

}  // namespace
}  // namespace atc::service::loop
