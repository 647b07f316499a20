// The advisory service's configuration: which file, its keys checked strictly, and the overrides.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "atc/common/config_keys.hpp"
#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"
#include "atc/service/phraseology.hpp"
#include "atc/service/track_prediction.hpp"
#include "atc/simulator/separation_minima.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::service {

/// advice.act_delay_s and advice.pilot_reaction_s at most (s): two minutes to act is no longer
/// tactical advice.
inline constexpr double kMaxActDelayS = 120.0;

/// A configuration that cannot be used. The message names where the bad value came from: the
/// file, its line and the full key ("advisor.toml:12: advice.k = 9: must be 1 to 8"), the
/// environment variable, or the command-line flag. Programs map it to exit code 2.
using common::ConfigError;

/// The least severe messages logged (log.level).
using common::LogLevel;

/// The service's settings, SI units, every default the shipped deploy/config/advisor.toml holds.
/// The comments give each key's TOML table and name.
struct AdvisorConfig {
  // [dds]
  int domain = 0;                 ///< dds.domain: DDS domain id, 0..232
  std::string profile = "local";  ///< dds.profile: XML profile name, or a path to `<name>.xml`
  // [model]
  /// model.path: the Q-network's model file, relative to the working directory; empty: no
  /// model, search-only advisories and health degraded ("no model").
  std::string model_path = "deploy/models/atc-dqn.bin";
  // [horizons], data seconds ahead of the data clock
  double detect_horizon_s = 600.0;  ///< horizons.detect_horizon_s: conflicts published to this
  double predict_horizon_s =
      simulator::kPredictionHorizonS;  ///< horizons.predict_horizon_s: >= detect_horizon_s + 120
  double end_hold_s = 5.0;  ///< horizons.end_hold_s: a conflict no longer predicted ends after
  // [advice]
  double advise_before_s = 330.0;  ///< advice.advise_before_s: advise losses this near; <= detect
  double urgent_below_s = 60.0;    ///< advice.urgent_below_s: nearer: search only, BASIS_URGENT
  double reask_interval_s = 60.0;  ///< advice.reask_interval_s: network asked at most this often
  int k = 3;                       ///< advice.k: resolutions per advisory, 1..8
  int top_verified = 3;            ///< advice.top_verified: network's best verified before search
  double hysteresis_q = 0.05;      ///< advice.hysteresis_q: Q differences below it keep the order
  /// advice.search_checks_per_s: the search's budget, checks per second from the time to act to
  /// the loss
  double search_checks_per_s = 2.0;
  double act_delay_s = 10.0;  ///< advice.act_delay_s: controller's and pilot's time to act
  /// advice.pilot_reaction_s: a clearance is predicted flown this long after it was issued, until
  /// the aircraft's plan shows it
  double pilot_reaction_s = 5.0;
  double settle_s = 1.0;              ///< advice.settle_s: both aircraft this long in the picture
  double level_band_min_m = 6000.0;   ///< advice.level_band_min_m: commands lead into the band
  double level_band_max_m = 12000.0;  ///< advice.level_band_max_m
  // [aircraft]
  std::string fallback_type = "A320";  ///< aircraft.fallback_type: unknown types fly as this
  double fallback_ceiling_m = 0.0;     ///< aircraft.fallback_ceiling_m: 0 = the type's own
  std::string types_path;              ///< aircraft.types_path: CSV address -> type; "" = none
  // [separation]
  double separation_h_m = 10000.0;                  ///< separation.horizontal_m
  double separation_v_m = 300.0;                    ///< separation.vertical_m
  double separation_tolerance_m = 0.0;              ///< separation.altimetry_tolerance_m
  LevelSystem level_system = LevelSystem::kMetric;  ///< separation.level_system
  /// separation.buffer_h_m: a resolution verifies only if horizontal_m + this is kept
  double separation_buffer_h_m = 500.0;
  // [input]
  double max_ahead_s = 30.0;          ///< input.max_ahead_s: data s ahead of the data clock
  double max_wall_ahead_s = 86400.0;  ///< input.max_wall_ahead_s: data s ahead of the wall clock
  double input_timeout_s = 10.0;      ///< input.input_timeout_s: wall s with no accepted sample
  double track_timeout_s = 30.0;      ///< input.track_timeout_s: data s before a track is dropped
  /// input.state_velocity: the ground velocity of a straight-line (plan-less) prediction
  StateVelocity state_velocity = StateVelocity::kReported;
  double conformance_h_m = 500.0;  ///< input.conformance_h_m: within it, no new prediction
  double conformance_v_m = 60.0;   ///< input.conformance_v_m: within it, no new prediction
  /// input.vertical_rate_dead_band_mps: a smaller vertical rate is taken as level
  double vertical_rate_dead_band_mps = 0.0;
  /// input.filter_max_gap_s: a longer gap between a track's fixes restarts its filter
  double filter_max_gap_s = 10.0;
  // [health]
  std::string instance;  ///< health.instance: at most 64 characters; empty: "<hostname>-<pid>"
  std::int64_t compute_budget_us = 20000;  ///< health.compute_budget_us: p99 arrival to done
  /// health.progress_interval_s: progress between a second's health reports at most this often
  double progress_interval_s = 0.02;
  // [log]
  LogLevel log_level = LogLevel::kInfo;  ///< log.level

  /// Where the file values came from: the file's path, or "built-in defaults".
  std::string source = "built-in defaults";
  /// The keys set by a flag or an environment variable, and by which ("dds.domain": "--domain").
  std::map<std::string, std::string> overridden_by;

  bool operator==(const AdvisorConfig&) const = default;
  /// The separation minima of [separation]: the detection's, and the shadow evaluation's.
  simulator::SeparationMinima minima() const {
    return {separation_h_m, separation_v_m, separation_tolerance_m};
  }
};

/// The command-line values main() parsed (CLI11); unset fields were not given.
struct ConfigOverrides {
  std::optional<std::string> config_path;  ///< --config PATH
  std::optional<std::int64_t> domain;      ///< --domain N
  std::optional<std::string> profile;      ///< --profile NAME|PATH
  std::optional<std::string> model_path;   ///< --model PATH ("" = no model)
  bool no_model = false;                   ///< --no-model: search only, whatever else says
  std::optional<std::string> log_level;    ///< --log-level error|warn|info|debug
  std::optional<std::string> instance;     ///< --instance NAME (health.instance)
  std::optional<double> act_delay_s;       ///< --act-delay S (advice.act_delay_s)
  std::optional<double> pilot_reaction_s;  ///< --pilot-reaction S (advice.pilot_reaction_s)
  /// --progress-interval S (health.progress_interval_s)
  std::optional<double> progress_interval_s;
};

/// The environment variables the configuration reads; unset fields were not set.
struct ConfigEnvironment {
  std::optional<std::string> config;     ///< ATC_CONFIG: the configuration file
  std::optional<std::string> domain;     ///< ATC_DOMAIN
  std::optional<std::string> profile;    ///< ATC_PROFILE
  std::optional<std::string> model;      ///< ATC_MODEL ("" = no model)
  std::optional<std::string> log_level;  ///< ATC_LOG_LEVEL
};

/// The variables of ConfigEnvironment as the process sees them. Thread safe as long as nothing
/// modifies the environment concurrently.
ConfigEnvironment read_environment();

/// The places searched when neither --config nor ATC_CONFIG names a file, in order:
/// `./deploy/config/advisor.toml`, `/etc/atc/advisor.toml`.
std::vector<std::filesystem::path> default_config_places();

/// The configuration file to read: `flag` (--config) if given, else `environment` (ATC_CONFIG)
/// if given, else the first of `default_places` that exists; nullopt when none does (the
/// built-in defaults apply). Throws ConfigError naming the flag or the variable when the file
/// it names does not exist or the value is empty.
std::optional<std::filesystem::path> find_config_file(
    const std::optional<std::string>& flag, const std::optional<std::string>& environment,
    const std::vector<std::filesystem::path>& default_places);
/// find_config_file() with ATC_CONFIG read from the environment and default_config_places().
std::optional<std::filesystem::path> find_config_file(const std::optional<std::string>& flag);

/// The built-in defaults overlaid by the TOML text (only the keys it sets change); `source`
/// names it in errors and becomes AdvisorConfig::source. No overrides, `instance` left as given.
/// @throws ConfigError naming source, line and key: malformed TOML, an unknown table or key, a
/// wrong type, a value out of its range, or two keys that disagree (both named).
AdvisorConfig parse_advisor_config(std::string_view toml_text, const std::string& source);
/// parse_advisor_config() of the file at `path`. Throws ConfigError (also: unreadable file).
AdvisorConfig read_advisor_config(const std::filesystem::path& path);

/// The configuration the service runs with: the file find_config_file() chooses (or the
/// built-in defaults), then per key the environment over the file and the flag over the
/// environment (domain through atc::common::resolve_domain); `no_model` empties model_path; an
/// empty instance becomes default_instance().
/// @throws ConfigError naming the file and key, the variable or the flag of a bad value.
AdvisorConfig resolve_advisor_config(const ConfigOverrides& overrides,
                                     const ConfigEnvironment& environment,
                                     const std::vector<std::filesystem::path>& default_places);
/// resolve_advisor_config() with read_environment() and default_config_places().
AdvisorConfig resolve_advisor_config(const ConfigOverrides& overrides);

/// "<hostname>-<pid>", the hostname shortened so that the whole fits ServiceHealth.instance
/// (64 characters).
std::string default_instance();

/// "metric" or "feet".
std::string_view to_string(LevelSystem level_system);
/// "error", "warn", "info" or "debug".
std::string_view to_string(LogLevel log_level);

/// The resolved configuration as JSON: the TOML file's tables and keys, plus "source" (where the
/// file values came from) and "overridden_by" (key: flag or variable). For the start-up log line
/// and --check-config.
nlohmann::json to_json(const AdvisorConfig& config);

/// The commented default configuration file: every key at its built-in default, with its
/// range, unit and meaning (atc-advisor --default-config; deploy/config/advisor.toml is it).
std::string default_config_file();

}  // namespace atc::service
