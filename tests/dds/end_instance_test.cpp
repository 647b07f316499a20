// The end of an instance (final sample, dispose, unregister) and a vanished writer, as readers see
// them.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "atmPubSubTypes.h"
#include "raw_probe.hpp"
#include "samples.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using namespace std::chrono_literals;
using eprosima::fastrtps::types::ReturnCode_t;

// On the wire: the final sample (state ENDED) comes first, then the dispose, then the
// unregistration; seen by a deep (keep-last 10) reader that keeps every change. Our keep-last-1
// reader (the ICD's QoS) sees the instance disposed and forgets it; its ENDED data may be replaced
// by the dispose in a keep-last-1 history, which is why Reader<T> hands back the last data it saw.
TEST(DdsEndInstance, FinalSampleThenDisposeThenUnregister) {
  namespace f = eprosima::fastdds::dds;
  const int domain = domain_id(kEndInstance);
  Participant a(local_options(domain));
  Participant b(local_options(domain));
  Writer<atm::Conflict> writer(a);
  Reader<atm::Conflict> reader(b);
  RawProbe probe(domain);
  f::DataReader* deep = probe.deep_reader(probe.topic<atm::ConflictPubSubType>(Topic::kConflicts));
  ASSERT_TRUE(writer.wait_for_readers(2, 5s));
  ASSERT_TRUE(reader.wait_for_writers(1, 5s));
  ASSERT_TRUE(eventually([&] { return RawProbe::matched(deep) == 1; }));

  ASSERT_TRUE(writer.write(make_conflict("A~B", atm::CONFLICT_PREDICTED)).ok());
  ASSERT_TRUE(writer.write(make_conflict("C~D", atm::CONFLICT_PREDICTED)).ok());
  std::size_t alive = 0;
  ASSERT_TRUE(eventually([&] {
    alive += reader.take(10ms).size();
    return alive == 2;
  }));
  ASSERT_EQ(reader.known_instances(), 2U);

  ASSERT_TRUE(writer.end_instance(make_conflict("A~B", atm::CONFLICT_ENDED)).ok());

  // Our reader: the instance is disposed, its identity known, and it is forgotten.
  bool disposed_seen = false;
  EXPECT_TRUE(eventually([&] {
    for (const Received<atm::Conflict>& r : reader.take(10ms)) {
      EXPECT_STREQ(r.data.conflict_id().c_str(), "A~B");
      if (!r.meta.valid_data && r.meta.state == InstanceState::kDisposed) {
        EXPECT_TRUE(r.known);
        disposed_seen = true;
      }
    }
    return disposed_seen;
  }));
  EXPECT_EQ(reader.known_instances(), 1U) << "the ended instance is forgotten, C~D stays";

  // The deep reader keeps every change; take_next_sample() returns them instance by instance.
  std::map<InstanceKey, std::vector<std::string>> events;  // by instance handle
  std::size_t count = 0;
  EXPECT_TRUE(eventually([&] {
    atm::Conflict c;
    f::SampleInfo info;
    while (deep->take_next_sample(&c, &info) == ReturnCode_t::RETCODE_OK) {
      InstanceKey key{};
      for (std::size_t i = 0; i < key.size(); ++i) {
        key[i] = info.instance_handle.value[i];
      }
      std::string event = "disposed";
      if (info.valid_data) {
        event = std::string(c.conflict_id().c_str()) + " " +
                (c.state() == atm::CONFLICT_ENDED ? "ENDED" : "PREDICTED");
      } else if (info.instance_state != f::NOT_ALIVE_DISPOSED_INSTANCE_STATE) {
        event = "not alive";
      }
      events[key].push_back(event);
      ++count;
    }
    return count >= 4;
  }));
  std::vector<std::string> ab;
  for (const auto& [key, list] : events) {
    if (!list.empty() && list.front() == "A~B PREDICTED") {
      ab = list;
    }
  }
  ASSERT_GE(ab.size(), 3U) << ::testing::PrintToString(ab);
  EXPECT_EQ(ab[1], "A~B ENDED");
  EXPECT_EQ(ab[2], "disposed");

  // The instance's slot is free again: the same key can start a new life.
  ASSERT_TRUE(writer.write(make_conflict("A~B", atm::CONFLICT_PREDICTED)).ok());
  bool reborn = false;
  EXPECT_TRUE(eventually([&] {
    for (const auto& r : reader.take(10ms)) {
      reborn = reborn || (r.meta.valid_data && r.meta.state == InstanceState::kAlive &&
                          r.data.state() == atm::CONFLICT_PREDICTED);
    }
    return reborn;
  }));
}

// A track or a flight plan cannot say "ended" in its data: dispose_instance() disposes and
// unregisters it without repeating its last sample (a repeated track report would reach the
// service as a sample out of time order). Shown on flight plans (reliable, like the deep reader).
TEST(DdsEndInstance, DisposeInstanceWritesNoSample) {
  namespace f = eprosima::fastdds::dds;
  const int domain = domain_id(kDisposeInstance);
  Participant a(local_options(domain));
  Writer<atm::FlightPlan> writer(a);
  RawProbe probe(domain);
  f::DataReader* deep =
      probe.deep_reader(probe.topic<atm::FlightPlanPubSubType>(Topic::kFlightPlans));
  ASSERT_TRUE(eventually([&] { return RawProbe::matched(deep) == 1; }));
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));

  ASSERT_TRUE(writer.write(make_flight_plan("CCA1234")).ok());
  ASSERT_TRUE(writer.dispose_instance(make_flight_plan("CCA1234")).ok());
  std::vector<std::string> events;
  EXPECT_TRUE(eventually([&] {
    atm::FlightPlan p;
    f::SampleInfo info;
    while (deep->take_next_sample(&p, &info) == ReturnCode_t::RETCODE_OK)
      events.emplace_back(info.valid_data ? "sample" : "not alive");
    return events.size() >= 2;
  }));
  std::this_thread::sleep_for(100ms);  // anything late would show now
  atm::FlightPlan p;
  f::SampleInfo info;
  while (deep->take_next_sample(&p, &info) == ReturnCode_t::RETCODE_OK)
    events.emplace_back(info.valid_data ? "sample" : "not alive");
  // The sample, then the dispose and the unregistration (states without data): no second sample.
  ASSERT_GE(events.size(), 2U);
  EXPECT_EQ(events.front(), "sample");
  EXPECT_EQ(std::count(events.begin(), events.end(), "sample"), 1)
      << testing::PrintToString(events);
}

TEST(DdsEndInstance, ReaderSeesItsWriterGone) {
  const int domain = domain_id(kWriterGone);
  Participant b(local_options(domain));
  Reader<atm::FlightPlan> reader(b);
  {
    Participant a(local_options(domain));
    Writer<atm::FlightPlan> writer(a);
    ASSERT_TRUE(writer.wait_for_readers(1, 5s));
    ASSERT_TRUE(writer.write(make_flight_plan("CCA1234")).ok());
    std::size_t got = 0;
    ASSERT_TRUE(eventually([&] {
      got += reader.take(10ms).size();
      return got == 1;
    }));
  }  // the writer and its participant go away
  bool gone_seen = false;
  EXPECT_TRUE(eventually(
      [&] {
        for (const auto& r : reader.take(10ms)) {
          if (!r.meta.valid_data && r.meta.state != InstanceState::kAlive) {
            gone_seen = true;
            EXPECT_TRUE(r.known);
            EXPECT_STREQ(r.data.callsign().c_str(), "CCA1234");
          }
        }
        return gone_seen;
      },
      10s));
  EXPECT_EQ(reader.known_instances(), 0U) << "instances of a gone writer are forgotten";
}

}  // namespace
}  // namespace atc::dds::test
