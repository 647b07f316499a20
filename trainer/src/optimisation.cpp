// Huber loss, per-tensor clipping and Adam.
#include "atc/trainer/optimisation.hpp"

#include <cmath>

namespace atc::trainer {

double huber(double x, double delta) {
  const double a = std::abs(x);
  return a <= delta ? 0.5 * x * x : delta * (a - 0.5 * delta);
}

double huber_derivative(double x, double delta) {
  return std::abs(x) <= delta ? x : (x > 0 ? delta : -delta);
}

void clip_each_tensor(policy::Gradients& g, double max_norm) {
  const auto clip = [&](double norm_squared, auto&& scale) {
    const double norm = std::sqrt(norm_squared);
    if (norm > max_norm) scale(static_cast<float>(max_norm / norm));
  };
  for (policy::Gradients::Layer& l : g.layers) {
    double w = 0.0;
    if (l.weights.size() > 0) {
      w = static_cast<double>(l.weights.squaredNorm());
    } else {
      for (const Eigen::VectorXf& r : l.row_values) w += static_cast<double>(r.squaredNorm());
    }
    clip(w, [&](float f) {
      l.weights *= f;
      for (Eigen::VectorXf& r : l.row_values) r *= f;
    });
    clip(static_cast<double>(l.bias.squaredNorm()), [&](float f) { l.bias *= f; });
  }
}

Adam::Adam(const std::vector<const policy::DenseLayer*>& layers, Settings settings) : s_(settings) {
  for (const policy::DenseLayer* l : layers) {
    m_w_.emplace_back(policy::RowMatrix::Zero(l->weights.rows(), l->weights.cols()));
    v_w_.emplace_back(policy::RowMatrix::Zero(l->weights.rows(), l->weights.cols()));
    m_b_.emplace_back(Eigen::VectorXf::Zero(l->bias.size()));
    v_b_.emplace_back(Eigen::VectorXf::Zero(l->bias.size()));
  }
}

void Adam::step(const std::vector<policy::DenseLayer*>& layers, const policy::Gradients& g) {
  ++t_;
  const auto b1 = static_cast<float>(s_.beta1), b2 = static_cast<float>(s_.beta2);
  const auto t = static_cast<double>(t_);
  const auto lr_t = static_cast<float>(s_.learning_rate * std::sqrt(1.0 - std::pow(s_.beta2, t)) /
                                       (1.0 - std::pow(s_.beta1, t)));
  const auto eps = static_cast<float>(s_.epsilon);
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const policy::Gradients::Layer& gl = g.layers[i];
    policy::RowMatrix& m = m_w_[i];
    policy::RowMatrix& v = v_w_[i];
    policy::RowMatrix& w = layers[i]->weights;
    if (gl.weights.size() > 0) {
      m = b1 * m + (1.0f - b1) * gl.weights;
      v = b2 * v + (1.0f - b2) * gl.weights.cwiseAbs2();
      w.array() -= lr_t * m.array() / (v.array().sqrt() + eps);
    } else {
      // Sparse first layer: every moment decays, the touched rows get their gradient. One pass
      // over the rows, each row's moments and weights updated while in cache (the same
      // arithmetic as three whole-matrix passes, element by element).
      touched_.assign(static_cast<std::size_t>(m.rows()), -1);
      for (std::size_t k = 0; k < gl.rows.size(); ++k) touched_[gl.rows[k]] = static_cast<int>(k);
      for (Eigen::Index r = 0; r < m.rows(); ++r) {
        auto mr = m.row(r);
        auto vr = v.row(r);
        const int k = touched_[static_cast<std::size_t>(r)];
        if (k >= 0) {
          const Eigen::VectorXf& grad = gl.row_values[static_cast<std::size_t>(k)];
          mr = b1 * mr + (1.0f - b1) * grad.transpose();
          vr = b2 * vr + (1.0f - b2) * grad.cwiseAbs2().transpose();
        } else {
          mr *= b1;
          vr *= b2;
        }
        w.row(r).array() -= lr_t * mr.array() / (vr.array().sqrt() + eps);
      }
    }
    m_b_[i] = b1 * m_b_[i] + (1.0f - b1) * gl.bias;
    v_b_[i] = b2 * v_b_[i] + (1.0f - b2) * gl.bias.cwiseAbs2();
    layers[i]->bias.array() -= lr_t * m_b_[i].array() / (v_b_[i].array().sqrt() + eps);
  }
}

}  // namespace atc::trainer
