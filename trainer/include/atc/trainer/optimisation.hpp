// The learner's numerics with Stable-Baselines 2's semantics: Huber loss, per-tensor gradient
// clipping by norm, and TensorFlow's Adam over every parameter.
#pragma once

#include <vector>

#include "atc/policy/dense_layer.hpp"

namespace atc::trainer {

/// Huber loss of an error x with threshold delta (SB2: delta 1): x^2 / 2 inside, linear outside.
double huber(double x, double delta = 1.0);
/// Its derivative: x inside, +-delta outside.
double huber_derivative(double x, double delta = 1.0);

/// Scales each gradient tensor (every layer's weights, every layer's bias, separately) whose
/// L2 norm exceeds max_norm down to max_norm (tf.clip_by_norm per tensor, SB2's
/// grad_norm_clipping = 10).
void clip_each_tensor(policy::Gradients& g, double max_norm);

/// TensorFlow's Adam (lr_t = lr sqrt(1 - b2^t) / (1 - b1^t); theta -= lr_t m / (sqrt(v) + eps)),
/// applied to every parameter at every step as TF does for a dense layer: the moments of
/// first-layer rows a batch did not touch still decay, and those weights still move.
class Adam {
 public:
  struct Settings {
    double learning_rate = 5e-4;
    double beta1 = 0.9;
    double beta2 = 0.999;
    double epsilon = 1e-8;
  };
  /// For a network's layers (QNetwork::layers(), SetQNetwork::layers(), QFunction::layers()).
  Adam(const std::vector<const policy::DenseLayer*>& layers, Settings settings);
  explicit Adam(const std::vector<const policy::DenseLayer*>& layers) : Adam(layers, Settings{}) {}

  /// One update of the layers (those Adam was made for) with the gradient `g`, laid out as the
  /// network's zero_gradients().
  void step(const std::vector<policy::DenseLayer*>& layers, const policy::Gradients& g);
  long steps() const { return t_; }

 private:
  Settings s_;
  long t_ = 0;
  std::vector<policy::RowMatrix> m_w_, v_w_;
  std::vector<Eigen::VectorXf> m_b_, v_b_;
  std::vector<int> touched_;  // per first-layer row: its index in the sparse gradient, or -1
};

}  // namespace atc::trainer
