// Synthetic airway networks for any region, shaped like the real airways of China.
#pragma once

#include "atc/simulator/random.hpp"
#include "atc/simulator/route_network.hpp"
#include "atc/simulator/units.hpp"

namespace atc::simulator {

/// Shape of a generated network. The defaults put the medians of leg length and crossing angle
/// close to those of the real airways of China (see tests/simulator/route_network_test.cpp).
struct AirwayGeneratorConfig {
  Region region = kChinaRegion;
  /// Typical distance between neighbouring junctions (VOR-like hubs where airways meet), m.
  double hub_spacing_m = 260.0e3;
  /// Mean length of a leg between consecutive fixes before crossing points split it, m.
  double leg_m = 80.0e3;
  /// An airway goes on through a hub along the straightest free link if it turns at most this, deg.
  double max_turn_deg = 40.0;
  /// Probability that an airway with no free link ahead goes on along a link that another airway
  /// already flies (at most three links in a row): shared trunk segments, as in real networks.
  double shared_link_probability = 0.9;
  /// Probability that an airway of three legs or more gets a parallel track.
  double parallel_fraction = 0.12;
  /// Lateral separation of a parallel track from its airway, m.
  double parallel_min_m = nm_to_m(10.0);
  double parallel_max_m = nm_to_m(20.0);
};

/// Generates a network inside `config.region`: hubs spread at random with a minimum spacing,
/// linked to their natural neighbours (a relaxed Gabriel graph), the links chained into airways
/// that go on straight through hubs (sometimes sharing a link with another airway); links are
/// divided into legs by named fixes (5 letters, unique in the network; designators like "A461",
/// unique too); some airways get a parallel track 10 to 20 nm abeam; wherever two legs cross, a fix
/// is inserted into both airways, so that airways share fixes where they cross. Deterministic: the
/// same config and generator state give the same network.
/// @throws std::invalid_argument for a config with non-positive spacings or min above max.
RouteNetwork generate_airways(const AirwayGeneratorConfig& config, Rng& rng);

}  // namespace atc::simulator
