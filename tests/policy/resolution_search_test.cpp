// The resolution search's order of plans, its budget in checks, and a search run in slices.
#include "atc/policy/resolution_search.hpp"

#include <gtest/gtest.h>

#include <set>

namespace atc::policy {
namespace {

SearchMove a(std::size_t option) { return {0, option}; }
SearchMove b(std::size_t option) { return {1, option}; }

TEST(SearchOrder, SinglesFirstThenOneCommandForEachAircraftByPlace) {
  SearchSpace space;
  space.pair_moves = {a(1), a(2), b(3), b(4)};
  const std::vector<SearchPlan> order = search_order(space);
  const std::vector<SearchPlan> expected{
      {a(1), std::nullopt},
      {a(2), std::nullopt},
      {b(3), std::nullopt},
      {b(4), std::nullopt},
      // places (0,2) sum 2; (0,3) and (1,2) sum 3, nearer place 0 first; (1,3) sum 4.
      {a(1), b(3)},
      {a(1), b(4)},
      {a(2), b(3)},
      {a(2), b(4)}};
  EXPECT_EQ(order, expected);
}

TEST(SearchOrder, NeverTwoCommandsForOneAircraft) {
  SearchSpace space;
  space.pair_moves = {a(1), b(1), a(2), b(2), a(3)};
  space.joint_moves = {a(1), b(1)};
  space.partner_moves = {{2, 0}, {2, 1}, {3, 0}};
  const std::vector<SearchPlan> order = search_order(space);
  std::set<std::pair<std::size_t, std::size_t>> seen;
  for (const SearchPlan& p : order) {
    if (!p.second) continue;
    EXPECT_NE(p.first.aircraft, p.second->aircraft);
    // Each pair of commands once.
    EXPECT_TRUE(seen.insert({p.first.aircraft * 100 + p.first.option,
                             p.second->aircraft * 100 + p.second->option})
                    .second);
  }
  // 5 singles; A x B: 3 x 2; joint: 2 x 3.
  EXPECT_EQ(order.size(), 5U + 6U + 6U);
  // By the sum of places: (a1, b1) places 0+1; the joint (a1, partner 2's first) 0+0 first.
  EXPECT_EQ(order[5], (SearchPlan{a(1), SearchMove{2, 0}}));
  EXPECT_EQ(order[6], (SearchPlan{a(1), b(1)}));
}

TEST(SearchBudget, ChecksPerSecondLeftWithAFloor) {
  EXPECT_EQ(search_budget(300.0, 2.0, 40), 600U);
  EXPECT_EQ(search_budget(10.0, 2.0, 40), 40U);
  EXPECT_EQ(search_budget(-5.0, 2.0, 40), 40U);
  EXPECT_EQ(search_budget(1e300, 1e300, 40), 40U);  // not finite: the floor, never an overflow
}

TEST(ResolutionSearch, RunsABudgetAtATimeAndStopsWhenEnoughPass) {
  SearchSpace space;
  space.pair_moves = {a(1), a(2), b(3), b(4)};
  ResolutionSearch search(space, 1);
  EXPECT_EQ(search.plans(), 8U);
  std::vector<SearchPlan> asked;
  const auto check = [&asked](const SearchPlan& p) {
    asked.push_back(p);
    return p.second.has_value() && p.second->option == 4;  // only plans with B's option 4
  };
  EXPECT_FALSE(search.run(check, 3));
  EXPECT_EQ(search.checked(), 3U);
  EXPECT_TRUE(search.found().empty());
  EXPECT_FALSE(search.run(check, 2));  // singles done, then (a1, b3): none passes
  EXPECT_EQ(asked.back(), (SearchPlan{a(1), b(3)}));
  EXPECT_TRUE(search.run(check, 100));
  EXPECT_EQ(search.found(), (std::vector<SearchPlan>{{a(1), b(4)}}));
  EXPECT_FALSE(search.exhausted());  // stopped at the first that passed
  EXPECT_EQ(search.checked(), 6U);
  EXPECT_TRUE(search.run(check, 100));  // finished: nothing more is checked
  EXPECT_EQ(search.checked(), 6U);
}

TEST(ResolutionSearch, ExhaustedWithoutEnough) {
  SearchSpace space;
  space.pair_moves = {a(1), b(2)};
  ResolutionSearch search(space, 1);
  EXPECT_TRUE(search.run([](const SearchPlan&) { return false; }, 10));
  EXPECT_TRUE(search.exhausted());
  EXPECT_EQ(search.checked(), 3U);
  EXPECT_TRUE(search.found().empty());
  EXPECT_TRUE(search.run([](const SearchPlan&) { return true; }, 10));  // nothing left to check
  EXPECT_TRUE(search.found().empty());
  EXPECT_THROW(ResolutionSearch(space, 0), std::invalid_argument);
}

}  // namespace
}  // namespace atc::policy
