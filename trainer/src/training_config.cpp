// The training configuration: the compiled-in reference profile overlaid by a TOML file.
#include "atc/trainer/training_config.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "atc/policy/checksums.hpp"
#include "atc/simulator/units.hpp"

namespace atc::trainer {
namespace detail {
extern const std::string_view kReferenceProfileToml;
}  // namespace detail

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr long kLongMax = std::numeric_limits<long>::max();

/// Reads the keys a file sets into a configuration, remembering every key it knows so that
/// finish() can name any key that is not one of them.
class Overlay {
 public:
  Overlay(const toml::table& root, std::string source) : root_(root), source_(std::move(source)) {}

  void number(const std::string& table, const std::string& key, double& out, double lo, double hi) {
    const toml::node* n = find(table, key);
    if (n == nullptr) return;
    const std::optional<double> v = n->value<double>();
    if (!v || (!n->is_floating_point() && !n->is_integer()))
      fail(*n, table, key, "expected a number");
    if (!std::isfinite(*v) || *v < lo || *v > hi) fail(*n, table, key, range(lo, hi));
    out = *v;
  }
  void integer(const std::string& table, const std::string& key, long& out, long lo, long hi) {
    const toml::node* n = find(table, key);
    if (n == nullptr) return;
    if (!n->is_integer()) fail(*n, table, key, "expected an integer");
    const auto v = n->value<std::int64_t>().value_or(0);
    if (v < lo || v > hi)
      fail(*n, table, key, range(static_cast<double>(lo), static_cast<double>(hi)));
    out = static_cast<long>(v);
  }
  void boolean(const std::string& table, const std::string& key, bool& out) {
    const toml::node* n = find(table, key);
    if (n == nullptr) return;
    if (!n->is_boolean()) fail(*n, table, key, "expected true or false");
    out = n->value<bool>().value_or(false);
  }
  void string(const std::string& table, const std::string& key, std::string& out) {
    const toml::node* n = find(table, key);
    if (n == nullptr) return;
    if (!n->is_string()) fail(*n, table, key, "expected a string");
    out = n->value<std::string>().value_or("");
  }
  void integers(const std::string& table, const std::string& key, std::vector<long>& out, long lo) {
    const toml::node* n = find(table, key);
    if (n == nullptr) return;
    const toml::array* a = n->as_array();
    if (a == nullptr) fail(*n, table, key, "expected an array of integers");
    std::vector<long> values;
    for (const toml::node& e : *a) {
      if (!e.is_integer()) fail(e, table, key, "expected an array of integers");
      const auto v = e.value<std::int64_t>().value_or(0);
      if (v < lo) fail(e, table, key, "every value must be >= " + std::to_string(lo));
      values.push_back(static_cast<long>(v));
    }
    out = std::move(values);
  }

  /// Fails on the first key of the file that no reader asked for.
  void finish() const { check_table(root_, ""); }

 private:
  const toml::node* find(const std::string& table, const std::string& key) {
    known_tables_.insert(table);
    if (table.find('.') != std::string::npos)
      known_tables_.insert(table.substr(0, table.find('.')));
    known_keys_[table].insert(key);
    const toml::node* t = root_.at_path(table).node();
    if (t == nullptr) return nullptr;
    if (!t->is_table()) fail(*t, table, "", "expected a table");
    return t->as_table()->get(key);
  }
  void check_table(const toml::table& t, const std::string& path) const {
    for (const auto& [k, v] : t) {
      const std::string key(k.str());
      const std::string sub = path.empty() ? key : path + "." + key;
      if (v.is_table() && known_tables_.contains(sub)) {
        check_table(*v.as_table(), sub);
        continue;
      }
      const auto it = known_keys_.find(path);
      if (it == known_keys_.end() || !it->second.contains(key))
        fail(v, path, key, path.empty() ? "unknown table or key" : "unknown key");
    }
  }
  [[noreturn]] void fail(const toml::node& n, const std::string& table, const std::string& key,
                         const std::string& what) const {
    std::ostringstream os;
    os << source_ << ':' << n.source().begin.line << ": "
       << (table.empty() ? key
           : key.empty() ? table
                         : table + "." + key)
       << ": " << what;
    throw TrainingConfigError(os.str());
  }
  static std::string range(double lo, double hi) {
    std::ostringstream os;
    os << "must be in [" << lo << ", " << (hi == kInf ? std::string("inf") : std::to_string(hi))
       << "]";
    return os.str();
  }

  const toml::table& root_;
  std::string source_;
  std::set<std::string> known_tables_;
  std::map<std::string, std::set<std::string>> known_keys_;
};

void overlay(Overlay& o, TrainingConfig& c) {
  LearnerSettings& l = c.learner;
  const std::string lt = "learner";
  o.integer(lt, "steps", l.steps, 1, kLongMax);
  o.number(lt, "learning_rate", l.learning_rate, 1e-12, 1.0);
  o.integer(lt, "buffer_size", l.buffer_size, 1, 100'000'000);
  o.integer(lt, "batch_size", l.batch_size, 1, 65536);
  o.number(lt, "gamma", l.gamma, 0.0, 1.0);
  o.integer(lt, "learning_starts", l.learning_starts, 0, kLongMax);
  o.integer(lt, "train_freq", l.train_freq, 1, kLongMax);
  o.integer(lt, "target_update_interval", l.target_update_interval, 1, kLongMax);
  o.number(lt, "exploration_fraction", l.exploration_fraction, 0.0, 1.0);
  o.number(lt, "exploration_initial_eps", l.exploration_initial_eps, 0.0, 1.0);
  o.number(lt, "exploration_final_eps", l.exploration_final_eps, 0.0, 1.0);
  o.number(lt, "grad_norm_clipping", l.grad_norm_clipping, 1e-12, kInf);
  o.number(lt, "huber_delta", l.huber_delta, 1e-12, kInf);
  o.number(lt, "adam_beta1", l.adam.beta1, 0.0, 0.999999);
  o.number(lt, "adam_beta2", l.adam.beta2, 0.0, 0.999999999);
  o.number(lt, "adam_epsilon", l.adam.epsilon, 1e-300, 1.0);
  o.boolean(lt, "double_q", l.double_q);
  o.integer(lt, "n_step", l.n_step, 1, 5);
  o.integers(lt, "checkpoints", l.checkpoints, 1);
  l.adam.learning_rate = l.learning_rate;

  const std::string pt = "learner.prioritized_replay";
  o.boolean(pt, "enabled", l.prioritized_replay.enabled);
  o.number(pt, "alpha", l.prioritized_replay.alpha, 0.0, 1.0);
  o.number(pt, "beta0", l.prioritized_replay.beta0, 0.0, 1.0);
  o.number(pt, "epsilon", l.prioritized_replay.epsilon, 1e-300, 1.0);

  std::vector<long> hidden{c.hidden1, c.hidden2};
  o.integers("network", "hidden", hidden, 1);
  if (hidden.size() != 2)
    throw TrainingConfigError("network.hidden: the paper's network has two hidden layers, got " +
                              std::to_string(hidden.size()));
  c.hidden1 = hidden[0];
  c.hidden2 = hidden[1];
  o.boolean("network", "dueling", c.dueling);

  EnvironmentSettings& e = c.environment;
  const std::string et = "environment";
  o.number(et, "period_s", e.period_s, 5.0, 600.0);
  long periods = e.max_periods;
  o.integer(et, "max_periods", periods, 1, 20);
  e.max_periods = static_cast<int>(periods);
  o.number(et, "window_after_los_s", e.window_after_los_s, 0.0, 360.0);
  o.number(et, "level_min_m", e.band.min_m, 0.0, 20000.0);
  o.number(et, "level_max_m", e.band.max_m, 0.0, 20000.0);
  o.string(et, "action_table", c.action_table);

  RewardParameters& r = e.reward;
  const std::string rt = "reward";
  o.number(rt, "p_time", r.p_time, -kInf, kInf);
  o.number(rt, "q_time", r.q_time, -kInf, kInf);
  o.number(rt, "p_altitude", r.p_altitude, -kInf, kInf);
  o.number(rt, "q_altitude", r.q_altitude, -kInf, kInf);
  o.number(rt, "h_max_m", r.h_max_m, 1.0, 10000.0);
  o.number(rt, "h_min_m", r.h_min_m, 0.0, 10000.0);
  o.number(rt, "p_speed", r.p_speed, -kInf, kInf);
  o.number(rt, "q_speed", r.q_speed, -kInf, kInf);
  double v_max_kt = simulator::mps_to_kt(r.v_max_mps), v_min_kt = simulator::mps_to_kt(r.v_min_mps);
  o.number(rt, "v_max_kt", v_max_kt, 1.0, 200.0);
  o.number(rt, "v_min_kt", v_min_kt, 0.0, 200.0);
  r.v_max_mps = simulator::kt_to_mps(v_max_kt);
  r.v_min_mps = simulator::kt_to_mps(v_min_kt);
  o.number(rt, "p_offset", r.p_offset, -kInf, kInf);
  o.number(rt, "q_direct", r.q_direct, -kInf, kInf);
  o.number(rt, "p_alt_change", r.p_alt_change, -kInf, kInf);
  o.number(rt, "q_alt_change", r.q_alt_change, -kInf, kInf);
  o.number(rt, "p_spd_change", r.p_spd_change, -kInf, kInf);
  o.number(rt, "q_spd_change", r.q_spd_change, -kInf, kInf);
  o.number(rt, "p_fail", r.p_fail, -kInf, kInf);
  o.number(rt, "scale", r.scale, 1e-12, kInf);
  std::string command_reward = r.every_period_commands ? "every_period" : "final_period";
  o.string(rt, "command_reward", command_reward);
  if (command_reward != "every_period" && command_reward != "final_period")
    throw TrainingConfigError("reward.command_reward: \"" + command_reward +
                              R"(" is neither "final_period" nor "every_period")");
  r.every_period_commands = command_reward == "every_period";
  o.finish();
}

/// Checks between keys, once the whole file is read.
void check_consistency(const TrainingConfig& c, const std::string& source) {
  const auto fail = [&](const std::string& what) {
    throw TrainingConfigError(source + ": " + what);
  };
  if (c.environment.band.min_m >= c.environment.band.max_m)
    fail("environment.level_min_m must be below environment.level_max_m");
  if (c.environment.reward.h_min_m >= c.environment.reward.h_max_m)
    fail("reward.h_min_m must be below reward.h_max_m");
  if (c.environment.reward.v_min_mps >= c.environment.reward.v_max_mps)
    fail("reward.v_min_kt must be below reward.v_max_kt");
  if (c.learner.buffer_size < c.learner.batch_size)
    fail("learner.buffer_size must hold at least one batch (learner.batch_size)");
  for (std::size_t i = 1; i < c.learner.checkpoints.size(); ++i)
    if (c.learner.checkpoints[i] <= c.learner.checkpoints[i - 1])
      fail("learner.checkpoints must be increasing");
  if (c.action_table != "paper")
    fail("environment.action_table: unknown table \"" + c.action_table + "\" (known: paper)");
  if (c.learner.prioritized_replay.enabled && c.learner.n_step > 1)
    fail("learner.n_step > 1 with prioritised replay is not supported: choose one");
}

}  // namespace

TrainingConfig parse_training_config(std::string_view toml_text, const std::string& source,
                                     const TrainingConfig& base) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source << ':' << e.source().begin.line << ": " << e.description();
    throw TrainingConfigError(os.str());
  }
  TrainingConfig c = base;
  Overlay o(root, source);
  overlay(o, c);
  check_consistency(c, source);
  return c;
}

TrainingConfig reference_config() {
  static const TrainingConfig reference =
      parse_training_config(detail::kReferenceProfileToml, "reference.toml", TrainingConfig{});
  return reference;
}

TrainingConfig read_training_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TrainingConfigError(path + ": cannot open the configuration file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw TrainingConfigError(path + ": cannot read the configuration file");
  return parse_training_config(text.str(), path, reference_config());
}

nlohmann::json to_json(const TrainingConfig& c) {
  const LearnerSettings& l = c.learner;
  const RewardParameters& r = c.environment.reward;
  using nlohmann::json;
  return json{{"learner",
               {{"steps", l.steps},
                {"learning_rate", l.learning_rate},
                {"buffer_size", l.buffer_size},
                {"batch_size", l.batch_size},
                {"gamma", l.gamma},
                {"learning_starts", l.learning_starts},
                {"train_freq", l.train_freq},
                {"target_update_interval", l.target_update_interval},
                {"exploration_fraction", l.exploration_fraction},
                {"exploration_initial_eps", l.exploration_initial_eps},
                {"exploration_final_eps", l.exploration_final_eps},
                {"grad_norm_clipping", l.grad_norm_clipping},
                {"huber_delta", l.huber_delta},
                {"adam_beta1", l.adam.beta1},
                {"adam_beta2", l.adam.beta2},
                {"adam_epsilon", l.adam.epsilon},
                {"double_q", l.double_q},
                {"n_step", l.n_step},
                {"checkpoints", l.checkpoints},
                {"prioritized_replay",
                 {{"enabled", l.prioritized_replay.enabled},
                  {"alpha", l.prioritized_replay.alpha},
                  {"beta0", l.prioritized_replay.beta0},
                  {"epsilon", l.prioritized_replay.epsilon}}}}},
              {"network", {{"hidden", {c.hidden1, c.hidden2}}, {"dueling", c.dueling}}},
              {"environment",
               {{"period_s", c.environment.period_s},
                {"max_periods", c.environment.max_periods},
                {"window_after_los_s", c.environment.window_after_los_s},
                {"level_min_m", c.environment.band.min_m},
                {"level_max_m", c.environment.band.max_m},
                {"action_table", c.action_table}}},
              {"reward",
               {{"p_time", r.p_time},
                {"q_time", r.q_time},
                {"p_altitude", r.p_altitude},
                {"q_altitude", r.q_altitude},
                {"h_max_m", r.h_max_m},
                {"h_min_m", r.h_min_m},
                {"p_speed", r.p_speed},
                {"q_speed", r.q_speed},
                {"v_max_kt", simulator::mps_to_kt(r.v_max_mps)},
                {"v_min_kt", simulator::mps_to_kt(r.v_min_mps)},
                {"p_offset", r.p_offset},
                {"q_direct", r.q_direct},
                {"p_alt_change", r.p_alt_change},
                {"q_alt_change", r.q_alt_change},
                {"p_spd_change", r.p_spd_change},
                {"q_spd_change", r.q_spd_change},
                {"p_fail", r.p_fail},
                {"scale", r.scale},
                {"command_reward", r.every_period_commands ? "every_period" : "final_period"}}}};
}

std::string config_hash(const TrainingConfig& config) {
  const std::string text = to_json(config).dump();
  return policy::to_hex(
      policy::sha256({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}));
}

policy::ActionTable action_table_of(const TrainingConfig& config) {
  if (config.action_table == "paper") return policy::ActionTable::paper();
  throw TrainingConfigError("environment.action_table: unknown table \"" + config.action_table +
                            "\"");
}

policy::QNetworkShape network_shape_of(const TrainingConfig& config) {
  policy::QNetworkShape shape;
  shape.inputs = policy::GridEncoder::kSize;
  shape.hidden1 = static_cast<std::size_t>(config.hidden1);
  shape.hidden2 = static_cast<std::size_t>(config.hidden2);
  shape.outputs = action_table_of(config).size();
  shape.dueling = config.dueling;
  return shape;
}

}  // namespace atc::trainer
