// The converters between the ICD's plain types and the generated ones (idl/src/*_codec.cpp),
// both ways, with the bounds they check; and the plain types through real DDS.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "codecs.hpp"
#include "samples.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using detail::from_idl;
using detail::to_idl;
using namespace std::chrono_literals;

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

// The plain types through a real Writer and Reader.
template <class T>
void expect_plain_round_trip(const Participant& writer_side, const Participant& reader_side,
                             const T& sample) {
  Writer<T> writer(writer_side);
  Reader<T> reader(reader_side);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s)) << topic_name(TopicOf<T>::value);
  ASSERT_TRUE(reader.wait_for_writers(1, 5s));
  bool seen = false;
  // Best-effort topics may lose the very first sample right after matching: write until seen.
  for (int attempt = 0; attempt < 20 && !seen; ++attempt) {
    ASSERT_TRUE(writer.write(sample).ok());
    for (const Received<T>& r : reader.take(250ms)) {
      if (!r.meta.valid_data) continue;
      EXPECT_TRUE(r.data == sample) << topic_name(TopicOf<T>::value);
      seen = true;
    }
  }
  EXPECT_TRUE(seen) << topic_name(TopicOf<T>::value);
}

TEST(DdsCodec, ThePlainTypesCrossDdsUnchangedAndOverLongIsRefused) {
  const int domain = domain_id(kPlainTypes);
  Participant a(local_options(domain));
  Participant b(local_options(domain));
  expect_plain_round_trip(a, b, from_idl(make_track("4CA7A8")));
  expect_plain_round_trip(a, b, from_idl(make_flight_plan("CCA1234")));
  expect_plain_round_trip(a, b, from_idl(make_clearance("CCA1234")));
  expect_plain_round_trip(a, b, from_idl(make_conflict("CCA1234~CES5678", atm::CONFLICT_ENDED)));
  expect_plain_round_trip(a, b, from_idl(make_advisory("CCA1234~CES5678")));
  expect_plain_round_trip(a, b, from_idl(make_health("advisor-1")));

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
