// The Q-network: parameters, initialisation, the sparse forward pass, tensors for the model file.
#include "atc/policy/q_network.hpp"

#include <cmath>

namespace atc::policy {
namespace {

DenseLayer make_layer(std::size_t in, std::size_t out) {
  return {RowMatrix::Zero(static_cast<Eigen::Index>(in), static_cast<Eigen::Index>(out)),
          Eigen::VectorXf::Zero(static_cast<Eigen::Index>(out))};
}

void glorot(DenseLayer& layer, simulator::Rng& rng) {
  const double limit =
      std::sqrt(6.0 / static_cast<double>(layer.weights.rows() + layer.weights.cols()));
  for (Eigen::Index r = 0; r < layer.weights.rows(); ++r) {
    for (Eigen::Index c = 0; c < layer.weights.cols(); ++c) {
      layer.weights(r, c) = static_cast<float>(simulator::uniform(rng, -limit, limit));
    }
  }
  layer.bias.setZero();
}

// h = relu(b + sum_k v_k W.row(i_k)): the first layer on a sparse input.
void sparse_relu(const DenseLayer& layer, const SparseState& s, Eigen::VectorXf& h) {
  h = layer.bias;
  for (std::size_t k = 0; k < s.index.size(); ++k) {
    h.noalias() +=
        s.value[k] * layer.weights.row(static_cast<Eigen::Index>(s.index[k])).transpose();
  }
  h = h.cwiseMax(0.0f);
}

void dense(const DenseLayer& layer, const Eigen::VectorXf& x, Eigen::VectorXf& y) {
  y.noalias() = layer.weights.transpose() * x;
  y += layer.bias;
}

const char* const kNames[] = {"dense1", "dense2", "dense3", "value1", "value2", "value3"};

}  // namespace

QNetwork::QNetwork(const QNetworkShape& shape)
    : shape_(shape),
      dense1_(make_layer(shape.inputs, shape.hidden1)),
      dense2_(make_layer(shape.hidden1, shape.hidden2)),
      dense3_(make_layer(shape.hidden2, shape.outputs)) {
  if (shape.dueling) {
    value1_ = make_layer(shape.inputs, shape.hidden1);
    value2_ = make_layer(shape.hidden1, shape.hidden2);
    value3_ = make_layer(shape.hidden2, 1);
  }
}

std::vector<DenseLayer*> QNetwork::layers() {
  std::vector<DenseLayer*> out{&dense1_, &dense2_, &dense3_};
  if (shape_.dueling) out.insert(out.end(), {&value1_, &value2_, &value3_});
  return out;
}

std::vector<const DenseLayer*> QNetwork::layers() const {
  std::vector<const DenseLayer*> out{&dense1_, &dense2_, &dense3_};
  if (shape_.dueling) out.insert(out.end(), {&value1_, &value2_, &value3_});
  return out;
}

void QNetwork::initialise(simulator::Rng& rng) {
  for (DenseLayer* layer : layers()) glorot(*layer, rng);
}

void QNetwork::forward(const SparseState& state, Activations& act) const {
  sparse_relu(dense1_, state, act.h1);
  dense(dense2_, act.h1, act.h2);
  act.h2 = act.h2.cwiseMax(0.0f);
  dense(dense3_, act.h2, act.q);
  if (!shape_.dueling) return;
  sparse_relu(value1_, state, act.v1);
  dense(value2_, act.v1, act.v2);
  act.v2 = act.v2.cwiseMax(0.0f);
  const float value = value3_.weights.col(0).dot(act.v2) + value3_.bias(0);
  act.q.array() += value - act.q.mean();
}

QNetwork::Gradients QNetwork::zero_gradients() const {
  Gradients g;
  const std::vector<const DenseLayer*> all = layers();
  for (std::size_t i = 0; i < all.size(); ++i) {
    Gradients::Layer l;
    const bool first = i % 3 == 0;
    if (!first) l.weights = RowMatrix::Zero(all[i]->weights.rows(), all[i]->weights.cols());
    l.bias = Eigen::VectorXf::Zero(all[i]->bias.size());
    g.layers.push_back(std::move(l));
  }
  return g;
}

float QNetwork::Gradients::weight(std::size_t layer, std::size_t row, std::size_t column) const {
  const Layer& l = layers[layer];
  if (l.weights.size() > 0) {
    return l.weights(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(column));
  }
  for (std::size_t k = 0; k < l.rows.size(); ++k) {
    if (l.rows[k] == row) return l.row_values[k](static_cast<Eigen::Index>(column));
  }
  return 0.0f;
}

namespace {

// Adds v * g to the sparse first-layer gradient row `row`.
void add_row(QNetwork::Gradients::Layer& l, std::uint32_t row, float v, const Eigen::VectorXf& g) {
  for (std::size_t k = 0; k < l.rows.size(); ++k) {
    if (l.rows[k] == row) {
      l.row_values[k] += v * g;
      return;
    }
  }
  l.rows.push_back(row);
  l.row_values.emplace_back(v * g);
}

// Back-propagates the gradient g_out at a tower's output through layers first..first+2.
void backward_tower(const std::vector<const DenseLayer*>& net, std::size_t first,
                    const SparseState& s, const Eigen::VectorXf& h1, const Eigen::VectorXf& h2,
                    const Eigen::VectorXf& g_out, QNetwork::Gradients& grads) {
  QNetwork::Gradients::Layer& l3 = grads.layers[first + 2];
  l3.weights.noalias() += h2 * g_out.transpose();
  l3.bias += g_out;
  const Eigen::VectorXf g2 =
      (net[first + 2]->weights * g_out).cwiseProduct((h2.array() > 0.0f).cast<float>().matrix());
  QNetwork::Gradients::Layer& l2 = grads.layers[first + 1];
  l2.weights.noalias() += h1 * g2.transpose();
  l2.bias += g2;
  const Eigen::VectorXf g1 =
      (net[first + 1]->weights * g2).cwiseProduct((h1.array() > 0.0f).cast<float>().matrix());
  QNetwork::Gradients::Layer& l1 = grads.layers[first];
  for (std::size_t k = 0; k < s.index.size(); ++k) add_row(l1, s.index[k], s.value[k], g1);
  l1.bias += g1;
}

}  // namespace

void QNetwork::backward(const SparseState& state, const Activations& act,
                        const Eigen::VectorXf& dloss_dq, Gradients& grads) const {
  const std::vector<const DenseLayer*> net = layers();
  if (!shape_.dueling) {
    backward_tower(net, 0, state, act.h1, act.h2, dloss_dq, grads);
    return;
  }
  // q = V + A - mean(A): dL/dA = dL/dq - mean(dL/dq), dL/dV = sum(dL/dq).
  const Eigen::VectorXf d_advantage = dloss_dq.array() - dloss_dq.mean();
  const Eigen::VectorXf d_value = Eigen::VectorXf::Constant(1, dloss_dq.sum());
  backward_tower(net, 0, state, act.h1, act.h2, d_advantage, grads);
  backward_tower(net, 3, state, act.v1, act.v2, d_value, grads);
}

std::vector<Tensor> QNetwork::to_tensors() const {
  std::vector<Tensor> out;
  const std::vector<const DenseLayer*> all = layers();
  for (std::size_t i = 0; i < all.size(); ++i) {
    const DenseLayer& l = *all[i];
    const auto rows = static_cast<std::size_t>(l.weights.rows());
    const auto cols = static_cast<std::size_t>(l.weights.cols());
    out.push_back({std::string(kNames[i]) + "/w",
                   {rows, cols},
                   std::vector<float>(l.weights.data(), l.weights.data() + rows * cols)});
    out.push_back({std::string(kNames[i]) + "/b",
                   {cols},
                   std::vector<float>(l.bias.data(), l.bias.data() + cols)});
  }
  return out;
}

QNetwork QNetwork::from_tensors(const QNetworkShape& shape, const std::vector<Tensor>& tensors,
                                const std::string& source) {
  QNetwork net(shape);
  const std::vector<DenseLayer*> all = net.layers();
  if (tensors.size() != 2 * all.size()) {
    throw ModelFileError(source, "the network needs " + std::to_string(2 * all.size()) +
                                     " tensors, the file has " + std::to_string(tensors.size()));
  }
  const auto shape_text = [](const std::vector<std::size_t>& s) {
    std::string t = "[";
    for (std::size_t i = 0; i < s.size(); ++i) t += (i ? ", " : "") + std::to_string(s[i]);
    return t + "]";
  };
  for (std::size_t i = 0; i < all.size(); ++i) {
    DenseLayer& l = *all[i];
    const auto rows = static_cast<std::size_t>(l.weights.rows());
    const auto cols = static_cast<std::size_t>(l.weights.cols());
    const Tensor& w = tensors[2 * i];
    const Tensor& b = tensors[2 * i + 1];
    const std::string wn = std::string(kNames[i]) + "/w", bn = std::string(kNames[i]) + "/b";
    if (w.name != wn || b.name != bn) {
      throw ModelFileError(source, "tensors " + std::to_string(2 * i) + " and " +
                                       std::to_string(2 * i + 1) + " are '" + w.name + "' and '" +
                                       b.name + "', expected '" + wn + "' and '" + bn + "'");
    }
    if (w.shape != std::vector<std::size_t>{rows, cols} ||
        b.shape != std::vector<std::size_t>{cols}) {
      throw ModelFileError(
          source, "tensor '" + wn + "' has shape " + shape_text(w.shape) + " and '" + bn + "' " +
                      shape_text(b.shape) + ", the network needs [" + std::to_string(rows) + ", " +
                      std::to_string(cols) + "] and [" + std::to_string(cols) + "]");
    }
    std::copy(w.values.begin(), w.values.end(), l.weights.data());
    std::copy(b.values.begin(), b.values.end(), l.bias.data());
  }
  return net;
}

}  // namespace atc::policy
