// The scenario generator on 1000 seeded scenarios, and the separation check on its pairs.
#include "atc/simulator/scenario_generator.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string_view>

#include "atc/simulator/conflict_detection.hpp"
#include "atc/simulator/navdata_reader.hpp"
#include "atc/simulator/scenario_file.hpp"
#include "atc/simulator/scenario_traffic.hpp"
#include "atc/simulator/separation_check.hpp"

namespace atc::simulator {
namespace {

// Every aircraft's position at time t of its predicted trajectory within the 200 km box
// centred on the conflict point and within the 6000..12000 m band.
bool all_in_box(const std::vector<Trajectory>& t, double t_s, LatLon centre) {
  const LocalFrame frame(centre);
  for (const Trajectory& tr : t) {
    const TrajectorySample& s = tr.samples[static_cast<std::size_t>(std::lround(t_s / tr.dt_s))];
    const Enu e = frame.to_enu(s.position, 0.0);
    if (std::abs(e[0]) >= 100000.0 || std::abs(e[1]) >= 100000.0) return false;
    if (s.alt_m < 6000.0 || s.alt_m > 12000.0) return false;
  }
  return true;
}

TEST(ScenarioGenerator, ThousandSeededScenariosMeetTheSpecification) {
  ScenarioGenerator generator(2024);
  const PerformanceTable& table = PerformanceTable::builtin();
  TrajectoryPredictor predictor;
  int categories[3] = {0, 0, 0};
  int level_changes = 0, blocked = 0;
  constexpr int kCount = 1000;
  for (int i = 0; i < kCount; ++i) {
    ScenarioFacts facts;
    const Scenario s = generator.generate(static_cast<std::size_t>(i), &facts);
    ASSERT_TRUE(s.conflict.has_value());
    ASSERT_GE(s.aircraft.size(), 10u) << s.id;
    ASSERT_LE(s.aircraft.size(), 30u) << s.id;
    char id[32];
    std::snprintf(id, sizeof id, "g2024_%06d", i);
    ASSERT_EQ(s.id, id);
    // The designated pair's first predicted loss lies 270..330 s ahead.
    const std::vector<Trajectory> t =
        predictor.predict_all(traffic_of(s, table), 0.0, {720.0, 5.0});
    const std::size_t a = index_of(s, s.conflict->a), b = index_of(s, s.conflict->b);
    const PairSeparation pair = analyze_pair(t[a], t[b], 0.0, 720.0);
    ASSERT_TRUE(pair.loss.has_value()) << s.id;
    EXPECT_GE(pair.loss->los_t_s, 270.0) << s.id;
    EXPECT_LE(pair.loss->los_t_s, 330.0) << s.id;
    EXPECT_NEAR(pair.loss->los_t_s, s.conflict->t_los_s, 1e-6) << s.id;
    EXPECT_EQ(pair.loss->category, s.conflict->category) << s.id;
    EXPECT_TRUE(all_in_box(t, pair.loss->los_t_s, pair.loss->los_position)) << s.id;
    ++categories[static_cast<int>(s.conflict->category)];
    if (facts.level_change) ++level_changes;
    if (facts.blocked) ++blocked;
  }
  EXPECT_GT(categories[0], 0);
  EXPECT_GT(categories[1], 0);
  EXPECT_GT(categories[2], 0);
  EXPECT_GE(level_changes, kCount / 5);  // at least 20 %
  EXPECT_GE(blocked, kCount / 4);        // at least 25 %
}

TEST(ScenarioGenerator, DeterministicFromTheSeedAndIndex) {
  ScenarioGenerator one(7), two(7), other(8);
  const Scenario a = one.generate(3), b = two.generate(3), c = other.generate(3);
  ASSERT_EQ(a.aircraft.size(), b.aircraft.size());
  for (std::size_t i = 0; i < a.aircraft.size(); ++i) {
    EXPECT_EQ(a.aircraft[i].callsign, b.aircraft[i].callsign);
    EXPECT_EQ(a.aircraft[i].position.lat_deg, b.aircraft[i].position.lat_deg);
  }
  EXPECT_NE(a.id, c.id);
}

// Scenario g7_000003 as generate(3) gives it: the default sets must stay bit for bit the same
// unless the flight model's numbers change on purpose. Last changed when CVODE's Newton systems
// moved to a fixed-size LU, whose round-off differs (the loss 1.3 us earlier, A 0.1 mm away).
TEST(ScenarioGenerator, DefaultScenarioIsUnchanged) {
  ScenarioGenerator generator(7);
  const Scenario s = generator.generate(3);
  EXPECT_EQ(s.id, "g7_000003");
  ASSERT_TRUE(s.conflict.has_value());
  EXPECT_EQ(s.conflict->a, "CES6278");
  EXPECT_EQ(s.conflict->b, "CSN5216");
  EXPECT_EQ(s.conflict->category, Category::kCrossing);
  EXPECT_NEAR(s.conflict->t_los_s, 290.0861319507311, 1e-9);  // s
  ASSERT_EQ(s.aircraft.size(), 12u);
  EXPECT_NEAR(s.aircraft[0].position.lat_deg, 48.557280703115339, 1e-12);  // about 0.1 um
  EXPECT_NEAR(s.aircraft[0].position.lon_deg, 115.16871107238758, 1e-12);
}

TEST(ScenarioGenerator, GivenCategoryIsTheCategoryOfThePair) {
  ScenarioGenerator generator(31);
  for (std::size_t i = 0; i < 8; ++i) {
    for (const Category c : {Category::kSame, Category::kReciprocal, Category::kCrossing}) {
      ScenarioFacts facts;
      const Scenario s = generator.generate(i, c, &facts);
      ASSERT_TRUE(s.conflict.has_value());
      EXPECT_EQ(s.conflict->category, c) << s.id;
      EXPECT_GE(s.conflict->t_los_s, 270.0) << s.id;
      EXPECT_LE(s.conflict->t_los_s, 330.0) << s.id;
      EXPECT_GE(s.aircraft.size(), 10u) << s.id;
      EXPECT_LE(s.aircraft.size(), 30u) << s.id;
      char id[32];
      std::snprintf(id, sizeof id, "g31_%06zu", i);
      EXPECT_EQ(s.id, id);
    }
  }
}

TEST(ScenarioGenerator, GivenTheDrawnCategoryTheScenarioIsTheDefaultOne) {
  ScenarioGenerator generator(7);
  for (std::size_t i = 0; i < 6; ++i) {
    const Scenario drawn = generator.generate(i);
    const Scenario given = generator.generate(i, drawn.conflict->category);
    EXPECT_EQ(to_json_line(given), to_json_line(drawn)) << drawn.id;
  }
}

TEST(ScenarioGenerator, ConfiguredAircraftCountAndBlockedShare) {
  ScenarioGeneratorConfig dense;
  dense.aircraft_min = 25;
  dense.aircraft_max = 30;
  ScenarioGeneratorConfig blocked;
  blocked.blocked_share = 1.0;
  blocked.blocker_must_block = true;
  ScenarioGenerator dense_generator(41, dense), blocked_generator(41, blocked);
  for (std::size_t i = 0; i < 10; ++i) {
    const Scenario s = dense_generator.generate(i);
    EXPECT_GE(s.aircraft.size(), 25u) << s.id;
    EXPECT_LE(s.aircraft.size(), 30u) << s.id;
    ScenarioFacts facts;
    const Scenario b = blocked_generator.generate(i, &facts);
    EXPECT_TRUE(facts.blocked) << b.id;
  }
}

// Pairs other than the designated one in loss within the first 120 s of the predicted flight.
int early_losses(const Scenario& s) {
  const std::vector<Trajectory> t = TrajectoryPredictor().predict_all(
      traffic_of(s, PerformanceTable::builtin()), 0.0, {720.0, 5.0});
  const std::size_t a = index_of(s, s.conflict->a), b = index_of(s, s.conflict->b);
  int n = 0;
  for (const PairConflict& c : detect_conflicts(t, 0.0, kPlausibleWithin_s))
    if (!(c.a == std::min(a, b) && c.b == std::max(a, b))) ++n;
  return n;
}

TEST(ScenarioGenerator, PlausibleSetsHaveNoOtherLossNearTheStartAndBlockersThatBlock) {
  // Blockers on one adjacent level, or on both (--block-both-levels).
  // The default set of this seed has such early losses (PAPER_NOTES allows them), so the check
  // below can fail; the plausible set has none, and each blocker it places blocks.
  ScenarioGenerator paper(1001), loop(1001, plausible({}));
  int paper_early = 0;
  for (std::size_t i = 0; i < 20; ++i) {
    paper_early += early_losses(paper.generate(i));
    ScenarioFacts facts;
    const Scenario s = loop.generate(i, &facts);
    EXPECT_EQ(early_losses(s), 0) << s.id;
  }
  EXPECT_GT(paper_early, 0);
  ScenarioGeneratorConfig blocked = plausible({});
  blocked.blocked_share = 1.0;
  ScenarioGenerator blocked_loop(1001, blocked);
  blocked.block_both_levels = true;
  ScenarioGenerator both_levels(1001, blocked);
  for (std::size_t i = 0; i < 5; ++i) {
    ScenarioFacts facts;
    const Scenario s = blocked_loop.generate(i, &facts);
    EXPECT_TRUE(facts.blocked) << s.id;
    EXPECT_EQ(early_losses(s), 0) << s.id;
    const Scenario b = both_levels.generate(i, &facts);
    EXPECT_TRUE(facts.both_levels_blocked) << b.id;
    EXPECT_EQ(early_losses(b), 0) << b.id;
  }
}

TEST(ScenarioGenerator, InterleavedCategoriesHaveExactCountsSpreadOverTheSet) {
  const std::vector<Category> order = interleaved_categories(15, 50, 35);
  ASSERT_EQ(order.size(), 100u);
  std::array<int, 3> seen{0, 0, 0};
  const std::array<double, 3> share{0.15, 0.50, 0.35};
  for (std::size_t i = 0; i < order.size(); ++i) {
    ++seen[static_cast<std::size_t>(order[i])];
    // Every prefix holds each category within one scenario of its share.
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_LE(std::abs(seen[k] - share[k] * static_cast<double>(i + 1)), 1.0) << i << " " << k;
  }
  EXPECT_EQ(seen, (std::array<int, 3>{15, 50, 35}));
  EXPECT_EQ(interleaved_categories(0, 0, 3),
            (std::vector<Category>{Category::kCrossing, Category::kCrossing, Category::kCrossing}));
  EXPECT_TRUE(interleaved_categories(0, 0, 0).empty());
}

// The committed designed set (tests/data/README.md) reads back with its 15 / 50 / 35 pairs.
TEST(DesignedScenarioSet, ReadsBackWithItsCategories) {
  const PerformanceTable& table = PerformanceTable::builtin();
  const std::vector<Scenario> set =
      read_scenarios(std::string(ATC_TEST_DATA_DIR) + "/designed_100.jsonl",
                     [&](std::string_view t) { return table.contains(t); });
  ASSERT_EQ(set.size(), 100u);
  std::array<int, 3> categories{0, 0, 0};
  for (std::size_t i = 0; i < set.size(); ++i) {
    const Scenario& s = set[i];
    char id[32];
    std::snprintf(id, sizeof id, "g900100_%06zu", i);
    EXPECT_EQ(s.id, id);
    ASSERT_TRUE(s.conflict.has_value()) << s.id;
    ++categories[static_cast<std::size_t>(s.conflict->category)];
    EXPECT_GE(s.aircraft.size(), 12u) << s.id;
    EXPECT_LE(s.aircraft.size(), 30u) << s.id;
  }
  EXPECT_EQ(categories, (std::array<int, 3>{15, 50, 35}));
}

TEST(SeparationCheck, NoCommandFailsAndTheRightLevelChangeSolves) {
  ScenarioGenerator generator(11);
  const PerformanceTable& table = PerformanceTable::builtin();
  TrajectoryPredictor predictor;
  int solved = 0;
  for (std::size_t i = 0; i < 20; ++i) {
    const Scenario s = generator.generate(i);
    std::vector<TrafficAircraft> traffic = traffic_of(s, table);
    const std::vector<Trajectory> t = predictor.predict_all(traffic, 0.0, {720.0, 5.0});
    const std::size_t a = index_of(s, s.conflict->a), b = index_of(s, s.conflict->b);
    std::vector<const Trajectory*> neighbours;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (k != a && k != b) neighbours.push_back(&t[k]);
    }
    const double window_end = s.conflict->t_los_s + 300.0;
    // Without a command the designated loss happens: the check must say so.
    EXPECT_FALSE(
        check_pair_separation(predictor, traffic[a], traffic[b], neighbours, 0.0, 0.0, window_end)
            .separated)
        << s.id;
    // Some vertical manoeuvre of aircraft a separates the pair in most scenarios.
    for (const double change : {600.0, -600.0, 900.0, -900.0}) {
      const CommandOutcome outcome =
          apply_command({change > 0 ? CommandKind::kClimb : CommandKind::kDescend, change},
                        traffic[a].intent, traffic[a].state, *traffic[a].perf);
      if (!outcome.accepted()) continue;
      TrafficAircraft commanded = traffic[a];
      commanded.intent = *outcome.intent;
      const SeparationVerdict v =
          check_pair_separation(predictor, commanded, traffic[b], neighbours, 0.0, 0.0, window_end);
      if (v.separated) {
        EXPECT_FALSE(v.pair.loss.has_value());
        ++solved;
        break;
      }
    }
  }
  EXPECT_GE(solved, 10);
}

TEST(ScenarioGenerator, ScenariosOnRealAirways) {
  const std::string path = std::string(ATC_SHARED_DIR) + "/realdata/airways_traffic/earth_awy.dat";
  if (!std::filesystem::exists(path))
    GTEST_SKIP() << path << " is absent: real-airway scenarios not tested";
  // Central and eastern China, where the real network is densest.
  ScenarioGenerator generator(5, read_earth_awy(path, Region{22.0, 42.0, 105.0, 123.0}));
  for (std::size_t i = 0; i < 10; ++i) {
    const Scenario s = generator.generate(i);
    EXPECT_GE(s.aircraft.size(), 10u);
    ASSERT_TRUE(s.conflict.has_value());
    EXPECT_GE(s.conflict->t_los_s, 270.0);
    EXPECT_LE(s.conflict->t_los_s, 330.0);
  }
}

}  // namespace
}  // namespace atc::simulator
