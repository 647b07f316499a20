// atc-advisor's loop on its own thread: DDS input to the engine, the engine's output to DDS,
// health once a second, until stopped.
#pragma once

#include <atomic>
#include <optional>
#include <string>

#include "atc/policy/policy.hpp"
#include "atc/service/advisor_config.hpp"

namespace atc::service::advisor {

/// Runs until `stop` is set (checked at least every 100 ms); returns the exit code. `policy`
/// may be empty (search only, health degraded "no model"); `fast_time`: the feed is replayed
/// faster than real time (EngineSettings::fast_time). Throws dds::DdsError when the
/// participant or an endpoint cannot be created.
int run_advisor(const AdvisorConfig& config, const std::optional<policy::Policy>& policy,
                const std::string& model_id, bool fast_time, const std::atomic<bool>& stop);

}  // namespace atc::service::advisor
