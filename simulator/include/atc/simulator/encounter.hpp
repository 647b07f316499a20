// Designed encounters: two aircraft converging on a point at a chosen angle, for hand-made
// scenario sets (the learning test's head-on pairs, the designed evaluation set).
#pragma once

#include <string>

#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/scenario.hpp"

namespace atc::simulator {

/// Aircraft A flies `track_a_deg` over `centre`, B flies track_a_deg + `angle_deg`; each level at
/// its altitude (or changing level to its cleared altitude) at its type's scheduled speed, both
/// passing the centre `t_centre_s` after the start. Routes: a fix 60 km before the start, the
/// centre, a fix 250 km beyond it (TO waypoint: the centre).
struct EncounterSpec {
  std::string id = "encounter";
  LatLon centre{30.0, 114.0};
  double track_a_deg = 0.0;
  double angle_deg = 180.0;  ///< 0 same track (B then starts `trail_m` behind A), 180 head-on
  double trail_m = 0.0;      ///< same-track only: B's extra distance behind the centre
  std::string type_a = "A320", type_b = "A320";
  double alt_a_m = 9200.0, alt_b_m = 9200.0;
  double cleared_a_m = 9200.0, cleared_b_m = 9200.0;
  double t_centre_s = 330.0;
};

/// The scenario of the encounter, its conflict (A, B, the first predicted loss of separation
/// and its category) found by prediction. @throws std::invalid_argument if the pair, so placed,
/// never loses separation within 600 s or a type is unknown.
Scenario make_encounter(const EncounterSpec& spec);

}  // namespace atc::simulator
