// atc-latency's traffic: background lanes, planted pairs, one report per slot and period.
#include "load_traffic.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "atc/simulator/guidance.hpp"
#include "atc/simulator/icd_reports.hpp"

namespace atc::service::latency {

namespace {

constexpr double kMaxBoxM = 1'500'000.0;
constexpr double kMinBoxM = 300'000.0;
constexpr double kBoxAircraft = 5000.0;  ///< the box is kMaxBoxM wide at this many aircraft
constexpr std::size_t kMaxPlantedPairs = 30;
constexpr double kPlantedShare = 0.8;          ///< of the aircraft, at most
constexpr double kMinLaneSpacingM = 20'000.0;  ///< twice the 10 km minimum
constexpr double kRouteBeyondM = 1'000'000.0;  ///< routes reach this far past the box
constexpr double kLevelMarginM = 600.0;        ///< below a type's ceiling
constexpr double kMinCrossingDeg = 40.0;
/// Each planted pair crosses in its own cell of this size. Its aircraft stay within about 75 km
/// of the crossing over the 600 s the service predicts, and pairs on one level are two cells or
/// more apart (kPairJitter included), so planted pairs do not meet each other.
constexpr double kPairCellM = 160'000.0;
constexpr double kPairJitter = 0.2;  ///< of a cell, each way

std::size_t cells_per_side(std::size_t pairs) {
  return static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(pairs))));
}

std::int64_t time_ns_of(std::int64_t epoch_ns, double t_s) {
  return epoch_ns + static_cast<std::int64_t>(std::llround(t_s * 1e9));
}

simulator::LatLon offset(simulator::LatLon centre, double east_m, double north_m) {
  return simulator::destination(simulator::destination(centre, 90.0, east_m), 0.0, north_m);
}

}  // namespace

LoadLayout layout_of(const LoadSettings& settings) {
  if (settings.aircraft < 2) throw std::invalid_argument("at least 2 aircraft are needed");
  if (!(settings.update_hz > 0.0)) throw std::invalid_argument("the update rate must be > 0");
  if (!(settings.planted_per_s > 0.0)) throw std::invalid_argument("planted_per_s must be > 0");
  const auto n = static_cast<double>(settings.aircraft);
  LoadLayout l;
  l.planted_pairs = std::clamp<std::size_t>(static_cast<std::size_t>(kPlantedShare * n / 2.0), 1,
                                            kMaxPlantedPairs);
  l.box_m = std::clamp(std::max(kMaxBoxM * std::sqrt(n / kBoxAircraft),
                                kPairCellM * static_cast<double>(cells_per_side(l.planted_pairs))),
                       kMinBoxM, kMaxBoxM);
  l.clusters = settings.cluster_every == 0 ? 0 : l.planted_pairs / settings.cluster_every;
  l.planted_aircraft = 2 * l.planted_pairs + l.clusters;
  if (l.planted_aircraft > settings.aircraft) {  // too few aircraft for the clusters: pairs
    l.clusters = 0;
    l.planted_aircraft = 2 * l.planted_pairs;
  }
  l.background = settings.aircraft - l.planted_aircraft;
  l.pair_life_s = std::max(settings.min_life_periods / settings.update_hz,
                           static_cast<double>(l.planted_pairs) / settings.planted_per_s);
  return l;
}

LoadTraffic::LoadTraffic(const LoadSettings& settings, const simulator::PerformanceTable& table)
    : settings_(settings),
      layout_(layout_of(settings)),
      table_(table),
      rng_(simulator::derive_seed(settings.seed, "latency-traffic")) {
  const std::size_t n = settings_.aircraft;
  const std::size_t pairs = layout_.planted_pairs;
  // Planted aircraft spread over the period; the background takes the other slots. Group k is a
  // cluster when k + 1 is a multiple of cluster_every, as many as the layout has.
  std::vector<std::optional<std::size_t>> planted_slot(n);  // slot -> pair
  pairs_.resize(pairs);
  const std::size_t planted = layout_.planted_aircraft;
  std::size_t j = 0, clusters = 0;
  for (std::size_t k = 0; k < pairs; ++k) {
    const bool cluster = layout_.clusters > clusters && settings_.cluster_every > 0 &&
                         (k + 1) % settings_.cluster_every == 0;
    clusters += cluster ? 1 : 0;
    for (std::size_t m = 0; m < (cluster ? 3U : 2U); ++m, ++j) {
      pairs_[k].slots.push_back(j * n / planted);
      planted_slot[pairs_[k].slots.back()] = k;
    }
  }
  aircraft_.reserve(n);
  std::size_t background = 0;
  for (std::size_t slot = 0; slot < n; ++slot) {
    if (planted_slot[slot]) {
      const simulator::AircraftPerformance& perf = table_.fallback();
      aircraft_.push_back(Aircraft{"", "", simulator::FlightIntegrator(perf), 0.0,
                                   planted_slot[slot], std::nullopt, false});
    } else {
      aircraft_.push_back(background_aircraft(background++, layout_.background));
    }
  }
  for (std::size_t k = 0; k < pairs; ++k) {
    plant(k, 0.0, 0.0);
    pairs_[k].replace_at_s = settings_.first_replacement_s + static_cast<double>(k) *
                                                                 layout_.pair_life_s /
                                                                 static_cast<double>(pairs);
  }
}

const simulator::AircraftPerformance& LoadTraffic::type_for(double level_m,
                                                            std::size_t index) const {
  const std::vector<simulator::AircraftPerformance>& types = table_.types();
  for (std::size_t i = 0; i < types.size(); ++i) {
    const simulator::AircraftPerformance& t = types[(index + i) % types.size()];
    if (t.ceiling_m >= level_m + kLevelMarginM) return t;
  }
  return table_.fallback();
}

LoadTraffic::Aircraft LoadTraffic::background_aircraft(std::size_t index, std::size_t count) {
  constexpr std::size_t kLevels = std::size(kBackgroundLevelsM);
  const std::size_t level = index % kLevels;
  const std::size_t per_level = (count + kLevels - 1) / kLevels;
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(per_level))));
  const double spacing_m = layout_.box_m / static_cast<double>(side);
  if (spacing_m < kMinLaneSpacingM)
    throw std::invalid_argument("too many aircraft for the box: lanes closer than 20 km");
  const std::size_t q = index / kLevels;
  const std::size_t lane_index = q % side, row = q / side;
  const double half = (static_cast<double>(side) - 1.0) / 2.0;
  const double east_m = (static_cast<double>(lane_index) - half) * spacing_m;
  const double north_m = (static_cast<double>(row) - half) * spacing_m;
  // Along a meridian (a great circle), northbound on even levels, southbound on odd ones.
  const simulator::LatLon lane = offset(settings_.centre, east_m, 0.0);
  const double reach_m = layout_.box_m / 2.0 + kRouteBeyondM;
  const bool north = level % 2 == 0;
  char name[32];
  std::snprintf(name, sizeof name, "L%03zu%c", lane_index % 1000, north ? 'S' : 'N');
  simulator::Waypoint from{name, simulator::destination(lane, north ? 180.0 : 0.0, reach_m)};
  std::snprintf(name, sizeof name, "L%03zu%c", lane_index % 1000, north ? 'N' : 'S');
  simulator::Waypoint to{name, simulator::destination(lane, north ? 0.0 : 180.0, reach_m)};

  const double alt_m = kBackgroundLevelsM[level];
  const simulator::AircraftPerformance& perf = type_for(alt_m, level);
  simulator::FlightIntent intent;
  intent.route = {from, to};
  intent.active_waypoint = 1;
  intent.filed_alt_m = intent.cleared_alt_m = alt_m;
  const simulator::AircraftState state{simulator::destination(lane, 0.0, north_m), alt_m,
                                       simulator::target_tas_mps(intent, perf, alt_m),
                                       north ? 0.0 : 180.0, perf.typical_mass_kg};
  char callsign[16];
  std::snprintf(callsign, sizeof callsign, "BKG%05zu", index % 100000);
  Aircraft a{callsign, perf.icao_type, simulator::FlightIntegrator(perf),
             0.0,      std::nullopt,   std::nullopt};
  a.integrator.reset(0.0, state, intent);
  return a;
}

void LoadTraffic::plant(std::size_t pair, double t_s, double first_report_s) {
  Pair& p = pairs_[pair];
  // Pair k crosses in cell k of a grid at the centre of the box, on level (column + 3 row) mod 6:
  // neighbouring cells, diagonals included, are on other levels.
  const std::size_t side = cells_per_side(layout_.planted_pairs);
  const std::size_t column = pair % side, row = pair / side;
  const double origin_m = -kPairCellM * static_cast<double>(side) / 2.0;
  const double jitter_m = kPairJitter * kPairCellM;
  const simulator::LatLon crossing =
      offset(settings_.centre,
             origin_m + (static_cast<double>(column) + 0.5) * kPairCellM +
                 simulator::uniform(rng_, -jitter_m, jitter_m),
             origin_m + (static_cast<double>(row) + 0.5) * kPairCellM +
                 simulator::uniform(rng_, -jitter_m, jitter_m));
  const double level_m = kPlantedLevelsM[(column + 3 * row) % std::size(kPlantedLevelsM)];
  const double cpa_s =
      first_report_s - t_s + simulator::uniform(rng_, kPlantedCpaMinS, kPlantedCpaMaxS);
  const double heading_a = simulator::uniform(rng_, 0.0, 360.0);
  const double turn = simulator::uniform(rng_, kMinCrossingDeg, 180.0) *
                      (simulator::uniform(rng_, 0.0, 1.0) < 0.5 ? -1.0 : 1.0);
  // A pair crosses at `turn`; a cluster's three converge 120 degrees apart.
  const std::size_t members = p.slots.size();
  std::vector<double> headings{heading_a};
  for (std::size_t m = 1; m < members; ++m)
    headings.push_back(std::fmod(
        heading_a + (members == 2 ? turn : 120.0 * static_cast<double>(m)) + 360.0, 360.0));
  const std::vector<std::size_t>& slots = p.slots;
  for (std::size_t m = 0; m < members; ++m) {
    const std::size_t serial = (3 * pairs_planted_ + m) % 100000;
    const auto type_index = static_cast<std::size_t>(
        simulator::uniform_int(rng_, 0, static_cast<std::int64_t>(table_.types().size()) - 1));
    const simulator::AircraftPerformance& perf = type_for(level_m, type_index);
    simulator::FlightIntent intent;
    intent.filed_alt_m = intent.cleared_alt_m = level_m;
    const double tas = simulator::target_tas_mps(intent, perf, level_m);
    const double run_m = tas * cpa_s;
    char name[32];
    std::snprintf(name, sizeof name, "P%05zuA", serial);
    simulator::Waypoint from{
        name, simulator::destination(crossing, headings[m] + 180.0, run_m + 100'000.0)};
    std::snprintf(name, sizeof name, "P%05zuB", serial);
    simulator::Waypoint to{name, simulator::destination(crossing, headings[m], kRouteBeyondM)};
    intent.route = {from, to};
    intent.active_waypoint = 1;
    const simulator::LatLon start = simulator::destination(crossing, headings[m] + 180.0, run_m);
    const simulator::AircraftState state{
        start, level_m, tas, simulator::bearing_deg(start, to.position), perf.typical_mass_kg};
    Aircraft& a = aircraft_[slots[m]];
    char callsign[16];
    std::snprintf(callsign, sizeof callsign, "PLT%05zu", serial);
    a.callsign = callsign;
    a.type = perf.icao_type;
    a.integrator.set_performance(perf);
    a.integrator.reset(t_s, state, intent);
    a.first_report_s = first_report_s;
    a.last_report.reset();
    a.ended = false;
  }
  ++pairs_planted_;
}

double LoadTraffic::slot_time_s(std::uint64_t cycle, std::size_t slot) const {
  return (static_cast<double>(cycle) +
          static_cast<double>(slot) / static_cast<double>(aircraft_.size())) /
         settings_.update_hz;
}

icd::FlightPlan LoadTraffic::plan_of(const Aircraft& a, std::int64_t time_ns) const {
  return simulator::flight_plan_report(a.callsign, a.type, a.integrator.intent(), time_ns);
}

std::vector<icd::FlightPlan> LoadTraffic::initial_plans(std::int64_t epoch_ns) const {
  std::vector<icd::FlightPlan> out;
  out.reserve(aircraft_.size());
  for (const Aircraft& a : aircraft_) out.push_back(plan_of(a, epoch_ns));
  return out;
}

std::vector<std::size_t> LoadTraffic::group(std::size_t slot) const {
  const Aircraft& a = aircraft_.at(slot);
  std::vector<std::size_t> out;
  if (!a.pair) return out;
  for (const std::size_t s : pairs_[*a.pair].slots)
    if (s != slot) out.push_back(s);
  return out;
}

SlotOutput LoadTraffic::step(std::size_t slot, double t_s, std::int64_t epoch_ns) {
  SlotOutput out;
  Aircraft& a = aircraft_.at(slot);
  const std::int64_t time_ns = time_ns_of(epoch_ns, t_s);
  if (a.pair && t_s >= pairs_[*a.pair].replace_at_s) {
    // The pair has stopped reporting. Each member's track ends in its own slot, a period after
    // its last report (ended at once, a report not yet taken would be lost to the dispose in
    // the reader's keep-last-1 history); once both have ended, the next pair is planted.
    Pair& p = pairs_[*a.pair];
    if (!a.ended) {
      if (a.last_report) out.ended_tracks.push_back(*a.last_report);
      out.ended_plans.push_back(plan_of(a, time_ns));
      a.ended = true;
    }
    if (std::any_of(p.slots.begin(), p.slots.end(),
                    [this](std::size_t s) { return !aircraft_[s].ended; }))
      return out;
    plant(*a.pair, t_s, t_s + 0.5 / settings_.update_hz);
    p.replace_at_s = t_s + layout_.pair_life_s;
    for (const std::size_t s : p.slots) out.new_plans.push_back(plan_of(aircraft_[s], time_ns));
    return out;
  }
  if (t_s < a.first_report_s) return out;
  if (a.integrator.advance_to(t_s) != simulator::IntegrationStatus::kOk)
    throw std::runtime_error("integration failed for " + a.callsign);
  const simulator::AircraftState s = a.integrator.state();
  const double vs = a.integrator.controls().vs_mps;
  a.last_report = simulator::track_report(a.callsign, a.type, time_ns, s, vs, 0.0);
  out.track = a.last_report;
  return out;
}

}  // namespace atc::service::latency
