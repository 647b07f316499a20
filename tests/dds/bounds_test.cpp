// String and sequence bounds: over-long values are refused with a named error, never truncated.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "samples.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using namespace std::chrono_literals;

TEST(DdsBounds, BoundCheckAcceptsTheBoundAndRefusesOneMore) {
  BoundCheck check;
  atm::Track t;
  EXPECT_TRUE(check.set(t.callsign(), "CCA12345", "Track.callsign"));  // exactly 8
  EXPECT_STREQ(t.callsign().c_str(), "CCA12345");
  EXPECT_TRUE(check.ok());
  EXPECT_FALSE(check.set(t.callsign(), "CCA123456", "Track.callsign"));  // 9
  ASSERT_FALSE(check.ok());
  ASSERT_EQ(check.violations().size(), 1U);
  EXPECT_EQ(check.violations()[0].field, "Track.callsign");
  EXPECT_EQ(check.violations()[0].bound, 8U);
  EXPECT_EQ(check.violations()[0].length, 9U);
  EXPECT_EQ(check.message(), "Track.callsign: 9 characters, bound 8");
  EXPECT_STREQ(t.callsign().c_str(), "") << "never a truncated value";
}

// A shorter value over a longer one leaves nothing of the old one.
TEST(DdsBounds, AShorterValueReplacesALongerOneWhole) {
  BoundCheck check;
  atm::Track t;
  ASSERT_TRUE(check.set(t.callsign(), "CCA1234", "Track.callsign"));
  ASSERT_TRUE(check.set(t.callsign(), "CES56", "Track.callsign"));
  EXPECT_STREQ(t.callsign().c_str(), "CES56");
  EXPECT_EQ(t.callsign().to_string(), "CES56");
  ASSERT_TRUE(check.set(t.callsign(), "", "Track.callsign"));
  EXPECT_STREQ(t.callsign().c_str(), "");
}

TEST(DdsBounds, OverlongValuesAreRefusedAndCountedNotWritten) {
  const int domain = domain_id(kBounds);
  Participant a(local_options(domain));
  Participant b(local_options(domain));
  Writer<atm::Track> tracks(a);
  Writer<atm::FlightPlan> plans(a);
  Reader<atm::Track> track_reader(b);
  Reader<atm::FlightPlan> plan_reader(b);
  ASSERT_TRUE(tracks.wait_for_readers(1, 5s));
  ASSERT_TRUE(plans.wait_for_readers(1, 5s));
  ASSERT_TRUE(track_reader.wait_for_writers(1, 5s));
  ASSERT_TRUE(plan_reader.wait_for_writers(1, 5s));

  // A 9-character call sign.
  atm::Track bad = make_track("4CA7A8");
  BoundCheck check;
  check.set(bad.callsign(), "CCA123456", "Track.callsign");
  const WriteResult r = tracks.write(bad, check);
  EXPECT_EQ(r.status, WriteStatus::kTooLong);
  EXPECT_NE(r.message.find("Track.callsign"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("bound 8"), std::string::npos) << r.message;
  EXPECT_EQ(tracks.refused_too_long(), 1U);

  // A route of 129 waypoints (bound 128) is refused by the writer's own sequence check.
  atm::FlightPlan long_plan = make_flight_plan("CCA1234");
  long_plan.route().resize(129);
  const WriteResult p = plans.write(long_plan);
  EXPECT_EQ(p.status, WriteStatus::kTooLong);
  EXPECT_NE(p.message.find("FlightPlan.route: 129 elements, bound 128"), std::string::npos)
      << p.message;
  EXPECT_EQ(plans.refused_too_long(), 1U);
  long_plan.route().resize(128);
  EXPECT_TRUE(plans.write(long_plan).ok()) << "exactly the bound is fine";

  // Nothing of the refused track reached the reader; a good sample after it does.
  std::this_thread::sleep_for(200ms);
  EXPECT_TRUE(track_reader.take(10ms).empty());
  bool good_seen = false;
  for (int i = 0; i < 20 && !good_seen; ++i) {
    ASSERT_TRUE(tracks.write(make_track("4CA7A8")).ok());
    for (const auto& s : track_reader.take(100ms)) {
      good_seen = good_seen || (s.meta.valid_data && s.data.callsign() == "CCA1234");
    }
  }
  EXPECT_TRUE(good_seen);
  bool plan_seen = false;
  EXPECT_TRUE(eventually([&] {
    for (const auto& s : plan_reader.take(10ms)) {
      plan_seen = plan_seen || (s.meta.valid_data && s.data.route().size() == 128U);
    }
    return plan_seen;
  }));
}

}  // namespace
}  // namespace atc::dds::test
