// The advisory service's configuration: file search, strict TOML reading, flags and environment.
#include "atc/service/advisor_config.hpp"

#include <toml++/toml.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <system_error>
#include <utility>

#include "atc/dds/domain.hpp"
#include "atc/dds/error.hpp"

namespace atc::service {
namespace {

namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::int64_t kIntMax = std::numeric_limits<int>::max();
/// ServiceHealth.instance is a string<64>.
constexpr std::size_t kInstanceMaxChars = 64;
/// advice.act_delay_s at most: two minutes to act is no longer tactical advice.
constexpr double kMaxActDelayS = 120.0;
/// Advisory.ranked is a sequence<Resolution, 8>.
constexpr std::int64_t kMaxRanked = 8;
/// A resolution is verified to 120 s beyond the detection horizon (DESIGN.md, "Horizons").
constexpr double kVerifyMarginS = 120.0;

template <class E>
struct Named {
  std::string_view name;
  E value;
};
constexpr std::array<Named<LevelSystem>, 2> kLevelSystems{{
    {"metric", LevelSystem::kMetric},
    {"feet", LevelSystem::kFeet},
}};
constexpr std::array<Named<LogLevel>, 4> kLogLevels{{
    {"error", LogLevel::kError},
    {"warn", LogLevel::kWarn},
    {"info", LogLevel::kInfo},
    {"debug", LogLevel::kDebug},
}};

template <class E, std::size_t N>
std::optional<E> value_named(const std::array<Named<E>, N>& names, std::string_view text) {
  for (const Named<E>& n : names) {
    if (n.name == text) return n.value;
  }
  return std::nullopt;
}

template <class E, std::size_t N>
std::string_view name_of(const std::array<Named<E>, N>& names, E value) {
  for (const Named<E>& n : names) {
    if (n.value == value) return n.name;
  }
  return "?";
}

template <class E, std::size_t N>
std::string one_of(const std::array<Named<E>, N>& names) {
  std::string text = "must be one of ";
  for (std::size_t i = 0; i < N; ++i) {
    text += (i == 0 ? "" : ", ") + std::string(names[i].name);
  }
  return text;
}

/// A number as people write it: whole numbers without exponent or decimals, others shortest.
std::string number_text(double v) {
  if (v == kInf) return "inf";
  if (std::floor(v) == v && std::fabs(v) < 1e15) {
    return std::to_string(static_cast<long long>(v));
  }
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return {buffer.data(), result.ptr};
}

std::string range_text(double lo, double hi) {
  if (hi == kInf) return "must be " + number_text(lo) + " or more";
  return "must be " + number_text(lo) + " to " + number_text(hi);
}

/// The value of a node as it appears in an error message.
std::string value_text(const toml::node& n) {
  if (const auto s = n.value_exact<std::string>()) return '"' + *s + '"';
  if (const auto i = n.value_exact<std::int64_t>()) return std::to_string(*i);
  if (const auto d = n.value_exact<double>()) return number_text(*d);
  if (const auto b = n.value_exact<bool>()) return *b ? "true" : "false";
  if (n.is_array()) return "[...]";
  if (n.is_table()) return "{...}";
  return "a date or time";
}

/// Reads the keys a file sets, remembering every key it was asked for, so that finish() can
/// name any table or key that is not one of them, and the line of each key for later checks.
class FileReader {
 public:
  FileReader(const toml::table& root, std::string source)
      : root_(root), source_(std::move(source)) {}

  template <class T>
  void number(const std::string& table, const std::string& key, T& out, double lo, double hi) {
    const toml::node* n = find(table, key);
    if (n == nullptr) return;
    if (!n->is_floating_point() && !n->is_integer()) fail(*n, table, key, "expected a number");
    const double v = n->value<double>().value_or(0.0);
    if (!std::isfinite(v) || v < lo || v > hi) fail(*n, table, key, range_text(lo, hi));
    out = static_cast<T>(v);
  }

  template <class T>
  void integer(const std::string& table, const std::string& key, T& out, std::int64_t lo,
               std::int64_t hi) {
    const toml::node* n = find(table, key);
    if (n == nullptr) return;
    if (!n->is_integer()) fail(*n, table, key, "expected an integer");
    const std::int64_t v = n->value_exact<std::int64_t>().value_or(0);
    if (v < lo || v > hi) {
      fail(*n, table, key, range_text(static_cast<double>(lo), static_cast<double>(hi)));
    }
    out = static_cast<T>(v);
  }

  /// A string of at most `max_chars` characters; `what_if_empty` rejects the empty string.
  void text(const std::string& table, const std::string& key, std::string& out,
            std::size_t max_chars, std::string_view what_if_empty = {}) {
    const toml::node* n = find(table, key);
    if (n == nullptr) return;
    if (!n->is_string()) fail(*n, table, key, "expected a string");
    std::string v = n->value_exact<std::string>().value_or("");
    if (v.empty() && !what_if_empty.empty()) fail(*n, table, key, std::string(what_if_empty));
    if (v.size() > max_chars) {
      fail(*n, table, key, "must be at most " + std::to_string(max_chars) + " characters");
    }
    out = std::move(v);
  }

  template <class E, std::size_t N>
  void choice(const std::string& table, const std::string& key, E& out,
              const std::array<Named<E>, N>& names) {
    const toml::node* n = find(table, key);
    if (n == nullptr) return;
    if (!n->is_string()) fail(*n, table, key, "expected a string");
    const std::optional<E> v = value_named(names, n->value_exact<std::string>().value_or(""));
    if (!v) fail(*n, table, key, one_of(names));
    out = *v;
  }

  /// Fails on the first table or key of the file that no reader asked for.
  void finish() const {
    for (const auto& [table_key, table_node] : root_) {
      const std::string table(table_key.str());
      const auto known = known_.find(table);
      if (known == known_.end()) {
        fail(table_node, table, "", table_node.is_table() ? "unknown table" : "unknown key");
      }
      if (!table_node.is_table()) fail(table_node, table, "", "expected a table");
      for (const auto& [key, node] : *table_node.as_table()) {
        if (!known->second.contains(std::string(key.str()))) {
          fail(node, table, std::string(key.str()), "unknown key");
        }
      }
    }
  }

  /// The line of `full_key` ("advice.k") if the file sets it.
  std::optional<std::int64_t> line_of(const std::string& full_key) const {
    const auto it = lines_.find(full_key);
    if (it == lines_.end()) return std::nullopt;
    return it->second;
  }

  const std::string& source() const { return source_; }

 private:
  const toml::node* find(const std::string& table, const std::string& key) {
    known_[table].insert(key);
    const toml::node* t = root_.get(table);
    if (t == nullptr) return nullptr;
    if (!t->is_table()) fail(*t, table, "", "expected a table");
    const toml::node* n = t->as_table()->get(key);
    if (n != nullptr) lines_[table + "." + key] = n->source().begin.line;
    return n;
  }

  [[noreturn]] void fail(const toml::node& n, const std::string& table, const std::string& key,
                         const std::string& what) const {
    std::ostringstream os;
    os << source_ << ':' << n.source().begin.line << ": " << table << (key.empty() ? "" : ".")
       << key;
    if (!n.is_table()) os << " = " << value_text(n);
    os << ": " << what;
    throw ConfigError(os.str());
  }

  const toml::table& root_;
  std::string source_;
  std::map<std::string, std::set<std::string>> known_;
  std::map<std::string, std::int64_t> lines_;
};

void read_keys(FileReader& r, AdvisorConfig& c) {
  r.integer("dds", "domain", c.domain, 0, dds::kMaxDomainId);
  r.text("dds", "profile", c.profile, std::numeric_limits<std::size_t>::max(), "must not be empty");

  r.text("model", "path", c.model_path, std::numeric_limits<std::size_t>::max());

  r.number("horizons", "detect_horizon_s", c.detect_horizon_s, 60.0, 3600.0);
  r.number("horizons", "predict_horizon_s", c.predict_horizon_s, 180.0, 7200.0);
  r.number("horizons", "end_hold_s", c.end_hold_s, 0.0, 60.0);

  r.number("advice", "advise_before_s", c.advise_before_s, 1.0, 3600.0);
  r.number("advice", "urgent_below_s", c.urgent_below_s, 0.0, 3600.0);
  r.number("advice", "reask_interval_s", c.reask_interval_s, 0.0, 3600.0);
  r.integer("advice", "k", c.k, 1, kMaxRanked);
  r.integer("advice", "top_verified", c.top_verified, 1, kIntMax);
  r.number("advice", "hysteresis_q", c.hysteresis_q, 0.0, kInf);
  r.number("advice", "search_checks_per_s", c.search_checks_per_s, 0.01, 1000.0);
  r.number("advice", "act_delay_s", c.act_delay_s, 0.0, kMaxActDelayS);
  r.number("advice", "pilot_reaction_s", c.pilot_reaction_s, 0.0, kMaxActDelayS);
  r.number("advice", "settle_s", c.settle_s, 0.0, 60.0);

  r.number("separation", "horizontal_m", c.separation_h_m, 1000.0, 100000.0);
  r.number("separation", "vertical_m", c.separation_v_m, 100.0, 1000.0);
  r.number("separation", "buffer_h_m", c.separation_buffer_h_m, 0.0, kInf);
  r.choice("separation", "level_system", c.level_system, kLevelSystems);

  r.number("input", "max_ahead_s", c.max_ahead_s, 0.0, 3600.0);
  r.number("input", "max_wall_ahead_s", c.max_wall_ahead_s, 1.0, 604800.0);
  r.number("input", "input_timeout_s", c.input_timeout_s, 1.0, 3600.0);
  r.number("input", "track_timeout_s", c.track_timeout_s, 1.0, 3600.0);
  r.number("input", "conformance_h_m", c.conformance_h_m, 0.0, kInf);
  r.number("input", "conformance_v_m", c.conformance_v_m, 0.0, kInf);

  r.text("health", "instance", c.instance, kInstanceMaxChars);
  r.integer("health", "compute_budget_us", c.compute_budget_us, 100, 10'000'000);

  r.choice("log", "level", c.log_level, kLogLevels);
  r.finish();
}

/// The rules between keys, once every key is read. The error names both keys and the line of
/// the first of them the file sets.
void check_rules(const FileReader& r, const AdvisorConfig& c) {
  const auto fail = [&](const std::string& first, double first_value, const std::string& rule,
                        const std::string& second, double second_value) {
    std::optional<std::int64_t> line = r.line_of(first);
    if (!line) line = r.line_of(second);
    std::ostringstream os;
    os << r.source();
    if (line) os << ':' << *line;
    os << ": " << first << " = " << number_text(first_value) << " must be " << rule << ' ' << second
       << " = " << number_text(second_value);
    throw ConfigError(os.str());
  };
  if (c.predict_horizon_s < c.detect_horizon_s + kVerifyMarginS) {
    fail("horizons.predict_horizon_s", c.predict_horizon_s,
         "at least " + number_text(kVerifyMarginS) + " s beyond", "horizons.detect_horizon_s",
         c.detect_horizon_s);
  }
  if (c.advise_before_s > c.detect_horizon_s) {
    fail("advice.advise_before_s", c.advise_before_s, "at most", "horizons.detect_horizon_s",
         c.detect_horizon_s);
  }
  if (c.urgent_below_s >= c.advise_before_s) {
    fail("advice.urgent_below_s", c.urgent_below_s, "below", "advice.advise_before_s",
         c.advise_before_s);
  }
  if (c.conformance_h_m >= c.separation_h_m) {
    fail("input.conformance_h_m", c.conformance_h_m, "below", "separation.horizontal_m",
         c.separation_h_m);
  }
  if (c.separation_buffer_h_m >= c.separation_h_m) {
    fail("separation.buffer_h_m", c.separation_buffer_h_m, "below", "separation.horizontal_m",
         c.separation_h_m);
  }
  if (c.conformance_v_m >= c.separation_v_m) {
    fail("input.conformance_v_m", c.conformance_v_m, "below", "separation.vertical_m",
         c.separation_v_m);
  }
}

/// One key that a flag and an environment variable may set: the flag wins over the variable,
/// the variable over the file. `parse` turns the text into the value or returns an error text.
template <class T, class Parse>
void override_key(AdvisorConfig& c, const std::string& key, T& field,
                  const std::optional<std::string>& flag, const std::string& flag_name,
                  const std::optional<std::string>& environment, const std::string& variable,
                  Parse parse) {
  std::string origin;
  std::string text;
  if (flag) {
    origin = flag_name + " '" + *flag + "'";
    text = *flag;
    c.overridden_by[key] = flag_name;
  } else if (environment) {
    origin = variable + "='" + *environment + "'";
    text = *environment;
    c.overridden_by[key] = variable;
  } else {
    return;
  }
  std::string error;
  std::optional<T> value = parse(text, error);
  if (!value) throw ConfigError(origin + ": " + error);
  field = std::move(*value);
}

std::optional<std::string> profile_value(const std::string& text, std::string& error) {
  if (text.empty()) {
    error = "must not be empty";
    return std::nullopt;
  }
  return text;
}

std::optional<std::string> model_value(const std::string& text, std::string& /*error*/) {
  return text;
}

std::optional<LogLevel> log_level_value(const std::string& text, std::string& error) {
  std::optional<LogLevel> level = value_named(kLogLevels, text);
  if (!level) error = one_of(kLogLevels);
  return level;
}

std::optional<std::string> variable(const char* name) {
  const char* value = std::getenv(name);  // NOLINT(concurrency-mt-unsafe)
  if (value == nullptr) return std::nullopt;
  return std::string(value);
}

}  // namespace

ConfigEnvironment read_environment() {
  return ConfigEnvironment{
      .config = variable("ATC_CONFIG"),
      .domain = variable("ATC_DOMAIN"),
      .profile = variable("ATC_PROFILE"),
      .model = variable("ATC_MODEL"),
      .log_level = variable("ATC_LOG_LEVEL"),
  };
}

std::vector<fs::path> default_config_places() {
  return {"./deploy/config/advisor.toml", "/etc/atc/advisor.toml"};
}

std::optional<fs::path> find_config_file(const std::optional<std::string>& flag,
                                         const std::optional<std::string>& environment,
                                         const std::vector<fs::path>& default_places) {
  std::error_code ec;
  const auto named = [&](const std::string& path, const std::string& origin) {
    if (path.empty()) throw ConfigError(origin + ": the configuration file name is empty");
    if (!fs::exists(path, ec)) {
      throw ConfigError(origin + ": configuration file " + path + " does not exist");
    }
    return fs::path(path);
  };
  if (flag) return named(*flag, "--config");
  if (environment) return named(*environment, "ATC_CONFIG");
  for (const fs::path& place : default_places) {
    if (fs::exists(place, ec)) return place;
  }
  return std::nullopt;
}

std::optional<fs::path> find_config_file(const std::optional<std::string>& flag) {
  return find_config_file(flag, read_environment().config, default_config_places());
}

AdvisorConfig parse_advisor_config(std::string_view toml_text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source << ':' << e.source().begin.line << ": " << e.description();
    throw ConfigError(os.str());
  }
  AdvisorConfig c;
  c.source = source;
  FileReader reader(root, source);
  read_keys(reader, c);
  check_rules(reader, c);
  return c;
}

AdvisorConfig read_advisor_config(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw ConfigError(path.string() + ": not a readable configuration file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path.string() + ": cannot open the configuration file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path.string() + ": cannot read the configuration file");
  return parse_advisor_config(text.str(), path.string());
}

AdvisorConfig resolve_advisor_config(const ConfigOverrides& overrides,
                                     const ConfigEnvironment& environment,
                                     const std::vector<fs::path>& default_places) {
  if (overrides.no_model && overrides.model_path) {
    throw ConfigError("--model and --no-model exclude each other");
  }
  const std::optional<fs::path> file =
      find_config_file(overrides.config_path, environment.config, default_places);
  AdvisorConfig c = file ? read_advisor_config(*file) : AdvisorConfig{};

  try {
    c.domain = dds::resolve_domain(dds::DomainSources{
        .flag = overrides.domain, .environment = environment.domain, .config = c.domain});
  } catch (const dds::ConfigError& e) {
    throw ConfigError(e.what());
  }
  if (overrides.domain) {
    c.overridden_by["dds.domain"] = "--domain";
  } else if (environment.domain) {
    c.overridden_by["dds.domain"] = "ATC_DOMAIN";
  }
  override_key(c, "dds.profile", c.profile, overrides.profile, "--profile", environment.profile,
               "ATC_PROFILE", profile_value);
  override_key(c, "model.path", c.model_path, overrides.model_path, "--model", environment.model,
               "ATC_MODEL", model_value);
  if (overrides.no_model) {
    c.model_path.clear();
    c.overridden_by["model.path"] = "--no-model";
  }
  override_key(c, "log.level", c.log_level, overrides.log_level, "--log-level",
               environment.log_level, "ATC_LOG_LEVEL", log_level_value);
  // Seconds a controller or a pilot takes, from a flag: 0 to kMaxActDelayS, as in the file.
  const auto override_delay = [&c](const char* key, double& field, std::optional<double> flag,
                                   const char* name) {
    if (!flag) return;
    if (!std::isfinite(*flag) || *flag < 0.0 || *flag > kMaxActDelayS)
      throw ConfigError(std::string(name) + ": " + std::to_string(*flag) +
                        " is not a number of seconds from 0 to " +
                        std::to_string(static_cast<int>(kMaxActDelayS)));
    field = *flag;
    c.overridden_by[key] = name;
  };
  override_delay("advice.act_delay_s", c.act_delay_s, overrides.act_delay_s, "--act-delay");
  override_delay("advice.pilot_reaction_s", c.pilot_reaction_s, overrides.pilot_reaction_s,
                 "--pilot-reaction");
  if (overrides.instance) {
    if (overrides.instance->empty() || overrides.instance->size() > kInstanceMaxChars)
      throw ConfigError("--instance: \"" + *overrides.instance + "\" must have 1 to " +
                        std::to_string(kInstanceMaxChars) + " characters");
    c.instance = *overrides.instance;
    c.overridden_by["health.instance"] = "--instance";
  }
  if (c.instance.empty()) c.instance = default_instance();
  return c;
}

AdvisorConfig resolve_advisor_config(const ConfigOverrides& overrides) {
  return resolve_advisor_config(overrides, read_environment(), default_config_places());
}

std::string default_instance() {
  const std::string pid = "-" + std::to_string(::getpid());
  std::array<char, 256> host{};
  std::string name = "unknown";
  if (::gethostname(host.data(), host.size() - 1) == 0 && host[0] != '\0') {
    name = host.data();
  }
  name.resize(std::min(name.size(), kInstanceMaxChars - pid.size()));
  return name + pid;
}

dds::ParticipantOptions participant_options(const AdvisorConfig& config) {
  const std::string& p = config.profile;
  const bool names_file = p.find('/') != std::string::npos || p.ends_with(".xml");
  if (names_file) {
    const fs::path file(p);
    return dds::ParticipantOptions{
        .domain_id = config.domain, .profile = file.stem().string(), .profile_file = file};
  }
  return dds::ParticipantOptions{.domain_id = config.domain, .profile = p, .profile_file = {}};
}

std::string_view to_string(LevelSystem level_system) {
  return name_of(kLevelSystems, level_system);
}

std::string_view to_string(LogLevel log_level) { return name_of(kLogLevels, log_level); }

nlohmann::json to_json(const AdvisorConfig& c) {
  using nlohmann::json;
  return json{
      {"dds", {{"domain", c.domain}, {"profile", c.profile}}},
      {"model", {{"path", c.model_path}}},
      {"horizons",
       {{"detect_horizon_s", c.detect_horizon_s},
        {"predict_horizon_s", c.predict_horizon_s},
        {"end_hold_s", c.end_hold_s}}},
      {"advice",
       {{"advise_before_s", c.advise_before_s},
        {"urgent_below_s", c.urgent_below_s},
        {"reask_interval_s", c.reask_interval_s},
        {"k", c.k},
        {"top_verified", c.top_verified},
        {"hysteresis_q", c.hysteresis_q},
        {"search_checks_per_s", c.search_checks_per_s},
        {"act_delay_s", c.act_delay_s},
        {"pilot_reaction_s", c.pilot_reaction_s},
        {"settle_s", c.settle_s}}},
      {"separation",
       {{"horizontal_m", c.separation_h_m},
        {"vertical_m", c.separation_v_m},
        {"buffer_h_m", c.separation_buffer_h_m},
        {"level_system", to_string(c.level_system)}}},
      {"input",
       {{"max_ahead_s", c.max_ahead_s},
        {"max_wall_ahead_s", c.max_wall_ahead_s},
        {"input_timeout_s", c.input_timeout_s},
        {"track_timeout_s", c.track_timeout_s},
        {"conformance_h_m", c.conformance_h_m},
        {"conformance_v_m", c.conformance_v_m}}},
      {"health", {{"instance", c.instance}, {"compute_budget_us", c.compute_budget_us}}},
      {"log", {{"level", to_string(c.log_level)}}},
      {"source", c.source},
      {"overridden_by", c.overridden_by},
  };
}

}  // namespace atc::service
