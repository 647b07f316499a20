// The search of one command per aircraft (atm_policy's ResolutionSearch) on a conflict's picture,
// with a budget in checks, when no candidate of the network verifies.
#include "atc/policy/resolution_search.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "atc/service/resolution_advisor.hpp"

namespace atc::service {

using simulator::CommandKind;
using simulator::Trajectory;

Advice ResolutionAdvisor::search(const ConflictPicture& picture, const Advice& pending) {
  Advice advice;
  advice.basis = pending.search_basis;
  advice.checks = pending.checks;
  Basis order_basis = Basis::kSearch;
  const std::vector<Candidate> order = candidates(picture, order_basis);
  // The search space: the pair's commands in that order, its small level changes and the
  // partners' with them (each partner command before the partners' next).
  policy::SearchSpace space;
  const std::vector<simulator::AtcCommand> partner_cmds = partner_commands();
  std::map<std::size_t, float> q_of;
  for (const Candidate& c : order) {
    const policy::PolicyAction a = actions_.action(c.index);
    const policy::SearchMove move{a.member == policy::PairMember::kA ? 0U : 1U, c.index};
    space.pair_moves.push_back(move);
    q_of[c.index] = c.q;
    const simulator::AtcCommand flown = flown_command(a.command, settings_.level_system);
    if (std::any_of(partner_cmds.begin(), partner_cmds.end(), [&flown](const auto& p) {
          return p.kind == flown.kind && std::abs(p.change - flown.change) < 1e-6;
        }))
      space.joint_moves.push_back(move);
  }
  for (std::size_t k = 0; k < partner_cmds.size(); ++k)
    for (std::size_t p = 0; p < picture.partners.size(); ++p)
      space.partner_moves.push_back({2 + p, k});

  // Each command's flights, flown once for every plan that gives it (null: cannot be flown).
  std::map<std::pair<std::size_t, std::size_t>, std::optional<std::vector<Trajectory>>> flights;
  const auto flights_of =
      [&](const policy::SearchMove& m) -> const std::optional<std::vector<Trajectory>>& {
    const auto key = std::make_pair(m.aircraft, m.option);
    const auto known = flights.find(key);
    if (known != flights.end()) return known->second;
    const PairAircraft& who =
        m.aircraft < 2 ? picture.pair.at(m.aircraft) : picture.partners.at(m.aircraft - 2);
    const simulator::AtcCommand command =
        m.aircraft < 2 ? flown_command(actions_.action(m.option).command, settings_.level_system)
                       : partner_cmds.at(m.option);
    return flights.emplace(key, fly_from_each_start(picture, who, command)).first->second;
  };
  const auto member_of = [](std::size_t aircraft) {
    return aircraft == 0 ? policy::PairMember::kA : policy::PairMember::kB;
  };
  const auto command_of = [this](const policy::SearchMove& m) {
    return flown_command(actions_.action(m.option).command, settings_.level_system);
  };

  std::map<std::size_t, Resolution> known;  // the single commands advise() checked
  for (const Resolution& r : pending.ranked) known.emplace(r.action_index, r);
  std::vector<Resolution> verified, unverified;
  const auto check = [&](const policy::SearchPlan& plan) {
    Resolution r;
    if (!plan.second) {
      const auto before = known.find(plan.first.option);
      if (before != known.end()) {
        r = before->second;
      } else {
        r = this->check(picture, {plan.first.option, q_of[plan.first.option]});
        ++advice.checks;
      }
      if (!r.verified) unverified.push_back(r);
    } else {
      ++advice.checks;
      const policy::SearchMove& x = plan.first;
      const policy::SearchMove& y = *plan.second;
      const PairAircraft& other =
          y.aircraft < 2 ? picture.pair.at(y.aircraft) : picture.partners.at(y.aircraft - 2);
      const simulator::AtcCommand other_command =
          y.aircraft < 2 ? command_of(y) : partner_cmds.at(y.option);
      r = jointly_described(picture, member_of(x.aircraft), command_of(x), other, other_command,
                            q_of[x.option]);
      r.action_index = x.option;
      const std::optional<std::vector<Trajectory>>& own = flights_of(x);
      const std::optional<std::vector<Trajectory>>& theirs = flights_of(y);
      if (!own || !theirs) {
        r.prediction_ok = false;
      } else if (y.aircraft < 2) {
        std::array<std::vector<Trajectory>, 2> both;
        both.at(x.aircraft) = *own;
        both.at(y.aircraft) = *theirs;
        judge_both(picture, both, r);
      } else {
        judge_jointly(picture, x.aircraft, *own, other, *theirs, r);
      }
    }
    if (r.verified) verified.push_back(r);
    return r.verified;
  };
  policy::ResolutionSearch plans(space, settings_.k);
  plans.run(check, policy::search_budget(picture.t_los_s - picture.t_s - settings_.act_delay_s,
                                         settings_.search_checks_per_s, space.pair_moves.size()));
  verified.insert(verified.end(), std::make_move_iterator(unverified.begin()),
                  std::make_move_iterator(unverified.end()));
  return ranked(std::move(advice), std::move(verified));
}

}  // namespace atc::service
