// Finite-difference check of the Q-networks' back-propagation (grid: plain and dueling; relative).
#include <gtest/gtest.h>

#include <cmath>

#include "atc/policy/q_function.hpp"

namespace atc::policy {
namespace {

SparseState small_state() {
  SparseState s;
  s.index = {2, 7, 8, 15, 29};
  s.value = {0.9f, 0.3f, 0.6f, 1.0f, 0.45f};
  return s;
}

// Three elements seen from A, one from B (the partner only), values in [-1, 1].
RelativeState small_relative_state(simulator::Rng& rng) {
  RelativeState s;
  const std::size_t elements[2] = {3, 1};
  for (std::size_t r = 0; r < 2; ++r) {
    for (std::size_t i = 0; i < RelativeEncoder::kOwnFeatures; ++i)
      s.views[r].own.push_back(static_cast<float>(simulator::uniform(rng, -1.0, 1.0)));
    for (std::size_t i = 0; i < elements[r] * RelativeEncoder::kElementFeatures; ++i)
      s.views[r].elements.push_back(static_cast<float>(simulator::uniform(rng, -1.0, 1.0)));
  }
  return s;
}

// 0.5 |q - target|^2, in double.
double loss(const QFunction& net, const EncodedState& s, const Eigen::VectorXf& target) {
  QFunction::Activations act;
  net.forward(s, act);
  return 0.5 * (act.q - target).cast<double>().squaredNorm();
}

// Every weight's and bias's analytic gradient against central differences; returns how many.
int check_gradients(QFunction& net, const EncodedState& s, simulator::Rng& rng) {
  // Non-zero biases so that every unit is exercised, away from the ReLU kink.
  for (DenseLayer* l : net.layers()) {
    for (Eigen::Index i = 0; i < l->bias.size(); ++i)
      l->bias(i) = static_cast<float>(simulator::uniform(rng, 0.05, 0.3));
  }
  const Eigen::VectorXf target = Eigen::VectorXf::LinSpaced(4, -1.0f, 2.0f);
  QFunction::Activations act;
  net.forward(s, act);
  Gradients grads = net.zero_gradients();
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
  if (const auto* sparse = std::get_if<SparseState>(&s)) {
    // Untouched input rows have no gradient; touched rows are held sparsely.
    EXPECT_EQ(grads.layers[0].rows.size(), sparse->index.size());
    EXPECT_EQ(grads.weight(0, 0, 0), 0.0f);
  }
  return checked;
}

void check_grid(bool dueling) {
  QFunction net(QNetwork(QNetworkShape{30, 6, 5, 4, dueling}));
  simulator::Rng rng(11);
  net.initialise(rng);
  EXPECT_GT(check_gradients(net, small_state(), rng), 200);
}

TEST(GradientCheck, BackPropagationMatchesFiniteDifferences) { check_grid(false); }
TEST(GradientCheck, DuelingBackPropagationMatchesFiniteDifferences) { check_grid(true); }

TEST(GradientCheck, TheRelativeNetworksBackPropagationMatchesFiniteDifferences) {
  SetQNetworkShape shape;
  shape.set_hidden1 = 6;
  shape.set_hidden2 = 5;
  shape.hidden1 = 5;
  shape.hidden2 = 4;
  shape.outputs = 4;  // 2 per reference aircraft
  QFunction net{SetQNetwork(shape)};
  simulator::Rng rng(12);
  net.initialise(rng);
  const RelativeState s = small_relative_state(rng);
  // (8 + 13) x 6 + 6 x 5 + (8 + 5) x 5 + 5 x 4 + 4 x 2 weights, 6 + 5 + 5 + 4 + 2 biases.
  EXPECT_EQ(check_gradients(net, s, rng), 126 + 30 + 65 + 20 + 8 + 22);
}

}  // namespace
}  // namespace atc::policy
