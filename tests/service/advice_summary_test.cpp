// atc-loop's account of the advice each conflict got: first verified resolution and its lead,
// withdrawals of a verified resolution.
#include "advice_summary.hpp"

#include <gtest/gtest.h>

namespace atc::service::loop {
namespace {

using simulator::CommandKind;

FirstResolution climb(bool verified) { return {"CCA1", {CommandKind::kClimb, 300.0}, verified}; }
FirstResolution offset(bool verified) {
  return {"CES2", {CommandKind::kOffsetRight, 11112.0}, verified};
}

AdvisoryHeard advisory(double t_s, std::optional<FirstResolution> first, bool ended = false,
                       bool resume = false) {
  return {"CCA1~CES2", t_s, 300.0, resume, ended, std::move(first), t_s};
}

TEST(AdviceSummary, FirstVerifiedResolutionAndItsLeadBeforeThePredictedLoss) {
  const std::vector<ConflictAdvice> s = summarize_advice(
      {advisory(10.0, climb(false)), advisory(12.0, climb(true)), advisory(15.0, climb(true))},
      {{"CCA1~CES2", 17.0}});
  ASSERT_EQ(s.size(), 1U);
  EXPECT_DOUBLE_EQ(s[0].first_advisory_t_s, 10.0);
  ASSERT_TRUE(s[0].first_verified_t_s.has_value());
  EXPECT_DOUBLE_EQ(*s[0].first_verified_t_s, 12.0);
  EXPECT_DOUBLE_EQ(*s[0].verified_lead_s, 288.0);
  EXPECT_EQ(s[0].clearances, 1U);
  EXPECT_EQ(s[0].withdrawn_verified, 0U);
}

TEST(AdviceSummary, NeverVerifiedHasNoLead) {
  const std::vector<ConflictAdvice> s =
      summarize_advice({advisory(10.0, climb(false)), advisory(20.0, std::nullopt)}, {});
  ASSERT_EQ(s.size(), 1U);
  EXPECT_FALSE(s[0].first_verified_t_s.has_value());
  EXPECT_FALSE(s[0].verified_lead_s.has_value());
}

TEST(AdviceSummary, AVerifiedResolutionReplacedBeforeAnyClearanceIsWithdrawn) {
  // Replaced by another verified one, then by an unverified one, then by none: three times.
  const std::vector<ConflictAdvice> s = summarize_advice(
      {advisory(10.0, climb(true)), advisory(13.0, offset(true)), advisory(14.0, offset(false)),
       advisory(15.0, climb(true)), advisory(16.0, std::nullopt)},
      {});
  ASSERT_EQ(s.size(), 1U);
  EXPECT_EQ(s[0].withdrawn_verified, 3U);
}

TEST(AdviceSummary, TheSameInstructionRepublishedIsNotAWithdrawal) {
  FirstResolution again = climb(true);
  again.command.change += 1e-4;  // within the 1e-3 of one instruction
  const std::vector<ConflictAdvice> s =
      summarize_advice({advisory(10.0, climb(true)), advisory(13.0, again)}, {});
  EXPECT_EQ(s[0].withdrawn_verified, 0U);
}

// "No further instruction" names the pair member not instructed by an earlier conflict: which one
// that is may change (the other's instruction cleared meanwhile), and there is nothing to clear in
// either (g3001_000080 of the dense loop set). Replaced by a command, it is withdrawn.
TEST(AdviceSummary, NoFurtherInstructionRepublishedForTheOtherMemberIsNotAWithdrawal) {
  const FirstResolution none_a{"CCA1", {CommandKind::kNone, 0.0}, true};
  const FirstResolution none_b{"CES2", {CommandKind::kNone, 0.0}, true};
  const std::vector<ConflictAdvice> s = summarize_advice(
      {advisory(10.0, none_a), advisory(13.0, none_b), advisory(15.0, climb(true))}, {});
  ASSERT_EQ(s.size(), 1U);
  EXPECT_EQ(s[0].withdrawn_verified, 1U) << "only the climb replacing it";
}

// A "no further instruction" relying on another conflict's instruction: when that conflict ends
// uncleared, the instruction becomes this conflict's own (the engine's advise_relied_on). The
// instruction to give is the same: nothing is withdrawn. Replaced by one no advisory gave, it is.
TEST(AdviceSummary, NoFurtherInstructionReplacedByTheInstructionItReliedOnIsNotAWithdrawal) {
  const FirstResolution none{"CES2", {CommandKind::kNone, 0.0}, true};
  const auto of = [](const char* id, double t_s, std::optional<FirstResolution> first,
                     bool ended = false) {
    return AdvisoryHeard{id, t_s, 300.0, false, ended, std::move(first), t_s};
  };
  const std::vector<ConflictAdvice> taken = summarize_advice(
      {of("CCA1~CHH3", 10.0, climb(true)), of("CCA1~CES2", 10.0, none),
       of("CCA1~CHH3", 14.0, climb(true), true), of("CCA1~CES2", 14.0, climb(true))},
      {});
  ASSERT_EQ(taken.size(), 2U);
  EXPECT_EQ(taken[0].withdrawn_verified + taken[1].withdrawn_verified, 0U);
  const std::vector<ConflictAdvice> other = summarize_advice(
      {of("CCA1~CHH3", 10.0, climb(true)), of("CCA1~CES2", 10.0, none),
       of("CCA1~CHH3", 14.0, climb(true), true), of("CCA1~CES2", 14.0, offset(true))},
      {});
  ASSERT_EQ(other.size(), 2U);
  EXPECT_EQ(other[1].conflict_id, "CCA1~CES2");
  EXPECT_EQ(other[1].withdrawn_verified, 1U);
}

TEST(AdviceSummary, ChangesAfterAClearanceOrTheEndAreNoWithdrawal) {
  // Cleared at 15 (heard after the advisory that followed it), then the way back (a resume).
  const std::vector<ConflictAdvice> cleared = summarize_advice(
      {advisory(10.0, climb(true)), advisory(15.0, offset(false)),
       advisory(400.0, FirstResolution{"CCA1", {CommandKind::kResume, 0.0}, true}, false, true)},
      {{"CCA1~CES2", 15.0}});
  EXPECT_EQ(cleared[0].withdrawn_verified, 0U);
  const std::vector<ConflictAdvice> ended =
      summarize_advice({advisory(10.0, climb(true)), advisory(12.0, climb(true), true)}, {});
  EXPECT_EQ(ended[0].withdrawn_verified, 0U);
  // The programs' data times differ by up to kProgramsSkewS: a replacement computed at 14.5 on
  // the service's clock for a clearance issued at 15.0 on the controller's, or an instant before
  // the conflict's end, is part of that change; 1.5 s before is not.
  EXPECT_EQ(summarize_advice({advisory(10.0, climb(true)), advisory(14.5, offset(true))},
                             {{"CCA1~CES2", 15.0}})[0]
                .withdrawn_verified,
            0U);
  EXPECT_EQ(summarize_advice({advisory(10.0, climb(true)), advisory(20.0, offset(true)),
                              advisory(20.0, offset(true), true)},
                             {})[0]
                .withdrawn_verified,
            0U);
  EXPECT_EQ(summarize_advice({advisory(10.0, climb(true)), advisory(13.5, offset(true))},
                             {{"CCA1~CES2", 15.0}})[0]
                .withdrawn_verified,
            1U);
}

TEST(AdviceSummary, AnEndCountsFromWhenItWasHeard) {
  // g1001_000105: no further instruction verified at 0 s, not verified at 2.0 s (the earlier
  // conflict it relied on ended), verified again at 2.14 s; the conflict ended at 7.2 s (the
  // clearance of the earlier one), its end carrying its last advice's time, 2.14 s.
  AdvisoryHeard end = advisory(2.14, climb(true), true);
  end.heard_t_s = 7.2;
  EXPECT_EQ(summarize_advice({advisory(0.0, climb(true)), advisory(2.0, climb(false)),
                              advisory(2.14, climb(true)), end},
                             {})[0]
                .withdrawn_verified,
            1U);
}

TEST(AdviceSummary, AConflictHeardOnlyEndingOrResumingWasNotAdvisedHere) {
  // The last scenario's conflict, its end heard after the next scenario began.
  EXPECT_TRUE(summarize_advice({advisory(1.0, climb(true), true)}, {}).empty());
  EXPECT_TRUE(
      summarize_advice(
          {advisory(1.0, FirstResolution{"CCA1", {CommandKind::kResume, 0.0}, true}, false, true),
           advisory(2.0, std::nullopt, true)},
          {})
          .empty());
}

TEST(AdviceSummary, ConflictsInOrderOfFirstAdvisory) {
  AdvisoryHeard other = advisory(5.0, offset(true));
  other.conflict_id = "AAA1~BBB2";
  const std::vector<ConflictAdvice> s =
      summarize_advice({advisory(1.0, climb(false)), other, advisory(6.0, climb(true))}, {});
  ASSERT_EQ(s.size(), 2U);
  EXPECT_EQ(s[0].conflict_id, "CCA1~CES2");
  EXPECT_EQ(s[1].conflict_id, "AAA1~BBB2");
  EXPECT_DOUBLE_EQ(*s[1].verified_lead_s, 295.0);
}

}  // namespace
}  // namespace atc::service::loop
