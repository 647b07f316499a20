// Either Q-network behind one face; their model-file headers.
#include "atc/policy/q_function.hpp"

#include <stdexcept>

namespace atc::policy {
namespace {

template <typename... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <typename... F>
Overloaded(F...) -> Overloaded<F...>;  // clang 14 deduces no aggregate's arguments

const char* const kDeepSets = "deep-sets";

}  // namespace

QFunction::QFunction(QNetwork grid) : net_(std::move(grid)) {}
QFunction::QFunction(SetQNetwork relative) : net_(std::move(relative)) {}

EncoderKind QFunction::encoder() const {
  return grid() != nullptr ? EncoderKind::kGrid : EncoderKind::kRelative;
}

std::size_t QFunction::outputs() const {
  return std::visit([](const auto& n) { return n.shape().outputs; }, net_);
}

void QFunction::initialise(simulator::Rng& rng) {
  std::visit([&](auto& n) { n.initialise(rng); }, net_);
}

void QFunction::forward(const EncodedState& state, Activations& act) const {
  if (const QNetwork* g = grid()) {
    const auto* s = std::get_if<SparseState>(&state);
    if (s == nullptr) throw std::invalid_argument("a grid network was given a relative state");
    g->forward(*s, act.grid);
    act.q = act.grid.q;
    return;
  }
  const auto* s = std::get_if<RelativeState>(&state);
  if (s == nullptr) throw std::invalid_argument("a relative network was given a grid state");
  relative()->forward(*s, act.relative);
  act.q = act.relative.q;
}

Gradients QFunction::zero_gradients() const {
  return std::visit([](const auto& n) { return n.zero_gradients(); }, net_);
}

void QFunction::backward(const EncodedState& state, const Activations& act,
                         const Eigen::VectorXf& dloss_dq, Gradients& grads) const {
  if (const QNetwork* g = grid()) {
    g->backward(std::get<SparseState>(state), act.grid, dloss_dq, grads);
    return;
  }
  relative()->backward(act.relative, dloss_dq, grads);
}

std::vector<DenseLayer*> QFunction::layers() {
  return std::visit([](auto& n) { return n.layers(); }, net_);
}

std::vector<const DenseLayer*> QFunction::layers() const {
  return std::visit([](const auto& n) { return n.layers(); }, net_);
}

std::vector<Tensor> QFunction::to_tensors() const {
  return std::visit([](const auto& n) { return n.to_tensors(); }, net_);
}

nlohmann::json QFunction::header() const {
  return std::visit(Overloaded{[](const QNetwork& n) -> nlohmann::json {
                                 const QNetworkShape& s = n.shape();
                                 return {{"inputs", s.inputs},
                                         {"hidden", {s.hidden1, s.hidden2}},
                                         {"outputs", s.outputs},
                                         {"dueling", s.dueling}};
                               },
                               [](const SetQNetwork& n) -> nlohmann::json {
                                 const SetQNetworkShape& s = n.shape();
                                 return {{"kind", kDeepSets},
                                         {"own", s.own},
                                         {"element", s.element},
                                         {"set_hidden", {s.set_hidden1, s.set_hidden2}},
                                         {"hidden", {s.hidden1, s.hidden2}},
                                         {"outputs", s.outputs}};
                               }},
                    net_);
}

QFunction QFunction::from_model(EncoderKind encoder, const nlohmann::json& n,
                                const std::vector<Tensor>& tensors, const std::string& source) {
  const std::string kind = n.is_object() ? n.value("kind", "") : "";
  if (encoder == EncoderKind::kGrid) {
    if (!kind.empty())
      throw ModelFileError(source, "network kind \"" + kind + "\" is not the grid encoder's");
    QNetworkShape shape;
    try {
      shape.inputs = n.at("inputs").get<std::size_t>();
      shape.hidden1 = n.at("hidden").at(0).get<std::size_t>();
      shape.hidden2 = n.at("hidden").at(1).get<std::size_t>();
      shape.outputs = n.at("outputs").get<std::size_t>();
      shape.dueling = n.at("dueling").get<bool>();
    } catch (const nlohmann::json::exception& e) {
      throw ModelFileError(source, std::string("header network: ") + e.what());
    }
    if (shape.inputs != GridEncoder::kSize) {
      throw ModelFileError(source, "network inputs " + std::to_string(shape.inputs) +
                                       " are not the encoder's " +
                                       std::to_string(GridEncoder::kSize));
    }
    return QNetwork::from_tensors(shape, tensors, source);
  }
  if (kind != kDeepSets)
    throw ModelFileError(source, std::string("network kind \"") + kind +
                                     "\" is not the relative encoder's \"" + kDeepSets + "\"");
  SetQNetworkShape shape;
  try {
    shape.own = n.at("own").get<std::size_t>();
    shape.element = n.at("element").get<std::size_t>();
    shape.set_hidden1 = n.at("set_hidden").at(0).get<std::size_t>();
    shape.set_hidden2 = n.at("set_hidden").at(1).get<std::size_t>();
    shape.hidden1 = n.at("hidden").at(0).get<std::size_t>();
    shape.hidden2 = n.at("hidden").at(1).get<std::size_t>();
    shape.outputs = n.at("outputs").get<std::size_t>();
  } catch (const nlohmann::json::exception& e) {
    throw ModelFileError(source, std::string("header network: ") + e.what());
  }
  if (shape.own != RelativeEncoder::kOwnFeatures ||
      shape.element != RelativeEncoder::kElementFeatures)
    throw ModelFileError(source, "network inputs " + std::to_string(shape.own) + " own and " +
                                     std::to_string(shape.element) +
                                     " element features are not the encoder's " +
                                     std::to_string(RelativeEncoder::kOwnFeatures) + " and " +
                                     std::to_string(RelativeEncoder::kElementFeatures));
  if (shape.outputs % 2 != 0)
    throw ModelFileError(source, "network outputs " + std::to_string(shape.outputs) +
                                     " are odd: a relative network has as many for A as for B");
  return SetQNetwork::from_tensors(shape, tensors, source);
}

std::string QFunction::describe() const {
  return std::visit(
      Overloaded{[](const QNetwork& n) {
                   const QNetworkShape& s = n.shape();
                   return "grid " + std::to_string(s.inputs) + "-" + std::to_string(s.hidden1) +
                          "-" + std::to_string(s.hidden2) + "-" + std::to_string(s.outputs) +
                          (s.dueling ? " dueling" : "");
                 },
                 [](const SetQNetwork& n) {
                   const SetQNetworkShape& s = n.shape();
                   return "relative (" + std::to_string(s.own) + "+" + std::to_string(s.element) +
                          ")-" + std::to_string(s.set_hidden1) + "-" +
                          std::to_string(s.set_hidden2) + ", head " + std::to_string(s.hidden1) +
                          "-" + std::to_string(s.hidden2) + "-" + std::to_string(s.outputs / 2) +
                          " per aircraft";
                 }},
      net_);
}

bool QFunction::same_shape(const QFunction& other) const {
  if (grid() != nullptr && other.grid() != nullptr) return grid()->shape() == other.grid()->shape();
  if (relative() != nullptr && other.relative() != nullptr)
    return relative()->shape() == other.relative()->shape();
  return false;
}

}  // namespace atc::policy
