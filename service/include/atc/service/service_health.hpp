// What atm/health says (ICD ServiceHealth; DESIGN.md, Health): the compute-time percentiles of
// the last minute and whether the service is degraded, and why.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "atc/icd/types.hpp"

namespace atc::service {

using icd::HealthState;

/// The compute time (sample arrival to done) of each processed sample, kept for one minute of
/// wall time.
class ComputeTimes {
 public:
  static constexpr std::int64_t kWindowNs = 60'000'000'000;

  void add(std::int64_t wall_ns, std::uint32_t compute_us);
  /// The q-quantile (nearest rank) of the samples within the minute before wall_ns; nullopt
  /// when there are none.
  std::optional<std::uint32_t> quantile(double q, std::int64_t wall_ns);
  std::size_t size() const { return samples_.size(); }

 private:
  void forget_before(std::int64_t wall_ns);
  std::deque<std::pair<std::int64_t, std::uint32_t>> samples_;
};

struct HealthVerdict {
  HealthState state = HealthState::kRunning;
  std::string reason;  ///< why degraded: "no model", "no input for 10 s", "p99 over budget"
};

/// Degraded, with the first reason that applies: no model (search only), no accepted sample for
/// input_timeout_s of wall time, or the p99 compute time over budget for a whole minute.
/// Starting until the first sample is accepted. Not thread-safe.
class HealthMonitor {
 public:
  HealthMonitor(bool model_loaded, double input_timeout_s, std::uint32_t compute_budget_us);
  /// wall_ns: now; last_accepted_wall_ns: 0 if no sample was ever accepted; p99_us: the last
  /// minute's, if any.
  HealthVerdict evaluate(std::int64_t wall_ns, std::int64_t last_accepted_wall_ns,
                         std::optional<std::uint32_t> p99_us);

 private:
  bool model_loaded_;
  double input_timeout_s_;
  std::uint32_t budget_us_;
  std::optional<std::int64_t> over_budget_since_ns_;
};

}  // namespace atc::service
