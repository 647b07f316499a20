// Time-shifted conflicts (docs/ICD.md "Shadow report"), as the FAA evaluates its conflict probes
// on real traffic that holds almost no losses: copies of real flights moved in time so that each
// meets another real flight at its level in a crossing, at a closest approach drawn under half
// the horizontal minimum, planned on the ground truth's own interpolation; written into the
// recording with the `shifted` table that lists them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "atc/shadow/ground_truth.hpp"
#include "atc/shadow/manoeuvres.hpp"
#include "atc/shadow/recorded_traffic.hpp"

namespace atc::shadow {

/// Copies one plan makes at most: the reserved ids and call signs number them in four digits.
inline constexpr std::size_t kMaxShiftedCopies = 9999;

/// The reserved track id of copy `number` (1 to kMaxShiftedCopies) of `original_id`: "shift",
/// the number in four digits, "/", then the original's id, cut to the IDL's 24 characters
/// ("shift0007/4CA7A8"; the number alone keeps it unique). No real id has that form: addresses
/// are six hex digits, radar ids SAC/SIC/number, the rest start "nonicao/" or are call signs of
/// at most 8 characters.
std::string shifted_track_id(std::size_t number, const std::string& original_id);

/// The reserved call sign of copy `number`: "SHFT" and the number in four digits ("SHFT0007").
/// Eight characters: never a real aircraft identification (ICAO: at most seven), so a copy never
/// takes a real flight's plan.
std::string shifted_callsign(std::size_t number);

/// What the plan is asked for.
struct TimeShiftSettings {
  std::size_t copies = 0;              ///< N, at most kMaxShiftedCopies (more: a contract failure)
  std::uint64_t seed = 0;              ///< S: the plan's one random stream
  simulator::SeparationMinima minima;  ///< the deployment's; a target is drawn in [0, H / 2)
  double max_gap_s = kMaxGapS;         ///< as the ground truth: a longer gap is not bridged
  /// Both aircraft are seen, level and without a gap from this long before the planned loss
  /// (a 10-minute look-ahead can see the conflict coming) ...
  double seen_before_s = 600.0;
  double level_after_s = 120.0;  ///< ... to this long after the planned closest approach
  /// A level: every altitude within this, plus the track's alt_quantum_m, of the level
  /// stretch's first; the same level: the two stretches' mean altitudes within this of each
  /// other. The manoeuvres' level band.
  double level_band_m = ManoeuvreRules{}.level_band_m;
};

/// One copy as planned: a row of the recording's `shifted` table.
struct ShiftedCopy {
  std::string copy_id;   ///< its reserved track id (shifted_track_id())
  std::string callsign;  ///< its reserved call sign (shifted_callsign())
  std::string original_id;
  /// The original's rows copied: those whose time_ns is in [from, to], the whole run of
  /// samples without a gap over max_gap_s around the meeting (disposes within it too).
  std::int64_t original_from_ns = 0, original_to_ns = 0;
  std::string met_id;             ///< the real flight it meets
  std::int64_t shift_ns = 0;      ///< added to each copied row's time_ns and received_ns
  double target_cpa_m = 0.0;      ///< drawn uniformly in [0, H / 2)
  double cpa_m = 0.0;             ///< planned: the ground truth's closest approach to met_id
  std::int64_t loss_time_ns = 0;  ///< planned: the loss's first grid instant (UTC ns)
  std::int64_t cpa_time_ns = 0;   ///< planned: the middle of the loss, the CPA of straight flight
  double level_m = 0.0;           ///< the met flight's level (its stretch's mean altitude)
  double crossing_deg = 0.0;      ///< the angle between the two tracks where the paths cross
  std::uint64_t seed = 0;         ///< the plan's S
};

/// Plans up to settings.copies copies on `traffic` (read_traffic() of a recording without
/// copies). Each copy is of a real flight X shifted so that it meets another real flight Y:
/// - both level (TimeShiftSettings::level_band_m) at the same level, seen without a gap from
///   seen_before_s before the planned loss to level_after_s after the planned CPA;
/// - their paths cross, the tracks 45 to 135 degrees apart where they do (simulator::
///   categorize()'s crossing);
/// - the target CPA drawn in [0, H / 2) for each copy in turn, the shift solved first on the
///   straight lines through the crossing, then by bisection on closest_approach() of the copy
///   and Y (1 s grid, the evaluation's own) to 1 ms, then rounded to the nanosecond;
/// - a plan is kept when the pair then has one loss, within the windows above, and cpa_m is
///   within Y's travel in half a grid step (as near as a 1 s grid lets two tracks come) plus
///   1 m of the target;
/// - each level stretch is copied once and met once at most.
/// The pairs of same-level stretches are tried once each in an order shuffled by the seed, so
/// the plan is the same for the same traffic and settings, another for another seed, and ends
/// with fewer copies than asked when the pairs run out. Numbered in the order planned. Pure.
std::vector<ShiftedCopy> plan_time_shift(const RecordedTraffic& traffic,
                                         const TimeShiftSettings& settings);

/// Plans the copies on the tracks of the recording `path` in `window` (plan_time_shift(): the
/// meetings, and so the copied rows, lie in it; atc-shadow run replays that window) and adds them
/// to it in one transaction: each copy's rows (recording::RecordingEditor::append_track_copy(),
/// icao24 0: a copy is not the aircraft that holds the original's address; received_ns shifted
/// with time_ns, so that every sample keeps the delay the recorder heard it with and the file's
/// data clock stays what it was for the original) and the `shifted` table, made even when no
/// copy could be planned. Returns the copies. Throws recording::RecordingError when `path` is
/// not a recording, cannot be written, or has a `shifted` table already; std::runtime_error on
/// an SQLite failure.
std::vector<ShiftedCopy> add_time_shifted_copies(const std::string& path,
                                                 const TimeShiftSettings& settings,
                                                 const recording::DataWindow& window = {});

/// The `shifted` table of the recording `path`, in the order planned; nullopt when it has none
/// (made without time shift). Throws recording::RecordingError as read_extra_table() does.
std::optional<std::vector<ShiftedCopy>> read_shifted_copies(const std::string& path);

/// Copies the `shifted` table of the recording `from` into the recording `to` (atc-shadow run
/// records the replay of `from` into `to`); false, and nothing done, when `from` has none.
/// Throws recording::RecordingError as RecordingEditor and read_extra_table() do.
bool copy_shifted_table(const std::string& from, const std::string& to);

}  // namespace atc::shadow
