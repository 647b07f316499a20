// atc-replay's run: a recording's rows republished on their data clock, each with its topic's
// ICD QoS; a disposed row disposes its instance.
#pragma once

#include <atomic>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atc/dds/participant.hpp"
#include "atc/dds/topics.hpp"
#include "atc/recording/recording_reader.hpp"

namespace atc::service::record {

struct ReplayOptions {
  std::vector<dds::Topic> topics;  ///< in the ICD's order, none twice
  recording::DataWindow window;
  double rate = 1.0;             ///< times real time
  bool fast = false;             ///< no pacing
  std::size_t wait_readers = 0;  ///< start once each topic has this many readers (10 s at most)
  /// --paced-by, --pace-margin: a row goes only when the programs named have done their work on
  /// what came before (docs/ICD.md, "Pacing"); with fast, as fast as they allow.
  std::vector<std::string> paced_by;
  double pace_margin_s = 1.0;
};

/// Republishes the rows of `options.topics` in the window, in data time order, the first at
/// once and each later one at its data time / rate (or at once with fast), and with paced_by no
/// sooner than those programs allow (the last row's then waited for, too). Returns the summary:
/// per topic the samples written and the instances disposed, the samples a writer refused, the
/// data time of the first and last row, the pacing's stalls, and wall_s. Throws RecordingError on a
/// row that cannot be read, dds::DdsError when a writer cannot be made.
nlohmann::ordered_json run_replay(const dds::Participant& participant,
                                  const recording::RecordingReader& recording,
                                  const ReplayOptions& options, const std::atomic<bool>& stop);

}  // namespace atc::service::record
