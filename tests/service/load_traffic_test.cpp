// atc-latency's traffic: its layout, that only the planted pairs conflict (predicted by the
// simulator's own predictor and detector), the report schedule and the replacement of pairs.
#include "load_traffic.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "atc/simulator/conflict_detection.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::service::latency {
namespace {

constexpr std::int64_t kEpochNs = 1'800'000'000'000'000'000;

TEST(LoadTraffic, LayoutScalesTheBoxAndPlantsPairs) {
  LoadSettings s;
  s.aircraft = 30;
  LoadLayout l = layout_of(s);
  EXPECT_EQ(l.planted_pairs, 12U);
  EXPECT_EQ(l.clusters, 4U);  // every third
  EXPECT_EQ(l.planted_aircraft, 28U);
  EXPECT_EQ(l.background, 2U);
  EXPECT_DOUBLE_EQ(l.box_m, 640'000.0);  // 4 x 4 cells of planted pairs, 160 km each
  EXPECT_DOUBLE_EQ(l.pair_life_s, 3.5);  // 12 pairs at 5 per second, but 3.5 periods at least

  s.aircraft = 5000;
  l = layout_of(s);
  EXPECT_EQ(l.planted_pairs, 30U);
  EXPECT_EQ(l.clusters, 10U);
  EXPECT_EQ(l.background, 4930U);
  EXPECT_DOUBLE_EQ(l.box_m, 1'500'000.0);
  EXPECT_DOUBLE_EQ(l.pair_life_s, 6.0);

  s.aircraft = 2;  // no room for a cluster: one pair
  l = layout_of(s);
  EXPECT_EQ(l.planted_pairs, 1U);
  EXPECT_EQ(l.clusters, 0U);
  EXPECT_EQ(l.background, 0U);

  s.aircraft = 1;
  EXPECT_THROW(layout_of(s), std::invalid_argument);
  s.aircraft = 30;
  s.update_hz = 0.0;
  EXPECT_THROW(layout_of(s), std::invalid_argument);
}

// The aircraft as the predictor flies them from their state now.
std::vector<simulator::Trajectory> predict(const LoadTraffic& traffic, double t_s) {
  simulator::TrajectoryPredictor predictor;
  std::vector<simulator::Trajectory> out;
  for (std::size_t i = 0; i < traffic.slots(); ++i) {
    const simulator::FlightIntegrator& f = traffic.flight(i);
    simulator::TrafficAircraft a;
    a.id = traffic.callsign(i);
    a.perf = &f.performance();
    a.state = f.state();
    a.intent = f.intent();
    std::optional<simulator::Trajectory> t =
        predictor.predict(a, t_s, {.horizon_s = 600.0, .dt_s = 5.0});
    EXPECT_TRUE(t.has_value()) << a.id;
    out.push_back(t ? *t : simulator::Trajectory{});
  }
  return out;
}

TEST(LoadTraffic, OnlyThePlantedGroupsConflictAndEachPairInThemDoes) {
  LoadSettings s;
  s.aircraft = 400;
  LoadTraffic traffic(s);
  const std::vector<simulator::Trajectory> predicted = predict(traffic, 0.0);
  std::set<std::pair<std::size_t, std::size_t>> in_conflict;
  for (const simulator::PairConflict& c : simulator::detect_conflicts(predicted, 0.0, 600.0)) {
    const std::vector<std::size_t> group = traffic.group(c.a);
    ASSERT_FALSE(group.empty()) << traffic.callsign(c.a) << " (background) in conflict with "
                                << traffic.callsign(c.b);
    EXPECT_NE(std::find(group.begin(), group.end(), c.b), group.end())
        << traffic.callsign(c.a) << " in conflict outside its group, with "
        << traffic.callsign(c.b);
    // Advised at once: the loss is within the service's 330 s, and 60 s or more ahead.
    EXPECT_GT(c.loss.los_t_s, 60.0);
    EXPECT_LE(c.loss.los_t_s, kPlantedCpaMaxS);
    in_conflict.insert({std::min(c.a, c.b), std::max(c.a, c.b)});
  }
  // A pair's one conflict, a cluster's three.
  const LoadLayout& l = traffic.layout();
  EXPECT_EQ(in_conflict.size(), (l.planted_pairs - l.clusters) + 3 * l.clusters);
  EXPECT_GT(l.clusters, 0U);
}

TEST(LoadTraffic, EachSlotReportsOncePerPeriodAtItsTime) {
  LoadSettings s;
  s.aircraft = 40;
  s.update_hz = 2.0;
  s.first_replacement_s = 100.0;  // no replacement in this test
  LoadTraffic traffic(s);
  const std::vector<icd::FlightPlan> plans = traffic.initial_plans(kEpochNs);
  ASSERT_EQ(plans.size(), 40U);
  EXPECT_EQ(plans[0].time_ns, kEpochNs);
  for (std::uint64_t cycle = 0; cycle < 3; ++cycle) {
    for (std::size_t slot = 0; slot < traffic.slots(); ++slot) {
      const double t = traffic.slot_time_s(cycle, slot);
      EXPECT_DOUBLE_EQ(t, (static_cast<double>(cycle) + static_cast<double>(slot) / 40.0) / 2.0);
      const SlotOutput out = traffic.step(slot, t, kEpochNs);
      ASSERT_TRUE(out.track.has_value());
      EXPECT_EQ(out.track->time_ns, kEpochNs + std::llround(t * 1e9));
      EXPECT_EQ(out.track->track_id, traffic.callsign(slot));
      EXPECT_TRUE(out.ended_tracks.empty());
      EXPECT_TRUE(out.new_plans.empty());
      EXPECT_GT(out.track->gs_mps, 150.0);
      EXPECT_GE(out.track->alt_m, 6000.0);
      EXPECT_LE(out.track->alt_m, 12200.0);
    }
  }
}

TEST(LoadTraffic, APairStopsReportingEndsAndIsReplacedByANewOne) {
  LoadSettings s;
  s.aircraft = 10;  // 4 planted groups (the third a cluster of three), 1 background
  s.first_replacement_s = 0.0;
  LoadTraffic traffic(s);
  const std::size_t a = 0;
  ASSERT_EQ(traffic.group(a).size(), 1U);  // a pair
  const std::size_t b = traffic.group(a).front();
  const std::string old_a = traffic.callsign(a), old_b = traffic.callsign(b);
  // Cycle 0: the first pair is due at once (its replacement time is 0): both members end in
  // their slots, without a report; the new pair's plans come with the second end.
  SlotOutput out_a = traffic.step(a, traffic.slot_time_s(0, a), kEpochNs);
  EXPECT_FALSE(out_a.track.has_value());
  ASSERT_EQ(out_a.ended_plans.size(), 1U);
  EXPECT_EQ(out_a.ended_plans[0].callsign, old_a);
  EXPECT_TRUE(out_a.ended_tracks.empty()) << "it never reported";
  EXPECT_TRUE(out_a.new_plans.empty()) << "its partner has not ended yet";
  SlotOutput out_b = traffic.step(b, traffic.slot_time_s(0, b), kEpochNs);
  ASSERT_EQ(out_b.ended_plans.size(), 1U);
  EXPECT_EQ(out_b.ended_plans[0].callsign, old_b);
  ASSERT_EQ(out_b.new_plans.size(), 2U);
  EXPECT_NE(traffic.callsign(a), old_a);
  EXPECT_NE(traffic.callsign(b), old_b);
  EXPECT_EQ(traffic.pairs_planted(), 5U);
  // The new pair reports from the next cycle on.
  const SlotOutput next = traffic.step(a, traffic.slot_time_s(1, a), kEpochNs);
  ASSERT_TRUE(next.track.has_value());
  EXPECT_EQ(next.track->callsign, traffic.callsign(a));
}

}  // namespace
}  // namespace atc::service::latency
