// Where atc-advisor's configuration comes from: the file found in DESIGN's order, then the
// environment, then the flags.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <system_error>
#include <utility>

#include "atc/common/domain.hpp"
#include "atc/icd/limits.hpp"
#include "atc/service/advisor_config.hpp"

namespace atc::service {
namespace {

namespace fs = std::filesystem;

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
  std::optional<LogLevel> level = common::parse_log_level(text);
  if (!level) error = common::one_of<LogLevel>(common::kLogLevelNames);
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

AdvisorConfig resolve_advisor_config(const ConfigOverrides& overrides,
                                     const ConfigEnvironment& environment,
                                     const std::vector<fs::path>& default_places) {
  if (overrides.no_model && overrides.model_path) {
    throw ConfigError("--model and --no-model exclude each other");
  }
  const std::optional<fs::path> file =
      find_config_file(overrides.config_path, environment.config, default_places);
  AdvisorConfig c = file ? read_advisor_config(*file) : AdvisorConfig{};

  c.domain = common::resolve_domain(common::DomainSources{
      .flag = overrides.domain, .environment = environment.domain, .config = c.domain});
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
  if (overrides.progress_interval_s) {
    const double s = *overrides.progress_interval_s;
    if (!(s >= 0.0001 && s <= 1.0))
      throw ConfigError("--progress-interval: " + std::to_string(s) +
                        " is not a number of seconds from 0.0001 to 1");
    c.progress_interval_s = s;
    c.overridden_by["health.progress_interval_s"] = "--progress-interval";
  }
  if (overrides.instance) {
    if (overrides.instance->empty() || overrides.instance->size() > icd::kInstanceChars)
      throw ConfigError("--instance: \"" + *overrides.instance + "\" must have 1 to " +
                        std::to_string(icd::kInstanceChars) + " characters");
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
  name.resize(std::min(name.size(), icd::kInstanceChars - pid.size()));
  return name + pid;
}

}  // namespace atc::service
