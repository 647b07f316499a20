// atc-loop's run: baselines in process, then the programs in their loop, scenario by scenario.
#include "loop_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <vector>

#include "advice_summary.hpp"
#include "atc/common/child_process.hpp"
#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"
#include "atc/common/quantile.hpp"
#include "atc/simulator/performance.hpp"
#include "atc/simulator/random.hpp"
#include "atc/simulator/scenario_file.hpp"
#include "atc/simulator/scenario_flight.hpp"
#include "atc/simulator/scenario_generator.hpp"
#include "cleared_prediction.hpp"
#include "loop_dds.hpp"
#include "loss_classes.hpp"
#include "sim_stream.hpp"

namespace atc::service::loop {

namespace fs = std::filesystem;
using common::ChildProcess;

namespace {

constexpr const char* kAdvisorInstance = "atc-loop-advisor";
constexpr const char* kControllerName = "atc-loop";  // Clearance.issued_by, its health instance
constexpr const char* kRecorderInstance = "atc-loop-recorder";
constexpr int kStartTimeoutMs = 60'000;
/// DESIGN: a clearance's window is its conflict's loss + 300 s; a scenario flies 300 s past it.
constexpr double kWindowAfterLossS = 300.0;
constexpr double kAfterLastWindowS = 300.0;

double seconds(std::int64_t from_ns, std::int64_t to_ns) {
  return static_cast<double>(to_ns - from_ns) * 1e-9;
}

std::vector<simulator::Scenario> load(const LoopOptions& o) {
  if (!o.scenarios_file.empty()) {
    const simulator::PerformanceTable& table = simulator::PerformanceTable::builtin();
    return simulator::read_scenarios(o.scenarios_file,
                                     [&](std::string_view t) { return table.contains(t); });
  }
  std::vector<simulator::Scenario> out;
  simulator::ScenarioGenerator generator(
      o.seed, o.plausible ? simulator::plausible({}) : simulator::ScenarioGeneratorConfig{});
  for (std::size_t i = 0; i < o.generate.value_or(0); ++i) out.push_back(generator.generate(i));
  return out;
}

/// What the baseline (no advice) gives a scenario: its losses, flown as atc-sim flies.
struct Baseline {
  std::vector<Loss> losses;
};

/// Flies every scenario without clearances through ScenarioFlight, as atc-sim run does (the
/// same perturbation stream of each scenario), for max_duration_s.
std::vector<Baseline> fly_baselines(const std::vector<simulator::Scenario>& scenarios,
                                    const LoopOptions& o, const std::atomic<bool>& stop) {
  const simulator::PerformanceTable& table = simulator::PerformanceTable::builtin();
  std::vector<Baseline> out;
  out.reserve(scenarios.size());
  for (const simulator::Scenario& s : scenarios) {
    if (stop.load()) throw std::runtime_error("stopped");
    simulator::Rng perturb(simulator::scenario_seed(o.seed, "performance-perturbation", s.id));
    simulator::ScenarioFlight flight(s, table, o.perturb ? &perturb : nullptr);
    std::vector<FlownTrack> tracks(flight.size());
    for (std::size_t i = 0; i < flight.size(); ++i) tracks[i].id = flight.callsign(i);
    for (double second = 0.0; second < o.max_duration_s; second += 1.0) {
      for (std::size_t i = 0; i < flight.size(); ++i) {
        const double t = flight.sample_time_s(second, i);
        const simulator::FlightStep step = flight.fly_to(i, t);
        tracks[i].samples.push_back({t, step.state.position, step.state.alt_m});
      }
    }
    out.push_back({losses_of(tracks, simulator::SeparationMinima{})});
  }
  return out;
}

/// Everything heard from the programs, over all scenarios, in arrival order.
struct Heard {
  std::vector<ConflictSeen> conflicts;
  std::vector<AdvisorySeen> advisories;
  std::vector<ClearanceSeen> clearances;
  /// The tracks of the scenario flying (from `tracks_from_ns` on), by track id, t_s from then,
  /// and their samples as heard, by call sign.
  std::map<std::string, FlownTrack> tracks;
  std::map<std::string, std::vector<TrackSample>> samples;
  std::int64_t tracks_from_ns = 0;
  /// The flight plans, by call sign, in arrival order.
  std::map<std::string, std::vector<icd::FlightPlan>> plans;
  void add(LoopHeard more) {
    for (ConflictSeen& c : more.conflicts) conflicts.push_back(std::move(c));
    for (AdvisorySeen& a : more.advisories) advisories.push_back(std::move(a));
    for (ClearanceSeen& c : more.clearances) clearances.push_back(std::move(c));
    for (TrackSample& t : more.tracks) {
      if (t.time_ns < tracks_from_ns) continue;  // a late one of the scenario before
      FlownTrack& track = tracks[t.track_id];
      track.id = t.track_id;
      track.alt_quantum_m = t.alt_quantum_m;
      track.samples.push_back(
          {seconds(tracks_from_ns, t.time_ns), {t.lat_deg, t.lon_deg}, t.alt_m});
      samples[t.callsign].push_back(std::move(t));
    }
    for (icd::FlightPlan& p : more.plans) plans[p.callsign].push_back(std::move(p));
  }
};

/// Whether scenario `start_ns` has flown long enough at `now_ns` (DESIGN, atc-loop): past the
/// floor (its baseline's last loss and its designated conflict's window), every conflict of
/// it ended, and 300 s past the window of its last clearance.
bool scenario_done(const Heard& heard, std::int64_t start_ns, double floor_s, std::int64_t now_ns) {
  const double now_s = seconds(start_ns, now_ns);
  if (now_s < floor_s) return false;
  std::map<std::string, const ConflictSeen*> last;
  for (const ConflictSeen& c : heard.conflicts)
    if (c.detected_time_ns >= start_ns) last[c.conflict_id] = &c;
  for (const auto& [id, c] : last)
    if (!c->ended) return false;
  for (const ClearanceSeen& c : heard.clearances) {
    if (c.issued_time_ns < start_ns) continue;
    const auto conflict = last.find(c.conflict_id);
    const double los_s = conflict != last.end() ? seconds(start_ns, conflict->second->los_time_ns)
                                                : seconds(start_ns, c.issued_time_ns);
    if (now_s < los_s + kWindowAfterLossS + kAfterLastWindowS) return false;
  }
  return true;
}

/// One scenario's outcome.
struct ScenarioOutcome {
  std::string id;
  std::int64_t start_ns = 0, end_ns = 0;
  LossComparison losses;
  LossComparison track_losses;              ///< the same on the tracks the service was sent
  std::map<std::string, FlownTrack> truth;  ///< kept until the rows are written
};

/// The service's prediction of each aircraft cleared in scenario `f` (heard flying it) against
/// its true flight until its next clearance: from the newest sample and plan it had heard when
/// the clearance came, the filed level the plan's first of the scenario, the clearance flown
/// `pilot_reaction_s` after it was issued (the service's --pilot-reaction).
std::vector<PredictionError> cleared_predictions(const Heard& heard, const ScenarioOutcome& f,
                                                 double pilot_reaction_s) {
  std::vector<PredictionError> out;
  std::set<std::tuple<std::string, std::int64_t, int>> measured;  // a clearance heard twice once
  for (const ClearanceSeen& c : heard.clearances) {
    if (c.issued_time_ns < f.start_ns || c.issued_time_ns > f.end_ns) continue;
    if (!measured.emplace(c.callsign, c.issued_time_ns, static_cast<int>(c.command.kind)).second)
      continue;
    const auto samples = heard.samples.find(c.callsign);
    const auto plans = heard.plans.find(c.callsign);
    const auto truth = f.truth.find(c.callsign);
    if (samples == heard.samples.end() || plans == heard.plans.end() || truth == f.truth.end())
      continue;
    const auto newest = [&c](const auto& list) {
      decltype(&list.front()) best = nullptr;
      for (const auto& x : list)
        if (x.time_ns <= c.issued_time_ns && (best == nullptr || x.time_ns >= best->time_ns))
          best = &x;
      return best;
    };
    const TrackSample* sample = newest(samples->second);
    const icd::FlightPlan* plan = newest(plans->second);
    if (sample == nullptr || plan == nullptr) continue;
    ClearedAircraft a{*sample, *plan, {}, std::nullopt, pilot_reaction_s, std::nullopt};
    a.clearance.callsign = c.callsign;
    a.clearance.track_id = c.track_id;
    a.clearance.kind = c.command.kind;
    a.clearance.change = c.command.change;
    a.clearance.conflict_id = c.conflict_id;
    a.clearance.issued_t_s = seconds(f.start_ns, c.issued_time_ns);
    for (const icd::FlightPlan& p : plans->second)
      if (p.time_ns >= f.start_ns) {
        a.filed_alt_m = p.cleared_alt_m;
        break;
      }
    for (const ClearanceSeen& next : heard.clearances)
      if (next.callsign == c.callsign && next.issued_time_ns > c.issued_time_ns) {
        const double next_s = seconds(f.start_ns, next.issued_time_ns);
        a.superseded_s = a.superseded_s ? std::min(*a.superseded_s, next_s) : next_s;
      }
    for (PredictionError& e : prediction_errors(a, truth->second, f.start_ns))
      out.push_back(std::move(e));
  }
  return out;
}

/// The pair's two call signs from a pair id "A~B".
std::pair<std::string, std::string> members(const std::string& pair) {
  const std::size_t tilde = pair.find('~');
  return {pair.substr(0, tilde), tilde == std::string::npos ? "" : pair.substr(tilde + 1)};
}

std::string interval(const Loss& l) {
  char text[64];
  std::snprintf(text, sizeof text, "%.0f-%.0f", l.begin_s, l.end_s);
  return text;
}

// A number with `decimals` decimals, or "" when there is none.
std::string optional_number(const std::optional<double>& v, int decimals) {
  if (!v) return "";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, *v);
  return text;
}

/// Per-scenario attribution: the index of the scenario whose flight contains data time t.
std::size_t scenario_of(const std::vector<ScenarioOutcome>& flown, std::int64_t t_ns) {
  std::size_t k = 0;
  while (k + 1 < flown.size() && flown[k + 1].start_ns <= t_ns) ++k;
  return k;
}

std::vector<std::string> program_args(const LoopOptions& o, const std::string& scenarios_path,
                                      bool recorded) {
  std::vector<std::string> sim{o.bin_dir + "/atc-sim",
                               "run",
                               "--scenarios",
                               scenarios_path,
                               "--seed",
                               std::to_string(o.seed),
                               "--domain",
                               std::to_string(o.domain),
                               "--profile",
                               o.profile,
                               "--paced-by",
                               kAdvisorInstance,
                               "--paced-by",
                               kControllerName,
                               "--controlled",
                               "--reaction-delay",
                               std::to_string(o.reaction_delay_s),
                               "--duration",
                               std::to_string(o.max_duration_s)};
  if (o.noise) sim.emplace_back("--noise");
  if (o.perturb) sim.emplace_back("--perturb");
  // The recorder keeps up too: every sample is a row.
  if (recorded) sim.insert(sim.end(), {"--paced-by", kRecorderInstance});
  return sim;
}

}  // namespace

nlohmann::ordered_json run_loop(const LoopOptions& o, const std::atomic<bool>& stop) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::vector<simulator::Scenario> scenarios = load(o);
  if (scenarios.empty()) throw common::InputError("no scenarios to fly");

  // The working directory: --out, or a temporary one removed at the end.
  const bool temporary = o.out_dir.empty();
  std::string dir = o.out_dir;
  if (temporary) {
    std::string name = (fs::temp_directory_path() / "atc-loop-XXXXXX").string();
    if (::mkdtemp(name.data()) == nullptr)
      throw std::runtime_error("cannot make a temporary directory");
    dir = name;
  } else {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw common::InputError("--out: cannot make " + dir + ": " + ec.message());
  }
  // A temporary directory stays when the run fails: the error names the logs in it.
  struct Cleanup {
    std::string dir;
    bool remove;
    ~Cleanup() {
      std::error_code ec;
      if (remove && std::uncaught_exceptions() == 0) fs::remove_all(dir, ec);
    }
  } cleanup{dir, temporary};
  const std::string scenarios_path = dir + "/scenarios.jsonl";
  simulator::write_scenarios(scenarios_path, scenarios);

  common::log_info("{} scenarios; flying the baselines (no advice)", scenarios.size());
  const std::vector<Baseline> baselines = fly_baselines(scenarios, o, stop);
  // The service's prediction of each cleared aircraft against its flight.
  std::vector<PredictionError> prediction_errors;
  std::ofstream predictions;
  if (!temporary) {
    predictions.open(dir + "/cleared_predictions.csv");
    predictions << "scenario,callsign,kind,issued_s,horizon_s,h_m,v_m\n";
  }

  // The programs: the service and the controller first, then the traffic they pace.
  std::vector<std::string> advisor{
      o.bin_dir + "/atc-advisor",
      "--domain",
      std::to_string(o.domain),
      "--profile",
      o.profile,
      "--instance",
      kAdvisorInstance,
      "--log-level",
      "warn",
      "--act-delay",
      std::to_string(o.act_delay_s.value_or(o.delay_s + o.reaction_delay_s)),
      "--pilot-reaction",
      std::to_string(o.reaction_delay_s)};
  if (!o.config_file.empty()) advisor.insert(advisor.end(), {"--config", o.config_file});
  if (o.no_model) advisor.emplace_back("--no-model");
  if (o.model_file) advisor.insert(advisor.end(), {"--model", *o.model_file});
  ChildProcess advisor_process(advisor, {false, false, dir + "/atc-advisor.log"});
  ChildProcess controller_process(
      {o.bin_dir + "/atc-controller", "--domain", std::to_string(o.domain), "--profile", o.profile,
       "--delay", std::to_string(o.delay_s), "--issued-by", kControllerName, "--pace-with",
       kAdvisorInstance},
      {false, false, dir + "/atc-controller.log"});
  LoopDds dds(o.domain, o.profile, temporary ? std::string() : dir);
  if (!dds.wait_for_writers(std::chrono::seconds(30)))
    throw std::runtime_error("atc-advisor and atc-controller did not come up in 30 s (see " + dir +
                             "/atc-advisor.log)");
  // What was flown, in the recording schema (docs/ICD.md "Recording"), for atc-shadow evaluate.
  std::optional<ChildProcess> recorder;
  if (!temporary)
    recorder.emplace(
        std::vector<std::string>{o.bin_dir + "/atc-record", "--out", dir + "/recording.db",
                                 "--instance", kRecorderInstance, "--progress-interval", "0.001",
                                 "--domain", std::to_string(o.domain), "--profile", o.profile},
        common::ChildStreams{false, false, dir + "/atc-record.log"});
  ChildProcess sim(program_args(o, scenarios_path, recorder.has_value()),
                   {true, true, dir + "/atc-sim.log"});
  SimStream stream(sim.stdout_fd());

  const auto check_programs = [&] {
    std::vector<ChildProcess*> programs{&advisor_process, &controller_process};
    if (recorder) programs.push_back(&*recorder);
    for (ChildProcess* p : programs)
      if (const std::optional<int> code = p->poll())
        throw std::runtime_error(p->name() + " exited with code " + std::to_string(*code) +
                                 " (logs in " + dir + ")");
    if (std::optional<std::string> e = stream.error()) throw std::runtime_error(*e);
  };

  Heard heard;
  std::vector<ScenarioOutcome> flown;
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    const simulator::Scenario& s = scenarios[k];
    const auto scenario_wall = std::chrono::steady_clock::now();
    const std::optional<std::int64_t> start_ns = stream.wait_start(s.id, kStartTimeoutMs);
    if (!start_ns)
      throw std::runtime_error("atc-sim did not start scenario " + s.id + " (logs in " + dir + ")");
    double floor_s = s.conflict ? s.conflict->t_los_s + kWindowAfterLossS : 0.0;
    for (const Loss& l : baselines[k].losses) floor_s = std::max(floor_s, l.end_s + 1.0);
    floor_s = std::min(floor_s, o.max_duration_s);

    heard.tracks.clear();
    heard.samples.clear();
    heard.tracks_from_ns = *start_ns;
    bool end_asked = false;
    std::optional<ScenarioFlown> done;
    while (!done) {
      if (stop.load()) throw std::runtime_error("stopped (the programs were stopped too)");
      LoopHeard more = dds.take(std::chrono::milliseconds(20));
      for (AdvisorySeen& a : more.advisories) a.heard_ns = stream.newest_ns();
      heard.add(std::move(more));
      check_programs();
      if (!end_asked && scenario_done(heard, *start_ns, floor_s, stream.newest_ns())) {
        sim.write_line("end " + s.id);
        end_asked = true;
      }
      done = stream.wait_end(s.id, 0);
      if (!done && stream.closed())
        throw std::runtime_error("atc-sim stopped during scenario " + s.id + " (logs in " + dir +
                                 ")");
    }
    ScenarioOutcome outcome{s.id, done->start_ns, *done->end_ns, {}, {}, std::move(done->truth)};
    const double flown_s = seconds(outcome.start_ns, outcome.end_ns);
    std::vector<FlownTrack> truth;
    for (const auto& [callsign, track] : outcome.truth) truth.push_back(track);
    std::vector<Loss> baseline;
    for (Loss l : baselines[k].losses) {
      if (l.begin_s >= flown_s) continue;  // the loop did not fly that far
      l.end_s = std::min(l.end_s, flown_s);
      baseline.push_back(l);
    }
    outcome.losses =
        compare_losses(losses_of(truth, simulator::SeparationMinima{}), baseline, o.min_warning_s);
    std::vector<FlownTrack> tracked;
    for (auto& [id, track] : heard.tracks) tracked.push_back(std::move(track));
    outcome.track_losses = compare_losses(losses_of(tracked, simulator::SeparationMinima{}),
                                          baseline, o.min_warning_s);
    for (PredictionError& e : cleared_predictions(heard, outcome, o.reaction_delay_s)) {
      if (predictions.is_open())
        predictions << s.id << ',' << e.callsign << ',' << simulator::to_string(e.kind) << ','
                    << optional_number(e.issued_s, 1) << ',' << e.horizon_s << ','
                    << optional_number(e.h_m, 0) << ',' << optional_number(e.v_m, 0) << '\n';
      prediction_errors.push_back(std::move(e));
    }
    common::log_info(
        "{}/{} {}: {:.0f} s flown in {:.1f} s; baseline losses {} ({} resolvable, {} resolved); "
        "loop losses present {}, unresolved {}, induced {}",
        k + 1, scenarios.size(), s.id, flown_s,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - scenario_wall).count(),
        baseline.size(), outcome.losses.resolvable(), outcome.losses.resolved(),
        outcome.losses.count(LossClass::kPresent), outcome.losses.count(LossClass::kUnresolved),
        outcome.losses.count(LossClass::kInduced));
    flown.push_back(std::move(outcome));
  }
  sim.close_stdin();
  sim.wait(std::chrono::seconds(10));
  // What was published at the end of the last scenario (its conflicts' ends).
  for (int i = 0; i < 10; ++i) heard.add(dds.take(std::chrono::milliseconds(50)));
  const int advisor_exit = advisor_process.stop(std::chrono::seconds(10));
  const int controller_exit = controller_process.stop(std::chrono::seconds(10));
  const int recorder_exit = recorder ? recorder->stop(std::chrono::seconds(20)) : 0;
  if (advisor_exit != 0 || controller_exit != 0 || recorder_exit != 0)
    throw std::runtime_error("atc-advisor exited with " + std::to_string(advisor_exit) +
                             ", atc-controller with " + std::to_string(controller_exit) +
                             ", atc-record with " + std::to_string(recorder_exit) + " (logs in " +
                             dir + ")");

  // The advice each scenario's conflicts got. A conflict, advisory or clearance belongs to the
  // scenario of its aircraft (a scenario's stragglers, tracks still reported after its end, are
  // heard in the next one's time), the latest of theirs begun by its time; by data time alone
  // where the aircraft is in none.
  std::map<std::string, std::vector<std::size_t>> scenarios_of_aircraft;
  for (std::size_t k = 0; k < flown.size(); ++k)
    for (const simulator::AircraftInit& a : scenarios[k].aircraft)
      scenarios_of_aircraft[a.callsign].push_back(k);
  const auto scenario_by = [&](const std::string& aircraft, std::int64_t t_ns) {
    const auto known = scenarios_of_aircraft.find(aircraft.substr(0, aircraft.find('~')));
    if (known == scenarios_of_aircraft.end()) return scenario_of(flown, t_ns);
    std::size_t k = known->second.front();
    for (const std::size_t i : known->second)
      if (flown[i].start_ns <= t_ns) k = i;
    return k;
  };
  std::vector<std::vector<AdvisoryHeard>> advisories(flown.size());
  std::vector<std::vector<ClearanceHeard>> clearances(flown.size());
  std::size_t advisory_samples = 0;
  for (const AdvisorySeen& a : heard.advisories) {
    const std::size_t k = scenario_by(a.heard.conflict_id, a.time_ns);
    AdvisoryHeard h = a.heard;
    h.t_s = seconds(flown[k].start_ns, a.time_ns);
    h.los_t_s = seconds(flown[k].start_ns, a.los_time_ns);
    h.heard_t_s = seconds(flown[k].start_ns, a.heard_ns);
    if (!h.ended) ++advisory_samples;
    advisories[k].push_back(std::move(h));
  }
  for (const ClearanceSeen& c : heard.clearances) {
    const std::size_t k = scenario_by(c.callsign, c.issued_time_ns);
    clearances[k].push_back({c.conflict_id, seconds(flown[k].start_ns, c.issued_time_ns)});
  }
  std::set<std::pair<std::size_t, std::string>> conflicts;
  for (const ConflictSeen& c : heard.conflicts)
    conflicts.insert({scenario_by(c.conflict_id, c.detected_time_ns), c.conflict_id});

  std::size_t baseline_losses = 0, resolvable = 0, resolved = 0, never_verified = 0, withdrawn = 0,
              advised = 0;
  std::size_t by_class[3] = {0, 0, 0}, on_tracks[3] = {0, 0, 0};
  std::vector<double> leads;
  std::ofstream rows;
  if (!temporary) {
    rows.open(dir + "/conflicts.csv");
    rows << "scenario,pair,baseline_losses,loop_losses,classes,first_advisory_s,"
            "first_verified_s,clearances,withdrawn_verified,min_h_m,min_v_m\n";
  }
  for (std::size_t k = 0; k < flown.size(); ++k) {
    const ScenarioOutcome& f = flown[k];
    baseline_losses += f.losses.baseline.size();
    resolvable += f.losses.resolvable();
    resolved += f.losses.resolved();
    for (const LossClass c : {LossClass::kPresent, LossClass::kUnresolved, LossClass::kInduced}) {
      by_class[static_cast<int>(c)] += f.losses.count(c);
      on_tracks[static_cast<int>(c)] += f.track_losses.count(c);
    }
    const std::vector<ConflictAdvice> advice = summarize_advice(advisories[k], clearances[k]);
    std::map<std::string, const ConflictAdvice*> advice_of;
    for (const ConflictAdvice& a : advice) {
      ++advised;
      advice_of[a.conflict_id] = &a;
      withdrawn += a.withdrawn_verified;
      if (a.first_verified_t_s) {
        leads.push_back(*a.verified_lead_s);
      } else {
        ++never_verified;
      }
    }
    if (!rows.is_open()) continue;
    // A row for each pair the service saw in conflict or that lost separation in either flight.
    std::set<std::string> pairs;
    for (const auto& [scenario, id] : conflicts)
      if (scenario == k) pairs.insert(id);
    for (const BaselineLoss& b : f.losses.baseline) pairs.insert(b.loss.pair);
    for (const ClassedLoss& l : f.losses.loop) pairs.insert(l.loss.pair);
    for (const std::string& pair : pairs) {
      std::string base, loop, classes;
      for (const BaselineLoss& b : f.losses.baseline)
        if (b.loss.pair == pair) base += (base.empty() ? "" : ";") + interval(b.loss);
      for (const ClassedLoss& l : f.losses.loop) {
        if (l.loss.pair != pair) continue;
        loop += (loop.empty() ? "" : ";") + interval(l.loss);
        classes += (classes.empty() ? "" : ";") + std::string(to_string(l.cls));
      }
      const auto [a, b] = members(pair);
      PairApproach approach;
      const auto ta = f.truth.find(a), tb = f.truth.find(b);
      if (ta != f.truth.end() && tb != f.truth.end())
        approach = closest_approach(ta->second, tb->second, simulator::SeparationMinima{});
      const auto adv = advice_of.find(pair);
      const ConflictAdvice* c = adv != advice_of.end() ? adv->second : nullptr;
      rows << f.id << ',' << pair << ',' << base << ',' << loop << ',' << classes << ','
           << (c ? optional_number(c->first_advisory_t_s, 1) : "") << ','
           << (c ? optional_number(c->first_verified_t_s, 1) : "") << ','
           << (c ? std::to_string(c->clearances) : "0") << ','
           << (c ? std::to_string(c->withdrawn_verified) : "0") << ','
           << optional_number(approach.min_h_m, 0) << ',' << optional_number(approach.min_v_m, 0)
           << '\n';
    }
  }

  nlohmann::ordered_json report;
  report["scenarios"] = flown.size();
  report["baseline_losses"] = baseline_losses;
  report["resolvable"] = resolvable;
  report["resolved"] = resolved;
  report["losses_present"] = by_class[static_cast<int>(LossClass::kPresent)];
  report["losses_unresolved"] = by_class[static_cast<int>(LossClass::kUnresolved)];
  report["losses_induced"] = by_class[static_cast<int>(LossClass::kInduced)];
  report["tracks_losses_present"] = on_tracks[static_cast<int>(LossClass::kPresent)];
  report["tracks_losses_unresolved"] = on_tracks[static_cast<int>(LossClass::kUnresolved)];
  report["tracks_losses_induced"] = on_tracks[static_cast<int>(LossClass::kInduced)];
  report["conflicts"] = conflicts.size();
  report["conflicts_advised"] = advised;
  report["advisories"] = advisory_samples;
  report["clearances"] = heard.clearances.size();
  report["conflicts_never_verified"] = never_verified;
  report["verified_lead_s_p50"] = common::nearest_rank(std::move(leads), 0.5).value_or(0.0);
  report["withdrawn_verified"] = withdrawn;
  report["cleared_prediction_error"] = summarize_errors(prediction_errors);
  double data_s = 0.0;
  for (const ScenarioOutcome& f : flown) data_s += seconds(f.start_ns, f.end_ns);
  report["data_s"] = data_s;
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  report["wall_s"] = wall_s;
  report["scenarios_per_minute"] =
      wall_s > 0.0 ? 60.0 * static_cast<double>(flown.size()) / wall_s : 0.0;
  return report;
}

}  // namespace atc::service::loop
