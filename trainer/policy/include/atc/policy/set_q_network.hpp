// The relative encoder's Q-network (Deep Sets): one network shared by both pair aircraft, run
// with A as the reference (A's outputs) and with B (B's), so that the A/B symmetry is built in.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "atc/policy/dense_layer.hpp"
#include "atc/policy/model_file.hpp"
#include "atc/policy/relative_encoder.hpp"
#include "atc/simulator/random.hpp"

namespace atc::policy {

/// Layer sizes. Per reference aircraft: each element, joined to the reference's own features, goes
/// through the element network (own + element -> set_hidden1 -> set_hidden2, ReLU); the elements
/// are pooled by their maximum, unit by unit (any number of them, in any order); the head maps
/// own features + pooled -> hidden1 -> hidden2 -> outputs_per_member (ReLU, then linear).
struct SetQNetworkShape {
  std::size_t own = RelativeEncoder::kOwnFeatures;
  std::size_t element = RelativeEncoder::kElementFeatures;
  std::size_t set_hidden1 = 64;
  std::size_t set_hidden2 = 64;
  std::size_t hidden1 = 64;
  std::size_t hidden2 = 64;
  std::size_t outputs = 40;  ///< both members': outputs / 2 per reference aircraft
  bool operator==(const SetQNetworkShape&) const = default;
};

/// The network's parameters, forward and backward passes. forward() is const and
/// thread-compatible (each thread passes its own Activations).
class SetQNetwork {
 public:
  explicit SetQNetwork(const SetQNetworkShape& shape);

  /// Glorot-uniform weights and zero biases, layer by layer in layers() order.
  void initialise(simulator::Rng& rng);

  /// One reference aircraft's pass.
  struct ViewActivations {
    RowMatrix input;                    ///< elements x (own + element)
    RowMatrix e1, e2;                   ///< elements x set_hidden1, elements x set_hidden2
    std::vector<Eigen::Index> arg_max;  ///< per pooled unit: the element that gave it
    Eigen::VectorXf head_input;         ///< own + pooled
    Eigen::VectorXf h1, h2, q;
  };
  /// Scratch of one forward pass (re-used: no allocation per decision once sized).
  struct Activations {
    std::array<ViewActivations, 2> views;
    Eigen::VectorXf q;  ///< A's outputs, then B's
  };
  /// Q-values of the state into act.q. @throws std::invalid_argument when a view has no element
  /// or features of another width than the shape's.
  void forward(const RelativeState& state, Activations& act) const;

  /// Empty (all dense) gradients shaped like layers().
  Gradients zero_gradients() const;
  /// Adds to `grads` the gradient of a loss whose derivative with respect to the Q-values of the
  /// forward pass in `act` is `dloss_dq`. `act` must come from forward(state).
  void backward(const Activations& act, const Eigen::VectorXf& dloss_dq, Gradients& grads) const;

  const SetQNetworkShape& shape() const { return shape_; }
  /// The layers in file order: set1, set2, head1, head2, head3.
  std::vector<DenseLayer*> layers();
  std::vector<const DenseLayer*> layers() const;

  std::vector<Tensor> to_tensors() const;
  /// The network from a model file's tensors; ModelFileError (naming `source`) when a tensor is
  /// missing, extra, or of the wrong shape for `shape`.
  static SetQNetwork from_tensors(const SetQNetworkShape& shape, const std::vector<Tensor>& tensors,
                                  const std::string& source);

 private:
  void forward_view(const RelativeView& view, ViewActivations& act) const;
  void backward_view(const ViewActivations& act, const Eigen::VectorXf& dq, Gradients& grads) const;

  SetQNetworkShape shape_;
  DenseLayer set1_, set2_, head1_, head2_, head3_;
};

}  // namespace atc::policy
