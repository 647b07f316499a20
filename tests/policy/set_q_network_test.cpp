// The relative encoder's Deep Sets network: the A/B symmetry built in, the set's order and size
// free, malformed states refused.
#include "atc/policy/set_q_network.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace atc::policy {
namespace {

Observation at(double east_m, double north_m, double alt_m, double track) {
  simulator::LatLon p =
      simulator::destination({30.0, 114.0}, east_m >= 0 ? 90.0 : 270.0, std::abs(east_m));
  p = simulator::destination(p, north_m >= 0 ? 0.0 : 180.0, std::abs(north_m));
  return {p, alt_m, 230.0, track, 0.0, "A320"};
}

SetQNetwork random_network() {
  SetQNetwork net{SetQNetworkShape{}};
  simulator::Rng rng(21);
  net.initialise(rng);
  return net;
}

Eigen::VectorXf q_of(const SetQNetwork& net, const std::vector<Observation>& traffic,
                     const std::array<ReferenceIntent, 2>& intents) {
  SetQNetwork::Activations act;
  net.forward(RelativeEncoder().encode(traffic, intents), act);
  return act.q;
}

TEST(SetQNetwork, SwappingAAndBSwapsTheirOutputs) {
  const SetQNetwork net = random_network();
  const std::vector<Observation> ab{at(0, 0, 9000, 0), at(0, 30000, 9000, 180),
                                    at(8000, 10000, 9300, 270), at(-5000, 20000, 8700, 90)};
  std::vector<Observation> ba = ab;
  std::swap(ba[0], ba[1]);
  const ReferenceIntent ia{9000.0, 30000.0, 15.0}, ib{9600.0, 80000.0, -40.0};
  const Eigen::VectorXf q = q_of(net, ab, {ia, ib}), swapped = q_of(net, ba, {ib, ia});
  ASSERT_EQ(q.size(), 40);
  EXPECT_TRUE(q.head(20).isApprox(swapped.tail(20), 1e-6F));
  EXPECT_TRUE(q.tail(20).isApprox(swapped.head(20), 1e-6F));
  EXPECT_FALSE(q.head(20).isApprox(q.tail(20), 1e-3F)) << "A and B are seen differently";
}

TEST(SetQNetwork, TheNeighboursOrderDoesNotMatterAndAnyNumberFits) {
  const SetQNetwork net = random_network();
  std::vector<Observation> traffic{at(0, 0, 9000, 0), at(0, 30000, 9000, 180)};
  for (int k = 0; k < 12; ++k)
    traffic.push_back(at(-40000 + 7000 * k, 5000 * k, 8400 + 300 * (k % 5), 30.0 * k));
  const Eigen::VectorXf q = q_of(net, traffic, {});
  std::vector<Observation> reversed = traffic;
  std::reverse(reversed.begin() + 2, reversed.end());
  EXPECT_TRUE(q.isApprox(q_of(net, reversed, {}), 1e-6F));
  const std::vector<Observation> pair_only(traffic.begin(), traffic.begin() + 2);
  EXPECT_FALSE(q.isApprox(q_of(net, pair_only, {}), 1e-3F)) << "the neighbours are seen";
}

TEST(SetQNetwork, AMalformedStateIsRefused) {
  const SetQNetwork net = random_network();
  SetQNetwork::Activations act;
  RelativeState s = RelativeEncoder().encode(
      std::vector<Observation>{at(0, 0, 9000, 0), at(0, 30000, 9000, 180)}, {});
  s.views[1].elements.clear();
  EXPECT_THROW(net.forward(s, act), std::invalid_argument);
  s.views[1].elements.assign(RelativeEncoder::kElementFeatures + 1, 0.0F);
  EXPECT_THROW(net.forward(s, act), std::invalid_argument);
  EXPECT_THROW((SetQNetwork{SetQNetworkShape{8, 13, 4, 4, 4, 4, 41}}), std::invalid_argument);
}

}  // namespace
}  // namespace atc::policy
