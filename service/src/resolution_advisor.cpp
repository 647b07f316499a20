// The advice for one conflict: ranking by the network, verification of one command, no further
// instruction (two commands together: joint_verification.cpp; the search: resolution_search.cpp).
#include "atc/service/resolution_advisor.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "atc/icd/limits.hpp"
#include "atc/simulator/separation_check.hpp"
#include "resolution_description.hpp"

namespace atc::service {

using detail::describe_target;
using detail::nearer;
using detail::spoken_name;
using simulator::CommandKind;
using simulator::Trajectory;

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
    const policy::EncodedState state = policy_->encoder().encode(
        {picture.observations,
         {policy::intent_of(picture.pair[0].traffic), policy::intent_of(picture.pair[1].traffic)}});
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

std::string published_text(const Resolution& r) {
  if (!r.intent_assumed) return r.text;
  for (const std::string_view note : {kIntentAssumedNote, kIntentAssumedShortNote})
    if (r.text.size() + note.size() <= icd::kResolutionTextChars) return r.text + std::string(note);
  return r.text;
}

Resolution ResolutionAdvisor::described(const ConflictPicture& picture, policy::PairMember member,
                                        const simulator::AtcCommand& command, float q_value) const {
  const PairAircraft& own = picture.pair.at(member == policy::PairMember::kA ? 0 : 1);
  Resolution r;
  r.member = member;
  r.command = command;
  r.q_value = q_value;
  describe_target(own.traffic, r);
  r.text =
      instruction_text(spoken_name(own), r.command, r.target, r.waypoint, settings_.level_system);
  r.intent_assumed = picture.pair[0].intent_assumed || picture.pair[1].intent_assumed;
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
      none.text = spoken_name(picture.pair[0]) + " and " + spoken_name(picture.pair[1]) +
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
