// The relative state encoder (PAPER_NOTES, State: the second encoder it allows): each aircraft of
// the pair in turn as the reference, its own state and intent, and every other aircraft near it
// as an element of a set, in the reference aircraft's track frame.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "atc/policy/grid_encoder.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::policy {

/// What a pair aircraft intends, as far as the encoder reads it (its plan and the commands in
/// force), from intent_of().
struct ReferenceIntent {
  double cleared_alt_m = 0.0;
  double to_waypoint_m = 0.0;  ///< great-circle distance to the active (TO) waypoint
  double turn_deg = 0.0;       ///< turn at that waypoint onto the next leg, (-180, 180], + right
};

/// The intent of a pair aircraft. A last waypoint has no turn (0).
ReferenceIntent intent_of(const simulator::TrafficAircraft& aircraft);

/// One reference aircraft's view: its own features and one row per element.
struct RelativeView {
  std::vector<float> own;       ///< kOwnFeatures values
  std::vector<float> elements;  ///< count() rows of kElementFeatures values, the partner first
  std::size_t count() const;
};

/// The relative state: A as the reference, then B.
struct RelativeState {
  std::array<RelativeView, 2> views;
};

/// The relative encoder. For each pair aircraft R (the reference) in turn, in R's local frame
/// rotated to R's track (x along track, y to its right):
///   own features (kOwnFeatures):
///     0 altitude (h - 9000 m) / 3000 m          1 ground speed (gs - 210 m/s) / 110 m/s
///     2 vertical speed vs / 20 m/s, in [-1, 1]  3 cleared level - h, / 1500 m, in [-2, 2]
///     4 distance to the active waypoint / 100 km, in [0, 2]
///     5, 6 sine and cosine of the turn at that waypoint
///     7 type: (index in the performance table + 1) / (number of types + 1); unknown 1
///   one element per other aircraft (the partner always; a neighbour when within kRange_m
///   horizontally and kLevelRange_m vertically), kElementFeatures:
///     0 partner 1, neighbour 0
///     1 level difference (h - h_R) / 600 m, in [-5, 5]
///     2, 3 along- and cross-track position / 50 km
///     4, 5 relative velocity along and across R's track / 250 m/s
///     6 relative vertical speed / 20 m/s, in [-2, 2]
///     7, 8 sine and cosine of the relative track
///     9 straight-line closest approach time / 600 s, in [0, 1] (0: diverging now)
///     10 its horizontal distance / 50 km, in [0, 4]
///     11 its vertical distance (level difference + relative vertical speed x time) / 600 m, in
///        [-5, 5]
///     12 horizontal distance now / 50 km, in [0, 4]
/// The partner is the first element; neighbours follow in traffic order (the network pools them
/// without regard to order). Pure; thread-safe.
class RelativeEncoder {
 public:
  static constexpr std::size_t kOwnFeatures = 8;
  static constexpr std::size_t kElementFeatures = 13;
  static constexpr double kRange_m = 150000.0;
  static constexpr double kLevelRange_m = 3000.0;
  static constexpr double kHorizon_s = 600.0;

  explicit RelativeEncoder(
      const simulator::PerformanceTable& types = simulator::PerformanceTable::builtin());

  /// Encodes the traffic (the pair first: A, B) with the pair's intents.
  RelativeState encode(std::span<const Observation> traffic,
                       const std::array<ReferenceIntent, 2>& intents) const;
  std::string name() const { return "relative-v1"; }

 private:
  void encode_view(std::span<const Observation> traffic, std::size_t reference,
                   const ReferenceIntent& intent, RelativeView& view) const;
  const simulator::PerformanceTable* types_;
};

}  // namespace atc::policy
