// The plans of a resolution search in their order, and the search run a budget at a time.
#include "atc/policy/resolution_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace atc::policy {

namespace {

// A two-command plan with the places of its commands in their lists.
struct Ranked {
  std::size_t i, j;
  SearchPlan plan;
};

// Two-command plans from moves of `firsts` and `seconds` for different aircraft (each pair once
// when both are one list).
void add_pairs(const std::vector<SearchMove>& firsts, const std::vector<SearchMove>& seconds,
               bool same_list, std::vector<Ranked>& out) {
  for (std::size_t i = 0; i < firsts.size(); ++i)
    for (std::size_t j = same_list ? i + 1 : 0; j < seconds.size(); ++j)
      if (firsts[i].aircraft != seconds[j].aircraft)
        out.push_back({i, j, SearchPlan{firsts[i], seconds[j]}});
}

}  // namespace

std::vector<SearchPlan> search_order(const SearchSpace& space) {
  std::vector<SearchPlan> out;
  for (const SearchMove& m : space.pair_moves) out.push_back({m, std::nullopt});
  std::vector<Ranked> pairs;
  add_pairs(space.pair_moves, space.pair_moves, true, pairs);
  add_pairs(space.joint_moves, space.partner_moves, false, pairs);
  std::stable_sort(pairs.begin(), pairs.end(), [](const Ranked& x, const Ranked& y) {
    return std::make_tuple(x.i + x.j, std::min(x.i, x.j), x.i) <
           std::make_tuple(y.i + y.j, std::min(y.i, y.j), y.i);
  });
  for (const Ranked& p : pairs) out.push_back(p.plan);
  return out;
}

std::size_t search_budget(double time_left_s, double checks_per_s, std::size_t minimum) {
  const double checks = std::max(time_left_s, 0.0) * std::max(checks_per_s, 0.0);
  if (!std::isfinite(checks)) return minimum;
  return std::max(minimum, static_cast<std::size_t>(checks));
}

ResolutionSearch::ResolutionSearch(const SearchSpace& space, std::size_t wanted)
    : order_(search_order(space)), wanted_(wanted) {
  if (wanted_ == 0) throw std::invalid_argument("a resolution search must want at least 1 plan");
}

bool ResolutionSearch::run(const Check& check, std::size_t budget) {
  for (std::size_t spent = 0; spent < budget && !finished(); ++spent) {
    const SearchPlan& plan = order_[next_++];
    if (check(plan)) found_.push_back(plan);
  }
  return finished();
}

}  // namespace atc::policy
