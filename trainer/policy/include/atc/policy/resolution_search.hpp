// The search for a resolution with one command per aircraft, shared by atc-eval's search
// baseline and atc-advisor (DESIGN.md, "Every advisory is checked before it is published"): the
// plans in the order they are checked, and a budget counted in checks.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace atc::policy {

/// A command for one aircraft. Aircraft 0 and 1 are the conflict's pair (A, B); 2 and on are
/// partners (aircraft of the conflicts around the pair that may take a command together with a
/// pair aircraft). `option` is the caller's: an action-table output for the pair, an index into
/// its list of commands for a partner.
struct SearchMove {
  std::size_t aircraft = 0;
  std::size_t option = 0;
  bool operator==(const SearchMove&) const = default;
};

/// What a plan gives: one command, or two for two different aircraft (one per aircraft).
struct SearchPlan {
  SearchMove first;
  std::optional<SearchMove> second;
  bool operator==(const SearchPlan&) const = default;
};

/// The commands a search may combine, each list in order of preference.
struct SearchSpace {
  /// The pair's commands (aircraft 0 or 1), e.g. a controller's order or the network's ranking.
  std::vector<SearchMove> pair_moves;
  /// Of the pair's commands, those tried together with a partner's.
  std::vector<SearchMove> joint_moves;
  /// The partners' commands (aircraft 2 and on).
  std::vector<SearchMove> partner_moves;
};

/// The plans of `space` in the order a search checks them:
///  1. each pair command alone, in its order;
///  2. two commands together: one for each aircraft of the pair (places in pair_moves), or a
///     joint move with a partner move (places in joint_moves and partner_moves); by the sum of
///     the two places, then the nearer place, then the first command's place, the pair's plans
///     first on ties.
/// No plan gives one aircraft two commands.
std::vector<SearchPlan> search_order(const SearchSpace& space);

/// The checks a search may spend on a conflict whose loss is `time_left_s` data seconds away:
/// `checks_per_s` for each of them, at least `minimum` (a conflict at the limit still has its
/// single commands tried), never negative time.
std::size_t search_budget(double time_left_s, double checks_per_s, std::size_t minimum);

/// A search that can be run a budget at a time: the plans of search_order, each checked by the
/// caller's judgement, until `wanted` of them pass or none is left. Not thread-safe; the check
/// runs on the calling thread.
class ResolutionSearch {
 public:
  /// `wanted` >= 1: the plans that must pass before the search stops.
  ResolutionSearch(const SearchSpace& space, std::size_t wanted);

  /// A plan's judgement: true if it resolves the conflict.
  using Check = std::function<bool(const SearchPlan&)>;
  /// Checks the next plans in order, at most `budget` of them; true once the search has finished
  /// (wanted plans found, or every plan checked).
  bool run(const Check& check, std::size_t budget);

  bool finished() const { return found_.size() >= wanted_ || next_ == order_.size(); }
  /// Every plan was checked.
  bool exhausted() const { return next_ == order_.size(); }
  /// The plans that passed, in the order found.
  const std::vector<SearchPlan>& found() const { return found_; }
  std::size_t checked() const { return next_; }
  std::size_t plans() const { return order_.size(); }

 private:
  std::vector<SearchPlan> order_;
  std::size_t wanted_;
  std::size_t next_ = 0;
  std::vector<SearchPlan> found_;
};

}  // namespace atc::policy
