// The network of a policy, for the encoder it reads: the paper's grid Q-network or the relative
// encoder's Deep Sets network, behind one face for the learners, the evaluation and the service.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

#include "atc/policy/dense_layer.hpp"
#include "atc/policy/model_file.hpp"
#include "atc/policy/q_network.hpp"
#include "atc/policy/set_q_network.hpp"
#include "atc/policy/state_encoder.hpp"
#include "atc/simulator/random.hpp"

namespace atc::policy {

/// A QNetwork (grid encoder) or a SetQNetwork (relative encoder). forward() is const and
/// thread-compatible (each thread passes its own Activations).
class QFunction {
 public:
  QFunction(QNetwork grid);         // NOLINT(google-explicit-constructor): either network is one
  QFunction(SetQNetwork relative);  // NOLINT(google-explicit-constructor)

  /// The encoder whose states it reads.
  EncoderKind encoder() const;
  std::size_t outputs() const;
  void initialise(simulator::Rng& rng);

  /// Scratch of one forward pass, for either network.
  struct Activations {
    QNetwork::Activations grid;
    SetQNetwork::Activations relative;
    Eigen::VectorXf q;  ///< the Q-values
  };
  /// Q-values of the state into act.q. @throws std::invalid_argument for a state of the other
  /// encoder (or, relative, a malformed one).
  void forward(const EncodedState& state, Activations& act) const;
  Gradients zero_gradients() const;
  /// Adds to `grads` the gradient of a loss whose derivative with respect to the Q-values of
  /// forward(state, act) is `dloss_dq`.
  void backward(const EncodedState& state, const Activations& act, const Eigen::VectorXf& dloss_dq,
                Gradients& grads) const;

  /// The layers in file order (the learners' Adam and clipping go over them).
  std::vector<DenseLayer*> layers();
  std::vector<const DenseLayer*> layers() const;
  std::vector<Tensor> to_tensors() const;
  /// The model file's "network" header: grid {"inputs", "hidden": [h1, h2], "outputs",
  /// "dueling"}; relative {"kind": "deep-sets", "own", "element", "set_hidden": [s1, s2],
  /// "hidden": [h1, h2], "outputs"}.
  nlohmann::json header() const;
  /// The network from a model file's header and tensors for the encoder it names;
  /// ModelFileError naming `source` and what does not match.
  static QFunction from_model(EncoderKind encoder, const nlohmann::json& network,
                              const std::vector<Tensor>& tensors, const std::string& source);
  /// The shape in words, e.g. "grid 64000-64-64-40" (for messages).
  std::string describe() const;
  bool same_shape(const QFunction& other) const;

  /// The grid network, or null for a relative one (and the reverse).
  const QNetwork* grid() const { return std::get_if<QNetwork>(&net_); }
  const SetQNetwork* relative() const { return std::get_if<SetQNetwork>(&net_); }

 private:
  std::variant<QNetwork, SetQNetwork> net_;
};

}  // namespace atc::policy
