// The DDS edge of atc-advisor: tracks, flight plans and clearances in; conflicts, advisories and
// health out, as the engine takes and gives them.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "atc/dds/participant.hpp"
#include "atc/icd/types.hpp"
#include "atc/service/track_picture.hpp"

namespace atc::service::advisor {

/// What the readers had waiting.
struct InputBatch {
  std::vector<TrackSample> tracks;
  /// Tracks disposed, or whose writer is gone, each with the number of `tracks` samples taken
  /// before its end: the two are handled in the order they came (a scenario's tracks end
  /// before the next one's first samples, which must find the picture empty).
  std::vector<std::pair<std::size_t, std::string>> tracks_ended;
  std::vector<icd::FlightPlan> plans;
  std::vector<std::string> plans_ended;
  std::vector<icd::Clearance> clearances;
  std::vector<std::string> clearances_ended;
  /// Track samples the reader refused since the last take: a string over its bound.
  std::uint64_t tracks_too_long = 0;
};

/// How many writers each input topic's reader is matched with (the feeds connected).
struct InputLinks {
  std::size_t tracks = 0, plans = 0, clearances = 0;
  bool operator==(const InputLinks&) const = default;
};

/// Readers and writers on one participant. Nothing runs on DDS threads: take() waits on the
/// track reader's wait-set from the caller's thread. Not thread-safe except wake().
class AdvisorDds {
 public:
  /// Throws dds::DdsError.
  explicit AdvisorDds(const dds::ParticipantOptions& options);
  ~AdvisorDds();
  AdvisorDds(const AdvisorDds&) = delete;
  AdvisorDds& operator=(const AdvisorDds&) = delete;

  /// Waits up to `timeout` for a track sample, then takes what waits on all three topics.
  InputBatch take(std::chrono::milliseconds timeout);
  void wake();
  InputLinks links() const;

  /// Writes (or ends, state ENDED: written, then disposed and unregistered) one conflict or
  /// advisory. False, with the reason on stderr, when a sample is refused (a string over its
  /// bound).
  bool publish(const icd::Conflict& conflict);
  bool publish(const icd::Advisory& advisory);
  bool publish(const icd::ServiceHealth& health);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace atc::service::advisor
