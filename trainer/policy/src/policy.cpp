// Loading, checking, saving and querying a policy.
#include "atc/policy/policy.hpp"

#include <algorithm>
#include <stdexcept>

namespace atc::policy {

nlohmann::json to_json(const ActionTable& table) {
  nlohmann::json commands = nlohmann::json::array();
  for (const simulator::AtcCommand& c : table.per_aircraft()) {
    commands.push_back({{"kind", std::string(simulator::to_string(c.kind))}, {"change", c.change}});
  }
  return {{"name", table.name()}, {"commands", commands}};
}

ActionTable action_table_from_json(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object() || !j.contains("name") || !j["name"].is_string() || !j.contains("commands") ||
      !j["commands"].is_array()) {
    throw ModelFileError(source, R"(action_table needs a string "name" and an array "commands")");
  }
  std::vector<simulator::AtcCommand> commands;
  for (std::size_t i = 0; i < j["commands"].size(); ++i) {
    const nlohmann::json& c = j["commands"][i];
    const std::string where = "action_table.commands[" + std::to_string(i) + "]";
    if (!c.is_object() || !c.contains("kind") || !c["kind"].is_string() || !c.contains("change") ||
        !c["change"].is_number()) {
      throw ModelFileError(source, where + R"( needs a string "kind" and a number "change")");
    }
    const auto kind = simulator::command_kind_from_string(c["kind"].get<std::string>());
    if (!kind)
      throw ModelFileError(source, where + ": unknown kind '" + c["kind"].get<std::string>() + "'");
    commands.push_back({*kind, c["change"].get<double>()});
  }
  try {
    return ActionTable(j["name"].get<std::string>(), std::move(commands));
  } catch (const std::invalid_argument& e) {
    throw ModelFileError(source, e.what());
  }
}

Policy::Policy(ActionTable actions, QNetwork network, nlohmann::json training)
    : actions_(std::move(actions)), network_(std::move(network)), training_(std::move(training)) {
  if (network_.shape().outputs != actions_.size()) {
    throw std::invalid_argument("the network has " + std::to_string(network_.shape().outputs) +
                                " outputs, the action table " + std::to_string(actions_.size()));
  }
}

nlohmann::json Policy::header() const {
  const QNetworkShape& s = network_.shape();
  return {{"format", "atc-dqn"},
          {"encoder", {{"name", encoder_.name()}}},
          {"action_table", to_json(actions_)},
          {"network",
           {{"inputs", s.inputs},
            {"hidden", {s.hidden1, s.hidden2}},
            {"outputs", s.outputs},
            {"dueling", s.dueling}}},
          {"training", training_}};
}

void Policy::save(const std::string& path) const {
  write_model(path, {header(), network_.to_tensors()});
}

Policy Policy::load(const std::string& path) {
  const Model model = read_model(path);
  const nlohmann::json& h = model.header;
  const auto need = [&](const char* key) -> const nlohmann::json& {
    if (!h.contains(key)) throw ModelFileError(path, std::string("header has no \"") + key + "\"");
    return h[key];
  };
  if (need("format") != "atc-dqn") throw ModelFileError(path, "header format is not \"atc-dqn\"");
  const GridEncoder encoder;
  const nlohmann::json& enc = need("encoder");
  if (!enc.is_object() || !enc.contains("name") || enc["name"] != encoder.name()) {
    throw ModelFileError(
        path, "encoder " + enc.dump() + " is not this build's \"" + encoder.name() + "\"");
  }
  ActionTable actions = action_table_from_json(need("action_table"), path);
  const nlohmann::json& n = need("network");
  QNetworkShape shape;
  try {
    shape.inputs = n.at("inputs").get<std::size_t>();
    shape.hidden1 = n.at("hidden").at(0).get<std::size_t>();
    shape.hidden2 = n.at("hidden").at(1).get<std::size_t>();
    shape.outputs = n.at("outputs").get<std::size_t>();
    shape.dueling = n.at("dueling").get<bool>();
  } catch (const nlohmann::json::exception& e) {
    throw ModelFileError(path, std::string("header network: ") + e.what());
  }
  if (shape.inputs != GridEncoder::kSize) {
    throw ModelFileError(path, "network inputs " + std::to_string(shape.inputs) +
                                   " are not the encoder's " + std::to_string(GridEncoder::kSize));
  }
  if (shape.outputs != actions.size()) {
    throw ModelFileError(path, "network outputs " + std::to_string(shape.outputs) +
                                   " are not the action table's " + std::to_string(actions.size()));
  }
  QNetwork network = QNetwork::from_tensors(shape, model.tensors, path);
  return Policy(std::move(actions), std::move(network),
                h.value("training", nlohmann::json::object()));
}

std::vector<RankedAction> Policy::rank(const SparseState& state, const std::vector<bool>& mask,
                                       QNetwork::Activations& scratch) const {
  network_.forward(state, scratch);
  std::vector<RankedAction> out;
  for (std::size_t i = 0; i < actions_.size() && i < mask.size(); ++i) {
    if (mask[i]) out.push_back({i, actions_.action(i), scratch.q(static_cast<Eigen::Index>(i))});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const RankedAction& a, const RankedAction& b) { return a.q > b.q; });
  return out;
}

}  // namespace atc::policy
