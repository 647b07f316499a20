// The advice for one conflict: ranking by the network, verification, the search of one command
// per aircraft with a budget in checks, no further instruction.
#include "atc/service/resolution_advisor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "atc/policy/resolution_search.hpp"
#include "atc/simulator/plan_route.hpp"
#include "atc/simulator/separation_check.hpp"

namespace atc::service {

using simulator::CommandKind;
using simulator::Trajectory;

namespace {

// The level or CAS a command leads to, and the fix of a direct-to.
void describe_target(const simulator::TrafficAircraft& a, Resolution& r) {
  const simulator::FlightIntent& intent = a.intent;
  switch (r.command.kind) {
    case CommandKind::kClimb:
    case CommandKind::kDescend:
      r.target = intent.cleared_alt_m + r.command.change;
      break;
    case CommandKind::kSpeedUp:
    case CommandKind::kSlowDown:
      r.target =
          simulator::current_cas_target_mps(intent, *a.perf, a.state.alt_m) + r.command.change;
      break;
    case CommandKind::kDirectTo: {
      const std::size_t fix = intent.active_waypoint + 1;
      if (fix < intent.route.size()) r.waypoint = intent.route[fix].name;
      // Its index in the flight plan's route, which shows a direct leg's turn point before the
      // TO waypoint (simulator/plan_route.hpp).
      r.waypoint_index = simulator::plan_route(intent).active_waypoint + 1;
      break;
    }
    default:
      break;
  }
}

// The nearer of two closest approaches, either of which may be undefined.
std::optional<double> nearer(std::optional<double> a, std::optional<double> b) {
  return a && b ? std::optional<double>(std::min(*a, *b)) : a ? a : b;
}

}  // namespace

ResolutionAdvisor::ResolutionAdvisor(const policy::Policy* policy, AdviceSettings settings)
    : policy_(policy),
      settings_(settings),
      actions_(policy != nullptr ? policy->actions() : policy::ActionTable::paper()),
      predictor_(simulator::kVerificationTolerances) {}

std::vector<ResolutionAdvisor::Candidate> ResolutionAdvisor::candidates(
    const ConflictPicture& picture, Basis& basis) {
  std::vector<bool> mask =
      actions_.feasible(picture.pair[0].traffic, picture.pair[1].traffic, settings_.band);
  // One instruction per aircraft: none for a member already instructed by an earlier conflict.
  // An offset is absolute: the one in force again changes nothing (it would be "verified" on a
  // fresher prediction than the conflict's, and then not cleared, being the same instruction).
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const policy::PolicyAction a = actions_.action(i);
    const std::size_t m = a.member == policy::PairMember::kA ? 0 : 1;
    const bool offset =
        a.command.kind == CommandKind::kOffsetLeft || a.command.kind == CommandKind::kOffsetRight;
    const double in_force = picture.pair.at(m).traffic.intent.offset_m;
    if (picture.pair.at(m).instructed || (offset && std::abs(a.command.change - in_force) < 1.0))
      mask[i] = false;
  }
  std::vector<Candidate> out;
  const bool urgent = picture.t_los_s - picture.t_s < settings_.urgent_below_s;
  if (policy_ != nullptr && !urgent && !picture.cluster) {
    basis = Basis::kDqn;
    const policy::SparseState state = policy_->encoder().encode(picture.observations, 0, 1);
    for (const policy::RankedAction& r : policy_->rank(state, mask, scratch_))
      if (r.action.command.kind != CommandKind::kNone) out.push_back({r.index, r.q});
    return out;
  }
  basis = picture.cluster ? Basis::kCluster : urgent ? Basis::kUrgent : Basis::kSearch;
  for (const std::size_t i : actions_.controller_order())
    if (mask.at(i)) out.push_back({i, 0.0F});
  return out;
}

std::vector<const Trajectory*> ResolutionAdvisor::neighbours_for(const ConflictPicture& picture,
                                                                 const Trajectory& what_if) const {
  if (!picture.neighbours_of) return picture.neighbours;
  std::vector<const Trajectory*> all = picture.neighbours;
  for (const Trajectory* t : picture.neighbours_of(what_if))
    if (std::find(all.begin(), all.end(), t) == all.end()) all.push_back(t);
  return all;
}

Resolution ResolutionAdvisor::check(const ConflictPicture& picture, const Candidate& c) {
  const policy::PolicyAction act = actions_.action(c.index);
  Resolution r =
      verify(picture, act.member, flown_command(act.command, settings_.level_system), c.q);
  r.action_index = c.index;
  return r;
}

Resolution ResolutionAdvisor::described(const ConflictPicture& picture, policy::PairMember member,
                                        const simulator::AtcCommand& command, float q_value) const {
  const PairAircraft& own = picture.pair.at(member == policy::PairMember::kA ? 0 : 1);
  Resolution r;
  r.member = member;
  r.command = command;
  r.q_value = q_value;
  describe_target(own.traffic, r);
  r.text = instruction_text(own.callsign, r.command, r.target, r.waypoint, settings_.level_system);
  return r;
}

Resolution ResolutionAdvisor::verify(const ConflictPicture& picture, policy::PairMember member,
                                     const simulator::AtcCommand& command, float q_value) {
  const std::size_t m = member == policy::PairMember::kA ? 0 : 1;
  const PairAircraft& other = picture.pair.at(1 - m);
  Resolution r = described(picture, member, command, q_value);
  if (other.prediction == nullptr) {
    r.prediction_ok = false;
    return r;
  }
  // A resolution must be in time for the loss; a resume (the loss is behind) has none ahead, and
  // no further instruction needs no time to act.
  r.verified = command.kind == simulator::CommandKind::kResume ||
               command.kind == simulator::CommandKind::kNone ||
               picture.t_los_s - picture.t_s >= settings_.act_delay_s;
  // The latest start first: it fails more often, and once one start fails the other need not be
  // flown (the closest approach is then that start's).
  const std::vector<double> starts = starts_of(picture, picture.pair.at(m));
  for (std::size_t i = starts.size(); i-- > 0;) {
    const std::optional<Trajectory> commanded =
        fly_from(picture, picture.pair.at(m), r.command, starts[i]);
    if (!commanded) {
      r.verified = r.prediction_ok = false;
      return r;
    }
    // What flies something new keeps the buffer: the commanded aircraft, or, with no further
    // instruction, the other (flying an earlier conflict's instruction); the aircraft as
    // predicted is judged with the neighbours as the detection judges it.
    const bool none = command.kind == simulator::CommandKind::kNone;
    const simulator::SeparationVerdict v = simulator::check_pair_separation(
        none ? *other.prediction : *commanded, none ? *commanded : *other.prediction,
        neighbours_for(picture, *commanded), picture.t_s, picture.window_end_s, settings_.minima,
        settings_.detection_minima);
    const bool first = i + 1 == starts.size();
    r.verified = r.verified && v.separated;
    r.prediction_ok = r.prediction_ok && v.prediction_ok;
    r.min_h_m = first ? v.pair.min_h_m : nearer(r.min_h_m, v.pair.min_h_m);
    r.min_v_m = first ? v.pair.min_v_m : nearer(r.min_v_m, v.pair.min_v_m);
    if (!r.verified || !r.prediction_ok) break;
  }
  r.verified = r.verified && r.prediction_ok;
  return r;
}

std::vector<double> ResolutionAdvisor::starts_of(const ConflictPicture& picture,
                                                 const PairAircraft& who) const {
  // Given at the earliest when the picture is (from the aircraft's own state time on), at the
  // latest the time to act later.
  const double earliest = std::max(who.state_t_s, picture.t_s);
  const double latest = picture.t_s + settings_.act_delay_s;
  if (latest > earliest) return {earliest, latest};
  return {earliest};
}

std::optional<Trajectory> ResolutionAdvisor::fly_from(const ConflictPicture& picture,
                                                      const PairAircraft& who,
                                                      const simulator::AtcCommand& command,
                                                      double start_s) {
  // From the aircraft's own state time, onto the grid the pair's predictions share.
  const double dt_s = picture.pair[0].prediction != nullptr ? picture.pair[0].prediction->dt_s
                                                            : picture.pair[1].prediction->dt_s;
  const simulator::PredictionSettings ps{std::max(picture.window_end_s - who.state_t_s, 0.0), dt_s,
                                         true};
  return predictor_.what_if_at(who.traffic, command, who.state_t_s, start_s, ps, nullptr,
                               settings_.band);
}

std::optional<std::vector<Trajectory>> ResolutionAdvisor::fly_from_each_start(
    const ConflictPicture& picture, const PairAircraft& who, const simulator::AtcCommand& command) {
  std::vector<Trajectory> out;
  for (const double start_s : starts_of(picture, who)) {
    std::optional<Trajectory> t = fly_from(picture, who, command, start_s);
    if (!t) return std::nullopt;
    out.push_back(std::move(*t));
  }
  return out;
}

void ResolutionAdvisor::judge_jointly(const ConflictPicture& picture, std::size_t m,
                                      const std::vector<Trajectory>& own,
                                      const PairAircraft& partner,
                                      const std::vector<Trajectory>& partner_flown,
                                      Resolution& r) const {
  const Trajectory& other = *picture.pair.at(1 - m).prediction;
  r.verified = picture.t_los_s - picture.t_s >= settings_.act_delay_s;
  for (std::size_t i = 0; i < own.size() && r.verified; ++i) {
    for (std::size_t j = 0; j < partner_flown.size() && r.verified; ++j) {
      const Trajectory& o = own[i];
      const Trajectory& q = partner_flown[j];
      // Everyone near either what-if, the partner as commanded rather than as predicted.
      std::vector<const Trajectory*> around = neighbours_for(picture, o);
      for (const Trajectory* t : neighbours_for(picture, q))
        if (std::find(around.begin(), around.end(), t) == around.end()) around.push_back(t);
      std::erase(around, partner.prediction);
      around.push_back(&q);
      // The pair with each other and with everyone, then the partner with everyone else.
      // The pair aircraft not commanded flies as predicted (the partner is checked below).
      const simulator::SeparationVerdict pair =
          simulator::check_pair_separation(o, other, around, picture.t_s, picture.window_end_s,
                                           settings_.minima, settings_.detection_minima);
      around.back() = &other;
      const simulator::SeparationVerdict with_partner = simulator::check_pair_separation(
          o, q, around, picture.t_s, picture.window_end_s, settings_.minima);
      r.verified = pair.separated && with_partner.separated;
      r.prediction_ok = pair.prediction_ok && with_partner.prediction_ok;
      r.min_h_m = i + j == 0 ? pair.pair.min_h_m : nearer(r.min_h_m, pair.pair.min_h_m);
      r.min_v_m = i + j == 0 ? pair.pair.min_v_m : nearer(r.min_v_m, pair.pair.min_v_m);
    }
  }
  r.verified = r.verified && r.prediction_ok;
}

Resolution ResolutionAdvisor::jointly_described(const ConflictPicture& picture,
                                                policy::PairMember member,
                                                const simulator::AtcCommand& command,
                                                const PairAircraft& partner,
                                                const simulator::AtcCommand& partner_command,
                                                float q_value) const {
  Resolution r = described(picture, member, command, q_value);
  Resolution partner_part;
  partner_part.command = partner_command;
  describe_target(partner.traffic, partner_part);
  r.with = PartnerCommand{partner.track_id, partner.callsign, partner_command, partner_part.target};
  r.text += ", with " + instruction_text(partner.callsign, partner_command, partner_part.target,
                                         partner_part.waypoint, settings_.level_system);
  return r;
}

Resolution ResolutionAdvisor::verify_jointly(
    const ConflictPicture& picture, policy::PairMember member, const simulator::AtcCommand& command,
    const PairAircraft& partner, const simulator::AtcCommand& partner_command, float q_value) {
  const std::size_t m = member == policy::PairMember::kA ? 0 : 1;
  Resolution r = jointly_described(picture, member, command, partner, partner_command, q_value);
  if (picture.pair.at(1 - m).prediction == nullptr || partner.prediction == nullptr) {
    r.prediction_ok = false;
    return r;
  }
  const std::optional<std::vector<Trajectory>> own =
      fly_from_each_start(picture, picture.pair.at(m), command);
  const std::optional<std::vector<Trajectory>> theirs =
      fly_from_each_start(picture, partner, partner_command);
  if (!own || !theirs) {
    r.prediction_ok = false;
    return r;
  }
  judge_jointly(picture, m, *own, partner, *theirs, r);
  return r;
}

std::vector<simulator::AtcCommand> ResolutionAdvisor::partner_commands() const {
  std::vector<simulator::AtcCommand> out;
  for (const std::size_t i : actions_.controller_order()) {
    const policy::PolicyAction a = actions_.action(i);
    const bool small_level_change =
        (a.command.kind == CommandKind::kClimb || a.command.kind == CommandKind::kDescend) &&
        std::abs(a.command.change) <= 600.0 + 1e-6;
    if (small_level_change && a.member == policy::PairMember::kA)
      out.push_back(flown_command(a.command, settings_.level_system));
  }
  return out;
}

void ResolutionAdvisor::judge_both(const ConflictPicture& picture,
                                   const std::array<std::vector<Trajectory>, 2>& flown,
                                   Resolution& r) const {
  r.verified = picture.t_los_s - picture.t_s >= settings_.act_delay_s;
  bool first = true;
  for (const Trajectory& a : flown[0]) {
    for (const Trajectory& b : flown[1]) {
      std::vector<const Trajectory*> around = neighbours_for(picture, a);
      for (const Trajectory* t : neighbours_for(picture, b))
        if (std::find(around.begin(), around.end(), t) == around.end()) around.push_back(t);
      const simulator::SeparationVerdict v = simulator::check_pair_separation(
          a, b, around, picture.t_s, picture.window_end_s, settings_.minima);
      r.verified = r.verified && v.separated;
      r.prediction_ok = r.prediction_ok && v.prediction_ok;
      r.min_h_m = first ? v.pair.min_h_m : nearer(r.min_h_m, v.pair.min_h_m);
      r.min_v_m = first ? v.pair.min_v_m : nearer(r.min_v_m, v.pair.min_v_m);
      first = false;
    }
  }
  r.verified = r.verified && r.prediction_ok;
}

Resolution ResolutionAdvisor::verify_both(const ConflictPicture& picture, policy::PairMember first,
                                          const simulator::AtcCommand& first_command,
                                          const simulator::AtcCommand& second_command) {
  const std::size_t m = first == policy::PairMember::kA ? 0 : 1;
  Resolution r = jointly_described(picture, first, first_command, picture.pair.at(1 - m),
                                   second_command, 0.0F);
  std::optional<std::vector<Trajectory>> own =
      fly_from_each_start(picture, picture.pair.at(m), first_command);
  std::optional<std::vector<Trajectory>> other =
      fly_from_each_start(picture, picture.pair.at(1 - m), second_command);
  if (!own || !other) {
    r.prediction_ok = false;
    return r;
  }
  std::array<std::vector<Trajectory>, 2> flown;
  flown.at(m) = std::move(*own);
  flown.at(1 - m) = std::move(*other);
  judge_both(picture, flown, r);
  return r;
}

Resolution ResolutionAdvisor::verify_as_instructed(const ConflictPicture& picture) {
  Resolution r = described(picture, policy::PairMember::kA, {CommandKind::kNone, 0.0}, 0.0F);
  const Trajectory* a = picture.pair[0].prediction;
  const Trajectory* b = picture.pair[1].prediction;
  if (a == nullptr || b == nullptr) {
    r.prediction_ok = false;
    return r;
  }
  // Both fly an earlier conflict's instruction: both keep the buffer.
  std::vector<const Trajectory*> around = neighbours_for(picture, *a);
  for (const Trajectory* t : neighbours_for(picture, *b))
    if (std::find(around.begin(), around.end(), t) == around.end()) around.push_back(t);
  const simulator::SeparationVerdict v = simulator::check_pair_separation(
      *a, *b, around, picture.t_s, picture.window_end_s, settings_.minima);
  r.verified = v.separated && v.prediction_ok;
  r.prediction_ok = v.prediction_ok;
  r.min_h_m = v.pair.min_h_m;
  r.min_v_m = v.pair.min_v_m;
  return r;
}

Advice ResolutionAdvisor::advise(const ConflictPicture& picture) {
  Advice advice;
  // A command an earlier conflict's resolution was verified together with: first, as that
  // resolution holds only with it given.
  if (picture.planned) {
    Resolution planned = verify(picture, picture.planned->member, picture.planned->command);
    ++advice.checks;
    if (planned.verified) {
      planned.action_index = actions_.index_of(picture.planned->member, planned.command);
      advice.basis = Basis::kCluster;
      advice.ranked.push_back(std::move(planned));
      return advice;
    }
  }
  // The instructions advised for earlier conflicts may separate this pair already.
  const bool a_instructed = picture.pair[0].instructed, b_instructed = picture.pair[1].instructed;
  if (a_instructed || b_instructed) {
    const policy::PairMember free = a_instructed ? policy::PairMember::kB : policy::PairMember::kA;
    Resolution none = a_instructed && b_instructed
                          ? verify_as_instructed(picture)
                          : verify(picture, free, {CommandKind::kNone, 0.0});
    ++advice.checks;
    if (none.verified) {
      none.action_index = 0;  // the table's "no command"
      none.text = picture.pair[0].callsign + " and " + picture.pair[1].callsign +
                  ": no further instruction, separated by the instructions advised";
      advice.basis = Basis::kSearch;
      advice.ranked.push_back(std::move(none));
      return advice;
    }
  }
  const std::vector<Candidate> order = candidates(picture, advice.search_basis);
  std::vector<Resolution> checked;
  if (advice.search_basis == Basis::kDqn) {
    const std::size_t top = std::min(settings_.top_verified, order.size());
    for (std::size_t i = 0; i < top; ++i) {
      checked.push_back(check(picture, order[i]));
      ++advice.checks;
    }
    for (const Resolution& r : checked)
      if (r.verified) return ranked(advice, std::move(checked));
    advice.search_basis = Basis::kSearch;
  }
  advice.basis = Basis::kPending;
  return ranked(advice, std::move(checked));
}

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

Unverified ResolutionAdvisor::why_unverified(const ConflictPicture& picture, Basis basis,
                                             const std::vector<Resolution>& ranked) const {
  if (!ranked.empty() && ranked.front().verified) return Unverified::kNone;
  if (basis == Basis::kPending) return Unverified::kSearching;
  if (basis != Basis::kResume && picture.t_los_s - picture.t_s < settings_.act_delay_s)
    return Unverified::kTooLate;
  if (picture.pair[0].instructed && picture.pair[1].instructed) return Unverified::kInstructed;
  return Unverified::kNoSeparation;
}

Advice ResolutionAdvisor::ranked(Advice advice, std::vector<Resolution> checked) const {
  std::stable_partition(checked.begin(), checked.end(),
                        [](const Resolution& r) { return r.verified; });
  if (checked.size() > settings_.k) checked.resize(settings_.k);
  advice.ranked = std::move(checked);
  return advice;
}

}  // namespace atc::service
