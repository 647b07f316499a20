// Hysteresis on an advisory's order; what counts as a change of its content.
#include "atc/service/advisory_stability.hpp"

#include <gtest/gtest.h>

namespace atc::service {
namespace {

using policy::PairMember;
using simulator::CommandKind;

Resolution resolution(PairMember m, CommandKind kind, double change, float q, bool verified) {
  Resolution r;
  r.member = m;
  r.command = {kind, change};
  r.q_value = q;
  r.verified = verified;
  return r;
}

const Resolution kClimbA = resolution(PairMember::kA, CommandKind::kClimb, 300.0, 1.30F, true);
const Resolution kDescendB = resolution(PairMember::kB, CommandKind::kDescend, -300.0, 1.29F, true);
const Resolution kOffsetA =
    resolution(PairMember::kA, CommandKind::kOffsetRight, 11112.0, 1.10F, true);

TEST(AdvisoryStability, ANegligibleQDifferenceKeepsThePublishedOrder) {
  const std::vector<Resolution> published{kClimbA, kDescendB, kOffsetA};
  Resolution climb = kClimbA, descend = kDescendB;
  climb.q_value = 1.28F;  // now just below the descent
  const std::vector<Resolution> fresh{descend, climb, kOffsetA};
  const std::vector<Resolution> kept = keep_published_order(published, fresh, 0.05);
  EXPECT_TRUE(same_content(kept, published));
  EXPECT_FLOAT_EQ(kept[0].q_value, 1.28F);  // the new values, the old order
}

TEST(AdvisoryStability, AClearQDifferenceReorders) {
  const std::vector<Resolution> published{kClimbA, kDescendB, kOffsetA};
  Resolution climb = kClimbA;
  climb.q_value = 1.00F;
  const std::vector<Resolution> fresh{kDescendB, kOffsetA, climb};
  EXPECT_TRUE(same_content(keep_published_order(published, fresh, 0.05), fresh));
  EXPECT_TRUE(same_content(keep_published_order(published, fresh, 0.0), fresh));
}

TEST(AdvisoryStability, AVerifiedResolutionIsNeverPutBehindAnUnverifiedOne) {
  Resolution climb = kClimbA;
  climb.verified = false;
  const std::vector<Resolution> published{kClimbA, kDescendB};
  const std::vector<Resolution> fresh{kDescendB, climb};  // the climb no longer verifies
  EXPECT_TRUE(same_content(keep_published_order(published, fresh, 1.0), fresh));
}

TEST(AdvisoryStability, ANewResolutionKeepsItsPlace) {
  const std::vector<Resolution> published{kClimbA, kDescendB};
  const std::vector<Resolution> fresh{kOffsetA, kDescendB, kClimbA};
  const std::vector<Resolution> kept = keep_published_order(published, fresh, 1.0);
  // The offset was not published: it stays first; climb and descent return to their order.
  ASSERT_EQ(kept.size(), 3U);
  EXPECT_EQ(kept[0].command.kind, CommandKind::kOffsetRight);
  EXPECT_EQ(kept[1].command.kind, CommandKind::kClimb);
  EXPECT_EQ(kept[2].command.kind, CommandKind::kDescend);
}

TEST(AdvisoryStability, ContentIsWhatTheControllerReads) {
  Resolution climb = kClimbA;
  climb.q_value = 0.5F;
  climb.min_h_m = 12345.0;
  EXPECT_TRUE(same_content({kClimbA}, {climb}));
  climb.verified = false;
  EXPECT_FALSE(same_content({kClimbA}, {climb}));
  Resolution higher = kClimbA;
  higher.command.change = 600.0;
  EXPECT_FALSE(same_content({kClimbA}, {higher}));
  EXPECT_FALSE(same_content({kClimbA}, {kClimbA, kDescendB}));
  Resolution direct = resolution(PairMember::kA, CommandKind::kDirectTo, 0.0, 1.0F, true);
  direct.waypoint = "PIKAS";
  Resolution other = direct;
  other.waypoint = "DOVOP";
  EXPECT_FALSE(same_content({direct}, {other}));
}

}  // namespace
}  // namespace atc::service
