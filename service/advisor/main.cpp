// atc-advisor: the conflict advisory daemon (thin main: options, configuration, model, loop).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "advisor_loop.hpp"
#include "atc/common/log.hpp"
#include "atc/common/program.hpp"
#include "atc/common/stop_signal.hpp"
#include "atc/dds/participant.hpp"
#include "atc/dds/profiles.hpp"
#include "atc/git_revision.hpp"
#include "atc/policy/model_file.hpp"
#include "atc/policy/policy.hpp"
#include "atc/service/advisor_config.hpp"

namespace {

constexpr const char* kProgram = "atc-advisor";

constexpr std::string_view kAbout =
    "atc-advisor: subscribes atm/tracks, atm/flight_plans and atm/clearances; detects "
    "conflicts up to the detection horizon; publishes them on atm/conflicts, ranked and "
    "verified resolution advisories on atm/advisories, and atm/health once a second. The "
    "controller decides; the service advises. Configuration: --config, $ATC_CONFIG, "
    "./deploy/config/advisor.toml, /etc/atc/advisor.toml (flags over environment over file). "
    "SIGINT or SIGTERM stop it.";

// Declares the options, parses them, runs.
int program(CLI::App& app, int argc, char** argv) {
  const std::atomic<bool>& stop = atc::common::stop_on_signals();
  atc::service::ConfigOverrides o;
  bool check_config = false;
  bool default_config = false;
  bool fast_time = false;
  app.add_option("--config", o.config_path, "configuration file (TOML)");
  app.add_option("--domain", o.domain, "DDS domain id 0..232 (over $ATC_DOMAIN and the file)");
  app.add_option("--profile", o.profile, "Fast DDS XML profile name or file");
  app.add_option("--model", o.model_path, "model file (\"\": search only)");
  app.add_flag("--no-model", o.no_model, "search only, whatever the configuration says");
  app.add_option("--act-delay", o.act_delay_s,
                 "seconds a controller and a pilot take to act on advice (advice.act_delay_s)");
  app.add_option("--pilot-reaction", o.pilot_reaction_s,
                 "seconds a pilot takes to act on a clearance (advice.pilot_reaction_s)");
  app.add_option("--progress-interval", o.progress_interval_s,
                 "seconds between progress reports within a second (health.progress_interval_s)");
  app.add_option("--instance", o.instance,
                 "its atm/health key (health.instance; default host name and process id)");
  app.add_flag("--fast-time", fast_time,
               "the feed is replayed faster than real time (atc-shadow run): a silence of the "
               "whole feed is also seen in data time");
  app.add_flag("--check-config", check_config,
               "validate the configuration (and the model file), print it as JSON, exit");
  app.add_flag("--default-config", default_config,
               "print the commented default configuration file (deploy/config/advisor.toml), "
               "exit");
  app.parse(argc, argv);
  if (default_config) {
    std::printf("%s", atc::service::default_config_file().c_str());
    return 0;
  }
  // --log-level is every program's (run_program's); here it is one of the configuration's layers.
  if (app.count("--log-level") != 0) o.log_level = app["--log-level"]->as<std::string>();
  const atc::service::AdvisorConfig config = atc::service::resolve_advisor_config(o);
  atc::common::set_log_level(config.log_level);
  // The model: none configured, or absent, is search only (said in health); a file that is
  // there but cannot be used is an error.
  std::optional<atc::policy::Policy> policy;
  std::string model_id;
  if (!config.model_path.empty()) {
    if (!std::filesystem::exists(config.model_path)) {
      atc::common::log_warn("no model file at {}: search only", config.model_path);
    } else {
      policy = atc::policy::Policy::load(config.model_path);
      model_id = atc::policy::model_id_of_file(config.model_path);
    }
  }
  // The DDS profile's file, found before anything starts: not there is a configuration error.
  const atc::dds::ParticipantOptions dds =
      atc::dds::participant_options(config.domain, config.profile);
  const std::filesystem::path profile_file =
      atc::dds::find_profile_file(dds.profile, dds.profile_file);
  if (check_config) {
    nlohmann::json j = atc::service::to_json(config);
    j["dds"]["profile_file"] = profile_file.string();
    j["model_id"] = model_id.empty() ? nlohmann::json(nullptr) : nlohmann::json(model_id);
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  return atc::service::advisor::run_advisor(config, policy, model_id, fast_time, stop);
}

}  // namespace

int main(int argc, char** argv) {
  return atc::common::run_program(kProgram, kAbout, {ATC_VERSION, ATC_GIT_REVISION},
                                  [&](CLI::App& app) { return program(app, argc, argv); });
}
