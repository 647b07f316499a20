// The advisory service's configuration: shipped file = defaults, strict errors, search, precedence.
#include "atc/service/advisor_config.hpp"

#include <gtest/gtest.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

namespace atc::service {
namespace {

namespace fs = std::filesystem;

std::string error_of(std::string_view text) {
  try {
    parse_advisor_config(text, "t.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

/// `T` with one optional field set (GCC's -Wmissing-field-initializers rejects partial
/// designated initialisers).
template <class T, class V>
T with(std::optional<V> T::*field, std::type_identity_t<V> value) {
  T t;
  t.*field = std::move(value);
  return t;
}

/// A fresh directory per test for configuration files, removed afterwards.
class AdvisorConfigFiles : public testing::Test {
 protected:
  void SetUp() override {
    const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(testing::TempDir()) /
           ("advisor_config_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  fs::path missing(const std::string& name) const { return dir_ / name; }

  /// The configuration resolved from a file `text` (none if empty) found by --config.
  AdvisorConfig resolve(const std::string& text, const ConfigOverrides& flags,
                        const ConfigEnvironment& environment) const {
    ConfigOverrides o = flags;
    if (!text.empty()) o.config_path = write("c.toml", text).string();
    return resolve_advisor_config(o, environment, {});
  }

  std::string resolve_error(const ConfigOverrides& flags,
                            const ConfigEnvironment& environment) const {
    try {
      resolve_advisor_config(flags, environment, {});
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST(AdvisorConfig, TheBuiltInDefaultsAreTheDesignsNumbers) {
  const AdvisorConfig c;
  EXPECT_EQ(c.domain, 0);
  EXPECT_EQ(c.profile, "local");
  EXPECT_EQ(c.model_path, "deploy/models/atc-dqn.bin");
  EXPECT_EQ(c.instance, "");
  EXPECT_DOUBLE_EQ(c.detect_horizon_s, 600.0);
  EXPECT_DOUBLE_EQ(c.predict_horizon_s, 720.0);
  EXPECT_DOUBLE_EQ(c.advise_before_s, 330.0);
  EXPECT_DOUBLE_EQ(c.urgent_below_s, 60.0);
  EXPECT_DOUBLE_EQ(c.reask_interval_s, 60.0);
  EXPECT_DOUBLE_EQ(c.separation_h_m, 10000.0);
  EXPECT_DOUBLE_EQ(c.separation_v_m, 300.0);
  EXPECT_DOUBLE_EQ(c.separation_buffer_h_m, 500.0);
  EXPECT_EQ(c.level_system, LevelSystem::kMetric);
  EXPECT_EQ(c.k, 3);
  EXPECT_EQ(c.top_verified, 3);
  EXPECT_DOUBLE_EQ(c.hysteresis_q, 0.05);
  EXPECT_EQ(c.search_checks_per_s, 2.0);
  EXPECT_DOUBLE_EQ(c.act_delay_s, 10.0);
  EXPECT_DOUBLE_EQ(c.settle_s, 1.0);
  EXPECT_DOUBLE_EQ(c.max_ahead_s, 30.0);
  EXPECT_DOUBLE_EQ(c.max_wall_ahead_s, 86400.0);
  EXPECT_DOUBLE_EQ(c.input_timeout_s, 10.0);
  EXPECT_DOUBLE_EQ(c.track_timeout_s, 30.0);
  EXPECT_DOUBLE_EQ(c.conformance_h_m, 500.0);
  EXPECT_DOUBLE_EQ(c.conformance_v_m, 60.0);
  EXPECT_DOUBLE_EQ(c.separation_tolerance_m, 0.0) << "as in training";
  EXPECT_DOUBLE_EQ(c.vertical_rate_dead_band_mps, 0.0);
  EXPECT_DOUBLE_EQ(c.filter_max_gap_s, 10.0);
  EXPECT_DOUBLE_EQ(c.level_band_min_m, 6000.0);
  EXPECT_DOUBLE_EQ(c.level_band_max_m, 12000.0);
  EXPECT_EQ(c.fallback_type, "A320");
  EXPECT_DOUBLE_EQ(c.fallback_ceiling_m, 0.0);
  EXPECT_EQ(c.types_path, "");
  EXPECT_EQ(c.compute_budget_us, 20000);
  EXPECT_DOUBLE_EQ(c.progress_interval_s, 0.02);
  EXPECT_EQ(c.log_level, LogLevel::kInfo);
  EXPECT_EQ(c.source, "built-in defaults");
}

// The Europe example reads cleanly: 5 NM, 1000 ft, flight levels, its altimetry (figures from
// tests/shadow/swiss_day_test.cpp), timeouts for 4-12 s feeds; every other key its default.
TEST(AdvisorConfig, TheEuropeExampleIsFiveMilesAThousandFeetAndFlightLevels) {
  const AdvisorConfig europe =
      read_advisor_config(fs::path(ATC_PROJECT_DIR) / "deploy/config/advisor-europe.toml");
  EXPECT_DOUBLE_EQ(europe.separation_h_m, 9260.0);
  EXPECT_DOUBLE_EQ(europe.separation_v_m, 304.8);
  EXPECT_EQ(europe.level_system, LevelSystem::kFeet);
  EXPECT_DOUBLE_EQ(europe.separation_tolerance_m, 30.48);
  EXPECT_DOUBLE_EQ(europe.vertical_rate_dead_band_mps, 0.762);
  EXPECT_DOUBLE_EQ(europe.settle_s, 12.0);
  EXPECT_DOUBLE_EQ(europe.input_timeout_s, 30.0);
  EXPECT_DOUBLE_EQ(europe.track_timeout_s, 40.0);
  EXPECT_DOUBLE_EQ(europe.filter_max_gap_s, 15.0);
  EXPECT_DOUBLE_EQ(europe.level_band_min_m, 5943.6);
  EXPECT_DOUBLE_EQ(europe.level_band_max_m, 14325.6);
  EXPECT_EQ(europe.fallback_type, "A320");
  EXPECT_DOUBLE_EQ(europe.fallback_ceiling_m, 14935.2);
  AdvisorConfig rest = europe;
  rest.level_band_min_m = AdvisorConfig{}.level_band_min_m;
  rest.level_band_max_m = AdvisorConfig{}.level_band_max_m;
  rest.fallback_ceiling_m = AdvisorConfig{}.fallback_ceiling_m;
  rest.filter_max_gap_s = AdvisorConfig{}.filter_max_gap_s;
  rest.settle_s = AdvisorConfig{}.settle_s;
  rest.input_timeout_s = AdvisorConfig{}.input_timeout_s;
  rest.track_timeout_s = AdvisorConfig{}.track_timeout_s;
  rest.separation_h_m = AdvisorConfig{}.separation_h_m;
  rest.separation_v_m = AdvisorConfig{}.separation_v_m;
  rest.level_system = AdvisorConfig{}.level_system;
  rest.separation_tolerance_m = AdvisorConfig{}.separation_tolerance_m;
  rest.vertical_rate_dead_band_mps = AdvisorConfig{}.vertical_rate_dead_band_mps;
  rest.source = AdvisorConfig{}.source;
  EXPECT_TRUE(rest == AdvisorConfig{}) << "a key beyond those twelve is set";
}

TEST(AdvisorConfig, TheShippedFileSetsEveryKeyToItsBuiltInDefault) {
  const fs::path path = fs::path(ATC_PROJECT_DIR) / "deploy/config/advisor.toml";
  const AdvisorConfig shipped = read_advisor_config(path);
  EXPECT_EQ(shipped.source, path.string());
  const nlohmann::json file = to_json(shipped);
  const nlohmann::json defaults = to_json(AdvisorConfig{});
  const toml::table toml_file = toml::parse_file(path.string());
  std::size_t keys = 0;
  for (const auto& [table, values] : defaults.items()) {
    if (table == "source" || table == "overridden_by") continue;
    for (const auto& [key, value] : values.items()) {
      ++keys;
      EXPECT_EQ(file.at(table).at(key), value) << table << "." << key;
      EXPECT_NE(toml_file.at_path(table + "." + key).node(), nullptr)
          << table << "." << key << " is missing from the shipped file";
    }
  }
  EXPECT_EQ(keys, 39u);
  AdvisorConfig same = shipped;
  same.source = AdvisorConfig{}.source;
  EXPECT_TRUE(same == AdvisorConfig{}) << "a field that to_json() leaves out differs";
}

// The shipped file is what the key table writes (atc-advisor --default-config > the file).
TEST(AdvisorConfig, TheShippedFileIsTheKeyTablesDefaultFile) {
  const fs::path path = fs::path(ATC_PROJECT_DIR) / "deploy/config/advisor.toml";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::ostringstream shipped;
  shipped << in.rdbuf();
  EXPECT_EQ(shipped.str(), default_config_file())
      << "regenerate it: ./build/bin/atc-advisor --default-config > deploy/config/advisor.toml";
  EXPECT_TRUE(parse_advisor_config(default_config_file(), "defaults") ==
              parse_advisor_config("", "defaults"));
}

TEST(AdvisorConfig, AFileChangesOnlyTheKeysItSets) {
  const AdvisorConfig c = parse_advisor_config(
      "[advice]\nk = 5\nhysteresis_q = 0\n[separation]\nlevel_system = \"feet\"\n", "t.toml");
  EXPECT_EQ(c.k, 5);
  EXPECT_DOUBLE_EQ(c.hysteresis_q, 0.0);  // an integer is a number
  EXPECT_EQ(c.level_system, LevelSystem::kFeet);
  EXPECT_EQ(c.top_verified, 3);
  EXPECT_EQ(c.source, "t.toml");
}

TEST(AdvisorConfig, UnknownTablesAndKeysAreNamedWithTheirLine) {
  EXPECT_EQ(error_of("[advice]\nk = 3\nkk = 3\n"), "t.toml:3: advice.kk = 3: unknown key");
  EXPECT_EQ(error_of("\n[advise]\nk = 3\n"), "t.toml:2: advise: unknown table");
  EXPECT_EQ(error_of("k = 3\n"), "t.toml:1: k = 3: unknown key");
}

TEST(AdvisorConfig, AWrongTypeIsNamedWithItsLineAndKey) {
  EXPECT_EQ(error_of("[advice]\nk = \"three\"\n"),
            "t.toml:2: advice.k = \"three\": expected an integer");
  EXPECT_EQ(error_of("[advice]\nk = 3.0\n"), "t.toml:2: advice.k = 3: expected an integer");
  EXPECT_EQ(error_of("[horizons]\ndetect_horizon_s = \"600\"\n"),
            "t.toml:2: horizons.detect_horizon_s = \"600\": expected a number");
  EXPECT_EQ(error_of("[dds]\nprofile = 3\n"), "t.toml:2: dds.profile = 3: expected a string");
  EXPECT_EQ(error_of("[log]\nlevel = 1\n"), "t.toml:2: log.level = 1: expected a string");
  EXPECT_EQ(error_of("advice = 3\n"), "t.toml:1: advice = 3: expected a table");
  EXPECT_EQ(error_of("[log]\nlevel = \"loud\"\n"),
            "t.toml:2: log.level = \"loud\": must be one of error, warn, info, debug");
  EXPECT_EQ(error_of("[separation]\nlevel_system = \"imperial\"\n"),
            "t.toml:2: separation.level_system = \"imperial\": must be one of metric, feet");
  EXPECT_EQ(error_of("[input]\nstate_velocity = \"radar\"\n"),
            "t.toml:2: input.state_velocity = \"radar\": must be one of reported, filter");
  EXPECT_EQ(error_of("[advice\nk = 3\n").rfind("t.toml:1: ", 0), 0u) << "malformed TOML";
}

TEST(AdvisorConfig, AValueOutOfItsRangeIsNamedWithItsLineAndKey) {
  EXPECT_EQ(error_of("[advice]\nk = 9\n"), "t.toml:2: advice.k = 9: must be 1 to 8");
  EXPECT_EQ(error_of("[advice]\nk = 0\n"), "t.toml:2: advice.k = 0: must be 1 to 8");
  EXPECT_EQ(error_of("[advice]\nk = 8\n"), "");
  EXPECT_EQ(error_of("[advice]\nk = 1\ntop_verified = 1\n"), "");
  EXPECT_EQ(error_of("[advice]\ntop_verified = 0\n"),
            "t.toml:2: advice.top_verified = 0: must be 1 to 2147483647");
  EXPECT_EQ(error_of("[dds]\ndomain = 233\n"), "t.toml:2: dds.domain = 233: must be 0 to 232");
  EXPECT_EQ(error_of("[dds]\ndomain = 232\n"), "");
  EXPECT_EQ(error_of("[dds]\nprofile = \"\"\n"), "t.toml:2: dds.profile = \"\": must not be empty");
  EXPECT_EQ(error_of("[advice]\nhysteresis_q = -0.01\n"),
            "t.toml:2: advice.hysteresis_q = -0.01: must be 0 or more");
  EXPECT_EQ(error_of("[horizons]\ndetect_horizon_s = nan\n"),
            "t.toml:2: horizons.detect_horizon_s = nan: must be 60 to 3600");
  EXPECT_EQ(error_of("[health]\ninstance = \"" + std::string(65, 'x') + "\"\n"),
            "t.toml:2: health.instance = \"" + std::string(65, 'x') +
                "\": must be at most 64 characters");
  EXPECT_EQ(error_of("[health]\ninstance = \"" + std::string(64, 'x') + "\"\n"), "");
  EXPECT_EQ(error_of("[advice]\nact_delay_s = 121\n"),
            "t.toml:2: advice.act_delay_s = 121: must be 0 to 120");
  EXPECT_EQ(error_of("[advice]\nact_delay_s = 0\n"), "");
  EXPECT_EQ(error_of("[advice]\npilot_reaction_s = -1\n"),
            "t.toml:2: advice.pilot_reaction_s = -1: must be 0 to 120");
  EXPECT_EQ(error_of("[separation]\nbuffer_h_m = -1\n"),
            "t.toml:2: separation.buffer_h_m = -1: must be 0 or more");
}

TEST(AdvisorConfig, KeysThatDisagreeAreBothNamed) {
  EXPECT_EQ(error_of("[horizons]\npredict_horizon_s = 719\n"),
            "t.toml:2: horizons.predict_horizon_s = 719 must be at least 120 s beyond "
            "horizons.detect_horizon_s = 600");
  EXPECT_EQ(error_of("[horizons]\npredict_horizon_s = 720\n"), "");
  // Only the second key of the rule is in the file: its line is given.
  EXPECT_EQ(error_of("[horizons]\ndetect_horizon_s = 601\n"),
            "t.toml:2: horizons.predict_horizon_s = 720 must be at least 120 s beyond "
            "horizons.detect_horizon_s = 601");
  EXPECT_EQ(error_of("[advice]\nadvise_before_s = 601\n"),
            "t.toml:2: advice.advise_before_s = 601 must be at most horizons.detect_horizon_s "
            "= 600");
  EXPECT_EQ(error_of("[advice]\nadvise_before_s = 600\n"), "");
  EXPECT_EQ(error_of("[advice]\nurgent_below_s = 330\n"),
            "t.toml:2: advice.urgent_below_s = 330 must be below advice.advise_before_s = 330");
  EXPECT_EQ(error_of("[advice]\nurgent_below_s = 329.5\n"), "");
  EXPECT_EQ(error_of("[input]\nconformance_h_m = 10000\n"),
            "t.toml:2: input.conformance_h_m = 10000 must be below separation.horizontal_m = "
            "10000");
  EXPECT_EQ(error_of("[input]\nconformance_v_m = 300\n"),
            "t.toml:2: input.conformance_v_m = 300 must be below separation.vertical_m = 300");
  EXPECT_EQ(error_of("[separation]\nbuffer_h_m = 10000\n"),
            "t.toml:2: separation.buffer_h_m = 10000 must be below separation.horizontal_m = "
            "10000");
  EXPECT_EQ(error_of("[separation]\nbuffer_h_m = 0\n"), "");
  EXPECT_EQ(error_of("[separation]\naltimetry_tolerance_m = 150\n"),
            "t.toml:2: separation.altimetry_tolerance_m = 150 must be below half of "
            "separation.vertical_m = 300");
  EXPECT_EQ(error_of("[separation]\naltimetry_tolerance_m = 45.72\nvertical_m = 304.8\n"), "");
  EXPECT_EQ(error_of("[advice]\nlevel_band_min_m = 12000\n"),
            "t.toml:2: advice.level_band_min_m = 12000 must be below advice.level_band_max_m = "
            "12000");
  EXPECT_EQ(error_of("[aircraft]\nfallback_type = \"GLF6\"\n"),
            "t.toml:2: aircraft.fallback_type = \"GLF6\" is not a type of the performance table");
  EXPECT_EQ(error_of("[aircraft]\nfallback_type = \"B788\"\n"), "");
}

TEST_F(AdvisorConfigFiles, AFileThatCannotBeReadIsNamed) {
  EXPECT_THROW(read_advisor_config(dir_), ConfigError);
  try {
    read_advisor_config(missing("none.toml"));
    FAIL() << "no error for a missing file";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              missing("none.toml").string() + ": not a readable configuration file");
  }
  const fs::path bad = write("bad.toml", "[advice]\nk = 9\n");
  try {
    read_advisor_config(bad);
    FAIL() << "no error for advice.k = 9";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), bad.string() + ":2: advice.k = 9: must be 1 to 8");
  }
}

TEST_F(AdvisorConfigFiles, TheFileIsSearchedInTheDesignsOrder) {
  const std::string flag = write("flag.toml", "").string();
  const std::string env = write("env.toml", "").string();
  const fs::path first = write("first.toml", "");
  const fs::path second = write("second.toml", "");
  EXPECT_EQ(find_config_file(flag, env, {first, second}), fs::path(flag));
  EXPECT_EQ(find_config_file(std::nullopt, env, {first, second}), fs::path(env));
  EXPECT_EQ(find_config_file(std::nullopt, std::nullopt, {first, second}), first);
  EXPECT_EQ(find_config_file(std::nullopt, std::nullopt, {missing("a.toml"), second}), second);
  EXPECT_EQ(find_config_file(std::nullopt, std::nullopt, {missing("a.toml"), missing("b.toml")}),
            std::nullopt);
  EXPECT_EQ(find_config_file(std::nullopt, std::nullopt, {}), std::nullopt);
}

TEST_F(AdvisorConfigFiles, AFileNamedByTheFlagOrTheVariableMustExist) {
  const std::string gone = missing("gone.toml").string();
  const fs::path present = write("present.toml", "");
  try {
    find_config_file(gone, std::nullopt, {present});
    FAIL() << "no error for a missing --config file";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "--config: configuration file " + gone + " does not exist");
  }
  try {
    find_config_file(std::nullopt, gone, {present});
    FAIL() << "no error for a missing ATC_CONFIG file";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "ATC_CONFIG: configuration file " + gone + " does not exist");
  }
  EXPECT_THROW(find_config_file(std::string(), std::nullopt, {present}), ConfigError);
  EXPECT_THROW(find_config_file(std::nullopt, std::string(), {present}), ConfigError);
}

TEST_F(AdvisorConfigFiles, TheResultSaysWhereItsValuesCameFrom) {
  const AdvisorConfig none = resolve_advisor_config({}, {}, {missing("a.toml")});
  EXPECT_EQ(none.source, "built-in defaults");
  EXPECT_EQ(none.k, 3);
  const fs::path file = write("a.toml", "[advice]\nk = 4\n");
  const AdvisorConfig found = resolve_advisor_config({}, {}, {file});
  EXPECT_EQ(found.source, file.string());
  EXPECT_EQ(found.k, 4);
  const nlohmann::json j = to_json(found);
  EXPECT_EQ(j.at("source"), file.string());
  EXPECT_EQ(j.at("advice").at("k"), 4);
  EXPECT_EQ(j.at("separation").at("level_system"), "metric");
  EXPECT_EQ(j.at("log").at("level"), "info");
}

TEST_F(AdvisorConfigFiles, TheDomainIsTheFlagsThenTheVariablesThenTheFiles) {
  const std::string file = "[dds]\ndomain = 5\n";
  EXPECT_EQ(resolve("", {}, {}).domain, 0);
  EXPECT_EQ(resolve(file, {}, {}).domain, 5);
  EXPECT_EQ(resolve(file, {}, with(&ConfigEnvironment::domain, "6")).domain, 6);
  const AdvisorConfig flagged =
      resolve(file, with(&ConfigOverrides::domain, 7), with(&ConfigEnvironment::domain, "6"));
  EXPECT_EQ(flagged.domain, 7);
  EXPECT_EQ(flagged.overridden_by.at("dds.domain"), "--domain");
  EXPECT_EQ(resolve(file, {}, with(&ConfigEnvironment::domain, "6")).overridden_by.at("dds.domain"),
            "ATC_DOMAIN");
  EXPECT_NE(resolve_error({}, with(&ConfigEnvironment::domain, "six")).find("ATC_DOMAIN='six'"),
            std::string::npos);
  EXPECT_NE(resolve_error({}, with(&ConfigEnvironment::domain, "233")).find("ATC_DOMAIN"),
            std::string::npos);
  EXPECT_NE(resolve_error(with(&ConfigOverrides::domain, 300), {}).find("--domain"),
            std::string::npos);
}

TEST_F(AdvisorConfigFiles, TheProfileIsTheFlagsThenTheVariablesThenTheFiles) {
  const std::string file = "[dds]\nprofile = \"multihost\"\n";
  EXPECT_EQ(resolve("", {}, {}).profile, "local");
  EXPECT_EQ(resolve(file, {}, {}).profile, "multihost");
  EXPECT_EQ(resolve(file, {}, with(&ConfigEnvironment::profile, "local-udp")).profile, "local-udp");
  EXPECT_EQ(resolve(file, with(&ConfigOverrides::profile, "discovery-client"),
                    with(&ConfigEnvironment::profile, "local-udp"))
                .profile,
            "discovery-client");
  EXPECT_EQ(resolve_error({}, with(&ConfigEnvironment::profile, "")),
            "ATC_PROFILE='': must not be empty");
  EXPECT_EQ(resolve_error(with(&ConfigOverrides::profile, ""), {}),
            "--profile '': must not be empty");
}

TEST_F(AdvisorConfigFiles, TheModelIsTheFlagsThenTheVariablesThenTheFiles) {
  const std::string file = "[model]\npath = \"file.bin\"\n";
  EXPECT_EQ(resolve("", {}, {}).model_path, "deploy/models/atc-dqn.bin");
  EXPECT_EQ(resolve(file, {}, {}).model_path, "file.bin");
  EXPECT_EQ(resolve(file, {}, with(&ConfigEnvironment::model, "env.bin")).model_path, "env.bin");
  EXPECT_EQ(resolve(file, with(&ConfigOverrides::model_path, "flag.bin"),
                    with(&ConfigEnvironment::model, "env.bin"))
                .model_path,
            "flag.bin");
  EXPECT_EQ(resolve(file, {}, with(&ConfigEnvironment::model, "")).model_path, "")
      << "empty: no model, as in the file";
}

TEST_F(AdvisorConfigFiles, NoModelForcesSearchOnly) {
  const std::string file = "[model]\npath = \"file.bin\"\n";
  ConfigOverrides no_model;
  no_model.no_model = true;
  const AdvisorConfig c = resolve(file, no_model, with(&ConfigEnvironment::model, "env.bin"));
  EXPECT_EQ(c.model_path, "");
  EXPECT_EQ(c.overridden_by.at("model.path"), "--no-model");
  ConfigOverrides both = no_model;
  both.model_path = "flag.bin";
  EXPECT_EQ(resolve_error(both, {}), "--model and --no-model exclude each other");
}

TEST_F(AdvisorConfigFiles, TheLogLevelIsTheFlagsThenTheVariablesThenTheFiles) {
  const std::string file = "[log]\nlevel = \"warn\"\n";
  EXPECT_EQ(resolve("", {}, {}).log_level, LogLevel::kInfo);
  EXPECT_EQ(resolve(file, {}, {}).log_level, LogLevel::kWarn);
  EXPECT_EQ(resolve(file, {}, with(&ConfigEnvironment::log_level, "debug")).log_level,
            LogLevel::kDebug);
  EXPECT_EQ(resolve(file, with(&ConfigOverrides::log_level, "error"),
                    with(&ConfigEnvironment::log_level, "debug"))
                .log_level,
            LogLevel::kError);
  EXPECT_EQ(resolve_error({}, with(&ConfigEnvironment::log_level, "loud")),
            "ATC_LOG_LEVEL='loud': must be one of error, warn, info, debug");
  EXPECT_EQ(resolve_error(with(&ConfigOverrides::log_level, "loud"), {}),
            "--log-level 'loud': must be one of error, warn, info, debug");
}

TEST_F(AdvisorConfigFiles, TheConfigFileComesFromTheFlagBeforeTheVariable) {
  const std::string flag = write("flag.toml", "[advice]\nk = 2\n").string();
  const std::string env = write("env.toml", "[advice]\nk = 4\n").string();
  EXPECT_EQ(resolve_advisor_config(with(&ConfigOverrides::config_path, flag),
                                   with(&ConfigEnvironment::config, env), {})
                .k,
            2);
  EXPECT_EQ(resolve_advisor_config({}, with(&ConfigEnvironment::config, env), {}).k, 4);
  EXPECT_EQ(resolve_advisor_config({}, with(&ConfigEnvironment::config, env), {}).source, env);
}

TEST_F(AdvisorConfigFiles, TheInstanceTheTimeToActAndThePilotsReactionComeFromTheirFlags) {
  const std::string file = "[health]\ninstance = \"atc-1\"\n[advice]\nact_delay_s = 12\n";
  const AdvisorConfig flagged =
      resolve(file, with(&ConfigOverrides::instance, std::string("atc-loop-advisor")), {});
  EXPECT_EQ(flagged.instance, "atc-loop-advisor");
  EXPECT_EQ(flagged.overridden_by.at("health.instance"), "--instance");
  EXPECT_DOUBLE_EQ(flagged.act_delay_s, 12.0);
  ConfigOverrides delay;
  delay.act_delay_s = 4.0;
  EXPECT_DOUBLE_EQ(resolve(file, delay, {}).act_delay_s, 4.0);
  EXPECT_EQ(resolve(file, delay, {}).overridden_by.at("advice.act_delay_s"), "--act-delay");
  EXPECT_EQ(resolve_error(with(&ConfigOverrides::instance, std::string()), {}),
            "--instance: \"\" must have 1 to 64 characters");
  delay.act_delay_s = -1.0;
  EXPECT_NE(resolve_error(delay, {}).find("--act-delay"), std::string::npos);
  ConfigOverrides reaction;
  reaction.pilot_reaction_s = 2.0;
  EXPECT_DOUBLE_EQ(resolve(file, reaction, {}).pilot_reaction_s, 2.0);
  EXPECT_EQ(resolve(file, reaction, {}).overridden_by.at("advice.pilot_reaction_s"),
            "--pilot-reaction");
  reaction.pilot_reaction_s = 121.0;
  EXPECT_NE(resolve_error(reaction, {}).find("--pilot-reaction"), std::string::npos);
  ConfigOverrides progress;
  progress.progress_interval_s = 0.001;
  EXPECT_DOUBLE_EQ(resolve(file, progress, {}).progress_interval_s, 0.001);
  EXPECT_EQ(resolve(file, progress, {}).overridden_by.at("health.progress_interval_s"),
            "--progress-interval");
  progress.progress_interval_s = 0.0;
  EXPECT_NE(resolve_error(progress, {}).find("--progress-interval"), std::string::npos);
}

TEST_F(AdvisorConfigFiles, AnEmptyInstanceBecomesHostnameAndPid) {
  const AdvisorConfig c = resolve("", {}, {});
  const std::string pid = "-" + std::to_string(::getpid());
  ASSERT_GT(c.instance.size(), pid.size());
  EXPECT_EQ(c.instance.substr(c.instance.size() - pid.size()), pid);
  EXPECT_LE(c.instance.size(), 64u);
  EXPECT_EQ(resolve("[health]\ninstance = \"atc-1\"\n", {}, {}).instance, "atc-1");
}

TEST(AdvisorConfig, EnumsHaveTheirFileNames) {
  EXPECT_EQ(to_string(LevelSystem::kMetric), "metric");
  EXPECT_EQ(to_string(LevelSystem::kFeet), "feet");
  EXPECT_EQ(to_string(LogLevel::kError), "error");
  EXPECT_EQ(to_string(LogLevel::kWarn), "warn");
  EXPECT_EQ(to_string(LogLevel::kDebug), "debug");
}

}  // namespace
}  // namespace atc::service
