// Finite-difference check of the Q-network's back-propagation (plain and dueling).
#include <gtest/gtest.h>

#include <cmath>

#include "atc/policy/q_network.hpp"

namespace atc::policy {
namespace {

SparseState small_state() {
  SparseState s;
  s.index = {2, 7, 8, 15, 29};
  s.value = {0.9f, 0.3f, 0.6f, 1.0f, 0.45f};
  return s;
}

// 0.5 |q - target|^2, in double.
double loss(const QNetwork& net, const SparseState& s, const Eigen::VectorXf& target) {
  QNetwork::Activations act;
  net.forward(s, act);
  return 0.5 * (act.q - target).cast<double>().squaredNorm();
}

void check_gradients(bool dueling) {
  QNetworkShape shape{30, 6, 5, 4, dueling};
  QNetwork net(shape);
  simulator::Rng rng(11);
  net.initialise(rng);
  // Non-zero biases so that every unit is exercised, away from the ReLU kink.
  for (DenseLayer* l : net.layers()) {
    for (Eigen::Index i = 0; i < l->bias.size(); ++i)
      l->bias(i) = static_cast<float>(simulator::uniform(rng, 0.05, 0.3));
  }
  const SparseState s = small_state();
  const Eigen::VectorXf target = Eigen::VectorXf::LinSpaced(4, -1.0f, 2.0f);
  QNetwork::Activations act;
  net.forward(s, act);
  QNetwork::Gradients grads = net.zero_gradients();
  net.backward(s, act, act.q - target, grads);

  constexpr float kEps = 1e-3f;
  int checked = 0;
  const std::vector<DenseLayer*> layers = net.layers();
  for (std::size_t li = 0; li < layers.size(); ++li) {
    DenseLayer& l = *layers[li];
    for (Eigen::Index r = 0; r < l.weights.rows(); ++r) {
      for (Eigen::Index c = 0; c < l.weights.cols(); ++c) {
        const float saved = l.weights(r, c);
        l.weights(r, c) = saved + kEps;
        const double up = loss(net, s, target);
        l.weights(r, c) = saved - kEps;
        const double down = loss(net, s, target);
        l.weights(r, c) = saved;
        const double numeric = (up - down) / (2.0 * static_cast<double>(kEps));
        const double analytic =
            grads.weight(li, static_cast<std::size_t>(r), static_cast<std::size_t>(c));
        EXPECT_NEAR(analytic, numeric, 2e-3 + 1e-2 * std::abs(numeric))
            << "layer " << li << " w(" << r << "," << c << ")";
        ++checked;
      }
    }
    for (Eigen::Index i = 0; i < l.bias.size(); ++i) {
      const float saved = l.bias(i);
      l.bias(i) = saved + kEps;
      const double up = loss(net, s, target);
      l.bias(i) = saved - kEps;
      const double down = loss(net, s, target);
      l.bias(i) = saved;
      const double numeric = (up - down) / (2.0 * static_cast<double>(kEps));
      EXPECT_NEAR(grads.layers[li].bias(i), numeric, 2e-3 + 1e-2 * std::abs(numeric))
          << "layer " << li << " b" << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
  // Untouched input rows have no gradient; touched rows are held sparsely.
  EXPECT_EQ(grads.layers[0].rows.size(), s.index.size());
  EXPECT_EQ(grads.weight(0, 0, 0), 0.0f);
}

TEST(GradientCheck, BackPropagationMatchesFiniteDifferences) { check_gradients(false); }
TEST(GradientCheck, DuelingBackPropagationMatchesFiniteDifferences) { check_gradients(true); }

}  // namespace
}  // namespace atc::policy
