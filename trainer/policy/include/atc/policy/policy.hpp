// A policy as the service uses it: the model file's network, encoder and action table, loaded
// and checked together, ranking the feasible actions by Q-value.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atc/policy/action_table.hpp"
#include "atc/policy/q_function.hpp"
#include "atc/policy/state_encoder.hpp"

namespace atc::policy {

/// One feasible action with its Q-value.
struct RankedAction {
  std::size_t index;
  PolicyAction action;
  float q;
};

/// Network + encoder + action table. The model file's header records:
///   "format": "atc-dqn", "encoder": {"name": ...}, "action_table": {"name", "commands": [{"kind",
///   "change"}]}, "network": {...} (QFunction::header(), by encoder), "training": {...}
/// (the training configuration, its hash, seeds, step count and git revision, written by the
/// trainer; free-form here). Thread-compatible: rank() is const, each thread its Activations.
class Policy {
 public:
  Policy(ActionTable actions, QFunction network,
         nlohmann::json training = nlohmann::json::object());

  /// Loads and checks a model file: the encoder must be one of this build's (grid or relative),
  /// the action table must parse and match the network's outputs, the network's header its
  /// encoder, the tensors the declared layer sizes.
  /// @throws ModelFileError naming the file and what does not match.
  static Policy load(const std::string& path);
  /// Writes the model file (header as above, the network's tensors).
  void save(const std::string& path) const;

  /// The feasible actions (mask[i] true) ranked by Q-value, best first.
  std::vector<RankedAction> rank(const EncodedState& state, const std::vector<bool>& mask,
                                 QFunction::Activations& scratch) const;

  const ActionTable& actions() const { return actions_; }
  const QFunction& network() const { return network_; }
  QFunction& network() { return network_; }
  /// The encoder the network reads (encode a DecisionInput with it, then rank()).
  const StateEncoder& encoder() const { return encoder_; }
  const nlohmann::json& training() const { return training_; }
  /// The header the model file carries.
  nlohmann::json header() const;

 private:
  ActionTable actions_;
  QFunction network_;
  StateEncoder encoder_;
  nlohmann::json training_;
};

/// The action table as JSON ({"name", "commands": [{"kind", "change"}]}) and back; the reader
/// throws ModelFileError naming `source` and the offending entry.
nlohmann::json to_json(const ActionTable& table);
ActionTable action_table_from_json(const nlohmann::json& j, const std::string& source);

}  // namespace atc::policy
