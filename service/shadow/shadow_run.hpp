// atc-shadow run: the service beside a real feed in fast time, on a private loopback domain.
// The gateway's tracks of the sources are recorded first (paced by the recorder); time-shifted
// copies, if asked for, join them; that recording is then replayed into a real atc-advisor
// (paced by it, or at a rate) while atc-record records every topic; the result is evaluated.
#pragma once

#include <atomic>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "atc/simulator/separation_minima.hpp"

namespace atc::shadow {

struct ShadowRunOptions {
  std::vector<std::string> sources;  ///< as atc-gateway takes them
  std::string gateway_config;        ///< atc-gateway --config, "" for none
  std::string sbs_timezone;          ///< atc-gateway --sbs-timezone, "" for its default
  std::string out_dir;
  std::string advisor_config;           ///< atc-advisor --config, "" for its own search
  std::optional<std::string> model;     ///< atc-advisor --model; "" = --no-model
  std::optional<std::string> from, to;  ///< the window replayed, ISO 8601 UTC
  std::optional<double> rate;           ///< the advisor's feed at R times real time
  std::size_t time_shift = 0;           ///< N copies (0: none)
  std::uint64_t shift_seed = 0;
  simulator::SeparationMinima minima;  ///< the advisor's: the copies' targets are drawn by them
  int domain = 0;
  std::string profile = "local-shm";
  std::string bin_dir;  ///< where atc-gateway, atc-record, atc-replay and atc-advisor are
};

/// Runs the programs and returns what the run did (its stages' summaries: the gateway's
/// published samples, the replay's, the rows recorded, the copies planned, wall times). Throws
/// std::runtime_error when a program fails or a sample is lost between two of them (naming the
/// counts and the logs in out_dir), common::InputError for a bad source or configuration (as the
/// program that found it said).
nlohmann::ordered_json run_shadow(const ShadowRunOptions& options, const std::atomic<bool>& stop);

}  // namespace atc::shadow
