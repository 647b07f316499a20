// atm/health's percentiles and degraded verdict.
#include "atc/service/service_health.hpp"

#include <gtest/gtest.h>

namespace atc::service {
namespace {

constexpr std::int64_t kS = 1'000'000'000;
constexpr std::int64_t kT = 1'750'000'000 * kS;

TEST(ServiceHealth, PercentilesCoverTheLastMinuteOnly) {
  ComputeTimes times;
  EXPECT_FALSE(times.quantile(0.5, kT));
  for (std::uint32_t us = 1; us <= 100; ++us) times.add(kT + us * kS / 10, us);
  EXPECT_EQ(times.quantile(0.5, kT + 10 * kS), 50U);
  EXPECT_EQ(times.quantile(0.99, kT + 10 * kS), 99U);
  EXPECT_EQ(times.quantile(1.0, kT + 10 * kS), 100U);
  // 65 s later only the samples of the last minute count (those from 5 s to 10 s).
  EXPECT_EQ(times.quantile(0.0, kT + 65 * kS), 50U);
  EXPECT_FALSE(times.quantile(0.5, kT + 200 * kS));
}

TEST(ServiceHealth, DegradedWithTheReasonThatApplies) {
  HealthMonitor no_model(false, 10.0, 20000);
  EXPECT_EQ(no_model.evaluate(kT, kT, 100).reason, "no model");

  HealthMonitor h(true, 10.0, 20000);
  EXPECT_EQ(h.evaluate(kT, 0, std::nullopt).state, HealthState::kStarting);
  EXPECT_EQ(h.evaluate(kT, kT, 100).state, HealthState::kRunning);
  const HealthVerdict silent = h.evaluate(kT + 10 * kS, kT, 100);
  EXPECT_EQ(silent.state, HealthState::kDegraded);
  EXPECT_EQ(silent.reason, "no input for 10 s");
}

TEST(ServiceHealth, OverBudgetForAWholeMinuteIsDegraded) {
  HealthMonitor h(true, 10.0, 20000);
  EXPECT_EQ(h.evaluate(kT, kT, 25000).state, HealthState::kRunning);  // over since now
  EXPECT_EQ(h.evaluate(kT + 59 * kS, kT + 59 * kS, 25000).state, HealthState::kRunning);
  const HealthVerdict over = h.evaluate(kT + 60 * kS, kT + 60 * kS, 25000);
  EXPECT_EQ(over.state, HealthState::kDegraded);
  EXPECT_EQ(over.reason, "p99 over budget");
  EXPECT_EQ(h.evaluate(kT + 61 * kS, kT + 61 * kS, 1000).state, HealthState::kRunning);
  EXPECT_EQ(h.evaluate(kT + 62 * kS, kT + 62 * kS, 25000).state, HealthState::kRunning);
}

}  // namespace
}  // namespace atc::service
