// Two commands verified together: a pair aircraft's with a partner's (a cluster), or one for each
// aircraft of the pair.
#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "atc/service/resolution_advisor.hpp"
#include "atc/simulator/separation_check.hpp"
#include "resolution_description.hpp"

namespace atc::service {

using detail::describe_target;
using detail::nearer;
using detail::spoken_name;
using simulator::CommandKind;
using simulator::Trajectory;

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
  r.text += ", with " + instruction_text(spoken_name(partner), partner_command, partner_part.target,
                                         partner_part.waypoint, settings_.level_system);
  r.intent_assumed = r.intent_assumed || partner.intent_assumed;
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

}  // namespace atc::service
