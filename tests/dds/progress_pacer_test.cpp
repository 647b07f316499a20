// dds::ProgressPacer against a real consumer's atm/health on loopback: the margin, the rule that
// lets data with gaps go on once everything sent is processed, and the stall after a rejection.
#include "atc/dds/progress_pacer.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "atc/dds/writer.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using namespace std::chrono_literals;

constexpr std::int64_t kT0 = 1'533'099'600'000'000'000;  // 2018-08-01T05:00:00Z
constexpr std::int64_t kS = 1'000'000'000;

// A consumer that has processed its input through `through_ns`. atm/health is best effort, so,
// like the programs (once a second), it says so again every 100 ms until it is destroyed: one
// sample lost at discovery would otherwise leave the pacer waiting for ever.
class Consumer {
 public:
  explicit Consumer(int domain)
      : participant_(local_options(domain)),
        health_(participant_),
        repeater_([this] { repeat(); }) {}
  ~Consumer() {
    stop_ = true;
    repeater_.join();
  }
  Consumer(const Consumer&) = delete;
  Consumer& operator=(const Consumer&) = delete;

  bool processed(std::int64_t through_ns) {
    through_ns_ = through_ns;
    return publish(through_ns);
  }
  bool wait_for_readers() { return health_.wait_for_readers(1, 5s); }

 private:
  bool publish(std::int64_t through_ns) {
    icd::ServiceHealth h;
    h.instance = "consumer";
    h.processed_through_ns = through_ns;
    h.state = icd::HealthState::kRunning;
    const std::lock_guard lock(write_mutex_);
    return health_.write(h).ok();
  }
  void repeat() {
    while (!stop_) {
      std::this_thread::sleep_for(100ms);
      if (const std::int64_t t = through_ns_; t != kNothingYet) publish(t);
    }
  }

  static constexpr std::int64_t kNothingYet = -1;
  Participant participant_;
  Writer<icd::ServiceHealth> health_;
  std::mutex write_mutex_;
  std::atomic<std::int64_t> through_ns_{kNothingYet};
  std::atomic<bool> stop_{false};
  std::thread repeater_;
};

TEST(ProgressPacer, ASampleWaitsForTheConsumerOrGoesOnceItHasProcessedEverythingSent) {
  const int domain = domain_id(kProgressPacer);
  Participant publisher(local_options(domain));
  std::atomic<bool> stop{false};
  ProgressPacer pacer(publisher, {{"consumer"}, 1.0, 0.0}, [&stop] { return stop.load(); });
  ASSERT_TRUE(pacer.active());
  Consumer consumer(domain);
  ASSERT_TRUE(consumer.wait_for_readers());
  ASSERT_TRUE(consumer.processed(0));
  ASSERT_TRUE(pacer.wait_for_all());

  // The first margin goes at once: nothing was processed before it.
  ASSERT_TRUE(pacer.wait_until(kT0));
  ASSERT_TRUE(pacer.wait_until(kT0 + kS));
  pacer.sent(kT0 + kS);
  // 2 s ahead of what it processed (nothing): waits until the consumer is through kT0 + 1 s,
  // all that was sent, though 20 s of data lie between (a gap in the feed).
  std::atomic<bool> released{false};
  std::thread later([&] {
    std::this_thread::sleep_for(300ms);
    released = true;
    ASSERT_TRUE(consumer.processed(kT0 + kS));
  });
  ASSERT_TRUE(pacer.wait_until(kT0 + 21 * kS));
  EXPECT_TRUE(released.load()) << "went before the consumer had processed what was sent";
  later.join();
  EXPECT_EQ(pacer.stalls(), 0U);

  // Stopped while waiting: false.
  pacer.sent(kT0 + 21 * kS);
  std::thread stopper([&] {
    std::this_thread::sleep_for(200ms);
    stop = true;
  });
  EXPECT_FALSE(pacer.wait_until(kT0 + 30 * kS));
  stopper.join();
}

// A consumer whose progress stops (it rejected the last sample sent): after the stall time the
// next sample goes anyway, and is counted.
TEST(ProgressPacer, AStalledConsumerIsPassedAfterTheStallTime) {
  const int domain = domain_id(kProgressPacerStall);
  Participant publisher(local_options(domain));
  ProgressPacer pacer(publisher, {{"consumer"}, 1.0, 0.3}, [] { return false; });
  Consumer consumer(domain);
  ASSERT_TRUE(consumer.wait_for_readers());
  ASSERT_TRUE(consumer.processed(kT0));
  ASSERT_TRUE(pacer.wait_for_all());
  ASSERT_TRUE(pacer.wait_until(kT0));
  pacer.sent(kT0 + 5 * kS);  // never processed
  const auto started = std::chrono::steady_clock::now();
  EXPECT_TRUE(pacer.wait_until(kT0 + 9 * kS));
  EXPECT_GE(std::chrono::steady_clock::now() - started, 300ms);
  EXPECT_EQ(pacer.stalls(), 1U);
}

TEST(ProgressPacer, WithoutInstancesItDoesNotPace) {
  Participant publisher(local_options(domain_id(kProgressPacer)));
  ProgressPacer pacer(publisher, {{}, 1.0, 0.0}, [] { return false; });
  EXPECT_FALSE(pacer.active());
}

}  // namespace
}  // namespace atc::dds::test
