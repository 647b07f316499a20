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
  a.clearance = {"CCA1234", "CCA1234", simulator::CommandKind::kClimb, 300.0, "", 10.5};
  a.filed_alt_m = 9200.0;
  return a;
}

// The aircraft as the service would predict it, at each second, as a flown track shifted up by
// `dv_m`.
FlownTrack flown_as_predicted(const ClearedAircraft& a, double dv_m, double until_s) {
  const simulator::AircraftPerformance& a320 = *simulator::PerformanceTable::builtin().find("A320");
  const std::optional<simulator::TrafficAircraft> t =
      intent_aircraft(a.sample, a.plan, &a.clearance, false, a320);
  EXPECT_TRUE(t.has_value());
  simulator::TrajectoryPredictor predictor;
  const std::optional<simulator::Trajectory> p = predictor.predict(*t, 10.0, {until_s, 1.0, false});
  EXPECT_TRUE(p.has_value());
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
    EXPECT_LT(e.h_m, 5.0) << e.horizon_s;  // the two grids (5 s and 1 s) interpolated
    EXPECT_LT(std::abs(e.v_m), 1.0) << e.horizon_s;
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
