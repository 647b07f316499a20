// The advice for one conflict: ranking by the network, verification, time-boxed search, the
// joint search of two commands, no further instruction.
#include "atc/service/resolution_advisor.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <utility>

#include "atc/simulator/separation_check.hpp"

namespace atc::service {

using simulator::CommandKind;
using simulator::Trajectory;

namespace {

using Clock = std::chrono::steady_clock;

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
    case CommandKind::kDirectTo:
      r.waypoint_index = intent.active_waypoint + 1;
      if (r.waypoint_index < intent.route.size()) r.waypoint = intent.route[r.waypoint_index].name;
      break;
    default:
      break;
  }
}

// The nearer of two closest approaches, either of which may be undefined.
std::optional<double> nearer(std::optional<double> a, std::optional<double> b) {
  return a && b ? std::optional<double>(std::min(*a, *b)) : a ? a : b;
}

}  // namespace

ResolutionAdvisor::ResolutionAdvisor(const trainer::Policy* policy, AdviceSettings settings)
    : policy_(policy),
      settings_(settings),
      actions_(policy != nullptr ? policy->actions() : trainer::ActionTable::paper()),
      predictor_(simulator::kVerificationTolerances) {}

std::vector<ResolutionAdvisor::Candidate> ResolutionAdvisor::candidates(
    const ConflictPicture& picture, Basis& basis) {
  std::vector<bool> mask =
      actions_.feasible(picture.pair[0].traffic, picture.pair[1].traffic, settings_.band);
  // One instruction per aircraft: none for a member already instructed by an earlier conflict.
  // An offset is absolute: the one in force again changes nothing (it would be "verified" on a
  // fresher prediction than the conflict's, and then not cleared, being the same instruction).
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const trainer::PolicyAction a = actions_.action(i);
    const std::size_t m = a.member == trainer::PairMember::kA ? 0 : 1;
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
    const trainer::SparseState state = policy_->encoder().encode(picture.observations, 0, 1);
    for (const trainer::RankedAction& r : policy_->rank(state, mask, scratch_))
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
  const trainer::PolicyAction act = actions_.action(c.index);
  Resolution r =
      verify(picture, act.member, flown_command(act.command, settings_.level_system), c.q);
  r.action_index = c.index;
  return r;
}

Resolution ResolutionAdvisor::described(const ConflictPicture& picture, trainer::PairMember member,
                                        const simulator::AtcCommand& command, float q_value) const {
  const PairAircraft& own = picture.pair.at(member == trainer::PairMember::kA ? 0 : 1);
  Resolution r;
  r.member = member;
  r.command = command;
  r.q_value = q_value;
  describe_target(own.traffic, r);
  r.text = instruction_text(own.callsign, r.command, r.target, r.waypoint, settings_.level_system);
  return r;
}

Resolution ResolutionAdvisor::verify(const ConflictPicture& picture, trainer::PairMember member,
                                     const simulator::AtcCommand& command, float q_value) {
  const std::size_t m = member == trainer::PairMember::kA ? 0 : 1;
  const PairAircraft& other = picture.pair.at(1 - m);
  Resolution r = described(picture, member, command, q_value);
  if (other.prediction == nullptr) {
    r.prediction_ok = false;
    return r;
  }
  const std::optional<std::vector<Trajectory>> flights =
      fly_from_each_start(picture, picture.pair.at(m), r.command);
  if (!flights) {
    r.prediction_ok = false;
    return r;
  }
  // A resolution must be in time for the loss; a resume (the loss is behind) has none ahead, and
  // no further instruction needs no time to act.
  r.verified = command.kind == simulator::CommandKind::kResume ||
               command.kind == simulator::CommandKind::kNone ||
               picture.t_los_s - picture.t_s >= settings_.act_delay_s;
  for (std::size_t i = 0; i < flights->size(); ++i) {
    const Trajectory& commanded = (*flights)[i];
    const simulator::SeparationVerdict v = simulator::check_pair_separation(
        m == 0 ? commanded : *other.prediction, m == 0 ? *other.prediction : commanded,
        neighbours_for(picture, commanded), picture.t_s, picture.window_end_s, settings_.minima);
    r.verified = r.verified && v.separated;
    r.prediction_ok = r.prediction_ok && v.prediction_ok;
    r.min_h_m = i == 0 ? v.pair.min_h_m : nearer(r.min_h_m, v.pair.min_h_m);
    r.min_v_m = i == 0 ? v.pair.min_v_m : nearer(r.min_v_m, v.pair.min_v_m);
  }
  r.verified = r.verified && r.prediction_ok;
  return r;
}

std::optional<std::vector<Trajectory>> ResolutionAdvisor::fly_from_each_start(
    const ConflictPicture& picture, const PairAircraft& who, const simulator::AtcCommand& command) {
  // From the aircraft's own state time, onto the grid the pair's predictions share; given at the
  // earliest when the picture is, at the latest the time to act later.
  const double dt_s = picture.pair[0].prediction != nullptr ? picture.pair[0].prediction->dt_s
                                                            : picture.pair[1].prediction->dt_s;
  const simulator::PredictionSettings ps{std::max(picture.window_end_s - who.state_t_s, 0.0), dt_s,
                                         true};
  const std::array<double, 2> starts{std::max(who.state_t_s, picture.t_s),
                                     picture.t_s + settings_.act_delay_s};
  std::vector<Trajectory> out;
  for (std::size_t i = 0; i < (starts[1] > starts[0] ? 2U : 1U); ++i) {
    std::optional<Trajectory> t = predictor_.what_if_at(who.traffic, command, who.state_t_s,
                                                        starts.at(i), ps, nullptr, settings_.band);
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
      const simulator::SeparationVerdict pair =
          simulator::check_pair_separation(m == 0 ? o : other, m == 0 ? other : o, around,
                                           picture.t_s, picture.window_end_s, settings_.minima);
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
                                                trainer::PairMember member,
                                                const simulator::AtcCommand& command,
                                                const PairAircraft& partner,
                                                const simulator::AtcCommand& partner_command,
                                                float q_value) const {
  Resolution r = described(picture, member, command, q_value);
  r.with = PartnerCommand{partner.track_id, partner.callsign, partner_command};
  Resolution partner_part;
  partner_part.command = partner_command;
  describe_target(partner.traffic, partner_part);
  r.text += ", with " + instruction_text(partner.callsign, partner_command, partner_part.target,
                                         partner_part.waypoint, settings_.level_system);
  return r;
}

Resolution ResolutionAdvisor::verify_jointly(const ConflictPicture& picture,
                                             trainer::PairMember member,
                                             const simulator::AtcCommand& command,
                                             const PairAircraft& partner,
                                             const simulator::AtcCommand& partner_command,
                                             float q_value) {
  const std::size_t m = member == trainer::PairMember::kA ? 0 : 1;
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

std::optional<Resolution> ResolutionAdvisor::joint_search(const ConflictPicture& picture,
                                                          std::size_t& checks) {
  if (picture.partners.empty() || picture.pair[0].prediction == nullptr ||
      picture.pair[1].prediction == nullptr)
    return std::nullopt;
  const std::vector<bool> mask =
      actions_.feasible(picture.pair[0].traffic, picture.pair[1].traffic, settings_.band);
  const auto small_level_change = [](const simulator::AtcCommand& c) {
    return (c.kind == CommandKind::kClimb || c.kind == CommandKind::kDescend) &&
           std::abs(c.change) <= 600.0 + 1e-6;
  };
  std::vector<std::size_t> order;  // the pair's, a controller's order
  std::vector<simulator::AtcCommand> partner_commands;
  for (const std::size_t i : actions_.controller_order()) {
    const trainer::PolicyAction a = actions_.action(i);
    if (!small_level_change(a.command)) continue;
    order.push_back(i);
    if (a.member == trainer::PairMember::kA)
      partner_commands.push_back(flown_command(a.command, settings_.level_system));
  }
  // Each partner's flights with each command, flown once (null: it cannot be flown).
  std::vector<std::vector<std::optional<std::vector<Trajectory>>>> partner_flights(
      picture.partners.size());
  for (std::size_t p = 0; p < picture.partners.size(); ++p)
    for (const simulator::AtcCommand& pc : partner_commands)
      partner_flights[p].push_back(fly_from_each_start(picture, picture.partners[p], pc));
  for (const std::size_t i : order) {
    const trainer::PolicyAction a = actions_.action(i);
    const std::size_t m = a.member == trainer::PairMember::kA ? 0 : 1;
    if (!mask.at(i) || picture.pair.at(m).instructed) continue;
    const simulator::AtcCommand command = flown_command(a.command, settings_.level_system);
    const std::optional<std::vector<Trajectory>> own =
        fly_from_each_start(picture, picture.pair.at(m), command);
    if (!own) continue;
    for (std::size_t p = 0; p < picture.partners.size(); ++p) {
      for (std::size_t k = 0; k < partner_commands.size(); ++k) {
        if (!partner_flights[p][k]) continue;
        Resolution r = jointly_described(picture, a.member, command, picture.partners[p],
                                         partner_commands[k], 0.0F);
        judge_jointly(picture, m, *own, picture.partners[p], *partner_flights[p][k], r);
        ++checks;
        if (r.verified) {
          r.action_index = i;
          return r;
        }
      }
    }
  }
  return std::nullopt;
}

Advice ResolutionAdvisor::advise(const ConflictPicture& picture) {
  Advice advice;
  // The instructions advised for earlier conflicts may separate this pair already.
  const bool a_instructed = picture.pair[0].instructed, b_instructed = picture.pair[1].instructed;
  if (a_instructed || b_instructed) {
    const trainer::PairMember free =
        a_instructed ? trainer::PairMember::kB : trainer::PairMember::kA;
    Resolution none = verify(picture, free, {CommandKind::kNone, 0.0});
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
  // A command an earlier conflict's resolution was verified together with.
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
  const std::vector<Candidate> order = candidates(picture, advice.basis);
  std::vector<Resolution> checked;
  if (advice.basis != Basis::kDqn) return search(picture, advice, std::move(checked), order, 0);

  const std::size_t top = std::min(settings_.top_verified, order.size());
  for (std::size_t i = 0; i < top; ++i) {
    checked.push_back(check(picture, order[i]));
    ++advice.checks;
  }
  for (const Resolution& r : checked)
    if (r.verified) return ranked(advice, std::move(checked));
  advice.basis = Basis::kSearch;
  return search(picture, advice, std::move(checked), order, top);
}

Advice ResolutionAdvisor::continue_search(const ConflictPicture& picture, const Advice& pending) {
  Advice advice;
  const std::vector<Candidate> order = candidates(picture, advice.basis);
  if (advice.basis == Basis::kDqn) advice.basis = Basis::kSearch;
  advice.checks = pending.checks;
  return search(picture, advice, pending.ranked, order, pending.search_next);
}

Advice ResolutionAdvisor::search(const ConflictPicture& picture, Advice advice,
                                 std::vector<Resolution> checked,
                                 const std::vector<Candidate>& order, std::size_t from) {
  const Basis basis = advice.basis;
  const Clock::time_point started = Clock::now();
  std::size_t verified = 0;
  for (const Resolution& r : checked)
    if (r.verified) ++verified;
  std::size_t i = from;
  for (; i < order.size() && verified < settings_.k; ++i) {
    const double spent_us =
        std::chrono::duration<double, std::micro>(Clock::now() - started).count();
    if (i > from && spent_us >= settings_.search_budget_us) break;
    checked.push_back(check(picture, order[i]));
    ++advice.checks;
    if (checked.back().verified) ++verified;
  }
  advice.search_next = i;
  advice.basis = verified == 0 && i < order.size() ? Basis::kPending : basis;
  if (verified == 0 && i == order.size()) {
    if (std::optional<Resolution> joint = joint_search(picture, advice.checks)) {
      checked.insert(checked.begin(), std::move(*joint));
      advice.basis = Basis::kCluster;
    }
  }
  return ranked(std::move(advice), std::move(checked));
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
