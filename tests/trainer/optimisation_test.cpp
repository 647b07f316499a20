// Huber loss, per-tensor gradient clipping and TensorFlow's Adam, as Stable-Baselines 2 uses them.
#include "atc/trainer/optimisation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "atc/policy/q_network.hpp"

namespace atc::trainer {
namespace {

policy::QNetwork tiny(std::uint64_t seed) {
  policy::QNetwork net(policy::QNetworkShape{20, 6, 5, 3, false});
  simulator::Rng rng(seed);
  net.initialise(rng);
  return net;
}

policy::SparseState state_of(std::vector<std::uint32_t> index, std::vector<float> value) {
  policy::SparseState s;
  s.index = std::move(index);
  s.value = std::move(value);
  return s;
}

TEST(Huber, QuadraticInsideLinearOutside) {
  EXPECT_DOUBLE_EQ(huber(0.5), 0.125);
  EXPECT_DOUBLE_EQ(huber(-3.0), 2.5);
  EXPECT_DOUBLE_EQ(huber(1.0), 0.5);
  EXPECT_DOUBLE_EQ(huber_derivative(0.5), 0.5);
  EXPECT_DOUBLE_EQ(huber_derivative(3.0), 1.0);
  EXPECT_DOUBLE_EQ(huber_derivative(-3.0), -1.0);
}

TEST(ClipEachTensor, ScalesOnlyTensorsAboveTheNormEachOnItsOwn) {
  const policy::QNetwork net = tiny(1);
  policy::QNetwork::Gradients g = net.zero_gradients();
  g.layers[0].rows = {3, 9};
  g.layers[0].row_values = {Eigen::VectorXf::Constant(6, 6.0f),
                            Eigen::VectorXf::Constant(6, 6.0f)};  // norm 20.8
  g.layers[0].bias = Eigen::VectorXf::Constant(6, 1.0f);          // norm 2.4
  g.layers[1].weights.setConstant(4.0f);                          // norm 21.9
  clip_each_tensor(g, 10.0);
  double first = 0.0;
  for (const auto& r : g.layers[0].row_values) first += static_cast<double>(r.squaredNorm());
  EXPECT_NEAR(std::sqrt(first), 10.0, 1e-4);
  EXPECT_NEAR(g.layers[0].bias.norm(), std::sqrt(6.0), 1e-5);  // below the norm: unchanged
  EXPECT_NEAR(g.layers[1].weights.norm(), 10.0, 1e-4);
  EXPECT_FLOAT_EQ(g.layers[1].weights(0, 0), g.layers[1].weights(2, 3));  // scaled, not clamped
}

TEST(Adam, FirstStepMovesEachParameterByTheLearningRateAgainstItsGradient) {
  policy::QNetwork net = tiny(2);
  const policy::QNetwork before = tiny(2);
  policy::QNetwork::Gradients g = net.zero_gradients();
  g.layers[0].rows = {4};
  g.layers[0].row_values = {Eigen::VectorXf::LinSpaced(6, -3.0f, 2.0f)};
  g.layers[2].weights.setConstant(-0.01f);
  Adam adam(std::as_const(net).layers());
  adam.step(net.layers(), g);
  // TF Adam, step 1: lr sqrt(1 - b2) / (1 - b1) (1 - b1) g / (sqrt(1 - b2) |g| + eps) = lr sign(g).
  const float delta = net.layers()[0]->weights(4, 0) - before.layers()[0]->weights(4, 0);
  EXPECT_NEAR(delta, 5e-4f, 1e-8f);  // g = -3: moves up by lr
  EXPECT_NEAR(net.layers()[2]->weights(1, 1) - before.layers()[2]->weights(1, 1), 5e-4f, 1e-7f);
  EXPECT_EQ(net.layers()[0]->weights(5, 0), before.layers()[0]->weights(5, 0));  // untouched row
  // Step 2 without gradient on row 4: TF's dense Adam keeps moving it with its momentum.
  const float after_one = net.layers()[0]->weights(4, 0);
  adam.step(net.layers(), net.zero_gradients());
  // m2 = b1 m1 = 0.9 x 0.1 x -3, v2 = b2 v1 = 0.999 x 0.001 x 9, lr_t = lr sqrt(1 - b2^2) / (1 -
  // b1^2).
  const double m2 = 0.9 * 0.1 * -3.0, v2 = 0.999 * 0.001 * 9.0;
  const double lr_t = 5e-4 * std::sqrt(1.0 - 0.999 * 0.999) / (1.0 - 0.9 * 0.9);
  EXPECT_NEAR(net.layers()[0]->weights(4, 0) - after_one, -lr_t * m2 / (std::sqrt(v2) + 1e-8),
              1e-8);
  EXPECT_EQ(adam.steps(), 2);
}

TEST(Adam, HuberRegressionOfQValuesConverges) {
  policy::QNetwork net = tiny(3);
  Adam adam(std::as_const(net).layers(), {1e-2, 0.9, 0.999, 1e-8});
  const std::vector<policy::SparseState> states{state_of({1, 5, 17}, {1.0f, 0.5f, 0.2f}),
                                                state_of({2, 5, 11}, {0.3f, 0.9f, 0.7f})};
  const std::vector<Eigen::Vector3f> targets{{1.0f, -0.5f, 2.0f}, {0.2f, 1.5f, -1.0f}};
  const auto total_loss = [&] {
    double l = 0.0;
    policy::QNetwork::Activations act;
    for (std::size_t i = 0; i < states.size(); ++i) {
      net.forward(states[i], act);
      for (int j = 0; j < 3; ++j) l += huber(static_cast<double>(act.q(j) - targets[i](j)));
    }
    return l;
  };
  const double start = total_loss();
  policy::QNetwork::Activations act;
  for (int step = 0; step < 500; ++step) {
    policy::QNetwork::Gradients g = net.zero_gradients();
    for (std::size_t i = 0; i < states.size(); ++i) {
      net.forward(states[i], act);
      Eigen::VectorXf d(3);
      for (int j = 0; j < 3; ++j)
        d(j) = static_cast<float>(huber_derivative(static_cast<double>(act.q(j) - targets[i](j))));
      net.backward(states[i], act, d, g);
    }
    clip_each_tensor(g, 10.0);
    adam.step(net.layers(), g);
  }
  EXPECT_LT(total_loss(), start / 100.0) << start;
}

}  // namespace
}  // namespace atc::trainer
