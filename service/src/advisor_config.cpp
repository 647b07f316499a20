// The advisory service's configuration: file search, strict TOML reading, flags and environment.
#include "atc/service/advisor_config.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <span>
#include <sstream>
#include <system_error>
#include <utility>

#include "atc/common/domain.hpp"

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

constexpr std::array<common::Named<LevelSystem>, 2> kLevelSystems{{
    {"metric", LevelSystem::kMetric},
    {"feet", LevelSystem::kFeet},
}};

using common::number_text;

/// The key table: every key of the file, once, with its range and its comment in the default
/// file (common/config_keys.hpp). `C` is AdvisorConfig, or const AdvisorConfig for the writers.
template <class V, class C>
void advisor_keys(V& v, C& c) {
  constexpr auto kAny = std::numeric_limits<std::size_t>::max();
  v.integer({"dds", "domain", "DDS domain id", "",
             "--domain and $ATC_DOMAIN override it (in that order)"},
            c.domain, 0, common::kMaxDomainId);
  v.text({"dds", "profile",
          "Fast DDS participant profile: a name, found as <name>.xml in $ATC_DDS_PROFILES, "
          "<program>/../../deploy/dds or /usr/share/atc/dds (local, local-udp, multihost, "
          "discovery-client), or a path to an XML file (contains '/' or ends in .xml) whose "
          "profile is named after the file",
          "", "--profile and $ATC_PROFILE override it"},
         c.profile, kAny, false);

  v.text({"model", "path",
          "The Q-network model file, relative to the working directory; \"\" = no model: "
          R"(search-only advisories and health degraded ("no model"))",
          "", R"(--model and $ATC_MODEL override it; --no-model forces "")"},
         c.model_path, kAny, true);

  v.number({"horizons", "detect_horizon_s",
            "Conflicts are detected and published up to this far ahead", "data seconds"},
           c.detect_horizon_s, 60.0, 3600.0);
  v.number(
      {"horizons", "predict_horizon_s", "Trajectories are predicted this far ahead", "data seconds",
       "at least detect_horizon_s + 120 (resolutions are verified beyond the detection "
       "horizon)"},
      c.predict_horizon_s, 180.0, 7200.0);
  v.number({"horizons", "end_hold_s",
            "A conflict whose loss is no longer predicted, and no clearance is for, ends this long "
            "after, unless it is predicted again meanwhile (one whose closest approach is near "
            "the minimum flickers out and back with the tracks' noise, and its advice, and what "
            "later advice relied on, would go with it); an aircraft gone ends its conflicts at "
            "once",
            "data seconds", "0: at once"},
           c.end_hold_s, 0.0, 60.0);

  v.number({"advice", "advise_before_s",
            "An advisory is computed for a conflict whose loss is at most this far ahead",
            "data seconds", "at most horizons.detect_horizon_s"},
           c.advise_before_s, 1.0, 3600.0);
  v.number({"advice", "urgent_below_s",
            "A loss nearer than this is advised by search alone (basis URGENT)", "data seconds",
            "below advise_before_s"},
           c.urgent_below_s, 0.0, 3600.0);
  v.number({"advice", "reask_interval_s",
            "The network is asked again about a conflict at most once per this interval (unless "
            "the conflict changes materially)",
            "data seconds", "0: at every sample"},
           c.reask_interval_s, 0.0, 3600.0);
  v.integer({"advice", "k", "Resolutions per advisory, best first", "",
             "Advisory.ranked holds at most 8"},
            c.k, 1, kMaxRanked);
  v.integer({"advice", "top_verified",
             "How many of the network's best commands are verified before the fallback search", "",
             "more than the action table holds verifies them all"},
            c.top_verified, 1, kIntMax);
  v.number({"advice", "hysteresis_q",
            "A new ranking that differs from the published one only by Q-value differences below "
            "this keeps the published order",
            "Q-value units (dimensionless)", "0: always reorder"},
           c.hysteresis_q, 0.0, kInf);
  v.number({"advice", "search_checks_per_s",
            "The budget of the search that runs (on its own thread) when none of the network's "
            "best commands verifies: checks per second of the time between the time to act and "
            "the loss (a loss 300 s away, 10 s to act: 580 checks), at least one per single "
            "command; a check is one command, or one pair of commands, flown from both ends of "
            "the time to act",
            "checks per data second"},
           c.search_checks_per_s, 0.01, 1000.0);
  v.number({"advice", "act_delay_s",
            "The time to act, counted from an advisory's time: the controller's and the pilot's "
            "delays. A command is verified only if it keeps separation whether it starts at once "
            "or this much later, and never when the loss is nearer than this",
            "seconds", "--act-delay overrides it"},
           c.act_delay_s, 0.0, kMaxActDelayS);
  v.number({"advice", "pilot_reaction_s",
            "The pilot's part of it: a clearance is predicted flown this long after it was issued, "
            "until the aircraft's flight plan shows it (then as the plan says)",
            "seconds", "--pilot-reaction overrides it"},
           c.pilot_reaction_s, 0.0, kMaxActDelayS);
  v.number(
      {"advice", "settle_s",
       "No advice for a conflict until both its aircraft have been in the picture this long "
       "in data time, so that their neighbours have reported at least once too: advice "
       "computed from the first samples, before a neighbour's, would change as soon as it "
       "came",
       "seconds", "at least the feed's update interval (advice after a restart waits as long)"},
      c.settle_s, 0.0, 60.0);

  v.number({"separation", "horizontal_m", "Horizontal separation minimum", "metres"},
           c.separation_h_m, 1000.0, 100000.0);
  v.number({"separation", "vertical_m", "Vertical separation minimum", "metres"}, c.separation_v_m,
           100.0, 1000.0);
  v.number({"separation", "buffer_h_m",
            "A resolution is verified only if the what-if keeps the commanded aircraft at least "
            "horizontal_m + this from the other pair aircraft and from everyone horizontally (or "
            "vertical_m vertically): the margin for the tracks' error and the prediction's (a "
            "prediction is kept while samples are within input.conformance_h_m of it). Conflicts "
            "are detected at horizontal_m, and the pair aircraft not commanded is judged with the "
            "others as detection judges it",
            "metres", "below horizontal_m"},
           c.separation_buffer_h_m, 0.0, kInf);
  v.choice({"separation", "level_system", "Level system of advised levels", "",
            "metric: 300 m levels, metres in phraseology; feet: 1000 ft levels, flight levels in "
            "phraseology"},
           c.level_system, std::span<const common::Named<LevelSystem>>(kLevelSystems));

  v.number({"input", "max_ahead_s",
            "A sample more than this far ahead of the data clock is rejected", "data seconds"},
           c.max_ahead_s, 0.0, 3600.0);
  v.number({"input", "max_wall_ahead_s",
            "A sample more than this far ahead of the wall clock is rejected", "seconds"},
           c.max_wall_ahead_s, 1.0, 604800.0);
  v.number({"input", "input_timeout_s",
            "With no accepted sample for this long, every conflict and advisory is ended and "
            "health turns degraded",
            "wall seconds"},
           c.input_timeout_s, 1.0, 3600.0);
  v.number({"input", "track_timeout_s",
            "A track with no update for this long is dropped from the picture", "data seconds"},
           c.track_timeout_s, 1.0, 3600.0);
  v.number({"input", "conformance_h_m",
            "A sample within this horizontal distance of its aircraft's current prediction needs "
            "no new prediction",
            "metres", "below separation.horizontal_m"},
           c.conformance_h_m, 0.0, kInf);
  v.number(
      {"input", "conformance_v_m", "The same vertically", "metres", "below separation.vertical_m"},
      c.conformance_v_m, 0.0, kInf);

  v.text({"health", "instance", R"(The ServiceHealth instance name; "" = "<hostname>-<pid>")", "",
          "--instance overrides it"},
         c.instance, kInstanceMaxChars, true);
  v.integer({"health", "compute_budget_us",
             "Health turns degraded when the p99 compute time (sample arrival to done, over the "
             "last minute) exceeds this for a minute",
             "microseconds"},
            c.compute_budget_us, 100, 10'000'000);

  v.choice({"log", "level", "The least severe messages logged", "",
            "--log-level and $ATC_LOG_LEVEL override it"},
           c.log_level, std::span<const common::Named<LogLevel>>(common::kLogLevelNames));
}

/// The rules between keys, once every key is read. The error names both keys and the line of
/// the first of them the file sets.
void check_rules(const common::TomlReader& r, const AdvisorConfig& c) {
  const auto fail = [&](const std::string& first, double first_value, const std::string& rule,
                        const std::string& second, double second_value) {
    throw r.rule_error({first, second}, first + " = " + number_text(first_value) + " must be " +
                                            rule + ' ' + second + " = " +
                                            number_text(second_value));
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

AdvisorConfig parse_advisor_config(std::string_view toml_text, const std::string& source) {
  common::TomlReader reader(toml_text, source);
  AdvisorConfig c;
  c.source = source;
  advisor_keys(reader, c);
  reader.finish();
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

std::string_view to_string(LevelSystem level_system) {
  return common::name_of<LevelSystem>(kLevelSystems, level_system);
}

std::string_view to_string(LogLevel log_level) { return common::log_level_name(log_level); }

nlohmann::json to_json(const AdvisorConfig& c) {
  common::JsonWriter writer;
  advisor_keys(writer, c);
  nlohmann::json j = std::move(writer.json());
  j["source"] = c.source;
  j["overridden_by"] = c.overridden_by;
  return j;
}

std::string default_config_file() {
  common::DefaultFileWriter writer(
      "atc-advisor's default configuration: every key with its built-in default, written by "
      "atc-advisor --default-config (a test checks that this file is what it writes). Found in "
      "this order: --config PATH, $ATC_CONFIG, ./deploy/config/advisor.toml, "
      "/etc/atc/advisor.toml; with none, the same defaults are built in. Unknown tables or "
      "keys, wrong types and values out of range are errors naming file, line, key. Units are "
      R"(SI; data seconds count the data clock (ICD "Time and identity"), wall seconds the )"
      "computer's clock.");
  const AdvisorConfig defaults;
  advisor_keys(writer, defaults);
  return writer.text();
}

}  // namespace atc::service
