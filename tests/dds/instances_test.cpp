// Resource limits: 12,000 distinct keyed instances written and received (Fast DDS's default is 10).
#include <gtest/gtest.h>

#include <chrono>
#include <set>
#include <string>
#include <thread>

#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "samples.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using namespace std::chrono_literals;

constexpr int kTracks = 12'000;

std::string id_of(int i) { return "T" + std::to_string(i); }

TEST(DdsLimits, TwelveThousandTrackInstancesAreWrittenAndReceived) {
  const int domain = domain_id(kManyInstances);
  Participant a(local_options(domain));
  Participant b(local_options(domain));
  Writer<atm::Track> writer(a);
  Reader<atm::Track> reader(b);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  ASSERT_TRUE(reader.wait_for_writers(1, 5s));

  std::set<std::string> seen;
  auto drain = [&] {
    for (const Received<atm::Track>& r : reader.take(1ms, 100'000)) {
      if (r.meta.valid_data) {
        seen.insert(r.data.track_id().c_str());
      }
    }
  };
  // Best effort may drop samples under a burst; rewriting a missing instance is what a feed
  // does anyway. A limit on instances would refuse the same ones every round.
  const auto start = std::chrono::steady_clock::now();
  for (int round = 0; round < 5 && static_cast<int>(seen.size()) < kTracks; ++round) {
    for (int i = 0; i < kTracks; ++i) {
      if (seen.count(id_of(i)) != 0) {
        continue;
      }
      const WriteResult w = writer.write(make_track(id_of(i), 30.0 + i * 1e-4));
      ASSERT_TRUE(w.ok()) << "instance " << i << ": " << w.message;
      if (i % 200 == 199) {
        drain();
      }
    }
    std::this_thread::sleep_for(50ms);
    drain();
    drain();
  }
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(static_cast<int>(seen.size()), kTracks);
  EXPECT_EQ(reader.known_instances(), static_cast<std::size_t>(kTracks));
  EXPECT_EQ(writer.failed(), 0U);
  std::cout << "[ measured ] " << kTracks << " instances in " << elapsed_s << " s\n";
}

}  // namespace
}  // namespace atc::dds::test
