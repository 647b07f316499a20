// atc-record's run: every chosen topic read with its ICD QoS on its own thread, each sample a row
// of the recording, committed twice a second.
#pragma once

#include <atomic>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atc/dds/participant.hpp"
#include "atc/dds/topics.hpp"
#include "atc/recording/recording_writer.hpp"

namespace atc::service::record {

struct RecordOptions {
  std::vector<dds::Topic> topics;  ///< in the ICD's order, none twice
  double duration_s = 0.0;         ///< wall seconds; 0: until `stop`
  double commit_interval_s = 0.5;  ///< at most this long between commits
  /// Its atm/health instance: processed_through_ns is the newest data time of the samples taken
  /// (atm/health's aside), so that a publisher can be paced by the recorder (--paced-by); its own
  /// health samples are not recorded.
  std::string instance = "atc-record";
  /// Between its health reports of each second, its progress is published at most this often
  /// (at once when it passes a data second).
  double progress_interval_s = 0.02;
};

/// Records until the duration has passed or `stop` is set, then commits the rest. Returns the
/// summary: per topic the samples received (data, and disposes and unregisters of instances
/// seen with data) and the rows committed (the same unless a row was lost), the state changes
/// of instances not seen with data (not recorded: nothing says which instance they were; an
/// unregister after a dispose is one), and wall_s. Throws std::runtime_error when the recording
/// cannot be written (a full disk), dds::DdsError when a reader cannot be made.
nlohmann::ordered_json run_record(const dds::Participant& participant,
                                  recording::RecordingWriter& writer, const RecordOptions& options,
                                  const std::atomic<bool>& stop);

}  // namespace atc::service::record
