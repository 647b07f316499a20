// Loading, checking, saving and querying a policy.
#include "atc/policy/policy.hpp"

#include <algorithm>
#include <optional>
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

Policy::Policy(ActionTable actions, QFunction network, nlohmann::json training)
    : actions_(std::move(actions)),
      network_(std::move(network)),
      encoder_(network_.encoder()),
      training_(std::move(training)) {
  if (network_.outputs() != actions_.size()) {
    throw std::invalid_argument("the network has " + std::to_string(network_.outputs()) +
                                " outputs, the action table " + std::to_string(actions_.size()));
  }
}

nlohmann::json Policy::header() const {
  return {{"format", "atc-dqn"},
          {"encoder", {{"name", encoder_.name()}}},
          {"action_table", to_json(actions_)},
          {"network", network_.header()},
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
  const nlohmann::json& enc = need("encoder");
  const std::optional<EncoderKind> kind =
      enc.is_object() && enc.contains("name") && enc["name"].is_string()
          ? StateEncoder::from_model_name(enc["name"].get<std::string>())
          : std::nullopt;
  if (!kind) {
    throw ModelFileError(path, "encoder " + enc.dump() + " is none of this build's (\"" +
                                   StateEncoder(EncoderKind::kGrid).name() + "\", \"" +
                                   StateEncoder(EncoderKind::kRelative).name() + "\")");
  }
  ActionTable actions = action_table_from_json(need("action_table"), path);
  QFunction network = QFunction::from_model(*kind, need("network"), model.tensors, path);
  if (network.outputs() != actions.size()) {
    throw ModelFileError(path, "network outputs " + std::to_string(network.outputs()) +
                                   " are not the action table's " + std::to_string(actions.size()));
  }
  return Policy(std::move(actions), std::move(network),
                h.value("training", nlohmann::json::object()));
}

std::vector<RankedAction> Policy::rank(const EncodedState& state, const std::vector<bool>& mask,
                                       QFunction::Activations& scratch) const {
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
