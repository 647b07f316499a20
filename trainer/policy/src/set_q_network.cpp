// The Deep Sets Q-network: element network, max pooling, head; forward and backward.
#include "atc/policy/set_q_network.hpp"

#include <stdexcept>

namespace atc::policy {
namespace {

const std::vector<std::string> kNames = {"set1", "set2", "head1", "head2", "head3"};

Eigen::VectorXf relu_mask(const Eigen::VectorXf& h) { return (h.array() > 0.0F).cast<float>(); }

}  // namespace

SetQNetwork::SetQNetwork(const SetQNetworkShape& shape)
    : shape_(shape),
      set1_(make_layer(shape.own + shape.element, shape.set_hidden1)),
      set2_(make_layer(shape.set_hidden1, shape.set_hidden2)),
      head1_(make_layer(shape.own + shape.set_hidden2, shape.hidden1)),
      head2_(make_layer(shape.hidden1, shape.hidden2)),
      head3_(make_layer(shape.hidden2, shape.outputs / 2)) {
  if (shape.outputs % 2 != 0)
    throw std::invalid_argument("a relative network needs an even number of outputs, not " +
                                std::to_string(shape.outputs));
}

std::vector<DenseLayer*> SetQNetwork::layers() {
  return {&set1_, &set2_, &head1_, &head2_, &head3_};
}

std::vector<const DenseLayer*> SetQNetwork::layers() const {
  return {&set1_, &set2_, &head1_, &head2_, &head3_};
}

void SetQNetwork::initialise(simulator::Rng& rng) {
  for (DenseLayer* layer : layers()) glorot(*layer, rng);
}

void SetQNetwork::forward_view(const RelativeView& view, ViewActivations& act) const {
  const auto own = static_cast<Eigen::Index>(shape_.own);
  const auto element = static_cast<Eigen::Index>(shape_.element);
  if (view.own.size() != shape_.own || view.elements.size() % shape_.element != 0 ||
      view.elements.empty())
    throw std::invalid_argument("a relative view needs " + std::to_string(shape_.own) +
                                " own features and at least one element of " +
                                std::to_string(shape_.element) + ", it has " +
                                std::to_string(view.own.size()) + " and " +
                                std::to_string(view.elements.size()) + " values");
  const auto n = static_cast<Eigen::Index>(view.elements.size() / shape_.element);
  const Eigen::Map<const Eigen::RowVectorXf> own_row(view.own.data(), own);
  act.input.resize(n, own + element);
  act.input.leftCols(own) = own_row.replicate(n, 1);
  act.input.rightCols(element) = Eigen::Map<const RowMatrix>(view.elements.data(), n, element);
  act.e1.noalias() = act.input * set1_.weights;
  act.e1.rowwise() += set1_.bias.transpose();
  act.e1 = act.e1.cwiseMax(0.0F);
  act.e2.noalias() = act.e1 * set2_.weights;
  act.e2.rowwise() += set2_.bias.transpose();
  act.e2 = act.e2.cwiseMax(0.0F);
  const Eigen::Index pooled = act.e2.cols();
  act.arg_max.resize(static_cast<std::size_t>(pooled));
  act.head_input.resize(own + pooled);
  act.head_input.head(own) = own_row.transpose();
  for (Eigen::Index j = 0; j < pooled; ++j) {
    Eigen::Index best = 0;
    act.head_input(own + j) = act.e2.col(j).maxCoeff(&best);
    act.arg_max[static_cast<std::size_t>(j)] = best;
  }
  act.h1.noalias() = head1_.weights.transpose() * act.head_input;
  act.h1 = (act.h1 + head1_.bias).cwiseMax(0.0F);
  act.h2.noalias() = head2_.weights.transpose() * act.h1;
  act.h2 = (act.h2 + head2_.bias).cwiseMax(0.0F);
  act.q.noalias() = head3_.weights.transpose() * act.h2;
  act.q += head3_.bias;
}

void SetQNetwork::forward(const RelativeState& state, Activations& act) const {
  const auto per_member = static_cast<Eigen::Index>(shape_.outputs / 2);
  act.q.resize(2 * per_member);
  for (std::size_t r = 0; r < 2; ++r) {
    forward_view(state.views[r], act.views[r]);
    act.q.segment(static_cast<Eigen::Index>(r) * per_member, per_member) = act.views[r].q;
  }
}

Gradients SetQNetwork::zero_gradients() const {
  Gradients g;
  for (const DenseLayer* l : layers())
    g.layers.push_back({RowMatrix::Zero(l->weights.rows(), l->weights.cols()),
                        Eigen::VectorXf::Zero(l->bias.size()),
                        {},
                        {}});
  return g;
}

void SetQNetwork::backward_view(const ViewActivations& act, const Eigen::VectorXf& dq,
                                Gradients& grads) const {
  Gradients::Layer &g_set1 = grads.layers[0], &g_set2 = grads.layers[1], &g_head1 = grads.layers[2],
                   &g_head2 = grads.layers[3], &g_head3 = grads.layers[4];
  g_head3.weights.noalias() += act.h2 * dq.transpose();
  g_head3.bias += dq;
  const Eigen::VectorXf d2 = (head3_.weights * dq).cwiseProduct(relu_mask(act.h2));
  g_head2.weights.noalias() += act.h1 * d2.transpose();
  g_head2.bias += d2;
  const Eigen::VectorXf d1 = (head2_.weights * d2).cwiseProduct(relu_mask(act.h1));
  g_head1.weights.noalias() += act.head_input * d1.transpose();
  g_head1.bias += d1;
  const Eigen::VectorXf d_input = head1_.weights * d1;
  // Max pooling: each pooled unit's gradient goes to the element that gave it, through its ReLU.
  const auto own = static_cast<Eigen::Index>(shape_.own);
  RowMatrix d_e2 = RowMatrix::Zero(act.e2.rows(), act.e2.cols());
  for (Eigen::Index j = 0; j < act.e2.cols(); ++j) {
    const Eigen::Index i = act.arg_max[static_cast<std::size_t>(j)];
    if (act.e2(i, j) > 0.0F) d_e2(i, j) = d_input(own + j);
  }
  g_set2.weights.noalias() += act.e1.transpose() * d_e2;
  g_set2.bias += d_e2.colwise().sum().transpose();
  const RowMatrix d_e1 = (d_e2 * set2_.weights.transpose())
                             .cwiseProduct((act.e1.array() > 0.0F).cast<float>().matrix());
  g_set1.weights.noalias() += act.input.transpose() * d_e1;
  g_set1.bias += d_e1.colwise().sum().transpose();
}

void SetQNetwork::backward(const Activations& act, const Eigen::VectorXf& dloss_dq,
                           Gradients& grads) const {
  const auto per_member = static_cast<Eigen::Index>(shape_.outputs / 2);
  for (std::size_t r = 0; r < 2; ++r)
    backward_view(act.views[r],
                  dloss_dq.segment(static_cast<Eigen::Index>(r) * per_member, per_member), grads);
}

std::vector<Tensor> SetQNetwork::to_tensors() const { return policy::to_tensors(kNames, layers()); }

SetQNetwork SetQNetwork::from_tensors(const SetQNetworkShape& shape,
                                      const std::vector<Tensor>& tensors,
                                      const std::string& source) {
  SetQNetwork net(shape);
  read_tensors(kNames, net.layers(), tensors, source);
  return net;
}

}  // namespace atc::policy
