// The advice for one conflict: the network's commands ranked by Q-value, each verified in fast
// time against the neighbours; when none of the best verifies, the search of atc-eval
// (policy::ResolutionSearch: one command per aircraft, with a partner's level change in a
// cluster) with a budget in checks; "no further instruction" when earlier conflicts'
// instructions separate the pair (DESIGN.md, "What gets advised, and when" and "Every advisory
// is checked before it is published"; docs/ICD.md, "What an advisory's first resolution
// means").
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "atc/icd/types.hpp"
#include "atc/policy/action_table.hpp"
#include "atc/policy/grid_encoder.hpp"
#include "atc/policy/policy.hpp"
#include "atc/policy/q_network.hpp"
#include "atc/service/phraseology.hpp"
#include "atc/simulator/atc_command.hpp"
#include "atc/simulator/separation_minima.hpp"
#include "atc/simulator/trajectory.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::service {

using icd::Basis;
using icd::Unverified;

struct AdviceSettings {
  std::size_t k = 3;             ///< resolutions per advisory
  std::size_t top_verified = 3;  ///< the network's best commands verified before searching
  double urgent_below_s = 60.0;  ///< loss nearer than this: search alone (basis kUrgent)
  /// The search's budget: checks per data second from the time to act to the loss, at least
  /// one per single command (policy::search_budget).
  double search_checks_per_s = 2.0;
  /// The time to act (controller and pilot): a command is verified only if it keeps separation
  /// when it starts at the picture's time and when it starts this much later, and never when the
  /// loss is nearer than this.
  double act_delay_s = 10.0;
  LevelSystem level_system = LevelSystem::kMetric;
  simulator::LevelBand band;
  /// The separation a what-if must keep to verify: the minima, with the service's buffer added
  /// to the horizontal one (separation.buffer_h_m; conflicts are detected at the minima).
  simulator::SeparationMinima minima;
  /// The minima conflicts are detected at: what a command does not change (the pair aircraft not
  /// commanded, with the neighbours) is judged at these, as the detection judges it.
  simulator::SeparationMinima detection_minima;
};

/// One aircraft of the conflict's pair.
struct PairAircraft {
  std::string track_id;
  std::string callsign;
  /// Its state (at state_t_s) and the intent with the clearances in force.
  simulator::TrafficAircraft traffic;
  double state_t_s = 0.0;  ///< data time of the state (its track's newest sample)
  /// Its prediction without a new command from state_t_s, on the neighbours' time grid
  /// (PredictionSettings::on_grid), reaching the window end. Not owned.
  const simulator::Trajectory* prediction = nullptr;
  /// An earlier conflict's first-ranked resolution instructs it (already in `traffic` and
  /// `prediction`): it gets no other command here (one instruction per aircraft).
  bool instructed = false;
  /// It has no flight plan: `traffic` flies the intent assumed from its state (IntentBook::
  /// flown_aircraft_of), and what is verified with it says so.
  bool intent_assumed = false;
};

/// A command for an aircraft of the pair that an earlier conflict's resolution was verified
/// together with (that conflict's cluster partner).
struct PlannedCommand {
  policy::PairMember member = policy::PairMember::kA;
  simulator::AtcCommand command;  ///< as flown
};

/// A partner's command that a resolution was verified together with: the partner's own
/// conflict advises it (it takes the resolution as an earlier conflict's instruction).
struct PartnerCommand {
  std::string track_id;
  std::string callsign;
  simulator::AtcCommand command;  ///< as flown
  double target = 0.0;            ///< the level (m) or CAS (m/s) it leads to; 0 otherwise
};

/// What one conflict's advice is computed from. Times are data seconds on the service's clock.
struct ConflictPicture {
  std::array<PairAircraft, 2> pair;  ///< A (the conflict's track_a), B
  double t_s = 0.0;                  ///< the picture's time: verified from here
  double t_los_s = 0.0;              ///< the predicted first loss of separation
  /// Verified to here: the first loss + 300 s, or the later window end of a conflict that will
  /// be checked with this advice as flown (WhatIfWorld), or the detection horizon for a resume.
  double window_end_s = 0.0;
  /// Every other aircraft as predicted (flight-plan intent with the clearances in force, earlier
  /// conflicts' first-ranked resolutions taken as flown), on one time grid. Not owned.
  std::vector<const simulator::Trajectory*> neighbours;
  /// If set, each what-if is checked against the aircraft this gives for it (e.g. those a
  /// spatial index finds near the what-if's own path: an offset or a direct-to can take the
  /// pair where the neighbours of its plain predictions are not), together with `neighbours`.
  std::function<std::vector<const simulator::Trajectory*>(const simulator::Trajectory& what_if)>
      neighbours_of;
  /// What the network's encoder sees: the pair first (A, B), then every other aircraft.
  std::vector<policy::Observation> observations;
  /// The pair is part of a cluster of more than two aircraft in mutual conflict: the network
  /// (trained on pairs) is not asked; the commands are searched (basis kCluster).
  bool cluster = false;
  /// The aircraft in another predicted conflict with either of the pair (a cluster, a chain)
  /// that no earlier conflict instructs: when no single command separates, a pair aircraft's
  /// level change is searched together with a partner's (one command per aircraft). Their
  /// predictions are among `neighbours` (by address).
  std::vector<PairAircraft> partners;
  /// The command an earlier conflict's resolution was verified together with, for one of the
  /// pair: checked first, and advised when it verifies (basis kCluster).
  std::optional<PlannedCommand> planned;
};

/// One ranked resolution.
struct Resolution {
  policy::PairMember member = policy::PairMember::kA;
  std::size_t action_index = 0;    ///< the network output it is (the policy's action table)
  simulator::AtcCommand command;   ///< as flown (in feet, level changes of 1000 ft steps)
  double target = 0.0;             ///< the level (m) or CAS (m/s) it leads to; 0 otherwise
  std::string waypoint;            ///< direct-to: the fix to fly to
  std::size_t waypoint_index = 0;  ///< its index in the route
  float q_value = 0.0F;            ///< the network's value; 0 for search results
  bool verified = false;           ///< no loss involving the pair until the window end
  bool prediction_ok = true;       ///< false: the what-if could not be flown (not verified)
  std::optional<double> min_h_m;   ///< the pair's predicted closest approach with it
  std::optional<double> min_v_m;
  /// Verified together with this partner's command (a cluster), not alone.
  std::optional<PartnerCommand> with;
  std::string text;  ///< the instruction as a controller says it (and the partner's)
  /// Flown or verified on an intent the service assumed (an aircraft of the pair, or the partner,
  /// has no flight plan): published with kIntentAssumedNote after the text.
  bool intent_assumed = false;
};

/// What a published resolution's text ends with when its intent was assumed (docs/ICD.md,
/// "Intent assumed"), or the short note where that would pass the text's bound (two commands
/// with long names); a text too long for either goes without (the conflict's METHOD_STATE
/// says it still).
inline constexpr std::string_view kIntentAssumedNote = " (intent assumed)";
inline constexpr std::string_view kIntentAssumedShortNote = " (assumed)";

/// The text a resolution is published with: its own, with the note that fits when its intent
/// was assumed.
std::string published_text(const Resolution& r);

struct Advice {
  Basis basis = Basis::kDqn;
  std::vector<Resolution> ranked;  ///< verified first, at most k
  std::size_t checks = 0;          ///< commands (or pairs of commands) checked for it
  /// kPending: a search is to run (search()); the basis its result takes.
  Basis search_basis = Basis::kSearch;
  bool verified_found() const { return !ranked.empty() && ranked.front().verified; }
};

/// Not thread-safe (one predictor and network scratch per instance): one per thread.
class ResolutionAdvisor {
 public:
  /// `policy` may be null: search only. It must outlive the advisor.
  ResolutionAdvisor(const policy::Policy* policy, AdviceSettings settings);

  /// The advice that needs no search. The planned command, if any and if it verifies (basis
  /// kCluster: the earlier resolution it was verified with holds only with it given). Then,
  /// when one or both aircraft of the pair are instructed by earlier conflicts and the pair is
  /// separated from everyone with no further command (verify, or verify_as_instructed when both
  /// are), that is the advice: a verified
  /// resolution of kind kNone ("no further instruction"; basis kSearch). Then, with a policy,
  /// the loss at least urgent_below_s ahead and no cluster, the top_verified best feasible
  /// commands by Q (no "no command"): basis kDqn if one verifies. Otherwise basis kPending with
  /// the commands checked so far, unverified: search() is to run, and search_basis says what
  /// its result is (kSearch after the network, kCluster for a cluster, kUrgent below
  /// urgent_below_s, kSearch without a policy).
  Advice advise(const ConflictPicture& picture);
  /// The search that `pending` (advise()'s kPending on the same picture) calls for: the plans of
  /// policy::search_order over the feasible commands of the pair (in the network's order, or a
  /// controller's order), each alone, then one for each aircraft of the pair, then a level change
  /// of 300 or 600 m of a pair aircraft with one of a partner; until k verify, within
  /// policy::search_budget(loss - picture time - act_delay_s, search_checks_per_s, the number of
  /// single commands) checks (the commands advise() checked are not flown again). Ranked: the
  /// verified ones in the order found, then the unverified single commands checked, at most k;
  /// basis pending.search_basis.
  Advice search(const ConflictPicture& picture, const Advice& pending);

  /// A pair aircraft's command and a cluster partner's checked together: each flown from the
  /// picture's time and from act_delay_s later (the four combinations), verified only if every
  /// one keeps both pair aircraft and the partner separated from each other and from everyone to
  /// the window's end, and the loss is at least act_delay_s away. The closest approach is the
  /// pair's, the nearest of the combinations flown.
  Resolution verify_jointly(const ConflictPicture& picture, policy::PairMember member,
                            const simulator::AtcCommand& command, const PairAircraft& partner,
                            const simulator::AtcCommand& partner_command, float q_value = 0.0F);

  /// A command for each aircraft of the pair checked together: each flown from the picture's time
  /// and from act_delay_s later (the four combinations), verified only if every one keeps the
  /// pair separated from each other and from everyone to the window's end, and the loss is at
  /// least act_delay_s away. The resolution is `first`'s (member A or B), `with` the other's.
  Resolution verify_both(const ConflictPicture& picture, policy::PairMember first,
                         const simulator::AtcCommand& first_command,
                         const simulator::AtcCommand& second_command);

  /// One command for one aircraft of the pair checked the same way (e.g. a resume): flown from
  /// the picture's time and from act_delay_s later (two what-ifs; starts in between are not
  /// flown), verified only if both keep the pair separated from everyone to the window's end and
  /// the loss is at least act_delay_s away (a resume: whatever the loss behind it); the closest
  /// approach is the nearer of the two.
  Resolution verify(const ConflictPicture& picture, policy::PairMember member,
                    const simulator::AtcCommand& command, float q_value = 0.0F);

  /// Both aircraft of the pair instructed by earlier conflicts: their predictions (with those
  /// instructions) checked as they are, verified only if they keep the pair separated from each
  /// other and from everyone to the window's end ("no further instruction"; kind kNone).
  Resolution verify_as_instructed(const ConflictPicture& picture);

  /// Why `ranked`, advised on `picture` with `basis`, has no verified resolution first: kNone
  /// if it has one; kSearching for a search under way (kPending); kTooLate when the loss is
  /// nearer than act_delay_s (not for a resume); kInstructed when both aircraft are instructed
  /// by earlier conflicts; otherwise kNoSeparation.
  Unverified why_unverified(const ConflictPicture& picture, Basis basis,
                            const std::vector<Resolution>& ranked) const;

  const policy::ActionTable& actions() const { return actions_; }

 private:
  struct Candidate {
    std::size_t index;
    float q;
  };
  std::vector<Candidate> candidates(const ConflictPicture& picture, Basis& basis);
  Resolution check(const ConflictPicture& picture, const Candidate& c);
  std::vector<const simulator::Trajectory*> neighbours_for(
      const ConflictPicture& picture, const simulator::Trajectory& what_if) const;
  // The partners' commands a joint plan may give: level changes of 300 and 600 m (as flown).
  std::vector<simulator::AtcCommand> partner_commands() const;
  // A resolution of `command` for `member`, described (target, fix, text), not yet checked.
  Resolution described(const ConflictPicture& picture, policy::PairMember member,
                       const simulator::AtcCommand& command, float q_value) const;
  // The same with another aircraft's command (`with`, and both in the text).
  Resolution jointly_described(const ConflictPicture& picture, policy::PairMember member,
                               const simulator::AtcCommand& command, const PairAircraft& other,
                               const simulator::AtcCommand& other_command, float q_value) const;
  // When `who` may start to fly a command: the picture's time (its own state time, if later) and
  // act_delay_s later.
  std::vector<double> starts_of(const ConflictPicture& picture, const PairAircraft& who) const;
  // `who` flown with `command` begun at start_s, onto the pair's grid to the window's end;
  // nullopt if it cannot be flown.
  std::optional<simulator::Trajectory> fly_from(const ConflictPicture& picture,
                                                const PairAircraft& who,
                                                const simulator::AtcCommand& command,
                                                double start_s);
  // `who` flown with `command` from each of starts_of, in that order; nullopt if it cannot be.
  std::optional<std::vector<simulator::Trajectory>> fly_from_each_start(
      const ConflictPicture& picture, const PairAircraft& who,
      const simulator::AtcCommand& command);
  // verify_jointly's judgement of the flights of pair member m and of the partner, into r.
  void judge_jointly(const ConflictPicture& picture, std::size_t m,
                     const std::vector<simulator::Trajectory>& own, const PairAircraft& partner,
                     const std::vector<simulator::Trajectory>& partner_flown, Resolution& r) const;
  // verify_both's judgement of the flights of A (flown[0]) and B (flown[1]), into r.
  void judge_both(const ConflictPicture& picture,
                  const std::array<std::vector<simulator::Trajectory>, 2>& flown,
                  Resolution& r) const;
  Advice ranked(Advice advice, std::vector<Resolution> checked) const;

  const policy::Policy* policy_;
  AdviceSettings settings_;
  policy::ActionTable actions_;
  simulator::TrajectoryPredictor predictor_;
  policy::QFunction::Activations scratch_;
};

}  // namespace atc::service
