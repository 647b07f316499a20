// One track per aircraft: samples of several sources that carry the same Mode S address are
// fused into the one track keyed by it. A sample goes out when it comes from the most accurate
// source heard within the window (ADS-B, then a system track, then a radar plot; among equals,
// each newer sample); the others stand by, and take over when it falls silent. The track is
// FUSED while more than one source has reported it within the window; its samples never go back
// in time. Samples without an address are not fused: they pass as they are.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "atc/icd/types.hpp"

namespace atc::surveillance {

/// How accurate a source's positions are, best first.
enum class SourceAccuracy : std::uint8_t {
  kAdsb,         ///< GNSS positions (ADS-B: CAT021, SBS-1)
  kSystemTrack,  ///< an SDPS's multi-sensor track (CAT062)
  kRadarPlot,    ///< a radar's plot (CAT048): range and azimuth errors grow with range
};

/// Not thread-safe: the gateway calls it under its publisher's lock.
class TrackFusion {
 public:
  /// `window_s`: how long (data time) a source counts as reporting a track.
  explicit TrackFusion(double window_s = 5.0, double forget_after_s = 600.0)
      : window_ns_(static_cast<std::int64_t>(window_s * 1e9)),
        forget_after_ns_(static_cast<std::int64_t>(forget_after_s * 1e9)) {}

  /// The sample `t` from sensor `sensor` (any number the caller gives each sensor: a source, or
  /// a radar or system within an ASTERIX source) makes, if any: `t` itself,
  /// marked FUSED, its call sign filled from another source when it has none; nullopt when a more
  /// accurate source reports the track, or when `t` is not newer than the track's last sample.
  std::optional<icd::Track> admit(const icd::Track& t, std::uint64_t sensor,
                                  SourceAccuracy accuracy);

  /// Sensor `sensor` ended track `track_id`: true when no other sensor reports it (end the
  /// instance), false while another does (it goes on).
  bool end(const std::string& track_id, std::uint64_t sensor);

  /// The fused tracks remembered.
  std::size_t tracks() const { return tracks_.size(); }

 private:
  struct Contribution {
    std::uint64_t sensor = 0;
    SourceAccuracy accuracy = SourceAccuracy::kRadarPlot;
    std::int64_t time_ns = 0;
    std::string callsign;
  };
  struct Fused {
    std::vector<Contribution> sources;
    std::int64_t published_ns = 0;  ///< the newest sample that went out (0: none)
  };
  void forget_silent(std::int64_t now_ns);

  std::int64_t window_ns_;
  std::int64_t forget_after_ns_;
  std::unordered_map<std::string, Fused> tracks_;
  std::int64_t newest_ns_ = 0;
  std::uint32_t since_forget_ = 0;
};

}  // namespace atc::surveillance
