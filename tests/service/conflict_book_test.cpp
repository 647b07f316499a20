// The life of a conflict: predicted, resolving under a clearance, resume due, ended.
#include "atc/service/conflict_book.hpp"

#include <gtest/gtest.h>

namespace atc::service {
namespace {

using simulator::CommandKind;

DetectedConflict conflict(double detected_t_s = 0.0, double cpa_t_s = 300.0) {
  DetectedConflict c;
  c.id = "CCA1~CES2";
  c.a = "CCA1";
  c.b = "CES2";
  c.loss.los_t_s = cpa_t_s - 20.0;
  c.loss.cpa_t_s = cpa_t_s;
  c.detected_t_s = detected_t_s;
  return c;
}

ConflictEvent event(ConflictChange change, const DetectedConflict& c) { return {change, c}; }

ClearanceInForce clearance(CommandKind kind, double issued_t_s, std::string conflict_id = "") {
  return {"CCA1", "CCA1", kind, 0.0, std::move(conflict_id), issued_t_s, 0.0, ""};
}

TEST(ConflictBook, AConflictThatClearsWithoutAClearanceEnds) {
  ConflictBook book;
  std::vector<BookEvent> e = book.on_detection({event(ConflictChange::kAppeared, conflict())}, 0.0);
  ASSERT_EQ(e.size(), 1U);
  EXPECT_EQ(e[0].kind, BookEvent::Kind::kPublish);
  EXPECT_EQ(e[0].conflict.state, ConflictState::kPredicted);
  e = book.on_detection({event(ConflictChange::kCleared, conflict())}, 0.0);
  ASSERT_EQ(e.size(), 1U);
  EXPECT_EQ(e[0].kind, BookEvent::Kind::kEnd);
  EXPECT_EQ(e[0].conflict.state, ConflictState::kEnded);
  EXPECT_TRUE(book.conflicts().empty());
}

TEST(ConflictBook, AClearedCommandResolvesItAndAResumeEndsIt) {
  ConflictBook book;
  book.on_detection({event(ConflictChange::kAppeared, conflict(10.0))}, 0.0);
  EXPECT_TRUE(book.on_clearance(clearance(CommandKind::kClimb, 20.0)).empty());
  std::vector<BookEvent> e =
      book.on_detection({event(ConflictChange::kCleared, conflict(10.0))}, 0.0);
  ASSERT_EQ(e.size(), 1U);
  EXPECT_EQ(e[0].kind, BookEvent::Kind::kPublish);
  EXPECT_EQ(e[0].conflict.state, ConflictState::kResolving);
  ASSERT_TRUE(e[0].conflict.clearance);
  EXPECT_EQ(e[0].conflict.clearance->kind, CommandKind::kClimb);

  EXPECT_TRUE(book.advance(299.0).empty());  // before the closest approach
  e = book.advance(301.0);
  ASSERT_EQ(e.size(), 1U);
  EXPECT_TRUE(e[0].conflict.resume_due);
  EXPECT_TRUE(book.advance(302.0).empty());  // published once

  e = book.on_clearance(clearance(CommandKind::kResume, 310.0));
  ASSERT_EQ(e.size(), 1U);
  EXPECT_EQ(e[0].kind, BookEvent::Kind::kEnd);
  EXPECT_TRUE(book.conflicts().empty());
}

TEST(ConflictBook, AResolvingConflictEndsFiveMinutesAfterItsClosestApproach) {
  ConflictBook book;
  book.on_detection({event(ConflictChange::kAppeared, conflict())}, 0.0);
  book.on_clearance(clearance(CommandKind::kClimb, 5.0, "CCA1~CES2"));
  book.on_detection({event(ConflictChange::kCleared, conflict())}, 0.0);
  book.advance(301.0);
  EXPECT_TRUE(book.advance(599.0).empty());
  const std::vector<BookEvent> e = book.advance(600.0);
  ASSERT_EQ(e.size(), 1U);
  EXPECT_EQ(e[0].kind, BookEvent::Kind::kEnd);
}

TEST(ConflictBook, OnlyAClearanceForTheConflictResolvesIt) {
  // Issued before the conflict was detected and naming no conflict: not for it.
  ConflictBook book;
  book.on_clearance(clearance(CommandKind::kClimb, 5.0));
  book.on_detection({event(ConflictChange::kAppeared, conflict(10.0))}, 0.0);
  std::vector<BookEvent> e =
      book.on_detection({event(ConflictChange::kCleared, conflict(10.0))}, 0.0);
  ASSERT_EQ(e.size(), 1U);
  EXPECT_EQ(e[0].kind, BookEvent::Kind::kEnd);

  // Naming the conflict: for it, whenever issued. Withdrawn: no longer.
  ConflictBook named;
  named.on_clearance(clearance(CommandKind::kClimb, 5.0, "CCA1~CES2"));
  named.on_detection({event(ConflictChange::kAppeared, conflict(10.0))}, 0.0);
  e = named.on_detection({event(ConflictChange::kCleared, conflict(10.0))}, 0.0);
  ASSERT_EQ(e.size(), 1U);
  EXPECT_EQ(e[0].conflict.state, ConflictState::kResolving);

  ConflictBook withdrawn;
  withdrawn.on_clearance(clearance(CommandKind::kClimb, 15.0));
  withdrawn.on_clearance_ended("CCA1");
  withdrawn.on_detection({event(ConflictChange::kAppeared, conflict(10.0))}, 0.0);
  e = withdrawn.on_detection({event(ConflictChange::kCleared, conflict(10.0))}, 0.0);
  ASSERT_EQ(e.size(), 1U);
  EXPECT_EQ(e[0].kind, BookEvent::Kind::kEnd);
}

TEST(ConflictBook, ALossPredictedAgainUnderTheClearanceIsPredictedAgain) {
  ConflictBook book;
  book.on_detection({event(ConflictChange::kAppeared, conflict())}, 0.0);
  book.on_clearance(clearance(CommandKind::kClimb, 5.0, "CCA1~CES2"));
  book.on_detection({event(ConflictChange::kCleared, conflict())}, 0.0);
  const std::vector<BookEvent> e =
      book.on_detection({event(ConflictChange::kAppeared, conflict())}, 0.0);
  ASSERT_EQ(e.size(), 1U);
  EXPECT_EQ(e[0].conflict.state, ConflictState::kPredicted);
  EXPECT_FALSE(e[0].conflict.clearance);
}

// g1001_000105 with --noise: a conflict whose closest approach is 9,970 m cleared from the
// prediction 0.9 s after it was detected and came back 4 s later. Ended at once, its advice
// ended, and a later conflict's "no further instruction", which relied on that advice's descent,
// was replaced. With an end hold of 5 s, it never ends.
TEST(ConflictBook, AConflictThatFlickersOutAndBackWithinTheHoldNeverEnds) {
  ConflictBook book(5.0);
  book.on_detection({event(ConflictChange::kAppeared, conflict())}, 0.9);
  EXPECT_TRUE(book.on_detection({event(ConflictChange::kCleared, conflict())}, 1.0).empty());
  ASSERT_EQ(book.conflicts().size(), 1U);
  EXPECT_EQ(book.conflicts().begin()->second.state, ConflictState::kPredicted);
  EXPECT_TRUE(book.advance(4.9).empty());
  const std::vector<BookEvent> back =
      book.on_detection({event(ConflictChange::kAppeared, conflict())}, 4.9);
  ASSERT_EQ(back.size(), 1U);
  EXPECT_EQ(back[0].kind, BookEvent::Kind::kPublish);
  EXPECT_FALSE(back[0].conflict.not_predicted_since_s);
  EXPECT_TRUE(book.advance(20.0).empty()) << "out of its end hold";
}

TEST(ConflictBook, AConflictNotPredictedAgainEndsOnceTheHoldHasPassed) {
  ConflictBook book(5.0);
  book.on_detection({event(ConflictChange::kAppeared, conflict())}, 0.0);
  book.on_detection({event(ConflictChange::kCleared, conflict())}, 10.0);
  book.on_detection({event(ConflictChange::kCleared, conflict())}, 12.0);  // the hold counts on
  EXPECT_TRUE(book.advance(14.9).empty());
  const std::vector<BookEvent> e = book.advance(15.0);
  ASSERT_EQ(e.size(), 1U);
  EXPECT_EQ(e[0].kind, BookEvent::Kind::kEnd);
  EXPECT_TRUE(book.conflicts().empty());
}

TEST(ConflictBook, AClearanceInTheEndHoldMakesTheConflictResolving) {
  ConflictBook book(5.0);
  book.on_detection({event(ConflictChange::kAppeared, conflict())}, 0.0);
  book.on_detection({event(ConflictChange::kCleared, conflict())}, 1.0);
  const std::vector<BookEvent> e =
      book.on_clearance(clearance(CommandKind::kClimb, 2.0, "CCA1~CES2"));
  ASSERT_EQ(e.size(), 1U);
  EXPECT_EQ(e[0].conflict.state, ConflictState::kResolving);
  EXPECT_FALSE(e[0].conflict.not_predicted_since_s);
  EXPECT_TRUE(book.advance(10.0).empty()) << "resolving: its resume comes after the approach";
}

TEST(ConflictBook, AConflictInItsEndHoldEndsWhenAnAircraftOfItIsGone) {
  ConflictBook book(5.0);
  book.on_detection({event(ConflictChange::kAppeared, conflict())}, 0.0);
  book.on_detection({event(ConflictChange::kCleared, conflict())}, 1.0);
  EXPECT_TRUE(book.on_aircraft_gone("CSN3").empty());
  const std::vector<BookEvent> e = book.on_aircraft_gone("CES2");
  ASSERT_EQ(e.size(), 1U);
  EXPECT_EQ(e[0].kind, BookEvent::Kind::kEnd);
  EXPECT_TRUE(book.conflicts().empty());
}

TEST(ConflictBook, AConflictClearedForGoodEndsAtOnce) {
  ConflictBook book(5.0);
  book.on_detection({event(ConflictChange::kAppeared, conflict())}, 0.0);
  const std::vector<BookEvent> e = book.on_detection({event(ConflictChange::kCleared, conflict())},
                                                     1.0, ConflictBook::Ends::kAtOnce);
  ASSERT_EQ(e.size(), 1U);
  EXPECT_EQ(e[0].kind, BookEvent::Kind::kEnd);
  EXPECT_TRUE(book.conflicts().empty());
}

TEST(ConflictBook, WhenTheInputStopsEverythingEnds) {
  ConflictBook book;
  DetectedConflict other = conflict();
  other.id = "CCA1~CSN3";
  other.b = "CSN3";
  book.on_detection(
      {event(ConflictChange::kAppeared, conflict()), event(ConflictChange::kAppeared, other)}, 0.0);
  const std::vector<BookEvent> e = book.end_all();
  ASSERT_EQ(e.size(), 2U);
  for (const BookEvent& x : e) {
    EXPECT_EQ(x.kind, BookEvent::Kind::kEnd);
    EXPECT_EQ(x.conflict.state, ConflictState::kEnded);
  }
  EXPECT_TRUE(book.conflicts().empty());
}

}  // namespace
}  // namespace atc::service
