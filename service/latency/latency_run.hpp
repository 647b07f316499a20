// atc-latency's run: the traffic published over DDS, each advisory timed from its trigger
// sample, the report.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "advisor_process.hpp"

namespace atc::service::latency {

/// The command line's choices (atc-latency --help).
struct LatencyOptions {
  std::size_t aircraft = 0;
  double update_hz = 1.0;
  double duration_s = 60.0;
  double warmup_s = 10.0;
  std::string profile = "local";
  bool attach = false;
  std::optional<std::int64_t> domain;
  std::string advisor = sibling_advisor_path();
  std::string model, config;
  std::uint64_t seed = 1;
  bool json = false;
  std::string out;  ///< CSV of the counted advisories, when given
};

/// What is wrong with the options, naming the option; empty when nothing is.
std::string usage_error(const LatencyOptions& o);

/// Starts atc-advisor (unless o.attach), publishes the traffic, measures until o.duration_s
/// after the warm-up or `stop`, prints the report (--json) and returns the exit code: 0, or 1 when
/// the service did not answer or exited with an error. Throws common::InputError for an --out
/// that cannot be written, std::invalid_argument for traffic settings it cannot lay out.
int run_latency(const LatencyOptions& o, const std::atomic<bool>& stop);

}  // namespace atc::service::latency
