// The scripted controller's rules: what is new, when it falls due, what drops or ends it.
#include "atc/service/clearance_scheduler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace atc::service {
namespace {

using simulator::CommandKind;

constexpr std::int64_t kS = 1'000'000'000;
constexpr std::int64_t kT0 = 1'527'840'000 * kS;  // 2018-06-01T08:00:00Z
constexpr const char* kConflict = "CCA1234~CES5678";

icd::Resolution resolution(const std::string& track_id, const std::string& callsign,
                           CommandKind kind, double change, double target,
                           const std::string& waypoint, std::uint16_t waypoint_index, bool verified,
                           const std::string& text) {
  icd::Resolution r;
  r.track_id = track_id;
  r.callsign = callsign;
  r.kind = kind;
  r.change = change;
  r.target = target;
  r.waypoint = waypoint;
  r.waypoint_index = waypoint_index;
  r.verified = verified;
  r.text = text;
  return r;
}

icd::Resolution climb(const std::string& callsign = "CCA1234", double change = 600.0) {
  return resolution(
      callsign, callsign, CommandKind::kClimb, change, 9200.0 + change, "", 0, true,
      callsign + " climb to " + std::to_string(static_cast<int>(9200.0 + change)) + " m");
}

icd::Resolution resume(const std::string& callsign = "CCA1234") {
  return resolution(callsign, callsign, CommandKind::kResume, 0.0, 0.0, "", 0, true,
                    callsign + " resume own navigation");
}

icd::Advisory advisory(std::int64_t time_ns, const std::optional<icd::Resolution>& first,
                       const std::string& id = kConflict,
                       icd::ConflictState state = icd::ConflictState::kPredicted) {
  icd::Advisory a;
  a.conflict_id = id;
  a.state = state;
  a.time_ns = time_ns;
  if (first) a.ranked.push_back(*first);
  return a;
}

TEST(ClearanceScheduler, ClearsAVerifiedFirstResolutionOnlyOnceTheDelayHasPassed) {
  ClearanceScheduler s(10.0, "atc-controller");
  const icd::Resolution direct = resolution("4CA7A8", "CCA1234", CommandKind::kDirectTo, 0.0, 0.0,
                                            "PIKAS", 3, true, "CCA1234 proceed direct PIKAS");
  s.on_advisory(advisory(kT0 + kS, direct));
  EXPECT_EQ(s.pending(), 1U);
  EXPECT_TRUE(s.advance(kT0 + 11 * kS - 1).empty());
  const std::vector<ClearanceOrder> due = s.advance(kT0 + 11 * kS);
  ASSERT_EQ(due.size(), 1U);
  const ClearanceOrder& c = due[0];
  EXPECT_EQ(c.callsign, "CCA1234");
  EXPECT_EQ(c.track_id, "4CA7A8");
  EXPECT_EQ(c.kind, CommandKind::kDirectTo);
  EXPECT_EQ(c.waypoint, "PIKAS");
  EXPECT_EQ(c.waypoint_index, 3);
  EXPECT_EQ(c.issued_time_ns, kT0 + 11 * kS);
  EXPECT_EQ(c.conflict_id, kConflict);
  EXPECT_EQ(c.issued_by, "atc-controller");
  EXPECT_EQ(c.text, "CCA1234 proceed direct PIKAS");
  EXPECT_EQ(s.pending(), 0U);
  ASSERT_NE(s.in_force("CCA1234"), nullptr);
  EXPECT_EQ(s.in_force("CCA1234")->kind, CommandKind::kDirectTo);
  EXPECT_TRUE(s.advance(kT0 + 100 * kS).empty()) << "cleared once";
}

TEST(ClearanceScheduler, IssuedTimeIsTheDueTimeEvenWhenTheClockJumpsPastIt) {
  ClearanceScheduler s(5.0, "x");
  s.on_advisory(advisory(kT0, climb()));
  const std::vector<ClearanceOrder> due = s.advance(kT0 + 60 * kS);
  ASSERT_EQ(due.size(), 1U);
  EXPECT_EQ(due[0].issued_time_ns, kT0 + 5 * kS);
  EXPECT_DOUBLE_EQ(due[0].change, 600.0);
  EXPECT_DOUBLE_EQ(due[0].target, 9800.0);
}

TEST(ClearanceScheduler, ZeroDelayClearsAtTheAdvisorysOwnTime) {
  ClearanceScheduler s(0.0, "x");
  s.on_advisory(advisory(kT0, climb()));
  EXPECT_TRUE(s.advance(kT0 - 1).empty());
  EXPECT_EQ(s.advance(kT0).size(), 1U);
}

TEST(ClearanceScheduler, AnUnverifiedOrMissingFirstResolutionIsNeverCleared) {
  ClearanceScheduler s(0.0, "x");
  icd::Resolution unverified = climb();
  unverified.verified = false;
  s.on_advisory(advisory(kT0, unverified, "A~B"));
  s.on_advisory(advisory(kT0, std::nullopt, "C~D"));
  EXPECT_EQ(s.pending(), 0U);
  EXPECT_TRUE(s.advance(kT0 + 1000 * kS).empty());
}

// "No further instruction" (a verified kNone: earlier conflicts' instructions separate the pair)
// has nothing to clear, and drops what was pending for its conflict.
TEST(ClearanceScheduler, NoFurtherInstructionIsNotClearedAndDropsThePendingOne) {
  ClearanceScheduler s(5.0, "x");
  s.on_advisory(advisory(kT0, climb(), "A~B"));
  ASSERT_EQ(s.pending(), 1U);
  const icd::Resolution none = resolution("4CA7A8", "CCA1234", CommandKind::kNone, 0.0, 0.0, "", 0,
                                          true, "CCA1234 and CES5678: no further instruction");
  s.on_advisory(advisory(kT0 + kS, none, "A~B"));
  EXPECT_EQ(s.pending(), 0U);
  EXPECT_TRUE(s.advance(kT0 + 1000 * kS).empty());
}

TEST(ClearanceScheduler, ARepublicationOfThePendingInstructionKeepsItsDueTimeAndTakesItsWords) {
  ClearanceScheduler s(10.0, "x");
  s.on_advisory(advisory(kT0, climb()));
  icd::Resolution again = climb();
  again.change = 600.0004;  // the same instruction within 1e-3 m
  again.text = "CCA1234 climb to 9800 m, expedite";
  s.on_advisory(advisory(kT0 + 5 * kS, again));
  const std::vector<ClearanceOrder> due = s.advance(kT0 + 10 * kS);
  ASSERT_EQ(due.size(), 1U) << "due 10 s after the first publication, not the second";
  EXPECT_EQ(due[0].text, "CCA1234 climb to 9800 m, expedite");
}

TEST(ClearanceScheduler, TheInstructionAlreadyClearedIsNotClearedAgain) {
  ClearanceScheduler s(10.0, "x");
  s.on_advisory(advisory(kT0, climb()));
  ASSERT_EQ(s.advance(kT0 + 10 * kS).size(), 1U);
  // RESOLVING: the advisory stays with the cleared command first.
  s.on_advisory(advisory(kT0 + 20 * kS, climb(), kConflict, icd::ConflictState::kResolving));
  EXPECT_EQ(s.pending(), 0U);
  EXPECT_TRUE(s.advance(kT0 + 100 * kS).empty());
}

TEST(ClearanceScheduler, ResumeAfterTheClearedCommandIsCleared) {
  ClearanceScheduler s(10.0, "x");
  s.on_advisory(advisory(kT0, climb()));
  ASSERT_EQ(s.advance(kT0 + 10 * kS).size(), 1U);
  s.on_advisory(advisory(kT0 + 200 * kS, resume(), kConflict, icd::ConflictState::kResolving));
  EXPECT_TRUE(s.advance(kT0 + 210 * kS - 1).empty());
  const std::vector<ClearanceOrder> due = s.advance(kT0 + 210 * kS);
  ASSERT_EQ(due.size(), 1U);
  EXPECT_EQ(due[0].kind, CommandKind::kResume);
  EXPECT_EQ(s.in_force("CCA1234")->kind, CommandKind::kResume);
}

// Each makes an instruction new, and so does the same step again from where the first led (a
// same-track pair's "reduce speed by 30 knots", advised again once the first is flown and the
// pair closes in after its window).
TEST(ClearanceScheduler, EachOfCallSignKindChangeWaypointAndTargetMakesAnInstructionNew) {
  icd::Resolution other_cs = climb("CES5678");
  icd::Resolution next_step = climb();
  next_step.target += next_step.change;
  icd::Resolution other_kind = climb();
  other_kind.kind = CommandKind::kDescend;
  icd::Resolution other_change = climb("CCA1234", 300.0);
  const icd::Resolution direct_a =
      resolution("CCA1234", "CCA1234", CommandKind::kDirectTo, 0, 0, "P1", 1, true, "");
  icd::Resolution direct_b = direct_a;
  direct_b.waypoint = "P2";
  const std::vector<std::pair<icd::Resolution, icd::Resolution>> pairs{{climb(), other_cs},
                                                                       {climb(), other_kind},
                                                                       {climb(), other_change},
                                                                       {direct_a, direct_b},
                                                                       {climb(), next_step}};
  for (const auto& [first, second] : pairs) {
    ClearanceScheduler s(10.0, "x");
    s.on_advisory(advisory(kT0, first));
    ASSERT_EQ(s.advance(kT0 + 10 * kS).size(), 1U);
    s.on_advisory(advisory(kT0 + 20 * kS, second));
    const std::vector<ClearanceOrder> due = s.advance(kT0 + 30 * kS);
    ASSERT_EQ(due.size(), 1U) << second.text;
    EXPECT_EQ(due[0].callsign, second.callsign);
    EXPECT_EQ(due[0].kind, second.kind);
    EXPECT_EQ(due[0].waypoint, second.waypoint);
  }
}

// A target that drifts by less than half the step between publications (a CAS target that
// follows the aircraft's altitude) is the same instruction: cleared once.
TEST(ClearanceScheduler, ATargetDriftingLessThanHalfAStepIsTheSameInstruction) {
  ClearanceScheduler s(10.0, "x");
  s.on_advisory(advisory(kT0, climb()));
  ASSERT_EQ(s.advance(kT0 + 10 * kS).size(), 1U);
  icd::Resolution drifted = climb();
  drifted.target += 0.4 * drifted.change;
  s.on_advisory(advisory(kT0 + 20 * kS, drifted));
  EXPECT_EQ(s.pending(), 0U);
  EXPECT_TRUE(s.advance(kT0 + 100 * kS).empty());
}

TEST(ClearanceScheduler, APendingOneIsDroppedWhenItsConflictEnds) {
  ClearanceScheduler s(10.0, "x");
  s.on_advisory(advisory(kT0, climb(), "A~B"));
  s.on_advisory(advisory(kT0, climb("CES5678"), "C~D"));
  s.on_advisory_ended("A~B");
  s.on_advisory(advisory(kT0 + kS, climb("CES5678"), "C~D", icd::ConflictState::kEnded));
  EXPECT_EQ(s.pending(), 0U);
  EXPECT_TRUE(s.advance(kT0 + 100 * kS).empty());
}

TEST(ClearanceScheduler, AnEndedConflictsHistoryIsForgotten) {
  ClearanceScheduler s(10.0, "x");
  s.on_advisory(advisory(kT0, climb()));
  ASSERT_EQ(s.advance(kT0 + 10 * kS).size(), 1U);
  s.on_advisory_ended(kConflict);
  EXPECT_NE(s.in_force("CCA1234"), nullptr) << "the clearance given stays in force";
  s.on_advisory(advisory(kT0 + 100 * kS, resume(), "A~C"));
  ASSERT_EQ(s.advance(kT0 + 110 * kS).size(), 1U);
  // The pair conflicts again later, back at its level: the same advice is new for the new
  // conflict.
  s.on_advisory(advisory(kT0 + 500 * kS, climb()));
  EXPECT_EQ(s.advance(kT0 + 510 * kS).size(), 1U);
}

TEST(ClearanceScheduler, APendingOneIsDroppedWhenTheAdviceTurnsUnverifiedAndStartsAfresh) {
  ClearanceScheduler s(10.0, "x");
  s.on_advisory(advisory(kT0, climb()));
  icd::Resolution unverified = climb();
  unverified.verified = false;
  s.on_advisory(advisory(kT0 + 2 * kS, unverified));
  EXPECT_TRUE(s.advance(kT0 + 10 * kS).empty());
  s.on_advisory(advisory(kT0 + 12 * kS, std::nullopt));
  EXPECT_EQ(s.pending(), 0U);
  // Verified again: scheduled from this advisory's time, as it was never cleared.
  s.on_advisory(advisory(kT0 + 14 * kS, climb()));
  EXPECT_TRUE(s.advance(kT0 + 24 * kS - 1).empty());
  EXPECT_EQ(s.advance(kT0 + 24 * kS).size(), 1U);
}

TEST(ClearanceScheduler, APendingOneIsReplacedByADifferentFirstResolution) {
  ClearanceScheduler s(10.0, "x");
  s.on_advisory(advisory(kT0, climb()));
  icd::Resolution descend = climb();
  descend.kind = CommandKind::kDescend;
  descend.change = -600.0;
  s.on_advisory(advisory(kT0 + 4 * kS, descend));
  EXPECT_EQ(s.pending(), 1U);
  EXPECT_TRUE(s.advance(kT0 + 14 * kS - 1).empty()) << "due from the newer advisory's time";
  const std::vector<ClearanceOrder> due = s.advance(kT0 + 14 * kS);
  ASSERT_EQ(due.size(), 1U);
  EXPECT_EQ(due[0].kind, CommandKind::kDescend);
}

TEST(ClearanceScheduler, AdviceBackToTheClearedInstructionDropsThePendingOne) {
  ClearanceScheduler s(10.0, "x");
  s.on_advisory(advisory(kT0, climb()));
  ASSERT_EQ(s.advance(kT0 + 10 * kS).size(), 1U);
  s.on_advisory(advisory(kT0 + 20 * kS, resume()));
  EXPECT_EQ(s.pending(), 1U);
  s.on_advisory(advisory(kT0 + 22 * kS, climb()));
  EXPECT_EQ(s.pending(), 0U);
  EXPECT_TRUE(s.advance(kT0 + 100 * kS).empty());
}

TEST(ClearanceScheduler, ANewClearanceReplacesTheOneInForceForItsCallSign) {
  ClearanceScheduler s(10.0, "x");
  s.on_advisory(advisory(kT0, climb(), "A~B"));
  ASSERT_EQ(s.advance(kT0 + 10 * kS).size(), 1U);
  s.on_advisory(advisory(kT0 + 20 * kS, resume(), "A~C"));
  ASSERT_EQ(s.advance(kT0 + 30 * kS).size(), 1U);
  ASSERT_NE(s.in_force("CCA1234"), nullptr);
  EXPECT_EQ(s.in_force("CCA1234")->kind, CommandKind::kResume);
  EXPECT_EQ(s.in_force("CCA1234")->conflict_id, "A~C");
  // The first conflict's advice is what it cleared: no ping-pong back to it.
  s.on_advisory(advisory(kT0 + 40 * kS, climb(), "A~B"));
  EXPECT_TRUE(s.advance(kT0 + 100 * kS).empty());
}

// Two conflicts advising one instruction: given once (a level change given again would be
// flown again, from the level the first reached).
TEST(ClearanceScheduler, AnInstructionInForceIsNotGivenAgainForAnotherConflict) {
  ClearanceScheduler s(10.0, "x");
  s.on_advisory(advisory(kT0, climb(), "A~B"));
  s.on_advisory(advisory(kT0 + 3 * kS, climb(), "A~C"));
  ASSERT_EQ(s.advance(kT0 + 10 * kS).size(), 1U);
  EXPECT_TRUE(s.advance(kT0 + 13 * kS).empty());
  EXPECT_EQ(s.pending(), 0U);
  EXPECT_EQ(s.in_force("CCA1234")->conflict_id, "A~B");
  // Cleared for A~C too: its republication is not new.
  s.on_advisory(advisory(kT0 + 20 * kS, climb(), "A~C"));
  EXPECT_EQ(s.pending(), 0U);
  // The same step again, from the level the first reached, is another instruction.
  icd::Resolution further = climb();
  further.target += further.change;
  s.on_advisory(advisory(kT0 + 30 * kS, further, "A~C"));
  ASSERT_EQ(s.advance(kT0 + 40 * kS).size(), 1U);
}

TEST(ClearanceScheduler, OfSeveralDueForOneCallSignAtOnceOnlyTheLastIsIssued) {
  ClearanceScheduler s(10.0, "x");
  s.on_advisory(advisory(kT0 + 2 * kS, resume(), "A~C"));
  s.on_advisory(advisory(kT0, climb(), "A~B"));
  s.on_advisory(advisory(kT0 + kS, climb("CES5678"), "D~E"));
  const std::vector<ClearanceOrder> due = s.advance(kT0 + 20 * kS);
  ASSERT_EQ(due.size(), 2U);
  EXPECT_EQ(due[0].callsign, "CES5678") << "in due order";
  EXPECT_EQ(due[1].callsign, "CCA1234");
  EXPECT_EQ(due[1].kind, CommandKind::kResume) << "the later of the two for CCA1234";
  EXPECT_EQ(s.in_force("CCA1234")->kind, CommandKind::kResume);
}

TEST(ClearanceScheduler, TheEndOfAFlightPlanEndsItsClearanceAndNoOther) {
  ClearanceScheduler s(0.0, "x");
  s.on_advisory(advisory(kT0, climb("CCA1234"), "A~B"));
  s.on_advisory(advisory(kT0, climb("CES5678"), "C~D"));
  ASSERT_EQ(s.advance(kT0).size(), 2U);
  const std::optional<ClearanceOrder> ended = s.on_flight_plan_ended("CCA1234", kT0 + 60 * kS);
  ASSERT_TRUE(ended.has_value());
  EXPECT_EQ(ended->callsign, "CCA1234");
  EXPECT_EQ(ended->kind, CommandKind::kClimb);
  EXPECT_EQ(s.in_force("CCA1234"), nullptr);
  EXPECT_NE(s.in_force("CES5678"), nullptr);
  EXPECT_FALSE(s.on_flight_plan_ended("CCA1234", kT0 + 61 * kS).has_value()) << "ended once";
  EXPECT_FALSE(s.on_flight_plan_ended("CSN123", kT0).has_value()) << "nothing in force";
}

TEST(ClearanceScheduler, TheEndOfAFlightPlanDropsItsPendingClearances) {
  ClearanceScheduler s(10.0, "x");
  s.on_advisory(advisory(kT0, climb("CCA1234"), "A~B"));
  s.on_advisory(advisory(kT0, climb("CES5678"), "C~D"));
  EXPECT_FALSE(s.on_flight_plan_ended("CCA1234", kT0 + 5 * kS).has_value());
  const std::vector<ClearanceOrder> due = s.advance(kT0 + 10 * kS);
  ASSERT_EQ(due.size(), 1U);
  EXPECT_EQ(due[0].callsign, "CES5678");
}

TEST(ClearanceScheduler, AdviceOlderThanTheFlightPlansEndIsIgnoredForThatCallSign) {
  ClearanceScheduler s(0.0, "x");
  EXPECT_FALSE(s.on_flight_plan_ended("CCA1234", kT0 + 600 * kS).has_value());
  // Computed before the old aircraft left, arriving after: not for the next one of that name.
  s.on_advisory(advisory(kT0 + 599 * kS, climb("CCA1234"), "A~B"));
  s.on_advisory(advisory(kT0 + 599 * kS, climb("CES5678"), "C~D"));
  std::vector<ClearanceOrder> due = s.advance(kT0 + 600 * kS);
  ASSERT_EQ(due.size(), 1U);
  EXPECT_EQ(due[0].callsign, "CES5678");
  // The call sign's next aircraft (a new scenario from the plan's end on) is cleared.
  s.on_advisory(advisory(kT0 + 600 * kS, climb("CCA1234"), "A~B"));
  due = s.advance(kT0 + 601 * kS);
  ASSERT_EQ(due.size(), 1U);
  EXPECT_EQ(due[0].callsign, "CCA1234");
}

TEST(ClearanceScheduler, AnAircraftWithNoKnownFlightPlanIsStillCleared) {
  ClearanceScheduler s(1.0, "x");  // no flight plan was ever reported
  s.on_advisory(advisory(kT0, climb("CSN123")));
  EXPECT_EQ(s.advance(kT0 + kS).size(), 1U);
  EXPECT_NE(s.in_force("CSN123"), nullptr);
}

TEST(ClearanceScheduler, TheDataClockNeverRunsBack) {
  ClearanceScheduler s(10.0, "x");
  EXPECT_TRUE(s.advance(kT0 + 20 * kS).empty());
  EXPECT_TRUE(s.advance(kT0 + 5 * kS).empty());
  EXPECT_EQ(s.now_ns(), kT0 + 20 * kS);
  s.on_advisory(advisory(kT0 + kS, climb()));  // due kT0 + 11 s, already behind the clock
  EXPECT_EQ(s.advance(kT0 + 5 * kS).size(), 1U);
}

TEST(ClearanceScheduler, RefusesANegativeOrNonFiniteDelay) {
  EXPECT_THROW(ClearanceScheduler(-0.5, "x"), std::invalid_argument);
  EXPECT_THROW(ClearanceScheduler(std::nan(""), "x"), std::invalid_argument);
  EXPECT_THROW(ClearanceScheduler(std::numeric_limits<double>::infinity(), "x"),
               std::invalid_argument);
  EXPECT_NO_THROW(ClearanceScheduler(0.0, "x"));
}

TEST(ClearanceScheduler, LinesGiveTheDataTimeInUtcAndTheWordsSaid) {
  EXPECT_EQ(utc_time_of_day(kT0 + kS * 3600 * 3 + kS * 60 * 25 + 6 * kS + 999'999'999), "11:25:06");
  EXPECT_EQ(utc_time_of_day(-1), "23:59:59");
  ClearanceOrder c{
      "CCA1234", "CCA1234",        CommandKind::kClimb,      600.0, 9800.0, "", 0, kT0 + 6 * kS,
      kConflict, "atc-controller", "CCA1234 climb to 9800 m"};
  EXPECT_EQ(cleared_line(c), "08:00:06 clear CCA1234 climb to 9800 m (conflict CCA1234~CES5678)");
  EXPECT_EQ(ended_line(c, kT0 + 600 * kS),
            "08:10:00 end CCA1234 climb to 9800 m (flight plan ended)");
  c.text.clear();  // no words from the advisory: the metric phraseology
  c.kind = CommandKind::kDescend;
  c.change = -600.0;
  c.target = 8600.0;
  EXPECT_EQ(cleared_line(c), "08:00:06 clear CCA1234 descend to 8600 m (conflict CCA1234~CES5678)");
}

}  // namespace
}  // namespace atc::service
