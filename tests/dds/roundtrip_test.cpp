// Writer -> reader round trips on every topic, and the ICD's QoS actually in effect.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "atmPubSubTypes.h"
#include "codecs.hpp"
#include "raw_probe.hpp"
#include "samples.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using namespace std::chrono_literals;

// Takes from `reader` until a valid sample arrives or `timeout` passes.
template <class T>
std::optional<Received<T>> first_valid(Reader<T>& reader, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    for (Received<T>& r : reader.take(50ms)) {
      if (r.meta.valid_data) {
        return r;
      }
    }
  }
  return std::nullopt;
}

// One writer/reader pair per topic; the reader gets exactly what was written.
template <class T>
void expect_round_trip(const Participant& writer_side, const Participant& reader_side,
                       const T& sample) {
  Writer<T> writer(writer_side);
  Reader<T> reader(reader_side);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s)) << topic_name(TopicOf<T>::value);
  ASSERT_TRUE(reader.wait_for_writers(1, 5s));
  const auto before_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                             std::chrono::system_clock::now().time_since_epoch())
                             .count();
  std::optional<Received<T>> got;
  // Best-effort topics may lose the very first sample right after matching: write until seen.
  for (int attempt = 0; attempt < 20 && !got; ++attempt) {
    ASSERT_TRUE(writer.write(sample).ok());
    got = first_valid(reader, 250ms);
  }
  ASSERT_TRUE(got.has_value()) << topic_name(TopicOf<T>::value);
  EXPECT_TRUE(got->data == sample) << topic_name(TopicOf<T>::value);
  EXPECT_EQ(got->meta.state, InstanceState::kAlive);
  // The reception timestamp is the local wall clock at arrival.
  EXPECT_GE(got->meta.reception_time_ns, before_ns - 1'000'000);
  EXPECT_LE(got->meta.reception_time_ns, before_ns + 10'000'000'000);
  EXPECT_GE(got->meta.reception_time_ns, got->meta.source_time_ns - 1'000'000);
}

TEST(DdsRoundTrip, EveryTopicDeliversTheSampleUnchanged) {
  const int domain = domain_id(kRoundTrip);
  Participant a(local_options(domain));
  Participant b(local_options(domain));
  expect_round_trip(a, b, make_track("4CA7A8"));
  expect_round_trip(a, b, make_flight_plan("CCA1234"));
  expect_round_trip(a, b, make_clearance("CCA1234"));
  expect_round_trip(a, b, make_conflict("CCA1234~CES5678", atm::CONFLICT_PREDICTED));
  expect_round_trip(a, b, make_advisory("CCA1234~CES5678"));
  // With a reason after the basis, so that a walk that skips it refuses the sample.
  atm::Advisory too_late = make_advisory("CCA1234~CES5678");
  too_late.unverified(atm::UNVERIFIED_TOO_LATE);
  too_late.ranked().front().verified(false);
  expect_round_trip(a, b, too_late);
  expect_round_trip(a, b, make_health("advisor-1"));
}

TEST(DdsRoundTrip, ThePlainTypesCrossUnchanged) {
  // The ICD's plain types, converted by atm_dds on the way out and on the way in.
  const int domain = domain_id(kPlainTypes);
  Participant a(local_options(domain));
  Participant b(local_options(domain));
  expect_round_trip(a, b, detail::from_idl(make_track("4CA7A8")));
  expect_round_trip(a, b, detail::from_idl(make_flight_plan("CCA1234")));
  expect_round_trip(a, b, detail::from_idl(make_clearance("CCA1234")));
  expect_round_trip(a, b, detail::from_idl(make_conflict("CCA1234~CES5678", atm::CONFLICT_ENDED)));
  expect_round_trip(a, b, detail::from_idl(make_advisory("CCA1234~CES5678")));
  expect_round_trip(a, b, detail::from_idl(make_health("advisor-1")));
}

TEST(DdsReader, SamplesWaitingTogetherAreTakenInTheOrderTheyArrived) {
  // Fast DDS hands them over by instance, in key order: written in the reverse of that order,
  // a take in key order would give them backwards (a newer report of one aircraft before an
  // older one of another, the picture built out of data-time order).
  const int domain = domain_id(kTakeOrder);
  Participant a(local_options(domain));
  Participant b(local_options(domain));
  Writer<icd::FlightPlan> writer(a);
  Reader<icd::FlightPlan> reader(b);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  ASSERT_TRUE(reader.wait_for_writers(1, 5s));
  icd::FlightPlan plan = detail::from_idl(make_flight_plan("CCA1234"));
  std::vector<std::string> written;
  for (int i = 19; i >= 0; --i) {
    plan.callsign = "P" + std::to_string(10 + i);
    ASSERT_TRUE(writer.write(plan).ok());
    written.push_back(plan.callsign);
    std::this_thread::sleep_for(2ms);
  }
  std::this_thread::sleep_for(300ms);  // all of them waiting in the reader
  std::vector<std::string> taken;
  for (const Received<icd::FlightPlan>& r : reader.take(0ms)) taken.push_back(r.data.callsign);
  EXPECT_EQ(taken, written);
}

TEST(DdsQos, TransientLocalTopicsReachALateJoiningReader) {
  const int domain = domain_id(kTransientLocal);
  Participant a(local_options(domain));
  Writer<atm::FlightPlan> plans(a);
  Writer<atm::Clearance> clearances(a);
  Writer<atm::Conflict> conflicts(a);
  Writer<atm::Advisory> advisories(a);
  ASSERT_TRUE(plans.write(make_flight_plan("CCA1234")).ok());
  ASSERT_TRUE(plans.write(make_flight_plan("CES5678")).ok());
  ASSERT_TRUE(clearances.write(make_clearance("CCA1234")).ok());
  ASSERT_TRUE(conflicts.write(make_conflict("A~B", atm::CONFLICT_PREDICTED)).ok());
  ASSERT_TRUE(advisories.write(make_advisory("A~B")).ok());
  std::this_thread::sleep_for(100ms);  // nobody is listening yet

  Participant b(local_options(domain));  // joins after everything was written
  Reader<atm::FlightPlan> plan_reader(b);
  Reader<atm::Clearance> clearance_reader(b);
  Reader<atm::Conflict> conflict_reader(b);
  Reader<atm::Advisory> advisory_reader(b);
  std::size_t plans_seen = 0;
  EXPECT_TRUE(eventually([&] {
    plans_seen += plan_reader.take(10ms).size();
    return plans_seen == 2;
  })) << plans_seen;
  auto c = first_valid(clearance_reader, 5000ms);
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(c->data == make_clearance("CCA1234"));
  EXPECT_TRUE(first_valid(conflict_reader, 5000ms).has_value());
  EXPECT_TRUE(first_valid(advisory_reader, 5000ms).has_value());
}

TEST(DdsQos, VolatileTopicsDoNotReachALateJoiningReader) {
  const int domain = domain_id(kVolatile);
  Participant a(local_options(domain));
  Writer<atm::Track> tracks(a);
  Writer<atm::ServiceHealth> health(a);
  ASSERT_TRUE(tracks.write(make_track("OLD")).ok());
  ASSERT_TRUE(health.write(make_health("old")).ok());

  Participant b(local_options(domain));
  Reader<atm::Track> track_reader(b);
  Reader<atm::ServiceHealth> health_reader(b);
  ASSERT_TRUE(tracks.wait_for_readers(1, 5s));
  ASSERT_TRUE(health.wait_for_readers(1, 5s));
  std::this_thread::sleep_for(300ms);
  EXPECT_TRUE(track_reader.take(10ms).empty());
  EXPECT_TRUE(health_reader.take(10ms).empty());
  // ...while a sample written now does arrive (the pair is matched and working).
  std::optional<Received<atm::Track>> fresh;
  for (int i = 0; i < 20 && !fresh; ++i) {
    ASSERT_TRUE(tracks.write(make_track("NEW")).ok());
    fresh = first_valid(track_reader, 100ms);
  }
  ASSERT_TRUE(fresh.has_value());
  EXPECT_STREQ(fresh->data.track_id().c_str(), "NEW");
}

// Requested/offered QoS matching tells what our endpoints really offer: a reliable reader
// matches only a reliable writer, a transient-local reader only a transient-local writer, and
// a best-effort writer only a best-effort reader.
TEST(DdsQos, EndpointsOfferTheIcdReliabilityAndDurability) {
  const int domain = domain_id(kReliabilityMatch);
  Participant ours(local_options(domain));
  Writer<atm::Track> track_writer(ours);
  Writer<atm::FlightPlan> plan_writer(ours);
  Writer<atm::ServiceHealth> health_writer(ours);
  Reader<atm::Track> track_reader(ours);
  Reader<atm::Conflict> conflict_reader(ours);

  RawProbe probe(domain);
  auto* track_topic = probe.topic<atm::TrackPubSubType>(Topic::kTracks);
  auto* plan_topic = probe.topic<atm::FlightPlanPubSubType>(Topic::kFlightPlans);
  auto* health_topic = probe.topic<atm::ServiceHealthPubSubType>(Topic::kHealth);
  auto* conflict_topic = probe.topic<atm::ConflictPubSubType>(Topic::kConflicts);
  auto* reliable_tracks = probe.reliable_reader(track_topic);
  auto* reliable_health = probe.reliable_reader(health_topic);
  auto* durable_plans = probe.transient_local_reader(plan_topic);
  auto* best_effort_tracks = probe.best_effort_writer(track_topic);
  auto* best_effort_conflicts = probe.best_effort_writer(conflict_topic);

  // Positive controls first: these must match.
  EXPECT_TRUE(eventually([&] { return RawProbe::matched(durable_plans) == 1; }));
  EXPECT_TRUE(eventually([&] { return RawProbe::matched(best_effort_tracks) == 1; }));
  // Then the ones that must not (given the same time to discover).
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(RawProbe::matched(reliable_tracks), 0) << "atm/tracks must be best effort";
  EXPECT_EQ(RawProbe::matched(reliable_health), 0) << "atm/health must be best effort";
  EXPECT_EQ(RawProbe::matched(best_effort_conflicts), 0) << "atm/conflicts must be reliable";
  EXPECT_EQ(track_writer.matched_readers(), 1U) << "only our own best-effort reader";
  EXPECT_EQ(track_reader.matched_writers(), 2U) << "ours and the best-effort probe";
  EXPECT_EQ(conflict_reader.matched_writers(), 0U);
}

}  // namespace
}  // namespace atc::dds::test
