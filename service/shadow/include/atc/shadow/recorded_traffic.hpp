// A recording's tracks as the ground truth reads them: one FlownTrack per track id, in data time,
// its manoeuvres, and what the traffic amounts to (flights, samples, flight hours).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "atc/recording/recording_reader.hpp"
#include "atc/shadow/data_clock.hpp"
#include "atc/shadow/ground_truth.hpp"
#include "atc/shadow/manoeuvres.hpp"
#include "atc/simulator/state_detection.hpp"

namespace atc::shadow {

/// A gap between two samples of a track longer than this is not bridged (docs/ICD.md, "Shadow
/// report": positions are interpolated to 1 s between samples, gaps over 30 s are not).
inline constexpr double kMaxGapS = 30.0;

struct RecordedTraffic {
  std::int64_t epoch_ns = 0;       ///< t_s = 0: the first real sample's data time (0 if none)
  std::vector<FlownTrack> tracks;  ///< the real tracks, sorted by id; samples in data time order
  /// The time-shifted copies' tracks (time_shift.hpp), sorted by id: in none of the figures of
  /// the traffic, nor in states and manoeuvres.
  std::vector<FlownTrack> copies;
  /// tracks[i]'s samples with their velocities (t_s on the same epoch), for extrapolation and
  /// the manoeuvres seen
  std::vector<std::vector<simulator::StateVector>> states;
  /// tracks[i]'s manoeuvres seen (manoeuvres_of(states[i])), found once for every alert
  std::vector<std::vector<Manoeuvre>> manoeuvres;
  std::uint64_t track_samples = 0;  ///< real rows read (disposes are not samples)
  /// The recording's data clock, from these rows, the copies' too: the recorder heard them as
  /// it heard the others.
  DataClock clock{{}};
};

/// The `tracks` rows of `recording` in `window`, those of the ids in `copy_ids` (the recording's
/// time-shifted copies) apart in RecordedTraffic::copies. A track's alt_quantum_m is the
/// coarsest its samples report (a fused track mixes sources). Throws recording::RecordingError
/// as the reader does.
RecordedTraffic read_traffic(const recording::RecordingReader& recording,
                             const recording::DataWindow& window = {},
                             const std::set<std::string>& copy_ids = {});

/// The last of `states` (in time order) at or before t_s, or nullptr.
const simulator::StateVector* last_at_or_before(const std::vector<simulator::StateVector>& states,
                                                double t_s);

/// The index of the track `id` in traffic.tracks, or nullopt.
std::optional<std::size_t> track_index(const RecordedTraffic& traffic, const std::string& id);

/// The hours the tracks were seen: each track's time from its first sample to its last, less
/// the gaps over max_gap_s.
double flight_hours(const std::vector<FlownTrack>& tracks, double max_gap_s = kMaxGapS);

}  // namespace atc::shadow
