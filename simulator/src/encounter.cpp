// Designed two-aircraft encounters, with their conflict found by the predictor.
#include "atc/simulator/encounter.hpp"

#include <stdexcept>

#include "atc/simulator/atc_command.hpp"
#include "atc/simulator/category.hpp"
#include "atc/simulator/conflict_detection.hpp"
#include "atc/simulator/isa.hpp"
#include "atc/simulator/scenario_traffic.hpp"
#include "atc/simulator/trajectory_predictor.hpp"
#include "atc/simulator/units.hpp"

namespace atc::simulator {

namespace {

AircraftInit aircraft_on(const std::string& callsign, const std::string& type, LatLon centre,
                         double track_deg, double alt_m, double cleared_m, double t_centre_s,
                         double extra_m) {
  const PerformanceTable& table = PerformanceTable::builtin();
  if (!table.contains(type)) throw std::invalid_argument("unknown aircraft type " + type);
  const AircraftPerformance& perf = table.find_or_fallback(type);
  AircraftInit a;
  a.callsign = callsign;
  a.type = type;
  a.alt_m = alt_m;
  a.cleared_alt_m = cleared_m;
  a.heading_deg = wrap_360(track_deg);
  a.tas_mps = cas_to_tas(current_cas_target_mps(FlightIntent{}, perf, alt_m), alt_m);
  const double to_centre_m = a.tas_mps * t_centre_s + extra_m;
  a.position = destination(centre, wrap_360(track_deg + 180.0), to_centre_m);
  a.route = {
      {callsign + "-IN", destination(centre, wrap_360(track_deg + 180.0), to_centre_m + 60e3)},
      {callsign + "-X", centre},
      {callsign + "-OUT", destination(centre, wrap_360(track_deg), 250e3)}};
  a.active_waypoint = 1;
  return a;
}

Category category_at(const Trajectory& a, const Trajectory& b, double t_s) {
  const auto k = static_cast<std::size_t>(t_s / a.dt_s);
  return categorize(a.samples.at(k).track_deg, b.samples.at(k).track_deg);
}

}  // namespace

Scenario make_encounter(const EncounterSpec& spec) {
  Scenario s;
  s.id = spec.id;
  s.aircraft.push_back(aircraft_on(spec.id + "A", spec.type_a, spec.centre, spec.track_a_deg,
                                   spec.alt_a_m, spec.cleared_a_m, spec.t_centre_s, 0.0));
  s.aircraft.push_back(aircraft_on(spec.id + "B", spec.type_b, spec.centre,
                                   spec.track_a_deg + spec.angle_deg, spec.alt_b_m,
                                   spec.cleared_b_m, spec.t_centre_s, spec.trail_m));
  TrajectoryPredictor predictor;
  const std::vector<TrafficAircraft> traffic = traffic_of(s, PerformanceTable::builtin());
  const std::vector<Trajectory> predicted = predictor.predict_all(traffic, 0.0);
  const PairSeparation sep = analyze_pair(predicted[0], predicted[1], 0.0, 600.0);
  if (!sep.loss)
    throw std::invalid_argument("encounter " + spec.id + ": the pair never loses separation");
  s.conflict = ScenarioConflict{s.aircraft[0].callsign, s.aircraft[1].callsign, sep.loss->los_t_s,
                                category_at(predicted[0], predicted[1], sep.loss->los_t_s)};
  return s;
}

}  // namespace atc::simulator
