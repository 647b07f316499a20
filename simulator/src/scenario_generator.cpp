// Conflict scenarios on an airway network: a designated pair losing separation 300 +- 30 s ahead,
// neighbours on the airways around it, some of them blocking the smallest level change.
#include "atc/simulator/scenario_generator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>

#include "atc/simulator/conflict_detection.hpp"
#include "atc/simulator/guidance.hpp"
#include "atc/simulator/scenario_traffic.hpp"
#include "atc/simulator/trajectory_predictor.hpp"
#include "atc/simulator/units.hpp"

namespace atc::simulator {
namespace {

constexpr int kAttempts = 400;
constexpr std::array<const char*, 10> kAirlines{"CCA", "CES", "CSN", "CHH", "CXA",
                                                "CSC", "CDG", "CQH", "CSZ", "CHB"};

struct Placement {
  AirwayPoint point;  ///< where the aircraft is at t_s
  Direction dir;
  double t_s;  ///< seconds after the start at which it passes `point`
};

class Builder {
 public:
  Builder(const RouteNetwork& network, const std::vector<std::size_t>& crossings,
          const ScenarioGeneratorConfig& config, Rng& rng)
      : network_(network),
        crossings_(crossings),
        config_(config),
        rng_(rng),
        table_(PerformanceTable::builtin()),
        levels_(metric_flight_levels(config.level_min_m, config.level_max_m)) {}

  std::optional<Scenario> build(std::size_t index, std::uint64_t seed, Category category,
                                bool level_change, ScenarioFacts* facts);

 private:
  /// The designated pair, placed and predicted, with its first loss on target.
  struct Pair {
    const AircraftPerformance* type_a = nullptr;
    const AircraftPerformance* type_b = nullptr;
    double level = 0.0;   ///< the conflict level (a's, and b's cleared level)
    double alt_b0 = 0.0;  ///< b's starting altitude (another level if it is changing level)
    Placement pa{}, pb{};
    AircraftInit a, b;
    Trajectory ta, tb;
    LossOfSeparation loss;
  };
  /// The scenario's aircraft so far (the pair first) and their predictions.
  struct Traffic {
    std::vector<AircraftInit> aircraft;
    std::vector<Trajectory> trajectories;
  };

  std::optional<Pair> place_pair(Category category, bool level_change);
  /// Separation window of the scenario: to 5 min after the pair's first loss.
  static double window_end(const Pair& pair) {
    return std::min(kPredictionHorizonS, pair.loss.los_t_s + 300.0);
  }
  /// In the box at the conflict time, never in loss with the pair in the window and, in a
  /// plausible set, with no other neighbour within plausible_within_s.
  bool neighbour_fits(const Trajectory& t, const Pair& pair, const Traffic& traffic) const;
  void add_if_fits(std::optional<AircraftInit> n, const Pair& pair, Traffic& traffic);
  void add_blocker(const Pair& pair, bool level_change, Traffic& traffic);
  void add_neighbours(const Pair& pair, std::size_t total, Traffic& traffic);
  /// Which +-300 m level changes of the pair aircraft would lose separation with a neighbour:
  /// [aircraft a, b][climb, descent].
  using BlockedChanges = std::array<std::array<bool, 2>, 2>;
  BlockedChanges blocked_level_changes(const Pair& pair, const Traffic& traffic);

  const AircraftPerformance& random_type() {
    const auto& types = table_.types();
    return types[static_cast<std::size_t>(
        uniform_int(rng_, 0, static_cast<std::int64_t>(types.size()) - 1))];
  }
  double random_level() {
    return levels_[static_cast<std::size_t>(
        uniform_int(rng_, 0, static_cast<std::int64_t>(levels_.size()) - 1))];
  }
  std::string callsign() {
    for (;;) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "%s%04d",
                    kAirlines[static_cast<std::size_t>(uniform_int(rng_, 0, 9))],
                    static_cast<int>(uniform_int(rng_, 100, 9999)));
      if (used_.insert(buf).second) return buf;
    }
  }
  double schedule_tas(const AircraftPerformance& perf, double alt_m) const {
    FlightIntent intent;
    return target_tas_mps(intent, perf, alt_m);
  }

  // The aircraft placed so that it passes `p.point` at p.t_s (flying at its level's TAS), on a
  // route reaching at least `beyond_m` past the point (past its last fix it holds the last course).
  std::optional<AircraftInit> place(const Placement& p, const AircraftPerformance& perf,
                                    double alt_m, double cleared_alt_m, double beyond_m = 50000.0) {
    const double v = schedule_tas(perf, alt_m);
    const auto route = network_.route_along(p.point, p.dir, -v * p.t_s, v * p.t_s + beyond_m);
    if (!route || route->waypoints.size() > 128) return std::nullopt;
    AircraftInit a;
    a.callsign = callsign();
    a.type = perf.icao_type;
    a.position = route->start;
    a.alt_m = alt_m;
    a.tas_mps = v;
    a.heading_deg = route->start_track_deg;
    a.cleared_alt_m = cleared_alt_m;
    a.mass_kg = perf.typical_mass_kg;
    a.alt_quantum_m = config_.alt_quantum_m;
    a.route = route->waypoints;
    a.active_waypoint = 1;
    return a;
  }

  std::optional<Trajectory> predict(const AircraftInit& a) {
    return predictor_.predict(traffic_of(a, table_), 0.0, {kPredictionHorizonS, 5.0});
  }

  bool in_box(const Trajectory& t, double t_s, LatLon centre) const {
    const auto k = static_cast<std::size_t>(std::lround(t_s / t.dt_s));
    if (k >= t.samples.size()) return false;
    const TrajectorySample& s = t.samples[k];
    const LocalFrame frame(centre);
    const Enu e = frame.to_enu(s.position, 0.0);
    return std::abs(e[0]) < config_.box_half_width_m && std::abs(e[1]) < config_.box_half_width_m &&
           s.alt_m >= config_.level_min_m && s.alt_m <= config_.level_max_m;
  }

  const RouteNetwork& network_;
  const std::vector<std::size_t>& crossings_;  ///< crossings steep enough for a crossing pair
  const ScenarioGeneratorConfig& config_;
  Rng& rng_;
  const PerformanceTable& table_;
  std::vector<double> levels_;
  std::set<std::string> used_;
  TrajectoryPredictor predictor_;
};

std::optional<Builder::Pair> Builder::place_pair(Category category, bool level_change) {
  const double t_target =
      config_.t_los_target_s + uniform(rng_, -0.6, 0.6) * config_.t_los_tolerance_s;
  Pair pair;
  pair.type_a = &random_type();
  pair.type_b = &random_type();
  pair.level = random_level();
  pair.alt_b0 = pair.level;
  if (level_change) {
    const double change = 300.0 * static_cast<double>(uniform_int(rng_, 2, 4));
    pair.alt_b0 = pair.level + (uniform(rng_, 0.0, 1.0) < 0.5 ? change : -change);
    if (pair.alt_b0 < config_.level_min_m || pair.alt_b0 > config_.level_max_m)
      pair.alt_b0 = 2.0 * pair.level - pair.alt_b0;
    if (pair.alt_b0 < config_.level_min_m || pair.alt_b0 > config_.level_max_m) return std::nullopt;
  }
  const double va = schedule_tas(*pair.type_a, pair.level);
  double vb = schedule_tas(*pair.type_b, pair.alt_b0);

  // Where and when each passes its point on the airways, from a first guess of the time
  // between the first loss and the closest approach (refined below).
  if (category == Category::kCrossing) {
    if (crossings_.empty()) return std::nullopt;
    const Crossing& c = network_.crossings()[crossings_[static_cast<std::size_t>(
        uniform_int(rng_, 0, static_cast<std::int64_t>(crossings_.size()) - 1))]];
    const Direction da = uniform(rng_, 0.0, 1.0) < 0.5 ? Direction::kForward : Direction::kBackward;
    const Direction db = uniform(rng_, 0.0, 1.0) < 0.5 ? Direction::kForward : Direction::kBackward;
    const double angle = deg_to_rad(encounter_angle_deg(c, da, db));
    const double closure = std::sqrt(va * va + vb * vb - 2.0 * va * vb * std::cos(angle));
    const double lead_s = 10000.0 / closure;
    const double miss_s = uniform(rng_, -15.0, 15.0);
    pair.pa = {c.a, da, t_target + lead_s};
    pair.pb = {c.b, db, t_target + lead_s + miss_s};
  } else {
    const std::optional<AirwayPoint> at = network_.random_point(rng_, 250000.0);
    if (!at) return std::nullopt;
    if (category == Category::kReciprocal) {
      const double lead_s = 10000.0 / (va + vb);
      pair.pa = {*at, Direction::kForward, t_target + lead_s};
      pair.pb = {*at, Direction::kBackward, t_target + lead_s + uniform(rng_, -5.0, 5.0)};
    } else {
      // Same track: the faster one overtakes; find types whose speeds differ enough.
      for (int i = 0; i < 20 && std::abs(va - vb) < 10.0; ++i) {
        pair.type_b = &random_type();
        vb = schedule_tas(*pair.type_b, pair.alt_b0);
      }
      if (std::abs(va - vb) < 10.0) return std::nullopt;
      // Both pass `at` together (the catch-up point), so the gap closes to 10 km at t_target.
      const double t_catch = t_target + 10000.0 / std::abs(va - vb);
      pair.pa = {*at, Direction::kForward, t_catch};
      pair.pb = {*at, Direction::kForward, t_catch};
    }
  }

  // Place, predict, and shift the passages until the first loss is on target.
  std::optional<LossOfSeparation> loss;
  for (int iteration = 0; iteration < 4; ++iteration) {
    used_.clear();
    std::optional<AircraftInit> a = place(pair.pa, *pair.type_a, pair.level, pair.level);
    std::optional<AircraftInit> b = place(pair.pb, *pair.type_b, pair.alt_b0, pair.level);
    if (!a || !b) return std::nullopt;
    std::optional<Trajectory> ta = predict(*a), tb = predict(*b);
    if (!ta || !tb) return std::nullopt;
    const PairSeparation sep = analyze_pair(*ta, *tb, 0.0, kPredictionHorizonS);
    if (!sep.loss) return std::nullopt;
    loss = sep.loss;
    pair.a = std::move(*a);
    pair.b = std::move(*b);
    pair.ta = std::move(*ta);
    pair.tb = std::move(*tb);
    const double error = loss->los_t_s - t_target;
    if (std::abs(error) < 3.0) break;
    if (category == Category::kSame) {
      // Overtaking: the initial gap sets the loss time (gap - 10 km = dv t_los). Moving the
      // faster aircraft's passage by -error dv / v_fast shortens its gap by error dv.
      Placement& faster = va > vb ? pair.pa : pair.pb;
      faster.t_s -= error * std::abs(va - vb) / std::max(va, vb);
    } else {
      pair.pa.t_s -= error;
      pair.pb.t_s -= error;
    }
  }
  if (!loss || std::abs(loss->los_t_s - config_.t_los_target_s) > config_.t_los_tolerance_s)
    return std::nullopt;
  if (loss->category != category) return std::nullopt;
  pair.loss = *loss;
  return pair;
}

bool Builder::neighbour_fits(const Trajectory& t, const Pair& pair, const Traffic& traffic) const {
  if (!in_box(t, pair.loss.los_t_s, pair.loss.los_position)) return false;
  // The neighbour is the one subject, so the pair is not tested against itself.
  const std::array<const Trajectory*, 1> subject{&t};
  const std::array<const Trajectory*, 2> both{&pair.ta, &pair.tb};
  if (any_loss(subject, both, 0.0, window_end(pair))) return false;
  if (config_.plausible_within_s <= 0.0) return true;
  std::vector<const Trajectory*> neighbours;
  for (std::size_t i = 2; i < traffic.trajectories.size(); ++i)
    neighbours.push_back(&traffic.trajectories[i]);
  return !any_loss(subject, neighbours, 0.0, config_.plausible_within_s);
}

void Builder::add_if_fits(std::optional<AircraftInit> n, const Pair& pair, Traffic& traffic) {
  if (!n) return;
  if (std::optional<Trajectory> t = predict(*n); t && neighbour_fits(*t, pair, traffic)) {
    traffic.aircraft.push_back(std::move(*n));
    traffic.trajectories.push_back(std::move(*t));
  }
}

void Builder::add_blocker(const Pair& pair, bool level_change, Traffic& traffic) {
  // Flies with a level pair aircraft, 300 m above or below it (or one on each), close alongside.
  const bool use_a = !level_change || uniform(rng_, 0.0, 1.0) < 0.5;
  const AircraftInit& x = use_a ? pair.a : pair.b;
  const double up = uniform(rng_, 0.0, 1.0) < 0.5 ? 300.0 : -300.0;
  const auto in_band = [this](double alt) {
    return alt <= config_.level_max_m && alt >= config_.level_min_m;
  };
  std::vector<double> levels{x.cleared_alt_m + up};
  if (config_.block_both_levels)
    levels.push_back(x.cleared_alt_m - up);
  else if (!in_band(levels[0]))
    levels[0] = x.cleared_alt_m - up;
  for (const double alt : levels) {
    if (!in_band(alt) || traffic.aircraft.size() >= static_cast<std::size_t>(config_.aircraft_max))
      continue;
    Placement q = use_a ? pair.pa : pair.pb;
    q.t_s += uniform(rng_, -20.0, 20.0);
    add_if_fits(place(q, table_.find_or_fallback(x.type), alt, alt), pair, traffic);
  }
}

void Builder::add_neighbours(const Pair& pair, std::size_t total, Traffic& traffic) {
  // Anywhere on the airways within 1.5 box half-widths, several per airway at other levels as
  // on a busy trunk route, passing their point at a random time before the conflict.
  const std::vector<std::size_t> legs =
      network_.legs_near(pair.loss.los_position, 1.5 * config_.box_half_width_m);
  for (int tries = 0; traffic.aircraft.size() < total && tries < 300 && !legs.empty(); ++tries) {
    const Leg& leg = network_.all_legs()[legs[static_cast<std::size_t>(
        uniform_int(rng_, 0, static_cast<std::int64_t>(legs.size()) - 1))]];
    const AirwayPoint point{leg.airway, leg.start_along_m + uniform(rng_, 0.0, leg.length_m)};
    const Direction dir =
        uniform(rng_, 0.0, 1.0) < 0.5 ? Direction::kForward : Direction::kBackward;
    const AircraftPerformance& perf = random_type();
    const double alt = random_level();
    std::optional<AircraftInit> n =
        place({point, dir, uniform(rng_, 0.0, pair.loss.los_t_s)}, perf, alt, alt, 1000.0);
    if (!n) n = place({point, dir, 0.0}, perf, alt, alt, 1000.0);  // near the airway's start
    add_if_fits(std::move(n), pair, traffic);
  }
}

Builder::BlockedChanges Builder::blocked_level_changes(const Pair& pair, const Traffic& traffic) {
  std::vector<const Trajectory*> neighbours;
  for (std::size_t i = 2; i < traffic.trajectories.size(); ++i)
    neighbours.push_back(&traffic.trajectories[i]);
  BlockedChanges blocked{};
  for (std::size_t x = 0; x < 2; ++x) {
    for (std::size_t d = 0; d < 2; ++d) {
      const double change = d == 0 ? 300.0 : -300.0;
      const std::optional<Trajectory> what_if =
          predictor_.what_if(traffic_of(traffic.aircraft[x], table_),
                             {d == 0 ? CommandKind::kClimb : CommandKind::kDescend, change}, 0.0,
                             {kPredictionHorizonS, 5.0});
      if (!what_if) continue;
      const std::array<const Trajectory*, 1> subject{&*what_if};
      blocked[x][d] = any_loss(subject, neighbours, 0.0, window_end(pair));
    }
  }
  return blocked;
}

std::optional<Scenario> Builder::build(std::size_t index, std::uint64_t seed, Category category,
                                       bool level_change, ScenarioFacts* facts) {
  used_.clear();
  std::optional<Pair> pair = place_pair(category, level_change);
  if (!pair) return std::nullopt;

  Traffic traffic{{pair->a, pair->b}, {pair->ta, pair->tb}};
  const auto total =
      static_cast<std::size_t>(uniform_int(rng_, config_.aircraft_min, config_.aircraft_max));
  // Drawn first, so that the stream does not depend on the room left (none only when max is 2).
  const bool blocker = uniform(rng_, 0.0, 1.0) < config_.blocked_share &&
                       traffic.aircraft.size() < static_cast<std::size_t>(config_.aircraft_max);
  if (blocker) add_blocker(*pair, level_change, traffic);
  add_neighbours(*pair, total, traffic);
  if (traffic.aircraft.size() < static_cast<std::size_t>(config_.aircraft_min)) return std::nullopt;

  // The check draws nothing from rng_, so asking for it leaves the scenario as it is.
  const bool must_block = blocker && config_.blocker_must_block;
  const BlockedChanges changes =
      facts != nullptr || must_block ? blocked_level_changes(*pair, traffic) : BlockedChanges{};
  const bool blocked = changes[0][0] || changes[0][1] || changes[1][0] || changes[1][1];
  const bool both_levels = (changes[0][0] && changes[0][1]) || (changes[1][0] && changes[1][1]);
  if (must_block && !(config_.block_both_levels ? both_levels : blocked)) return std::nullopt;
  if (facts != nullptr) {
    facts->level_change = level_change;
    facts->blocked = blocked;
    facts->both_levels_blocked = both_levels;
  }
  Scenario scenario;
  char id[48];
  std::snprintf(id, sizeof id, "g%llu_%06zu", static_cast<unsigned long long>(seed), index);
  scenario.id = id;
  scenario.start_time_ns = config_.start_time_ns;
  scenario.conflict =
      ScenarioConflict{pair->a.callsign, pair->b.callsign, pair->loss.los_t_s, category};
  scenario.aircraft = std::move(traffic.aircraft);
  return scenario;
}

RouteNetwork default_network(std::uint64_t seed) {
  Rng rng(derive_seed(seed, "airways"));
  return generate_airways(AirwayGeneratorConfig{}, rng);
}

}  // namespace

ScenarioGeneratorConfig plausible(ScenarioGeneratorConfig config) {
  config.plausible_within_s = kPlausibleWithin_s;
  config.blocker_must_block = true;
  return config;
}

std::vector<double> metric_flight_levels(double min_m, double max_m) {
  std::vector<double> levels;
  for (double l = 600.0; l <= 8400.0; l += 300.0) levels.push_back(l);
  for (double l = 8900.0; l <= 12500.0; l += 300.0) levels.push_back(l);
  std::erase_if(levels, [&](double l) { return l < min_m || l > max_m; });
  return levels;
}

ScenarioGenerator::ScenarioGenerator(std::uint64_t seed, ScenarioGeneratorConfig config)
    : ScenarioGenerator(seed, default_network(seed), config) {}

ScenarioGenerator::ScenarioGenerator(std::uint64_t seed, RouteNetwork network,
                                     ScenarioGeneratorConfig config)
    : seed_(seed), config_(config), network_(std::move(network)) {
  // Airways meeting at 55 degrees or more (line angle, 0..90): flown either way they give a
  // crossing encounter (45..135 degrees between the tracks) with a margin.
  for (std::size_t i = 0; i < network_.crossings().size(); ++i) {
    if (network_.crossings()[i].angle_deg >= 55.0) crossings_.push_back(i);
  }
}

Scenario ScenarioGenerator::generate(std::size_t index, ScenarioFacts* facts) {
  return generate(index, std::optional<Category>{}, facts);
}

Scenario ScenarioGenerator::generate(std::size_t index, Category category, ScenarioFacts* facts) {
  return generate(index, std::optional<Category>{category}, facts);
}

Scenario ScenarioGenerator::generate(std::size_t index, std::optional<Category> given,
                                     ScenarioFacts* facts) {
  Rng rng(derive_seed(derive_seed(seed_, "scenario") + index, "index"));
  // Category and level change are drawn once, so that retries keep the configured shares. The
  // category is drawn even when it is given, so that the rest of the stream stays the same.
  const double total = config_.share_same + config_.share_reciprocal + config_.share_crossing;
  const double draw = uniform(rng, 0.0, total);
  const Category category = given                       ? *given
                            : draw < config_.share_same ? Category::kSame
                            : draw < config_.share_same + config_.share_reciprocal
                                ? Category::kReciprocal
                                : Category::kCrossing;
  const bool level_change = uniform(rng, 0.0, 1.0) < config_.level_change_share;
  Builder builder(network_, crossings_, config_, rng);
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    if (std::optional<Scenario> s = builder.build(index, seed_, category, level_change, facts))
      return *s;
  }
  throw std::runtime_error("scenario generator: no scenario met the constraints after " +
                           std::to_string(kAttempts) + " attempts (index " + std::to_string(index) +
                           ")");
}

std::vector<Category> interleaved_categories(std::size_t same, std::size_t reciprocal,
                                             std::size_t crossing) {
  constexpr std::array<Category, 3> kOrder{Category::kSame, Category::kReciprocal,
                                           Category::kCrossing};
  const std::array<std::int64_t, 3> count{static_cast<std::int64_t>(same),
                                          static_cast<std::int64_t>(reciprocal),
                                          static_cast<std::int64_t>(crossing)};
  const std::int64_t n = count[0] + count[1] + count[2];
  std::array<std::int64_t, 3> placed{0, 0, 0};
  std::vector<Category> out;
  out.reserve(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) {
    // Deficit of category k over the first i + 1 positions, times n: (i + 1) count_k - n placed_k.
    std::size_t best = kOrder.size();
    std::int64_t best_deficit = 0;
    for (std::size_t k = 0; k < kOrder.size(); ++k) {
      if (placed[k] == count[k]) continue;
      const std::int64_t deficit = (i + 1) * count[k] - n * placed[k];
      if (best == kOrder.size() || deficit > best_deficit) {
        best = k;
        best_deficit = deficit;
      }
    }
    ++placed[best];
    out.push_back(kOrder[best]);
  }
  return out;
}

}  // namespace atc::simulator
