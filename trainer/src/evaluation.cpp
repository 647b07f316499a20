// Evaluating a decider on scenarios: episodes, flights to the window end, the report.
#include "atc/trainer/evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "atc/common/quantile.hpp"
#include "atc/simulator/conflict_detection.hpp"
#include "atc/simulator/random.hpp"
#include "atc/simulator/units.hpp"

namespace atc::trainer {

using simulator::CommandKind;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Flies the episode from env's reset to its end with the decider; returns the periods flown.
int run_episode(ConflictEnvironment& env, Decider& decider) {
  while (!env.done()) {
    const std::size_t a = decider.decide(env);
    if (a >= env.mask().size() || !env.mask()[a])
      throw std::logic_error("decider " + decider.name() + " chose infeasible action " +
                             std::to_string(a) + " in scenario " + env.scenario().id);
    env.step(a);
  }
  return env.period();
}

// (pair member 0/1, neighbour number) of every pair in loss over [0, window end] as flown.
std::vector<std::pair<int, std::size_t>> neighbour_losses_flown(const ConflictEnvironment& env) {
  std::vector<std::pair<int, std::size_t>> out;
  const std::vector<const simulator::Trajectory*> others = env.flown_neighbours();
  for (int m = 0; m < 2; ++m) {
    const simulator::Trajectory& own =
        env.flown(m == 0 ? policy::PairMember::kA : policy::PairMember::kB);
    for (std::size_t n = 0; n < others.size(); ++n)
      if (simulator::any_loss(own, *others[n], 0.0, env.window_end_s())) out.emplace_back(m, n);
  }
  return out;
}

// The earliest loss of separation of a pair member, with the other member or with a neighbour
// (except the (member, neighbour) pairs in `anyway`), over [0, window end] as flown (after
// fly_to_window_end).
std::optional<EvaluatedEpisode::ReflownLoss> first_loss(
    const ConflictEnvironment& env, const std::vector<std::pair<int, std::size_t>>& anyway) {
  std::optional<EvaluatedEpisode::ReflownLoss> first;
  const auto consider = [&](policy::PairMember m, const simulator::Trajectory& other) {
    const simulator::PairSeparation s =
        simulator::analyze_pair(env.flown(m), other, 0.0, env.window_end_s());
    if (s.loss && (!first || s.loss->los_t_s < first->loss.los_t_s))
      first = EvaluatedEpisode::ReflownLoss{m, other.id, *s.loss};
  };
  consider(policy::PairMember::kA, env.flown(policy::PairMember::kB));
  const std::vector<const simulator::Trajectory*> neighbours = env.flown_neighbours();
  for (int m = 0; m < 2; ++m)
    for (std::size_t n = 0; n < neighbours.size(); ++n)
      if (std::find(anyway.begin(), anyway.end(), std::pair{m, n}) == anyway.end())
        consider(m == 0 ? policy::PairMember::kA : policy::PairMember::kB, *neighbours[n]);
  return first;
}

nlohmann::json commands_json(const std::vector<GivenCommand>& commands) {
  nlohmann::json out = nlohmann::json::array();
  for (const GivenCommand& c : commands)
    out.push_back({{"period", c.period},
                   {"aircraft", c.action.member == policy::PairMember::kA ? "A" : "B"},
                   {"kind", std::string(simulator::to_string(c.action.command.kind))},
                   {"change", c.action.command.change}});
  return out;
}

void count_first_command(const EvaluatedEpisode& e, ActionFigures& f) {
  if (e.commands.empty()) {
    ++f.none;
    return;
  }
  const simulator::AtcCommand& c = e.commands.front().action.command;
  switch (c.kind) {
    case CommandKind::kClimb:
    case CommandKind::kDescend:
      ++f.altitude;
      ++f.altitude_m[std::lround(c.change)];
      break;
    case CommandKind::kSpeedUp:
    case CommandKind::kSlowDown:
      ++f.speed;
      ++f.speed_kt[std::lround(simulator::mps_to_kt(c.change))];
      break;
    case CommandKind::kOffsetLeft:
    case CommandKind::kOffsetRight:
      ++f.heading;
      ++f.offset;
      break;
    case CommandKind::kDirectTo:
      ++f.heading;
      ++f.direct;
      break;
    default:
      ++f.none;  // resume or none: not a resolution command of Table 1
      break;
  }
}

nlohmann::json distribution(const std::vector<double>& v) {
  if (v.empty()) return {{"count", 0}, {"min", nullptr}, {"p5", nullptr}, {"median", nullptr}};
  return {{"count", v.size()},
          {"min", *std::min_element(v.begin(), v.end())},
          {"p5", *common::nearest_rank(v, 0.05)},
          {"median", *common::nearest_rank(v, 0.5)}};
}

template <typename T>
nlohmann::json or_null(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

std::pair<double, double> wilson_interval(std::size_t successes, std::size_t n, double z) {
  if (n == 0) return {0.0, 1.0};
  const auto nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / denominator;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

EvaluationReport evaluate(const std::vector<simulator::Scenario>& scenarios, Decider& decider,
                          const EvaluationOptions& options) {
  const Clock::time_point t0 = Clock::now();
  EvaluationReport r;
  r.policy = decider.name();
  r.scenarios = scenarios.size();
  r.noise = options.noise;
  r.perturb = options.perturb;
  ConflictEnvironment env(decider.actions(), options.settings);
  auto* search = dynamic_cast<SearchDecider*>(&decider);
  const std::size_t hits_before = search != nullptr ? search->budget_hits() : 0;
  const std::size_t decisions_before = decider.decision_us().size();
  const auto report_progress = [&](const char* phase, std::size_t done, std::size_t total,
                                   std::size_t solved, Clock::time_point since) {
    if (options.progress) options.progress({phase, done, total, solved, seconds_since(since)});
  };

  double reward_sum = 0.0;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const simulator::Scenario& s = scenarios[i];
    EvaluatedEpisode e;
    e.id = s.id;

    // The same scenario without commands: the losses that happen anyway, and the category.
    env.reset(s);
    while (!env.done()) env.step(0);
    env.fly_to_window_end();
    const std::vector<std::pair<int, std::size_t>> baseline = neighbour_losses_flown(env);
    if (s.conflict) {
      e.category = s.conflict->category;
    } else {
      const simulator::PairSeparation p =
          simulator::analyze_pair(env.flown(policy::PairMember::kA),
                                  env.flown(policy::PairMember::kB), 0.0, env.window_end_s());
      if (p.loss) e.category = p.loss->category;
    }

    env.reset(s);
    e.periods = run_episode(env, decider);
    e.solved = env.outcome() == PeriodOutcome::kSuccess;
    e.reward = env.episode_reward();
    e.commands = env.commands();
    env.fly_to_window_end();
    for (const auto& loss : neighbour_losses_flown(env))
      if (std::find(baseline.begin(), baseline.end(), loss) == baseline.end()) ++e.neighbour_losses;

    reward_sum += e.reward;
    CategoryFigures& category = r.by_category.at(static_cast<std::size_t>(e.category));
    ++category.scenarios;
    ++r.periods_used[e.periods];
    r.neighbour_losses += e.neighbour_losses;
    if (e.neighbour_losses > 0) ++r.neighbour_loss_scenarios;
    if (e.solved) {
      ++r.solved;
      ++category.solved;
      count_first_command(e, r.actions);
      const simulator::PairSeparation p =
          simulator::analyze_pair(env.flown(policy::PairMember::kA),
                                  env.flown(policy::PairMember::kB), 0.0, env.window_end_s());
      if (p.min_h_m) r.min_h_m.push_back(*p.min_h_m);
      if (p.min_v_m) r.min_v_m.push_back(*p.min_v_m);
      e.min_h_m = p.min_h_m;
      e.min_v_m = p.min_v_m;
    }
    r.episodes.push_back(std::move(e));
    report_progress("evaluate", i + 1, scenarios.size(), r.solved, t0);
  }
  r.mean_reward = scenarios.empty() ? 0.0 : reward_sum / static_cast<double>(scenarios.size());
  const std::vector<double>& times = decider.decision_us();
  r.decision_us.assign(times.begin() + static_cast<std::ptrdiff_t>(decisions_before), times.end());

  if (search != nullptr) {
    r.solvable = r.solved;
    r.search_budget_hits = search->budget_hits() - hits_before;
  } else if (options.solvable) {
    SearchDecider searcher(decider.actions(), options.search_checks_per_s);
    const Clock::time_point since = Clock::now();
    std::size_t solvable = 0;
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      env.reset(scenarios[i]);
      run_episode(env, searcher);
      if (env.outcome() == PeriodOutcome::kSuccess) ++solvable;
      report_progress("solvable", i + 1, scenarios.size(), solvable, since);
    }
    r.solvable = solvable;
  }

  if (options.noise || options.perturb) {
    const Clock::time_point since = Clock::now();
    std::size_t reflown = 0, losses = 0, solved = 0, inherent = 0;
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      EvaluatedEpisode& e = r.episodes[i];
      if (!e.solved) continue;
      const simulator::Scenario& s = scenarios[i];
      const Uncertainty uncertainty{options.noise, options.perturb,
                                    simulator::derive_seed(options.uncertainty_seed, s.id.c_str())};
      // The same uncertain traffic without commands: the neighbour losses that happen anyway.
      env.reset(s, uncertainty);
      while (!env.done()) env.step(0);
      env.fly_to_window_end();
      const std::vector<std::pair<int, std::size_t>> anyway = neighbour_losses_flown(env);

      env.reset(s, uncertainty);
      run_episode(env, decider);
      if (env.outcome() == PeriodOutcome::kSuccess) ++solved;
      env.fly_to_window_end();
      e.reflown_commands = env.commands();
      bool neighbour_loss_anyway = false;
      for (const auto& loss : neighbour_losses_flown(env))
        if (std::find(anyway.begin(), anyway.end(), loss) != anyway.end())
          neighbour_loss_anyway = true;
      e.reflown_first_loss = first_loss(env, anyway);
      e.reflown_loss = e.reflown_first_loss.has_value();
      ++reflown;
      if (*e.reflown_loss) ++losses;
      if (neighbour_loss_anyway) ++inherent;
      report_progress("reflown", reflown, r.solved, solved, since);
    }
    r.reflown = reflown;
    r.reflown_losses = losses;
    r.reflown_solved = solved;
    r.reflown_losses_anyway = inherent;
  }
  r.wall_s = seconds_since(t0);
  return r;
}

nlohmann::json to_json(const EvaluationReport& r, bool with_episodes) {
  nlohmann::json j;
  j["policy"] = r.policy;
  j["model_id"] = or_null(r.model_id);
  j["encoder"] = or_null(r.encoder);
  j["scenarios"] = r.scenarios;
  j["solved"] = r.solved;
  j["success_rate"] =
      r.scenarios == 0 ? 0.0 : static_cast<double>(r.solved) / static_cast<double>(r.scenarios);
  const auto [lo, hi] = wilson_interval(r.solved, r.scenarios);
  j["success_ci95"] = {lo, hi};
  j["solvable"] = or_null(r.solvable);
  j["mean_reward"] = r.mean_reward;

  nlohmann::json categories = nlohmann::json::object();
  for (const simulator::Category c : {simulator::Category::kSame, simulator::Category::kReciprocal,
                                      simulator::Category::kCrossing}) {
    const CategoryFigures& f = r.by_category.at(static_cast<std::size_t>(c));
    categories[std::string(simulator::to_string(c))] = {
        {"count", f.scenarios},
        {"solved", f.solved},
        {"success_rate", f.scenarios == 0 ? nlohmann::json(nullptr)
                                          : nlohmann::json(static_cast<double>(f.solved) /
                                                           static_cast<double>(f.scenarios))}};
  }
  j["by_category"] = std::move(categories);

  const ActionFigures& a = r.actions;
  nlohmann::json altitude_m = nlohmann::json::object(), speed_kt = nlohmann::json::object();
  for (const auto& [value, count] : a.altitude_m) altitude_m[std::to_string(value)] = count;
  for (const auto& [value, count] : a.speed_kt) speed_kt[std::to_string(value)] = count;
  j["actions"] = {{"altitude", a.altitude},   {"speed", a.speed},    {"heading", a.heading},
                  {"none", a.none},           {"offset", a.offset},  {"direct", a.direct},
                  {"altitude_m", altitude_m}, {"speed_kt", speed_kt}};

  j["min_sep"] = {{"min_h_m", distribution(r.min_h_m)}, {"min_v_m", distribution(r.min_v_m)}};
  j["neighbour_losses"] = r.neighbour_losses;
  j["neighbour_loss_scenarios"] = r.neighbour_loss_scenarios;
  j["decisions"] = r.decision_us.size();
  j["decision_p50_us"] = or_null(common::nearest_rank(r.decision_us, 0.5));
  j["decision_p99_us"] = or_null(common::nearest_rank(r.decision_us, 0.99));
  nlohmann::json periods = nlohmann::json::object();
  for (const auto& [k, count] : r.periods_used) periods[std::to_string(k)] = count;
  j["periods_used"] = std::move(periods);
  j["search_budget_hits"] = or_null(r.search_budget_hits);
  j["noise"] = r.noise;
  j["perturb"] = r.perturb;
  j["verify_top"] = or_null(r.verify_top);
  j["verified_first_ranked"] = or_null(r.verified_first_ranked);
  j["verified_beyond_top"] = or_null(r.verified_beyond_top);
  j["verified_nominal_only"] = or_null(r.verified_nominal_only);
  j["verified_by_search"] = or_null(r.verified_by_search);
  j["none_verified"] = or_null(r.none_verified);
  j["verify_bounds"] = r.verify_bounds;
  j["verification_p50_us"] = or_null(common::nearest_rank(r.verification_us, 0.5));
  j["verification_p99_us"] = or_null(common::nearest_rank(r.verification_us, 0.99));
  j["reflown"] = or_null(r.reflown);
  j["reflown_losses"] = or_null(r.reflown_losses);
  j["reflown_solved"] = or_null(r.reflown_solved);
  j["reflown_losses_anyway"] = or_null(r.reflown_losses_anyway);
  j["wall_s"] = r.wall_s;

  if (with_episodes) {
    nlohmann::json episodes = nlohmann::json::array();
    for (const EvaluatedEpisode& e : r.episodes) {
      episodes.push_back({{"id", e.id},
                          {"category", std::string(simulator::to_string(e.category))},
                          {"solved", e.solved},
                          {"reward", e.reward},
                          {"periods", e.periods},
                          {"commands", commands_json(e.commands)},
                          {"neighbour_losses", e.neighbour_losses},
                          {"min_h_m", or_null(e.min_h_m)},
                          {"min_v_m", or_null(e.min_v_m)},
                          {"reflown_loss", or_null(e.reflown_loss)}});
      if (e.reflown_loss) episodes.back()["reflown_commands"] = commands_json(e.reflown_commands);
      if (e.reflown_first_loss) {
        const EvaluatedEpisode::ReflownLoss& l = *e.reflown_first_loss;
        episodes.back()["reflown_first_loss"] = {
            {"aircraft", l.member == policy::PairMember::kA ? "A" : "B"},
            {"other", l.other},
            {"t_s", l.loss.los_t_s},
            {"cpa_t_s", l.loss.cpa_t_s},
            {"cpa_h_m", l.loss.cpa_h_m},
            {"cpa_v_m", l.loss.cpa_v_m}};
      }
    }
    j["episodes"] = std::move(episodes);
  }
  return j;
}

}  // namespace atc::trainer
