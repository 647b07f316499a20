// Published verified first resolutions kept first while they verify.
#include "atc/service/first_resolution_keeper.hpp"

#include <algorithm>
#include <utility>

#include "atc/common/log.hpp"

namespace atc::service {

bool FirstResolutionKeeper::advise_relied_on(const std::string& conflict_id,
                                             const ConflictPicture& picture,
                                             const InstructedFlights& flown,
                                             std::vector<Resolution>& ranked) {
  const auto relied = ledger_.relied_on.find(conflict_id);
  if (relied == ledger_.relied_on.end()) return false;
  if (!ranked.empty() && ranked.front().verified &&
      ranked.front().command.kind == simulator::CommandKind::kNone)
    return false;  // still separated by the instructions advised
  for (const auto& [track_id, command] : relied->second) {
    // Still advised by an earlier conflict (or another instruction now): nothing went.
    if (flown.instructed.count(track_id) != 0) continue;
    const std::size_t m = picture.pair[0].track_id == track_id ? 0 : 1;
    const PairAircraft& own = picture.pair.at(m);
    if (own.track_id != track_id || intents_.in_force(own.callsign, command)) continue;
    Resolution r =
        advisor_.verify(picture, m == 0 ? policy::PairMember::kA : policy::PairMember::kB, command);
    if (!r.verified) continue;
    const auto same = [&r](const Resolution& x) {
      return x.member == r.member && same_command(x.command, r.command);
    };
    ranked.erase(std::remove_if(ranked.begin(), ranked.end(), same), ranked.end());
    ranked.insert(ranked.begin(), std::move(r));
    if (ranked.size() > k_) ranked.resize(k_);
    ++counters_.verified_kept;
    return true;
  }
  ++counters_.verified_lost;
  common::log_warn("{}: \"{}\" no longer holds: replaced", conflict_id,
                   ledger_.published.at(conflict_id).ranked.front().resolution.text);
  return false;
}

void FirstResolutionKeeper::remember_relied_on(const std::string& conflict_id,
                                               const ConflictPicture& picture,
                                               const InstructedFlights& flown,
                                               const std::vector<Resolution>& ranked) {
  if (ranked.empty() || !ranked.front().verified ||
      ranked.front().command.kind != simulator::CommandKind::kNone) {
    ledger_.relied_on.erase(conflict_id);
    return;
  }
  Instructions relied;
  for (const PairAircraft& m : picture.pair) {
    const auto i = flown.instructed.find(m.track_id);
    if (m.instructed && i != flown.instructed.end() && !intents_.in_force(m.callsign, i->second))
      relied.emplace_back(m.track_id, i->second);
  }
  ledger_.relied_on[conflict_id] = std::move(relied);
}

Resolution FirstResolutionKeeper::check_again(const ConflictPicture& picture,
                                              const InstructedFlights& flown,
                                              const Resolution& first) {
  const std::size_t m = first.member == policy::PairMember::kA ? 0 : 1;
  // An aircraft an earlier conflict now instructs with the very command this one gives it: that
  // part is given already (and flown in the picture); the rest is checked with it in place.
  const auto given = [&flown](const std::string& track_id, const simulator::AtcCommand& c) {
    const auto i = flown.instructed.find(track_id);
    return i != flown.instructed.end() && same_command(i->second, c);
  };
  const PairAircraft& own = picture.pair.at(m);
  const bool own_given = own.instructed && given(own.track_id, first.command);
  if (own.instructed && !own_given) return Resolution{};
  // A command an earlier conflict's resolution was verified together with is this conflict's to
  // give: a resolution that gives that aircraft another is not kept.
  if (const std::optional<PlannedCommand>& planned = picture.planned) {
    const std::string& track =
        picture.pair.at(planned->member == policy::PairMember::kA ? 0 : 1).track_id;
    const auto other_command = [&](const std::string& id, const simulator::AtcCommand& c) {
      return id == track && !same_command(c, planned->command);
    };
    if (other_command(own.track_id, first.command) ||
        (first.with && other_command(first.with->track_id, first.with->command)))
      return Resolution{};
  }
  const bool with_pair = first.with && first.with->track_id == picture.pair.at(1 - m).track_id;
  const bool with_given = first.with && given(first.with->track_id, first.with->command);
  const policy::PairMember other =
      first.member == policy::PairMember::kA ? policy::PairMember::kB : policy::PairMember::kA;
  const simulator::AtcCommand none{simulator::CommandKind::kNone, 0.0};
  Resolution again;
  if (!first.with || with_given) {
    again = own_given ? advisor_.verify(picture, other, none)
                      : advisor_.verify(picture, first.member, first.command, first.q_value);
  } else if (with_pair) {
    if (picture.pair.at(1 - m).instructed) return Resolution{};
    again = own_given
                ? advisor_.verify(picture, other, first.with->command)
                : advisor_.verify_both(picture, first.member, first.command, first.with->command);
  } else {
    const auto partner = std::find_if(
        picture.partners.begin(), picture.partners.end(),
        [&first](const PairAircraft& a) { return a.track_id == first.with->track_id; });
    if (partner == picture.partners.end()) return Resolution{};
    again = advisor_.verify_jointly(picture, first.member, own_given ? none : first.command,
                                    *partner, first.with->command, first.q_value);
  }
  if (!again.verified) return again;
  // The resolution as published (the same instruction, its text), verified again.
  Resolution kept = first;
  kept.min_h_m = again.min_h_m;
  kept.min_v_m = again.min_v_m;
  kept.prediction_ok = again.prediction_ok;
  return kept;
}

bool FirstResolutionKeeper::keep_verified_first(const std::string& conflict_id,
                                                const ConflictPicture& picture,
                                                const InstructedFlights& flown,
                                                std::vector<Resolution>& ranked) {
  const auto published = ledger_.published.find(conflict_id);
  if (published == ledger_.published.end() || published->second.ranked.empty()) return false;
  const Resolution& first = published->second.ranked.front().resolution;
  // Cleared already, it is in the plan the conflict is predicted with: not a resolution any more.
  if (intents_.in_force(published->second.ranked.front().callsign, first.command, first.target))
    return false;
  if (first.verified && first.command.kind == simulator::CommandKind::kNone)
    return advise_relied_on(conflict_id, picture, flown, ranked);
  // A resume is advised again as it comes.
  if (!first.verified || first.command.kind == simulator::CommandKind::kResume) return false;
  const auto is_first = [&first](const Resolution& r) {
    return r.member == first.member && same_command(r.command, first.command);
  };
  if (!ranked.empty() && is_first(ranked.front()) && ranked.front().verified)
    return false;  // the new advice agrees
  // Checked again as it was verified: alone, or with the other command it was verified with.
  Resolution again = check_again(picture, flown, first);
  if (!again.verified) {
    ++counters_.verified_lost;
    // A controller may have been about to clear it.
    common::log_warn(
        "{}: \"{}\" no longer verifies (the pair's closest approach with it {:.0f} m, "
        "{:.0f} m): replaced",
        conflict_id, first.text, again.min_h_m.value_or(-1.0), again.min_v_m.value_or(-1.0));
    return false;
  }
  ranked.erase(std::remove_if(ranked.begin(), ranked.end(), is_first), ranked.end());
  ranked.insert(ranked.begin(), std::move(again));
  if (ranked.size() > k_) ranked.resize(k_);
  ++counters_.verified_kept;
  return true;
}

}  // namespace atc::service
