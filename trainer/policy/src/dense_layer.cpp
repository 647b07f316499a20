// Dense layers: zeros, Glorot initialisation, gradients, tensors.
#include "atc/policy/dense_layer.hpp"

#include <algorithm>
#include <cmath>

namespace atc::policy {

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

float Gradients::weight(std::size_t layer, std::size_t row, std::size_t column) const {
  const Layer& l = layers[layer];
  if (l.weights.size() > 0) {
    return l.weights(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(column));
  }
  for (std::size_t k = 0; k < l.rows.size(); ++k) {
    if (l.rows[k] == row) return l.row_values[k](static_cast<Eigen::Index>(column));
  }
  return 0.0f;
}

std::vector<Tensor> to_tensors(const std::vector<std::string>& names,
                               const std::vector<const DenseLayer*>& layers) {
  std::vector<Tensor> out;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const DenseLayer& l = *layers[i];
    const auto rows = static_cast<std::size_t>(l.weights.rows());
    const auto cols = static_cast<std::size_t>(l.weights.cols());
    out.push_back({names[i] + "/w",
                   {rows, cols},
                   std::vector<float>(l.weights.data(), l.weights.data() + rows * cols)});
    out.push_back(
        {names[i] + "/b", {cols}, std::vector<float>(l.bias.data(), l.bias.data() + cols)});
  }
  return out;
}

void read_tensors(const std::vector<std::string>& names, const std::vector<DenseLayer*>& layers,
                  const std::vector<Tensor>& tensors, const std::string& source) {
  if (tensors.size() != 2 * layers.size()) {
    throw ModelFileError(source, "the network needs " + std::to_string(2 * layers.size()) +
                                     " tensors, the file has " + std::to_string(tensors.size()));
  }
  const auto shape_text = [](const std::vector<std::size_t>& s) {
    std::string t = "[";
    for (std::size_t i = 0; i < s.size(); ++i) t += (i ? ", " : "") + std::to_string(s[i]);
    return t + "]";
  };
  for (std::size_t i = 0; i < layers.size(); ++i) {
    DenseLayer& l = *layers[i];
    const auto rows = static_cast<std::size_t>(l.weights.rows());
    const auto cols = static_cast<std::size_t>(l.weights.cols());
    const Tensor& w = tensors[2 * i];
    const Tensor& b = tensors[2 * i + 1];
    const std::string wn = names[i] + "/w", bn = names[i] + "/b";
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
}

}  // namespace atc::policy
