// atc-latency's bookkeeping: which advisories count, which are republications, warm-up,
// excluded or ends, and nearest-rank percentiles.
#include "latency_record.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace atc::service::latency {
namespace {

constexpr std::int64_t kMs = 1'000'000;

ReceivedAdvisory heard(const std::string& conflict, const std::string& track, std::int64_t time_ns,
                       std::int64_t received_ns) {
  ReceivedAdvisory a;
  a.conflict_id = conflict;
  a.trigger_track_id = track;
  a.trigger_time_ns = time_ns;
  a.received_ns = received_ns;
  a.first_verified = true;
  a.any_verified = true;
  return a;
}

TEST(LatencyRecord, PublishLogFindsOnlyWhatWasSent) {
  PublishLog log;
  log.add("A", 100, 5'000);
  log.add("A", 200, 6'000);
  EXPECT_EQ(log.sent_ns("A", 200), 6'000);
  EXPECT_FALSE(log.sent_ns("A", 150).has_value());
  EXPECT_FALSE(log.sent_ns("B", 100).has_value());
  EXPECT_EQ(log.size(), 2U);
}

TEST(LatencyRecord, PercentilesAreNearestRank) {
  std::vector<double> v;
  for (int i = 1; i <= 200; ++i) v.push_back(i);
  const Percentiles p = percentiles_of(v);
  EXPECT_EQ(p.count, 200U);
  EXPECT_DOUBLE_EQ(p.p50_us, 100.0);
  EXPECT_DOUBLE_EQ(p.p99_us, 198.0);
  EXPECT_DOUBLE_EQ(p.max_us, 200.0);
  EXPECT_EQ(percentiles_of({}).count, 0U);
}

TEST(LatencyRecord, EachAdvisoryIsClassified) {
  PublishLog log;
  const std::int64_t from = 10'000 * kMs;   // the measured window starts here (data time)
  log.add("A", 9'000 * kMs, 1'000 * kMs);   // a warm-up trigger
  log.add("A", 11'000 * kMs, 2'000 * kMs);  // triggers two advisories
  log.add("B", 11'500 * kMs, 3'000 * kMs);
  std::vector<ReceivedAdvisory> h{
      heard("A~B", "A", 9'000 * kMs, 1'002 * kMs),   // warm-up
      heard("A~B", "A", 11'000 * kMs, 2'003 * kMs),  // counted: 3 ms
      heard("A~C", "A", 11'000 * kMs, 2'005 * kMs),  // counted: another advisory, 5 ms
      heard("A~B", "A", 11'000 * kMs, 2'100 * kMs),  // republication: 100 ms
      heard("B~C", "B", 11'500 * kMs, 3'004 * kMs),  // counted: 4 ms, first not verified
      heard("X~Y", "X", 11'000 * kMs, 2'010 * kMs),  // not ours: excluded
      heard("A~D", "", 0, 2'010 * kMs),              // no trigger: excluded
  };
  h[4].first_verified = false;
  h[2].compute_us = 700;
  ReceivedAdvisory ended = heard("A~B", "A", 11'000 * kMs, 2'200 * kMs);
  ended.ended = true;
  h.push_back(ended);

  const LatencyFigures f = analyse(log, h, from);
  EXPECT_EQ(f.latency.count, 3U);
  EXPECT_DOUBLE_EQ(f.latency.p50_us, 4'000.0);
  EXPECT_DOUBLE_EQ(f.latency.max_us, 5'000.0);
  EXPECT_EQ(f.republication.count, 1U);
  EXPECT_DOUBLE_EQ(f.republication.max_us, 100'000.0);
  EXPECT_EQ(f.warmup, 1U);
  EXPECT_EQ(f.excluded, 2U);
  EXPECT_EQ(f.ended, 1U);
  EXPECT_EQ(f.first_verified, 2U);
  EXPECT_EQ(f.verified_not_first, 1U);
  // The counted ones, as heard: what --out writes.
  ASSERT_EQ(f.measured.size(), 3U);
  EXPECT_EQ(f.measured[1].conflict_id, "A~C");
  EXPECT_EQ(f.measured[1].trigger_track_id, "A");
  EXPECT_EQ(f.measured[1].trigger_time_ns, 11'000 * kMs);
  EXPECT_EQ(f.measured[1].sent_ns, 2'000 * kMs);
  EXPECT_EQ(f.measured[1].received_ns, 2'005 * kMs);
  EXPECT_EQ(f.measured[1].compute_us, 700U);
  EXPECT_EQ(f.measured[2].conflict_id, "B~C");
}

}  // namespace
}  // namespace atc::service::latency
