// The advice for one conflict: the shipped network's ranking verified, search without a model,
// urgent conflicts, blocked levels, a budget that stops the search and its continuation.
#include "atc/service/resolution_advisor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "atc/icd/limits.hpp"
#include "atc/simulator/encounter.hpp"
#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/scenario_traffic.hpp"
#include "atc/simulator/units.hpp"
#include "three_converging.hpp"

namespace atc::service {
namespace {

using policy::PairMember;
using simulator::CommandKind;

// A scenario's traffic predicted from t = 0, and the picture of its conflict at t = 0.
struct Traffic {
  explicit Traffic(simulator::Scenario s) : scenario(std::move(s)) {
    traffic = simulator::traffic_of(scenario, simulator::PerformanceTable::builtin());
    predictions = simulator::TrajectoryPredictor().predict_all(traffic, 0.0, {720.0, 5.0, true});
  }
  ConflictPicture picture() const {
    ConflictPicture p;
    const simulator::ScenarioConflict& c = scenario.conflict.value();
    p.t_s = 0.0;
    p.t_los_s = c.t_los_s;
    p.window_end_s = c.t_los_s + 300.0;
    std::vector<std::size_t> others;
    for (std::size_t i = 0; i < traffic.size(); ++i) {
      const std::string& id = traffic[i].id;
      const int m = id == c.a ? 0 : id == c.b ? 1 : -1;
      if (m < 0) {
        others.push_back(i);
        continue;
      }
      p.pair.at(static_cast<std::size_t>(m)) =
          PairAircraft{id, id, traffic[i], 0.0, &predictions[i]};
    }
    const auto observe = [&](std::size_t i) {
      const simulator::AircraftState& st = traffic[i].state;
      return policy::Observation{st.position,    st.alt_m, st.tas_mps,
                                 st.heading_deg, 0.0,      scenario.aircraft[i].type};
    };
    for (const PairAircraft& a : p.pair)
      for (std::size_t i = 0; i < traffic.size(); ++i)
        if (traffic[i].id == a.track_id) p.observations.push_back(observe(i));
    for (const std::size_t i : others) {
      p.neighbours.push_back(&predictions[i]);
      p.observations.push_back(observe(i));
    }
    return p;
  }
  simulator::Scenario scenario;
  std::vector<simulator::TrafficAircraft> traffic;
  std::vector<simulator::Trajectory> predictions;
};

// The head-on encounter at 9200 m, with neighbours flying A's route at the given levels.
simulator::Scenario head_on(const std::vector<double>& blocking_levels_m = {}) {
  simulator::Scenario s = simulator::make_encounter({});
  const simulator::AircraftInit a = s.aircraft.at(0);
  for (std::size_t i = 0; i < blocking_levels_m.size(); ++i) {
    simulator::AircraftInit n = a;
    n.callsign = "NBR" + std::to_string(i);
    n.alt_m = n.cleared_alt_m = blocking_levels_m[i];
    s.aircraft.push_back(n);
  }
  return s;
}

// `a` renamed `callsign`, flying `m` metres to the right of its route (the route moved too).
simulator::AircraftInit beside(simulator::AircraftInit a, const std::string& callsign, double m) {
  a.callsign = callsign;
  const double right_deg = std::fmod(a.heading_deg + 90.0, 360.0);
  a.position = simulator::destination(a.position, right_deg, m);
  for (simulator::Waypoint& w : a.route)
    w.position = simulator::destination(w.position, right_deg, m);
  return a;
}

AdviceSettings unlimited() {
  AdviceSettings s;
  s.search_checks_per_s = 1e6;  // searched to the end
  return s;
}

// The advice, searched when advise() calls for a search (the engine runs it on its thread).
Advice advised(ResolutionAdvisor& advisor, const ConflictPicture& p) {
  const Advice quick = advisor.advise(p);
  return quick.basis == Basis::kPending ? advisor.search(p, quick) : quick;
}

// The feasible commands of each aircraft of the pair (no "no command").
std::array<std::size_t, 2> commands_of(const ResolutionAdvisor& advisor, const ConflictPicture& p) {
  const std::vector<bool> mask = advisor.actions().feasible(p.pair[0].traffic, p.pair[1].traffic);
  std::array<std::size_t, 2> n{};
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const policy::PolicyAction a = advisor.actions().action(i);
    if (mask[i] && a.command.kind != CommandKind::kNone) ++n.at(a.member == PairMember::kA ? 0 : 1);
  }
  return n;
}

const policy::Policy& shipped_policy() {
  static const policy::Policy policy =
      policy::Policy::load(std::string(ATC_PROJECT_DIR) + "/deploy/models/atc-dqn.bin");
  return policy;
}

TEST(ResolutionAdvisor, TheShippedNetworksBestVerifiedCommandComesFirst) {
  const Traffic t(head_on());
  const ConflictPicture p = t.picture();
  ResolutionAdvisor advisor(&shipped_policy(), unlimited());
  const Advice advice = advised(advisor, p);
  EXPECT_EQ(advice.basis, Basis::kDqn);
  ASSERT_FALSE(advice.ranked.empty());
  EXPECT_LE(advice.ranked.size(), 3U);
  EXPECT_TRUE(advice.verified_found());
  bool seen_unverified = false;
  for (std::size_t i = 0; i < advice.ranked.size(); ++i) {
    const Resolution& r = advice.ranked[i];
    EXPECT_NE(r.command.kind, CommandKind::kNone);
    EXPECT_FALSE(seen_unverified && r.verified) << "verified after unverified at " << i;
    seen_unverified = seen_unverified || !r.verified;
    if (i > 0 && r.verified == advice.ranked[i - 1].verified) {
      EXPECT_LE(r.q_value, advice.ranked[i - 1].q_value) << "not by Q at " << i;
    }
    const std::string& callsign = p.pair.at(r.member == PairMember::kA ? 0 : 1).callsign;
    EXPECT_EQ(r.text.rfind(callsign + " ", 0), 0U) << r.text;
    if (r.verified) {
      ASSERT_TRUE(r.min_h_m || r.min_v_m);
      EXPECT_TRUE(r.min_h_m.value_or(1e9) >= 10000.0 || r.min_v_m.value_or(1e9) >= 300.0);
    }
  }
}

TEST(ResolutionAdvisor, ARelativeModelIsAskedWithThePairsIntent) {
  policy::QFunction net{policy::SetQNetwork(policy::SetQNetworkShape{})};
  simulator::Rng rng(5);
  net.initialise(rng);
  const policy::Policy relative(policy::ActionTable::paper(), std::move(net));
  const Traffic t(head_on({8900.0}));
  const ConflictPicture p = t.picture();
  ResolutionAdvisor advisor(&relative, unlimited());
  const Advice advice = advised(advisor, p);
  EXPECT_EQ(advice.basis, Basis::kDqn);
  ASSERT_FALSE(advice.ranked.empty());
  const std::vector<bool> all(40, true);
  const auto q_with = [&](const std::array<policy::ReferenceIntent, 2>& intents) {
    policy::QFunction::Activations act;
    (void)relative.rank(relative.encoder().encode({p.observations, intents}), all, act);
    return act.q;
  };
  const Eigen::VectorXf q =
      q_with({policy::intent_of(p.pair[0].traffic), policy::intent_of(p.pair[1].traffic)});
  for (const Resolution& r : advice.ranked)
    EXPECT_FLOAT_EQ(r.q_value, q(static_cast<Eigen::Index>(r.action_index))) << r.text;
  EXPECT_FALSE(q.isApprox(q_with({}), 1e-4F)) << "the intent is part of the state";
}

TEST(ResolutionAdvisor, WithoutAModelTheSearchGivesTheControllersFirstChoice) {
  const Traffic t(head_on());
  ResolutionAdvisor advisor(nullptr, unlimited());
  const Advice advice = advised(advisor, t.picture());
  EXPECT_EQ(advice.basis, Basis::kSearch);
  ASSERT_EQ(advice.ranked.size(), 3U);
  const Resolution& first = advice.ranked.front();
  EXPECT_TRUE(first.verified);
  EXPECT_EQ(first.member, PairMember::kA);
  EXPECT_EQ(first.command.kind, CommandKind::kClimb);
  EXPECT_DOUBLE_EQ(first.command.change, 300.0);
  EXPECT_DOUBLE_EQ(first.target, 9500.0);
  EXPECT_EQ(first.text, "encounterA climb to 9500 m");
  EXPECT_FLOAT_EQ(first.q_value, 0.0F);
}

TEST(ResolutionAdvisor, ALossUnderAMinuteAheadIsSearchedAlone) {
  const Traffic t(head_on());
  ConflictPicture p = t.picture();
  p.t_los_s = 45.0;
  ResolutionAdvisor advisor(&shipped_policy(), unlimited());
  EXPECT_EQ(advised(advisor, p).basis, Basis::kUrgent);
}

TEST(ResolutionAdvisor, ALevelTakenByANeighbourIsNotAdvised) {
  const Traffic t(head_on({9500.0}));
  ResolutionAdvisor advisor(nullptr, unlimited());
  const Advice advice = advised(advisor, t.picture());
  ASSERT_TRUE(advice.verified_found());
  const Resolution& first = advice.ranked.front();
  EXPECT_EQ(first.member, PairMember::kA);
  EXPECT_EQ(first.command.kind, CommandKind::kDescend);  // the controller's next choice
  for (const Resolution& r : advice.ranked)
    EXPECT_FALSE(r.member == PairMember::kA && r.command.kind == CommandKind::kClimb &&
                 r.command.change == 300.0 && r.verified);
}

TEST(ResolutionAdvisor, WhenNothingVerifiesTheAdvisoryStillHasResolutions) {
  const Traffic t(head_on());
  AdviceSettings s = unlimited();
  s.minima.horizontal_m = 1e6;  // everything is in conflict with everything
  ResolutionAdvisor advisor(&shipped_policy(), s);
  const ConflictPicture p = t.picture();
  const Advice advice = advised(advisor, p);
  EXPECT_FALSE(advice.verified_found());
  EXPECT_EQ(advice.basis, Basis::kSearch);  // searched to the end: not pending
  EXPECT_EQ(advice.ranked.size(), 3U);
  // Every feasible command alone, then every one of A's with every one of B's.
  const std::array<std::size_t, 2> n = commands_of(advisor, p);
  EXPECT_EQ(advice.checks, n[0] + n[1] + n[0] * n[1]);
  EXPECT_EQ(advisor.why_unverified(p, advice.basis, advice.ranked), Unverified::kNoSeparation);
  // Both aircraft instructed by earlier conflicts: nothing may be given to either.
  ConflictPicture both = p;
  both.pair[0].instructed = both.pair[1].instructed = true;
  const Advice none = advised(advisor, both);
  EXPECT_TRUE(none.ranked.empty());
  EXPECT_EQ(advisor.why_unverified(both, none.basis, none.ranked), Unverified::kInstructed);
}

// An offset is absolute: the one in force again changes nothing, and is not a candidate.
TEST(ResolutionAdvisor, TheOffsetInForceIsNotAdvisedAgain) {
  const Traffic t(head_on());
  AdviceSettings s = unlimited();
  s.minima.horizontal_m = 1e6;  // nothing verifies: every candidate is flown
  ResolutionAdvisor advisor(nullptr, s);
  ConflictPicture p = t.picture();
  const std::size_t all = advised(advisor, p).checks;
  p.pair[0].traffic.intent.offset_m = -simulator::nm_to_m(6.0);  // A offset 6 NM left
  const Advice advice = advised(advisor, p);
  EXPECT_EQ(advice.checks + 1 + commands_of(advisor, p)[1], all);  // alone, and with each of B's
  for (const Resolution& r : advice.ranked)
    EXPECT_FALSE(r.member == PairMember::kA && r.command.kind == CommandKind::kOffsetLeft);
}

TEST(ResolutionAdvisor, ASearchIsCalledForAndItsBudgetIsCountedInChecks) {
  const Traffic t(head_on({9500.0, 8900.0}));
  AdviceSettings s;
  s.search_checks_per_s = 1e-6;  // the floor: one check per single command
  s.minima.horizontal_m = 1e6;   // nothing verifies
  ResolutionAdvisor advisor(nullptr, s);
  const ConflictPicture p = t.picture();
  const Advice quick = advisor.advise(p);
  EXPECT_EQ(quick.basis, Basis::kPending);
  EXPECT_EQ(quick.search_basis, Basis::kSearch);
  EXPECT_EQ(quick.checks, 0U);  // without a model nothing is checked before the search
  EXPECT_EQ(advisor.why_unverified(p, quick.basis, quick.ranked), Unverified::kSearching);
  const Advice searched = advisor.search(p, quick);
  const std::array<std::size_t, 2> n = commands_of(advisor, p);
  EXPECT_EQ(searched.checks, n[0] + n[1]);  // the singles, none of the pairs of commands
  EXPECT_FALSE(searched.verified_found());
  EXPECT_EQ(searched.basis, Basis::kSearch);

  // With the shipped budget: the neighbours on 9500 and 8900 m fly A's route, A's and B's 300 m
  // changes meet one of them, and so does A's 600 m climb or descent on the way through; B's
  // 600 m climb passes 9500 m while the neighbour is still far: the controller's seventh choice.
  ResolutionAdvisor shipped(nullptr, AdviceSettings{});
  const Advice found = advised(shipped, p);
  ASSERT_TRUE(found.verified_found());
  const Resolution& first = found.ranked.front();
  EXPECT_EQ(first.member, PairMember::kB);
  EXPECT_EQ(first.command.kind, CommandKind::kClimb);
  EXPECT_DOUBLE_EQ(first.command.change, 600.0);
  EXPECT_FALSE(first.with.has_value());
}

TEST(ResolutionAdvisor, FeetDeploymentsAdviseThousandFootChanges) {
  const Traffic t(head_on());
  AdviceSettings s = unlimited();
  s.level_system = LevelSystem::kFeet;
  ResolutionAdvisor advisor(nullptr, s);
  const Advice advice = advised(advisor, t.picture());
  ASSERT_TRUE(advice.verified_found());
  const Resolution& first = advice.ranked.front();
  EXPECT_DOUBLE_EQ(first.command.change, simulator::ft_to_m(1000.0));
  EXPECT_DOUBLE_EQ(first.target, 9200.0 + simulator::ft_to_m(1000.0));
  EXPECT_EQ(first.text, "encounterA climb to FL312");
}

// Tracks report between grid times: each what-if starts at its aircraft's own state time and
// lands on the grid the other predictions share (off it, the check would abort).
TEST(ResolutionAdvisor, StatesBetweenGridTimesArePredictedOntoTheGrid) {
  const simulator::Scenario s = head_on({9500.0});
  const std::vector<simulator::TrafficAircraft> traffic =
      simulator::traffic_of(s, simulator::PerformanceTable::builtin());
  simulator::TrajectoryPredictor predictor;
  std::vector<simulator::Trajectory> predictions;
  const std::vector<double> state_t_s{2.5, 3.7, 1.2};
  for (std::size_t i = 0; i < traffic.size(); ++i)
    predictions.push_back(*predictor.predict(traffic[i], state_t_s[i], {720.0, 5.0, true}));
  ConflictPicture p;
  p.t_s = 3.7;
  p.t_los_s = s.conflict->t_los_s;
  p.window_end_s = p.t_los_s + 300.0;
  for (std::size_t m = 0; m < 2; ++m)
    p.pair.at(m) =
        PairAircraft{traffic[m].id, traffic[m].id, traffic[m], state_t_s[m], &predictions[m]};
  p.neighbours = {&predictions[2]};
  ResolutionAdvisor advisor(nullptr, unlimited());
  const Advice advice = advised(advisor, p);
  ASSERT_TRUE(advice.verified_found());
  EXPECT_EQ(advice.ranked.front().command.kind, CommandKind::kDescend);  // 9500 m is taken
}

// A neighbour 16 km to the right of A's route is not near A's plain prediction, but a 6 NM
// offset to the right takes A within 10 km of it: the what-if's own neighbours are asked for.
TEST(ResolutionAdvisor, EachWhatIfIsCheckedAgainstTheNeighboursOfItsOwnPath) {
  simulator::Scenario s = head_on();
  s.aircraft.push_back(beside(s.aircraft.at(0), "RIGHT", 16000.0));
  const Traffic t(s);
  ConflictPicture p = t.picture();
  const simulator::Trajectory* right = p.neighbours.at(0);
  ResolutionAdvisor advisor(nullptr, unlimited());
  p.neighbours.clear();  // as if the plain predictions' neighbours did not include it
  EXPECT_TRUE(
      advisor.verify(p, PairMember::kA, {CommandKind::kOffsetRight, simulator::nm_to_m(6.0)})
          .verified);
  p.neighbours_of = [right](const simulator::Trajectory&) {
    return std::vector<const simulator::Trajectory*>{right};
  };
  EXPECT_FALSE(
      advisor.verify(p, PairMember::kA, {CommandKind::kOffsetRight, simulator::nm_to_m(6.0)})
          .verified);
}

TEST(ResolutionAdvisor, ACommandMustKeepSeparationWhenItStartsTheTimeToActLater) {
  // Head on, the loss about 110 s ahead: a 600 m climb given at once resolves it; the same
  // climb begun 95 s later cannot.
  simulator::EncounterSpec spec;
  spec.t_centre_s = 120.0;
  const Traffic t(simulator::make_encounter(spec));
  const ConflictPicture p = t.picture();
  ASSERT_GT(p.t_los_s, 95.0);
  AdviceSettings at_once = unlimited(), late = unlimited();
  at_once.act_delay_s = 0.0;
  late.act_delay_s = 95.0;
  ResolutionAdvisor now(nullptr, at_once), delayed(nullptr, late);
  const Resolution r_now = now.verify(p, PairMember::kA, {CommandKind::kClimb, 600.0});
  const Resolution r_late = delayed.verify(p, PairMember::kA, {CommandKind::kClimb, 600.0});
  EXPECT_TRUE(r_now.verified);
  EXPECT_FALSE(r_late.verified);
  EXPECT_TRUE(r_late.prediction_ok);
  ASSERT_TRUE(r_now.min_v_m && r_late.min_v_m);
  EXPECT_LT(*r_late.min_v_m, *r_now.min_v_m);  // the nearer of the two starts
}

// What a command changes keeps the buffer; what it does not is judged as the detection judges
// it. C flies beside B, 10.3 km to its right at its level: no conflict at 10 km (B~C is not one),
// inside the buffer of 500 m (the both-levels loop set, g4001_000191: every resolution that left
// B as predicted was withdrawn when the noise moved B~C inside 10.5 km). A's climb verifies; B's
// own climb, which passes C within the buffer while it climbs, does not.
TEST(ResolutionAdvisor, TheAircraftNotCommandedIsJudgedWithItsNeighboursAtTheDetectionMinima) {
  simulator::Scenario s = head_on();
  s.aircraft.push_back(beside(s.aircraft.at(1), "BESIDE", 10300.0));
  const Traffic t(s);
  const ConflictPicture p = t.picture();
  AdviceSettings buffered = unlimited();
  buffered.minima = {10500.0, 300.0};
  buffered.detection_minima = {10000.0, 300.0};
  ResolutionAdvisor advisor(nullptr, buffered);
  EXPECT_TRUE(advisor.verify(p, PairMember::kA, {CommandKind::kClimb, 300.0}).verified);
  EXPECT_FALSE(advisor.verify(p, PairMember::kB, {CommandKind::kClimb, 300.0}).verified);
  AdviceSettings everyone_buffered = buffered;
  everyone_buffered.detection_minima = everyone_buffered.minima;
  ResolutionAdvisor strict(nullptr, everyone_buffered);
  EXPECT_FALSE(strict.verify(p, PairMember::kA, {CommandKind::kClimb, 300.0}).verified);
}

// Both aircraft instructed by earlier conflicts (the two commands of a cluster's resolution: the
// dense loop set, g3001_000155, published UNVERIFIED_INSTRUCTED until the clearance came, and
// counted never verified): the pair as instructed is checked, and separated it needs no further
// instruction. Instructed into one level, it is not verified.
TEST(ResolutionAdvisor, BothAircraftInstructedAndSeparatedNeedNoFurtherInstruction) {
  const Traffic t(head_on());
  ConflictPicture p = t.picture();
  const simulator::Trajectory* b_as_filed = p.pair[1].prediction;
  simulator::TrajectoryPredictor predictor;
  const simulator::PredictionSettings ps{720.0, 5.0, true};
  // A's instruction alone does not separate them (a head-on at one level); B's descent does.
  const std::optional<simulator::Trajectory> a_slows =
      predictor.what_if(p.pair[0].traffic, {CommandKind::kSlowDown, -10.0}, 0.0, ps);
  const std::optional<simulator::Trajectory> b_descends =
      predictor.what_if(p.pair[1].traffic, {CommandKind::kDescend, -300.0}, 0.0, ps);
  ASSERT_TRUE(a_slows && b_descends);
  p.pair[0].prediction = &*a_slows;
  p.pair[1].prediction = &*b_descends;
  p.pair[0].instructed = p.pair[1].instructed = true;
  ResolutionAdvisor advisor(nullptr, unlimited());
  const Advice separated = advisor.advise(p);
  ASSERT_FALSE(separated.ranked.empty());
  EXPECT_TRUE(separated.ranked[0].verified);
  EXPECT_EQ(separated.ranked[0].command.kind, CommandKind::kNone);
  EXPECT_EQ(separated.basis, Basis::kSearch);
  p.pair[1].prediction = b_as_filed;  // B's instruction changes nothing: still in conflict
  EXPECT_FALSE(advisor.advise(p).verified_found());
}

TEST(ResolutionAdvisor, NothingIsVerifiedWhenTheLossIsNearerThanTheTimeToAct) {
  simulator::EncounterSpec spec;
  spec.t_centre_s = 120.0;
  const Traffic t(simulator::make_encounter(spec));
  const ConflictPicture p = t.picture();
  AdviceSettings in_time = unlimited(), too_late = unlimited();
  in_time.act_delay_s = 0.0;
  too_late.act_delay_s = p.t_los_s + 1.0;
  EXPECT_TRUE([&] {
    ResolutionAdvisor a(nullptr, in_time);
    return advised(a, p);
  }()
                  .verified_found());
  ResolutionAdvisor late(nullptr, too_late);
  const Advice none = advised(late, p);
  EXPECT_FALSE(none.verified_found());
  EXPECT_FALSE(none.ranked.empty());  // still shown, none verified
  EXPECT_EQ(late.why_unverified(p, none.basis, none.ranked), Unverified::kTooLate);
}

// A command an earlier resolution was verified together with comes first, before "no further
// instruction" (g3001_000052, dense with --noise: the partner's next conflict advised "no further
// instruction" and never gave the command; flown without it, the earlier resolution left a loss
// unresolved).
TEST(ResolutionAdvisor, APlannedCommandComesBeforeNoFurtherInstruction) {
  const Traffic t(head_on());
  ResolutionAdvisor advisor(nullptr, unlimited());
  ConflictPicture p = t.picture();
  // A flies an earlier conflict's climb: the pair is separated with no further command.
  simulator::TrajectoryPredictor predictor;
  const std::optional<simulator::Trajectory> climb =
      predictor.what_if(p.pair[0].traffic, {CommandKind::kClimb, 300.0}, 0.0, {720.0, 5.0, true});
  ASSERT_TRUE(climb);
  p.pair[0].prediction = &*climb;
  p.pair[0].instructed = true;
  const Advice none = advised(advisor, p);
  ASSERT_TRUE(none.verified_found());
  ASSERT_EQ(none.ranked.front().command.kind, CommandKind::kNone);
  // B's descent was verified with an earlier resolution: it is the advice, to be cleared.
  p.planned = PlannedCommand{PairMember::kB, {CommandKind::kDescend, -300.0}};
  const Advice planned = advised(advisor, p);
  ASSERT_TRUE(planned.verified_found());
  EXPECT_EQ(planned.basis, Basis::kCluster);
  EXPECT_EQ(planned.ranked.front().member, PairMember::kB);
  EXPECT_EQ(planned.ranked.front().command.kind, CommandKind::kDescend);
}

// Three aircraft converging on one point 120 degrees apart at one level. For the pair A~B, any
// single command leaves one of them in conflict with C: nothing verifies alone. With C as a
// cluster partner, a level change of a pair aircraft is searched together with one of C's, and
// the first pair that separates everyone is advised (A's, with C's).
TEST(ResolutionAdvisor, AClusterIsSolvedByTwoCommandsWhenNoSingleOneSeparates) {
  const simulator::Scenario s = test::three_converging();
  const Traffic t(s);
  ConflictPicture p = t.picture();
  ResolutionAdvisor advisor(nullptr, unlimited());
  // No single command: one for each aircraft of the pair (one climbs, one descends) does.
  const Advice pair = advised(advisor, p);
  ASSERT_TRUE(pair.verified_found());
  ASSERT_TRUE(pair.ranked.front().with.has_value());
  EXPECT_EQ(pair.ranked.front().with->track_id, "encounterB");
  EXPECT_TRUE(advisor
                  .verify_both(p, pair.ranked.front().member, pair.ranked.front().command,
                               pair.ranked.front().with->command)
                  .verified);
  for (const Resolution& r : pair.ranked) EXPECT_TRUE(!r.verified || r.with.has_value());

  ASSERT_EQ(t.traffic.at(2).id, "encounterC");
  p.cluster = true;
  p.partners.push_back(
      PairAircraft{"encounterC", "encounterC", t.traffic[2], 0.0, &t.predictions[2]});
  const Advice joint = advised(advisor, p);
  ASSERT_TRUE(joint.verified_found());
  EXPECT_EQ(joint.basis, Basis::kCluster);
  const Resolution& first = joint.ranked.front();
  ASSERT_TRUE(first.with.has_value());
  EXPECT_EQ(first.with->track_id, "encounterC");
  const auto vertical = [](simulator::CommandKind k) {
    return k == CommandKind::kClimb || k == CommandKind::kDescend;
  };
  EXPECT_TRUE(vertical(first.command.kind));
  EXPECT_TRUE(vertical(first.with->command.kind));
  EXPECT_NE(first.text.find(", with encounterC "), std::string::npos) << first.text;
  // The same two commands checked again verify; the partner following the pair aircraft to its
  // level does not.
  EXPECT_TRUE(
      advisor.verify_jointly(p, first.member, first.command, p.partners[0], first.with->command)
          .verified);
  EXPECT_FALSE(advisor.verify_jointly(p, first.member, first.command, p.partners[0], first.command)
                   .verified);
}

}  // namespace
}  // namespace atc::service

namespace atc::service {
namespace {

// A resolution verified on an assumed intent says so in its text, within the text's bound: the
// short note where the full one would pass it, none where neither fits.
TEST(PublishedText, TheIntentAssumedNoteFitsTheTextsBound) {
  Resolution r;
  r.text = "SWR123 descend to FL370";
  EXPECT_EQ(published_text(r), "SWR123 descend to FL370");
  r.intent_assumed = true;
  EXPECT_EQ(published_text(r), "SWR123 descend to FL370 (intent assumed)");
  r.text = "AEE61PGX offset 6 miles left of route, with EZY74DGX offset 6 miles left of route";
  EXPECT_EQ(published_text(r), r.text + " (assumed)") << r.text.size() << " characters";
  EXPECT_LE(published_text(r).size(), icd::kResolutionTextChars);
  r.text = std::string(icd::kResolutionTextChars - 5, 'x');
  EXPECT_EQ(published_text(r), r.text);
}

}  // namespace
}  // namespace atc::service
