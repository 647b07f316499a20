// The Q-network of the paper (Figure 3) in Eigen: input -> 64 -> 64 -> outputs, ReLU, float32;
// the first layer is a sparse-times-dense product. Optionally dueling (a second full tower).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "atc/policy/dense_layer.hpp"
#include "atc/policy/grid_encoder.hpp"
#include "atc/policy/model_file.hpp"
#include "atc/simulator/random.hpp"

namespace atc::policy {

/// Layer sizes. `dueling`: Q = V + A - mean(A), with V from a second input -> h1 -> h2 -> 1 tower
/// (Stable-Baselines 2's dueling head as PAPER_NOTES reads it: 8.2 M weights at 64,000 inputs).
struct QNetworkShape {
  std::size_t inputs = GridEncoder::kSize;
  std::size_t hidden1 = 64;
  std::size_t hidden2 = 64;
  std::size_t outputs = 40;
  bool dueling = false;
  bool operator==(const QNetworkShape&) const = default;
};

/// The network's parameters and its forward pass. forward() is const and thread-compatible
/// (each thread passes its own Activations).
class QNetwork {
 public:
  explicit QNetwork(const QNetworkShape& shape);

  /// Glorot-uniform weights and zero biases (TensorFlow's dense-layer defaults, as SB2 uses).
  void initialise(simulator::Rng& rng);

  /// Scratch of one forward pass (re-used: no allocation per decision).
  struct Activations {
    Eigen::VectorXf h1, h2, v1, v2, q;
  };
  /// Q-values of the sparse state into act.q (size outputs); indices must be < inputs.
  void forward(const SparseState& state, Activations& act) const;

  /// Gradients laid out like layers(); the first layer of each tower is sparse (only the input
  /// rows a state touched are held).
  using Gradients = policy::Gradients;
  /// Empty gradients shaped for this network.
  Gradients zero_gradients() const;
  /// Adds to `grads` the gradient of a loss whose derivative with respect to the Q-values of
  /// the forward pass in `act` (on `state`) is `dloss_dq`. `act` must come from forward(state).
  void backward(const SparseState& state, const Activations& act, const Eigen::VectorXf& dloss_dq,
                Gradients& grads) const;

  const QNetworkShape& shape() const { return shape_; }
  /// The layers in file order: dense1..3, then (dueling) value1..3.
  std::vector<DenseLayer*> layers();
  std::vector<const DenseLayer*> layers() const;

  /// Tensors for the model file ("dense1/w", "dense1/b", ...), in declared order.
  std::vector<Tensor> to_tensors() const;
  /// The network from a model file's tensors; ModelFileError (naming `source`) when a tensor is
  /// missing, extra, or of the wrong shape for `shape`.
  static QNetwork from_tensors(const QNetworkShape& shape, const std::vector<Tensor>& tensors,
                               const std::string& source);

 private:
  QNetworkShape shape_;
  DenseLayer dense1_, dense2_, dense3_;
  DenseLayer value1_, value2_, value3_;  // dueling only
};

}  // namespace atc::policy
