// The dense layer both Q-networks are made of, its gradient, its initialisation and its tensors
// in the model file.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "atc/policy/model_file.hpp"
#include "atc/simulator/random.hpp"

namespace atc::policy {

/// Row-major float matrix: row i of a first-layer weight matrix is input i's fan-out, so a
/// sparse input is a sum of a few rows.
using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// One dense layer: y = W^T x + b, W stored inputs x outputs.
struct DenseLayer {
  RowMatrix weights;
  Eigen::VectorXf bias;
};

/// A layer of `in` inputs and `out` outputs, all zeros.
DenseLayer make_layer(std::size_t in, std::size_t out);

/// Glorot-uniform weights and zero biases (TensorFlow's dense-layer defaults, as SB2 uses),
/// drawn row by row.
void glorot(DenseLayer& layer, simulator::Rng& rng);

/// Gradient of a loss with respect to a network's layers, in the network's layer order. A layer
/// on a sparse input holds only the input rows a state touched (`rows`, one row of `row_values`
/// each; `weights` empty), so that a step costs what the state's non-zeros cost; every other
/// layer holds its whole `weights`.
struct Gradients {
  struct Layer {
    RowMatrix weights;  ///< dense layers (empty for a sparse first layer)
    Eigen::VectorXf bias;
    std::vector<std::uint32_t> rows;  ///< sparse first layers: the input rows touched
    std::vector<Eigen::VectorXf> row_values;
  };
  std::vector<Layer> layers;
  /// The gradient of weight (row, column) of layer `layer` (0 for untouched sparse rows).
  float weight(std::size_t layer, std::size_t row, std::size_t column) const;
};

/// The layers as model-file tensors "NAME/w" ([inputs, outputs]) and "NAME/b" ([outputs]),
/// names[i] for layers[i].
std::vector<Tensor> to_tensors(const std::vector<std::string>& names,
                               const std::vector<const DenseLayer*>& layers);
/// Fills the layers (already shaped) from tensors written by to_tensors(); ModelFileError naming
/// `source` when a tensor is missing, extra, misnamed or of another shape.
void read_tensors(const std::vector<std::string>& names, const std::vector<DenseLayer*>& layers,
                  const std::vector<Tensor>& tensors, const std::string& source);

}  // namespace atc::policy
