// Compute-time percentiles over the last minute and the degraded verdict of atm/health.
#include "atc/service/service_health.hpp"

#include <cmath>
#include <vector>

#include "atc/common/quantile.hpp"

namespace atc::service {

void ComputeTimes::add(std::int64_t wall_ns, std::uint32_t compute_us) {
  samples_.emplace_back(wall_ns, compute_us);
  forget_before(wall_ns - kWindowNs);
}

void ComputeTimes::forget_before(std::int64_t wall_ns) {
  while (!samples_.empty() && samples_.front().first < wall_ns) samples_.pop_front();
}

std::optional<std::uint32_t> ComputeTimes::quantile(double q, std::int64_t wall_ns) {
  forget_before(wall_ns - kWindowNs);
  if (samples_.empty()) return std::nullopt;
  std::vector<std::uint32_t> v;
  v.reserve(samples_.size());
  for (const auto& s : samples_) v.push_back(s.second);
  return common::nearest_rank(std::move(v), q);
}

HealthMonitor::HealthMonitor(bool model_loaded, double input_timeout_s,
                             std::uint32_t compute_budget_us)
    : model_loaded_(model_loaded),
      input_timeout_s_(input_timeout_s),
      budget_us_(compute_budget_us) {}

HealthVerdict HealthMonitor::evaluate(std::int64_t wall_ns, std::int64_t last_accepted_wall_ns,
                                      std::optional<std::uint32_t> p99_us) {
  if (p99_us && *p99_us > budget_us_) {
    if (!over_budget_since_ns_) over_budget_since_ns_ = wall_ns;
  } else {
    over_budget_since_ns_.reset();
  }
  if (!model_loaded_) return {HealthState::kDegraded, "no model"};
  if (last_accepted_wall_ns == 0) return {HealthState::kStarting, ""};
  const double silent_s = static_cast<double>(wall_ns - last_accepted_wall_ns) * 1e-9;
  if (silent_s >= input_timeout_s_)
    return {HealthState::kDegraded,
            "no input for " + std::to_string(std::lround(input_timeout_s_)) + " s"};
  if (over_budget_since_ns_ && wall_ns - *over_budget_since_ns_ >= ComputeTimes::kWindowNs)
    return {HealthState::kDegraded, "p99 over budget"};
  return {HealthState::kRunning, ""};
}

}  // namespace atc::service
