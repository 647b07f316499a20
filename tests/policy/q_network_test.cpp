// The Q-network's sparse forward pass against a dense reference, dueling, and its tensors.
#include "atc/policy/q_network.hpp"

#include <gtest/gtest.h>

#include "atc/simulator/geodesy.hpp"

namespace atc::policy {
namespace {

// A state of 30 aircraft around 30N 114E, encoded by the grid encoder.
SparseState thirty_aircraft() {
  std::vector<Observation> traffic;
  traffic.reserve(30);
  for (int i = 0; i < 30; ++i) {
    const simulator::LatLon p =
        simulator::destination({30.0, 114.0}, 12.0 * i, 2500.0 * i + 3000.0);
    traffic.push_back(
        {p, 8000.0 + 150.0 * i, 200.0 + 3.0 * i, 11.0 * i, (i % 5) - 2.0, i % 3 ? "A320" : "B738"});
  }
  return GridEncoder().encode(traffic, 0, 1);
}

Eigen::VectorXf relu(const Eigen::VectorXf& x) { return x.cwiseMax(0.0f); }

// The same network evaluated densely on the 64,000-element input.
Eigen::VectorXf dense_reference(const QNetwork& net, const SparseState& s, bool advantage_only) {
  Eigen::VectorXf x = Eigen::VectorXf::Zero(static_cast<Eigen::Index>(net.shape().inputs));
  for (std::size_t k = 0; k < s.index.size(); ++k)
    x(static_cast<Eigen::Index>(s.index[k])) = s.value[k];
  const auto l = net.layers();
  const auto tower = [&](std::size_t first) {
    const Eigen::VectorXf h1 = relu(l[first]->weights.transpose() * x + l[first]->bias);
    const Eigen::VectorXf h2 = relu(l[first + 1]->weights.transpose() * h1 + l[first + 1]->bias);
    return Eigen::VectorXf(l[first + 2]->weights.transpose() * h2 + l[first + 2]->bias);
  };
  Eigen::VectorXf q = tower(0);
  if (net.shape().dueling && !advantage_only) q.array() += tower(3)(0) - q.mean();
  return q;
}

TEST(QNetwork, SparseForwardEqualsTheDenseNetwork) {
  QNetwork net(QNetworkShape{});
  simulator::Rng rng(5);
  net.initialise(rng);
  const SparseState s = thirty_aircraft();
  ASSERT_GT(s.index.size(), 100u);
  QNetwork::Activations act;
  net.forward(s, act);
  const Eigen::VectorXf ref = dense_reference(net, s, false);
  ASSERT_EQ(act.q.size(), 40);
  for (Eigen::Index i = 0; i < 40; ++i)
    EXPECT_NEAR(act.q(i), ref(i), 1e-5f * (1.0f + std::abs(ref(i)))) << i;
  EXPECT_GT(act.q.cwiseAbs().maxCoeff(), 1e-3f);  // a trivial all-zero network would pass the above
}

TEST(QNetwork, DuelingAddsTheValueToTheCentredAdvantages) {
  QNetworkShape shape;
  shape.dueling = true;
  QNetwork net(shape);
  simulator::Rng rng(6);
  net.initialise(rng);
  ASSERT_EQ(net.layers().size(), 6u);
  const SparseState s = thirty_aircraft();
  QNetwork::Activations act;
  net.forward(s, act);
  const Eigen::VectorXf ref = dense_reference(net, s, false);
  const Eigen::VectorXf advantage = dense_reference(net, s, true);
  for (Eigen::Index i = 0; i < 40; ++i)
    EXPECT_NEAR(act.q(i), ref(i), 1e-5f * (1.0f + std::abs(ref(i)))) << i;
  // The advantages are centred: Q - A is the same for every action.
  const Eigen::VectorXf diff = act.q - advantage;
  EXPECT_NEAR(diff.maxCoeff() - diff.minCoeff(), 0.0f, 1e-4f);
}

TEST(QNetwork, InitialisationIsSeededAndGlorotBounded) {
  QNetwork a(QNetworkShape{}), b(QNetworkShape{}), c(QNetworkShape{});
  simulator::Rng r1(9), r2(9), r3(10);
  a.initialise(r1);
  b.initialise(r2);
  c.initialise(r3);
  EXPECT_TRUE(a.layers()[1]->weights.isApprox(b.layers()[1]->weights, 0.0f));
  EXPECT_FALSE(a.layers()[1]->weights.isApprox(c.layers()[1]->weights));
  const float limit = std::sqrt(6.0f / (64000.0f + 64.0f));
  EXPECT_LE(a.layers()[0]->weights.cwiseAbs().maxCoeff(), limit);
}

TEST(QNetwork, TensorsRoundTripThroughTheModelFile) {
  QNetworkShape shape;
  shape.dueling = true;
  QNetwork net(shape);
  simulator::Rng rng(7);
  net.initialise(rng);
  const std::vector<std::uint8_t> bytes = serialize({{{"encoder", "grid"}}, net.to_tensors()});
  const Model back = parse(bytes, "net.bin");
  const QNetwork loaded = QNetwork::from_tensors(shape, back.tensors, "net.bin");
  const SparseState s = thirty_aircraft();
  QNetwork::Activations x, y;
  net.forward(s, x);
  loaded.forward(s, y);
  EXPECT_EQ(x.q, y.q);
}

TEST(QNetwork, MismatchedTensorsAreRefusedWithTheirNames) {
  QNetwork net(QNetworkShape{});
  const std::vector<Tensor> tensors = net.to_tensors();
  QNetworkShape other;
  other.outputs = 58;  // the paper's text says 29 per aircraft
  try {
    (void)QNetwork::from_tensors(other, tensors, "net.bin");
    FAIL() << "no error";
  } catch (const ModelFileError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("net.bin"), std::string::npos) << what;
    EXPECT_NE(what.find("dense3/w"), std::string::npos) << what;
  }
  QNetworkShape dueling;
  dueling.dueling = true;
  EXPECT_THROW((void)QNetwork::from_tensors(dueling, tensors, "net.bin"), ModelFileError);
}

}  // namespace
}  // namespace atc::policy
