// atc-loop's losses of separation classed against the baseline's.
#include "loss_classes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/separation_minima.hpp"
#include "flown_tracks.hpp"

namespace atc::service::loop {
namespace {

using simulator::destination;
using simulator::LatLon;
using simulator::SeparationMinima;
using test::at_chord;
using test::flown;

constexpr LatLon kOrigin{50.0, 8.0};
constexpr double kLevelM = 9000.0;

Loss loss(const std::string& pair, double begin_s, double end_s) {
  return {pair, begin_s, end_s, 5000.0, 0.0};
}

LossClass class_of(const Loss& loop, const std::vector<Loss>& baseline) {
  const LossComparison c = compare_losses({loop}, baseline);
  return c.loop.at(0).cls;
}

TEST(CompareLosses, NamesOfTheClasses) {
  EXPECT_EQ(to_string(LossClass::kPresent), "present");
  EXPECT_EQ(to_string(LossClass::kUnresolved), "unresolved");
  EXPECT_EQ(to_string(LossClass::kInduced), "induced");
}

TEST(CompareLosses, PresentIfTheBaselineLossBeganWithinTheMinimumWarningTime) {
  const Loss l = loss("A~B", 125.0, 160.0);
  EXPECT_EQ(class_of(l, {loss("A~B", 119.0, 150.0)}), LossClass::kPresent);
  EXPECT_EQ(class_of(l, {loss("A~B", 120.0, 150.0)}), LossClass::kPresent);
  EXPECT_EQ(class_of(l, {loss("A~B", 121.0, 150.0)}), LossClass::kUnresolved);
  // Already in loss at the scenario's start.
  EXPECT_EQ(class_of(loss("A~B", 0.0, 30.0), {loss("A~B", 0.0, 40.0)}), LossClass::kPresent);
}

TEST(CompareLosses, UnresolvedIfItOverlapsALaterBaselineLossWithinTheSlack) {
  const Loss b = loss("A~B", 200.0, 210.0);
  // After the baseline loss: 30 s after its end is the edge.
  EXPECT_EQ(class_of(loss("A~B", 240.0, 250.0), {b}), LossClass::kUnresolved);
  EXPECT_EQ(class_of(loss("A~B", 241.0, 250.0), {b}), LossClass::kInduced);
  // Before it: ending 30 s before its begin is the edge.
  EXPECT_EQ(class_of(loss("A~B", 150.0, 170.0), {b}), LossClass::kUnresolved);
  EXPECT_EQ(class_of(loss("A~B", 150.0, 169.0), {b}), LossClass::kInduced);
  // Inside it, and containing it.
  EXPECT_EQ(class_of(loss("A~B", 203.0, 205.0), {b}), LossClass::kUnresolved);
  EXPECT_EQ(class_of(loss("A~B", 190.0, 230.0), {b}), LossClass::kUnresolved);
}

TEST(CompareLosses, TheSlackAppliesToPresentToo) {
  const Loss early = loss("A~B", 100.0, 110.0);
  EXPECT_EQ(class_of(loss("A~B", 140.0, 150.0), {early}), LossClass::kPresent);
  EXPECT_EQ(class_of(loss("A~B", 141.0, 150.0), {early}), LossClass::kInduced);
}

TEST(CompareLosses, PresentWinsOverUnresolved) {
  const std::vector<Loss> baseline{loss("A~B", 160.0, 200.0), loss("A~B", 100.0, 130.0)};
  EXPECT_EQ(class_of(loss("A~B", 120.0, 165.0), baseline), LossClass::kPresent);
}

TEST(CompareLosses, ALossOfAPairWithoutBaselineLossIsInduced) {
  EXPECT_EQ(class_of(loss("A~B", 200.0, 220.0), {}), LossClass::kInduced);
  // Another pair's baseline loss at the same time does not count.
  EXPECT_EQ(class_of(loss("A~B", 200.0, 220.0), {loss("A~C", 200.0, 220.0)}), LossClass::kInduced);
  EXPECT_EQ(class_of(loss("A~B", 100.0, 120.0), {loss("B~C", 100.0, 120.0)}), LossClass::kInduced);
}

TEST(CompareLosses, BaselineLossAfterTheWarningTimeIsResolvableAndResolvedWithoutLoopLoss) {
  const LossComparison none = compare_losses({}, {loss("A~B", 200.0, 220.0)});
  ASSERT_EQ(none.baseline.size(), 1U);
  EXPECT_TRUE(none.baseline[0].resolvable);
  EXPECT_TRUE(none.baseline[0].resolved);
  // A loop loss of another pair, or of this pair outside the slack, leaves it resolved.
  const LossComparison apart = compare_losses(
      {loss("A~C", 200.0, 220.0), loss("A~B", 251.0, 260.0)}, {loss("A~B", 200.0, 220.0)});
  EXPECT_TRUE(apart.baseline[0].resolved);
  // Began exactly at the warning time: not resolvable (and so not resolved).
  const LossComparison early = compare_losses({}, {loss("A~B", 120.0, 150.0)});
  EXPECT_FALSE(early.baseline[0].resolvable);
  EXPECT_FALSE(early.baseline[0].resolved);
  EXPECT_TRUE(compare_losses({}, {loss("A~B", 121.0, 150.0)}).baseline[0].resolvable);
}

TEST(CompareLosses, BaselineLossOverlappedByALoopLossIsResolvableNotResolved) {
  const LossComparison c = compare_losses({loss("A~B", 250.0, 260.0)}, {loss("A~B", 200.0, 220.0)});
  ASSERT_EQ(c.baseline.size(), 1U);
  EXPECT_TRUE(c.baseline[0].resolvable);
  EXPECT_FALSE(c.baseline[0].resolved);
  EXPECT_EQ(c.loop[0].cls, LossClass::kUnresolved);
}

TEST(CompareLosses, CountsAndParameters) {
  const std::vector<Loss> loop{
      loss("A~B", 10.0, 40.0),    // present: the baseline's A~B began at 5
      loss("C~D", 300.0, 320.0),  // unresolved: the baseline's C~D at 290..330
      loss("C~D", 400.0, 410.0),  // induced: 70 s after the baseline's C~D ended
      loss("E~F", 200.0, 210.0),  // induced: no baseline loss of E~F
  };
  const std::vector<Loss> baseline{
      loss("A~B", 5.0, 60.0),     // not resolvable
      loss("C~D", 290.0, 330.0),  // resolvable, not resolved
      loss("G~H", 500.0, 520.0),  // resolvable, resolved
      loss("G~H", 600.0, 610.0),  // resolvable, resolved
  };
  const LossComparison c = compare_losses(loop, baseline);
  ASSERT_EQ(c.loop.size(), 4U);
  ASSERT_EQ(c.baseline.size(), 4U);
  EXPECT_EQ(c.count(LossClass::kPresent), 1U);
  EXPECT_EQ(c.count(LossClass::kUnresolved), 1U);
  EXPECT_EQ(c.count(LossClass::kInduced), 2U);
  EXPECT_EQ(c.resolvable(), 3U);
  EXPECT_EQ(c.resolved(), 2U);
  EXPECT_EQ(c.loop[2].loss.begin_s, 400.0);  // in the order given
  EXPECT_EQ(c.loop[2].cls, LossClass::kInduced);
  // A longer slack reaches the baseline's C~D from the third loop loss; a shorter warning time
  // makes the first unresolved and the baseline's A~B resolvable.
  const LossComparison wide = compare_losses(loop, baseline, 120.0, 70.0);
  EXPECT_EQ(wide.loop[2].cls, LossClass::kUnresolved);
  const LossComparison short_warning = compare_losses(loop, baseline, 4.0, 30.0);
  EXPECT_EQ(short_warning.loop[0].cls, LossClass::kUnresolved);
  EXPECT_EQ(short_warning.resolvable(), 4U);
  EXPECT_EQ(short_warning.resolved(), 2U);
}

TEST(CompareLosses, FromFlownTracks) {
  // The loop flies the pair 5 km apart from t = 200 s; the baseline from t = 190 s: unresolved.
  const LatLon near = at_chord(kOrigin, 45.0, 5000.0);
  const auto level = [](double) { return kLevelM; };
  const auto flight = [&](double from_s) {
    return losses_of(
        {flown(
             "A", 0.0, 300.0, 1.0, [](double) { return kOrigin; }, level),
         flown(
             "B", 0.0, 300.0, 1.0,
             [&](double t) { return t < from_s ? destination(kOrigin, 45.0, 20e3) : near; },
             level)},
        SeparationMinima{});
  };
  const LossComparison c = compare_losses(flight(200.0), flight(190.0));
  ASSERT_EQ(c.loop.size(), 1U);
  EXPECT_EQ(c.loop[0].cls, LossClass::kUnresolved);
  EXPECT_EQ(c.resolvable(), 1U);
  EXPECT_EQ(c.resolved(), 0U);
}

}  // namespace
}  // namespace atc::service::loop
