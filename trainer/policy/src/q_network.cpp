// The Q-network: parameters, initialisation, the sparse forward pass, tensors for the model file.
#include "atc/policy/q_network.hpp"

#include <cmath>

namespace atc::policy {
namespace {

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

const std::vector<std::string> kNames = {"dense1", "dense2", "dense3",
                                         "value1", "value2", "value3"};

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
  const std::vector<const DenseLayer*> all = layers();
  return policy::to_tensors(
      {kNames.begin(), kNames.begin() + static_cast<std::ptrdiff_t>(all.size())}, all);
}

QNetwork QNetwork::from_tensors(const QNetworkShape& shape, const std::vector<Tensor>& tensors,
                                const std::string& source) {
  QNetwork net(shape);
  const std::vector<DenseLayer*> all = net.layers();
  read_tensors({kNames.begin(), kNames.begin() + static_cast<std::ptrdiff_t>(all.size())}, all,
               tensors, source);
  return net;
}

}  // namespace atc::policy
