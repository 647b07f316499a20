// The converters between the ICD's plain types and the generated ones (idl/src/*_codec.cpp),
// both ways, with the bounds they check (roundtrip_test.cpp sends the plain types through DDS).
#include <gtest/gtest.h>

#include <string>

#include "atc/dds/writer.hpp"
#include "codecs.hpp"
#include "samples.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using detail::from_idl;
using detail::to_idl;

// idl -> plain -> idl gives the generated sample back, and plain -> idl -> plain the plain one.
template <class Idl>
void expect_both_ways(const Idl& idl) {
  const auto plain = from_idl(idl);
  BoundCheck check;
  const Idl back = to_idl(plain, check);
  EXPECT_TRUE(check.ok()) << check.message();
  EXPECT_TRUE(back == idl);
  EXPECT_TRUE(from_idl(back) == plain);
}

TEST(DdsCodec, EveryTopicConvertsBothWaysUnchanged) {
  expect_both_ways(make_track("4CA7A8"));
  // Every field away from its default, so that a field a converter drops shows.
  atm::Track fused = make_track("25/100/4713");
  fused.source(atm::SOURCE_FUSED);
  expect_both_ways(fused);
  atm::Advisory full = make_advisory("CCA1234~CES5678");
  full.basis(atm::BASIS_SEARCH);
  full.unverified(atm::UNVERIFIED_NO_INTENT);
  full.state(atm::CONFLICT_RESOLVING);
  full.trigger_track_id("4CA7A8");
  full.trigger_time_ns(1'527'840'000'500'000'000);
  full.ranked().front().kind(atm::CMD_DIRECT_TO);
  full.ranked().front().waypoint("PIKAS");
  full.ranked().front().waypoint_index(3);
  full.ranked().front().min_h_sep_m(11200.0);
  full.ranked().front().min_v_sep_m(150.0);
  expect_both_ways(full);
  expect_both_ways(make_flight_plan("CCA1234"));
  expect_both_ways(make_clearance("CCA1234"));
  expect_both_ways(make_conflict("CCA1234~CES5678", atm::CONFLICT_RESOLVING));
  expect_both_ways(make_advisory("CCA1234~CES5678"));
  expect_both_ways(make_health("advisor-1"));
}

TEST(DdsCodec, FieldsCarryTheirValuesAndEnumeratorsTheirMeaning) {
  const icd::Track t = from_idl(make_track("4CA7A8", 31.25));
  EXPECT_EQ(t.track_id, "4CA7A8");
  EXPECT_DOUBLE_EQ(t.lat_deg, 31.25);
  atm::Clearance c = make_clearance("CCA1234");
  c.kind(atm::CMD_OFFSET_RIGHT);
  EXPECT_EQ(from_idl(c).kind, icd::CommandKind::kOffsetRight);
  atm::Advisory a = make_advisory("CCA1234~CES5678");
  a.basis(atm::BASIS_CLUSTER);
  a.unverified(atm::UNVERIFIED_INSTRUCTED);
  EXPECT_EQ(from_idl(a).basis, icd::Basis::kCluster);
  EXPECT_EQ(from_idl(a).unverified, icd::Unverified::kInstructed);
}

TEST(DdsCodec, AnEnumeratorBeyondTheIdlsReadsAsTheFirst) {
  atm::Clearance c = make_clearance("CCA1234");
  c.kind(static_cast<atm::CommandKind>(42));
  EXPECT_EQ(from_idl(c).kind, icd::CommandKind::kNone);
}

TEST(DdsCodec, AValueOverItsBoundIsNamedAndNotConverted) {
  icd::Track t = from_idl(make_track("4CA7A8"));
  t.callsign = "CCA123456";  // 9 characters, bound 8
  BoundCheck check;
  const atm::Track idl = to_idl(t, check);
  ASSERT_EQ(check.violations().size(), 1U);
  EXPECT_EQ(check.violations()[0].field, "Track.callsign");
  EXPECT_EQ(check.violations()[0].bound, icd::kCallsignChars);
  EXPECT_TRUE(idl.callsign().to_string().empty());

  icd::FlightPlan p = from_idl(make_flight_plan("CCA1234"));
  p.route.resize(icd::kRouteWaypoints + 1, p.route.front());
  BoundCheck route_check;
  EXPECT_TRUE(to_idl(p, route_check).route().empty());
  ASSERT_EQ(route_check.violations().size(), 1U);
  EXPECT_EQ(route_check.violations()[0].field, "FlightPlan.route");
  EXPECT_TRUE(route_check.violations()[0].sequence);

  icd::Advisory a = from_idl(make_advisory("CCA1234~CES5678"));
  a.ranked.front().text = std::string(icd::kResolutionTextChars + 1, 'x');
  BoundCheck text_check;
  (void)to_idl(a, text_check);
  ASSERT_EQ(text_check.violations().size(), 1U);
  EXPECT_EQ(text_check.violations()[0].field, "Advisory.ranked[0].text");
}

TEST(DdsCodec, APlainSampleOverItsBoundIsRefusedByTheWriter) {
  const int domain = domain_id(kPlainTooLong);
  Participant a(local_options(domain));
  Writer<icd::Track> writer(a);
  icd::Track t = from_idl(make_track("4CA7A8"));
  t.track_id = std::string(icd::kTrackIdChars + 1, '7');
  const WriteResult refused = writer.write(t);
  EXPECT_EQ(refused.status, WriteStatus::kTooLong);
  EXPECT_NE(refused.message.find("Track.track_id"), std::string::npos) << refused.message;
  EXPECT_EQ(writer.refused_too_long(), 1U);
}

}  // namespace
}  // namespace atc::dds::test
