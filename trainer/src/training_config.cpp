// The training configuration: the reference profile overlaid by a TOML file, on a key table.
#include "atc/trainer/training_config.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <functional>
#include <limits>
#include <span>
#include <sstream>
#include <type_traits>

#include "atc/common/config_keys.hpp"
#include "atc/policy/checksums.hpp"
#include "atc/simulator/units.hpp"

namespace atc::trainer {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::int64_t kLongMax = std::numeric_limits<long>::max();

constexpr std::array<common::Named<policy::EncoderKind>, 2> kEncoders{{
    {"grid", policy::EncoderKind::kGrid},
    {"relative", policy::EncoderKind::kRelative},
}};

constexpr std::array<common::Named<bool>, 2> kCommandRewards{{
    {"final_period", false},
    {"every_period", true},
}};

constexpr std::string_view kHeader =
    "The reference profile (PAPER_NOTES.md, Learner and Reward): the paper's Table 3 read as "
    "Stable-Baselines 2 reads it, Table 4's reward, the paper's network. atc-train uses it when "
    "no --config is given; a --config file changes only the keys it sets (every key must be one "
    "of these). Compiled into atc-train: this file is what `atc-train --default-config` prints, "
    "and "
    "a test keeps the two equal.";

/// A speed kept in m/s and written in knots. A reader changes it only when the file sets it.
template <class V, class Mps>
void knots(V& v, const common::KeyDoc& doc, Mps& mps, double lo, double hi) {
  double kt = simulator::mps_to_kt(mps);
  const double before = kt;
  v.number(doc, kt, lo, hi);
  if constexpr (!std::is_const_v<Mps>) {
    if (kt != before) mps = simulator::kt_to_mps(kt);
  }
}

/// The key table (common/config_keys.hpp): every key of the profile, once. `C` is
/// TrainingConfig, or const TrainingConfig for the writers.
template <class V, class C>
void training_keys(V& v, C& c) {
  auto& l = c.learner;
  v.integer({"learner", "steps", "Training steps (environment steps)", "", "--steps overrides it"},
            l.steps, 1, kLongMax);
  v.number({"learner", "learning_rate", "Adam's learning rate"}, l.learning_rate, 1e-12, 1.0);
  v.integer(
      {"learner", "buffer_size", "Replay memory", "transitions", "at least learner.batch_size"},
      l.buffer_size, 1, 100'000'000);
  v.integer({"learner", "batch_size", "Transitions per update"}, l.batch_size, 1, 65536);
  v.number({"learner", "gamma", "Discount"}, l.gamma, 0.0, 1.0);
  v.integer({"learner", "learning_starts", "No update before this many steps"}, l.learning_starts,
            0, kLongMax);
  v.integer({"learner", "train_freq", "Environment steps per update"}, l.train_freq, 1, kLongMax);
  v.integer({"learner", "target_update_interval",
             "The target network is copied every this many steps once learning started"},
            l.target_update_interval, 1, kLongMax);
  v.number({"learner", "exploration_fraction",
            "Epsilon falls linearly from exploration_initial_eps to exploration_final_eps over "
            "this share of the steps"},
           l.exploration_fraction, 0.0, 1.0);
  v.number({"learner", "exploration_initial_eps", "Epsilon at the first step"},
           l.exploration_initial_eps, 0.0, 1.0);
  v.number({"learner", "exploration_final_eps", "Epsilon once exploration_fraction is over"},
           l.exploration_final_eps, 0.0, 1.0);
  v.number({"learner", "grad_norm_clipping", "Each gradient tensor is clipped to this L2 norm"},
           l.grad_norm_clipping, 1e-12, kInf);
  v.number({"learner", "huber_delta", "The Huber loss's delta"}, l.huber_delta, 1e-12, kInf);
  v.number({"learner", "adam_beta1", "Adam's beta1"}, l.adam.beta1, 0.0, 0.999999);
  v.number({"learner", "adam_beta2", "Adam's beta2"}, l.adam.beta2, 0.0, 0.999999999);
  v.number({"learner", "adam_epsilon", "Adam's epsilon"}, l.adam.epsilon, 1e-300, 1.0);
  v.boolean({"learner", "double_q", "Double-DQN targets", "", "false: vanilla DQN targets"},
            l.double_q);
  v.integer({"learner", "n_step", "n-step returns", "",
             "1: one-step, as Stable-Baselines 2; more only without prioritised replay"},
            l.n_step, 1, 5);
  v.integers({"learner", "checkpoints", "Model files are written at these steps", "",
              "increasing; --checkpoints overrides them"},
             l.checkpoints, 1, kLongMax);

  auto& p = l.prioritized_replay;
  v.boolean({"learner.prioritized_replay", "enabled",
             "Stable-Baselines 2's prioritised replay (Schaul et al.)", "",
             "off, as in Stable-Baselines 2's defaults"},
            p.enabled);
  v.number({"learner.prioritized_replay", "alpha", "Priorities are |TD error| + epsilon to alpha"},
           p.alpha, 0.0, 1.0);
  v.number(
      {"learner.prioritized_replay", "beta0",
       "The importance-sampling exponent at the first step, raised linearly to 1 over the run"},
      p.beta0, 0.0, 1.0);
  v.number({"learner.prioritized_replay", "epsilon", "Added to every priority"}, p.epsilon, 1e-300,
           1.0);

  v.choice({"network", "encoder", "The state encoder", "",
            "grid: the paper's 20 x 20 x 20 cells; relative: each pair aircraft's own state and "
            "intent and the others as a set in its track frame, a Deep Sets network shared by A "
            "and B (trainer/README.md)"},
           c.encoder, std::span<const common::Named<policy::EncoderKind>>(kEncoders));
  std::vector<long> hidden{c.hidden1, c.hidden2};
  v.integers({"network", "hidden", "Units of the two hidden layers", "",
              "64 and 64: the paper's network; relative: the head's, after the pooling"},
             hidden, 1, kLongMax, 2);
  if constexpr (!std::is_const_v<C>) {
    c.hidden1 = hidden[0];
    c.hidden2 = hidden[1];
  }
  std::vector<long> set_hidden{c.set_hidden1, c.set_hidden2};
  v.integers({"network", "set_hidden",
              "Units of the two layers each element goes through before the pooling", "",
              "relative encoder only"},
             set_hidden, 1, kLongMax, 2);
  if constexpr (!std::is_const_v<C>) {
    c.set_hidden1 = set_hidden[0];
    c.set_hidden2 = set_hidden[1];
  }
  v.boolean({"network", "dueling", "A dueling head (value and advantage streams)", "",
             "false: the paper's one stream; grid encoder only"},
            c.dueling);

  auto& e = c.environment;
  v.number({"environment", "period_s", "One resolution period", "seconds"}, e.period_s, 5.0, 600.0);
  v.integer({"environment", "max_periods", "Periods an episode lasts at most"}, e.max_periods, 1,
            20);
  v.number({"environment", "window_after_los_s",
            "Success: separated until the first predicted loss + this", "seconds"},
           e.window_after_los_s, 0.0, 360.0);
  v.number({"environment", "level_min_m", "Commands stay within this band: its lowest level",
            "metres", "below level_max_m"},
           e.band.min_m, 0.0, 20000.0);
  v.number({"environment", "level_max_m", "Its highest level", "metres"}, e.band.max_m, 0.0,
           20000.0);
  v.text({"environment", "action_table", "The action table", "", "known: \"paper\""},
         c.action_table, 64, false);

  auto& r = e.reward;
  v.number({"reward", "p_time", "r1 on success at minute i: p_time - q_time i (Table 4)"}, r.p_time,
           -kInf, kInf);
  v.number({"reward", "q_time", "r1's cost per minute"}, r.q_time, -kInf, kInf);
  v.number({"reward", "p_altitude", "r2: p_altitude - |H| / h_max_m q_altitude"}, r.p_altitude,
           -kInf, kInf);
  v.number({"reward", "q_altitude", "r2's cost of the full change"}, r.q_altitude, -kInf, kInf);
  v.number({"reward", "h_max_m", "r2's and r5's largest level change", "metres"}, r.h_max_m, 1.0,
           10000.0);
  v.number({"reward", "h_min_m", "r5's smallest level change", "metres", "below h_max_m"},
           r.h_min_m, 0.0, 10000.0);
  v.number({"reward", "p_speed", "r3: p_speed - |V| / v_max_kt q_speed"}, r.p_speed, -kInf, kInf);
  v.number({"reward", "q_speed", "r3's cost of the full change"}, r.q_speed, -kInf, kInf);
  knots(v, {"reward", "v_max_kt", "r3's and r6's largest speed change", "knots"}, r.v_max_mps, 1.0,
        200.0);
  knots(v, {"reward", "v_min_kt", "r6's smallest speed change", "knots", "below v_max_kt"},
        r.v_min_mps, 0.0, 200.0);
  v.number({"reward", "p_offset", "r4 of a lateral offset"}, r.p_offset, -kInf, kInf);
  v.number({"reward", "q_direct", "r4 of a direct to the next waypoint"}, r.q_direct, -kInf, kInf);
  v.number({"reward", "p_alt_change",
            "r5: p_alt_change - |(H - H_prev) / (h_max_m - h_min_m)| q_alt_change"},
           r.p_alt_change, -kInf, kInf);
  v.number({"reward", "q_alt_change", "r5's cost"}, r.q_alt_change, -kInf, kInf);
  v.number({"reward", "p_spd_change",
            "r6: p_spd_change - |(V - V_prev) / (v_max_kt - v_min_kt)| q_spd_change"},
           r.p_spd_change, -kInf, kInf);
  v.number({"reward", "q_spd_change", "r6's cost"}, r.q_spd_change, -kInf, kInf);
  v.number({"reward", "p_fail", "r7 on failure"}, r.p_fail, -kInf, kInf);
  v.number({"reward", "scale", "R = (the sum of the components) / scale"}, r.scale, 1e-12, kInf);
  v.choice({"reward", "command_reward", "Which commands earn r2 to r6", "",
            "every_period is PAPER_NOTES read literally: then useless commands earn more than "
            "they cost (trainer/README.md)"},
           r.every_period_commands, std::span<const common::Named<bool>>(kCommandRewards));
}

/// The rules between keys, once every key is read.
void check_rules(const common::TomlReader& reader, const TrainingConfig& c) {
  const auto below = [&](std::string_view low, double low_value, std::string_view high,
                         double high_value) {
    if (low_value < high_value) return;
    throw reader.rule_error({low, high}, std::string(low) + " = " + common::number_text(low_value) +
                                             " must be below " + std::string(high) + " = " +
                                             common::number_text(high_value));
  };
  const EnvironmentSettings& e = c.environment;
  below("environment.level_min_m", e.band.min_m, "environment.level_max_m", e.band.max_m);
  below("reward.h_min_m", e.reward.h_min_m, "reward.h_max_m", e.reward.h_max_m);
  below("reward.v_min_kt", simulator::mps_to_kt(e.reward.v_min_mps), "reward.v_max_kt",
        simulator::mps_to_kt(e.reward.v_max_mps));
  const LearnerSettings& l = c.learner;
  if (l.buffer_size < l.batch_size)
    throw reader.rule_error(
        {"learner.buffer_size", "learner.batch_size"},
        "learner.buffer_size must hold at least one batch (learner.batch_size)");
  if (std::adjacent_find(l.checkpoints.begin(), l.checkpoints.end(), std::greater_equal<>()) !=
      l.checkpoints.end())
    throw reader.rule_error({"learner.checkpoints"}, "learner.checkpoints must be increasing");
  if (c.action_table != "paper")
    throw reader.rule_error(
        {"environment.action_table"},
        "environment.action_table: unknown table \"" + c.action_table + "\" (known: paper)");
  if (c.dueling && c.encoder != policy::EncoderKind::kGrid)
    throw reader.rule_error({"network.dueling", "network.encoder"},
                            "network.dueling is for the grid encoder only");
  if (l.prioritized_replay.enabled && l.n_step > 1)
    throw reader.rule_error(
        {"learner.n_step", "learner.prioritized_replay.enabled"},
        "learner.n_step > 1 with prioritised replay is not supported: choose one");
}

}  // namespace

TrainingConfig parse_training_config(std::string_view toml_text, const std::string& source,
                                     const TrainingConfig& base) {
  common::TomlReader reader(toml_text, source);
  TrainingConfig c = base;
  training_keys(reader, c);
  reader.finish();
  c.learner.adam.learning_rate = c.learner.learning_rate;
  check_rules(reader, c);
  return c;
}

TrainingConfig reference_config() { return TrainingConfig{}; }

TrainingConfig read_training_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TrainingConfigError(path + ": cannot open the configuration file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw TrainingConfigError(path + ": cannot read the configuration file");
  return parse_training_config(text.str(), path, reference_config());
}

nlohmann::json to_json(const TrainingConfig& config) {
  common::JsonWriter writer;
  training_keys(writer, config);
  return writer.json();
}

std::string default_training_file() {
  common::DefaultFileWriter writer(kHeader);
  const TrainingConfig reference = reference_config();
  training_keys(writer, reference);
  return writer.text();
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

policy::QFunction network_of(const TrainingConfig& config) {
  const std::size_t outputs = action_table_of(config).size();
  if (config.encoder == policy::EncoderKind::kRelative) {
    policy::SetQNetworkShape shape;
    shape.set_hidden1 = static_cast<std::size_t>(config.set_hidden1);
    shape.set_hidden2 = static_cast<std::size_t>(config.set_hidden2);
    shape.hidden1 = static_cast<std::size_t>(config.hidden1);
    shape.hidden2 = static_cast<std::size_t>(config.hidden2);
    shape.outputs = outputs;
    return policy::SetQNetwork(shape);
  }
  policy::QNetworkShape shape;
  shape.inputs = policy::GridEncoder::kSize;
  shape.hidden1 = static_cast<std::size_t>(config.hidden1);
  shape.hidden2 = static_cast<std::size_t>(config.hidden2);
  shape.outputs = outputs;
  shape.dueling = config.dueling;
  return policy::QNetwork(shape);
}

}  // namespace atc::trainer
