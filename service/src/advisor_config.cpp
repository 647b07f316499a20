// The advisory service's configuration: its keys, strict TOML reading, the rules between keys,
// JSON and the default file (where the values come from: advisor_config_sources.cpp).
#include "atc/service/advisor_config.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <span>
#include <utility>

#include "atc/common/domain.hpp"
#include "atc/icd/limits.hpp"
#include "atc/simulator/performance.hpp"

namespace atc::service {
namespace {

namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::int64_t kIntMax = std::numeric_limits<int>::max();
/// Advisory.ranked is a sequence<Resolution, 8>.
constexpr std::int64_t kMaxRanked = 8;
/// A resolution is verified to 120 s beyond the detection horizon (DESIGN.md, "Horizons").
constexpr double kVerifyMarginS = 120.0;

constexpr std::array<common::Named<LevelSystem>, 2> kLevelSystems{{
    {"metric", LevelSystem::kMetric},
    {"feet", LevelSystem::kFeet},
}};

constexpr std::array<common::Named<StateVelocity>, 2> kStateVelocities{{
    {"reported", StateVelocity::kReported},
    {"filter", StateVelocity::kFilter},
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

  v.number({"advice", "level_band_min_m",
            "Commands are offered only into the band of levels from here to level_band_max_m "
            "(the paper's 6,000-12,000 m); an aircraft without a flight plan climbing or "
            "descending is predicted to level off at the band's edge",
            "metres", "below advice.level_band_max_m"},
           c.level_band_min_m, 0.0, 20000.0);
  v.number({"advice", "level_band_max_m", "The band's top", "metres"}, c.level_band_max_m, 0.0,
           20000.0);

  v.text({"aircraft", "fallback_type",
          "The type an aircraft of unknown type is flown as (neither its track, its flight plan "
          "nor aircraft.types_path names a type of the performance table)",
          "", "a type of the performance table, simulator/data/aircraft_performance.csv"},
         c.fallback_type, icd::kAircraftTypeChars, false);
  v.number({"aircraft", "fallback_ceiling_m",
            "The fallback type's ceiling, when the traffic flies above its own (business jets "
            "cruise at FL470, 14,300 m; the A320's is 12,131 m): commands for an aircraft of "
            "unknown type are refused above it. 0 = the type's own",
            "metres"},
           c.fallback_ceiling_m, 0.0, 20000.0);
  v.text({"aircraft", "types_path",
          "A CSV table of aircraft types by address (docs/ICD.md, \"Aircraft type table\"), "
          "relative to the working directory; \"\" = none",
          "", ""},
         c.types_path, kAny, true);

  v.number({"separation", "horizontal_m", "Horizontal separation minimum", "metres"},
           c.separation_h_m, 1000.0, 100000.0);
  v.number({"separation", "vertical_m", "Vertical separation minimum", "metres"}, c.separation_v_m,
           100.0, 1000.0);
  v.number({"separation", "altimetry_tolerance_m",
            "Reported altitudes are a loss only this far inside the quantised vertical "
            "threshold: |dh| < vertical_m - (q_a + q_b) / 2 - this (docs/ICD.md, Separation). "
            "Aircraft level on adjacent levels read nearer than the levels are (900-950 ft on "
            "1000 ft levels in real feeds); 0 as in training",
            "metres", "below half of vertical_m"},
           c.separation_tolerance_m, 0.0, 1000.0);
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
  v.choice({"input", "state_velocity",
            "The ground velocity a track without a flight plan is predicted with in a straight "
            "line",
            "",
            "reported: its newest sample's ground speed and track, ADS-B's own or a system "
            "tracker's; filter: its track filter's, from the positions. A position of the "
            "OpenSky 10 s grid can be seconds older than its time: differenced over 10 s (as the "
            "filter's gains at 10 s all but do), the Swiss day's positions give a velocity 25 m/s "
            "off the reported one at p90, 15 km in 10 minutes"},
           c.state_velocity, std::span<const common::Named<StateVelocity>>(kStateVelocities));
  v.number({"input", "conformance_h_m",
            "A sample within this horizontal distance of its aircraft's current prediction needs "
            "no new prediction",
            "metres", "below separation.horizontal_m"},
           c.conformance_h_m, 0.0, kInf);
  v.number(
      {"input", "conformance_v_m", "The same vertically", "metres", "below separation.vertical_m"},
      c.conformance_v_m, 0.0, kInf);
  v.number({"input", "vertical_rate_dead_band_mps",
            "A track's vertical rate under this in magnitude is taken as level (0) for its "
            "prediction: real feeds report level aircraft at +-64 ft/min (0.33 m/s), ADS-B's step, "
            "and a level aircraft predicted at that rate moves 100 m in 5 minutes",
            "m/s"},
           c.vertical_rate_dead_band_mps, 0.0, 10.0);
  v.number({"input", "filter_max_gap_s",
            "A track's fixes further apart than this are not smoothed by its filter, which "
            "starts again from the reported velocity: above the feed's update interval (a 12 s "
            "radar scan needs more than the default)",
            "data seconds"},
           c.filter_max_gap_s, 1.0, 3600.0);

  v.text({"health", "instance", R"(The ServiceHealth instance name; "" = "<hostname>-<pid>")", "",
          "--instance overrides it"},
         c.instance, icd::kInstanceChars, true);
  v.integer({"health", "compute_budget_us",
             "Health turns degraded when the p99 compute time (sample arrival to done, over the "
             "last minute) exceeds this for a minute",
             "microseconds"},
            c.compute_budget_us, 100, 10'000'000);
  v.number({"health", "progress_interval_s",
            "Between its health reports of each second, the data time processed through "
            "(docs/ICD.md, Pacing) is published each time it passes a data second, or has moved "
            "and this long has passed: a feed paced by the service (atc-sim --paced-by, "
            "atc-shadow run) with times between whole seconds waits up to this long per step",
            "seconds", "--progress-interval overrides it; atc-shadow run gives 0.001"},
           c.progress_interval_s, 0.0001, 1.0);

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
  if (c.separation_tolerance_m >= 0.5 * c.separation_v_m) {
    fail("separation.altimetry_tolerance_m", c.separation_tolerance_m, "below half of",
         "separation.vertical_m", c.separation_v_m);
  }
  if (c.level_band_min_m >= c.level_band_max_m) {
    fail("advice.level_band_min_m", c.level_band_min_m, "below", "advice.level_band_max_m",
         c.level_band_max_m);
  }
  if (simulator::PerformanceTable::builtin().find(c.fallback_type) == nullptr)
    throw r.rule_error({"aircraft.fallback_type"}, "aircraft.fallback_type = \"" + c.fallback_type +
                                                       "\" is not a type of the performance table");
  if (c.conformance_v_m >= c.separation_v_m) {
    fail("input.conformance_v_m", c.conformance_v_m, "below", "separation.vertical_m",
         c.separation_v_m);
  }
}

}  // namespace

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
  return parse_advisor_config(common::read_config_file(path.string()), path.string());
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
