// atc-latency's traffic: N aircraft with flight plans in a box, flown by the point-mass model
// (CVODE), each reporting in its own slot of the update period; conflict-free background lanes
// and planted conflicts (pairs, and clusters of three that only a search resolves) that are
// replaced by new ones at a steady rate.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "atc/icd/types.hpp"
#include "atc/simulator/flight_integrator.hpp"
#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/performance.hpp"
#include "atc/simulator/random.hpp"

namespace atc::service::latency {

/// What the traffic looks like (times in data seconds from the first cycle).
struct LoadSettings {
  std::size_t aircraft = 30;
  double update_hz = 1.0;
  /// Planted pairs report for (pairs / planted_per_s) seconds, then stop and are replaced a
  /// period later (30 pairs: each reports 6 s, about 4.3 new pairs per second at 1 Hz)...
  double planted_per_s = 5.0;
  /// ... but none reports for fewer than this many update periods: both aircraft must report,
  /// settle (the service's advice.settle_s, 1 s: a second sample at least a period after the
  /// first, by the service's median clock) and be predicted before the service advises. With 2
  /// periods a replaced pair reported twice and was never advised.
  double min_life_periods = 3.5;
  /// The first replacements happen from here on (before it, the service builds its picture).
  double first_replacement_s = 10.0;
  /// Every this many planted groups, one is a cluster of three aircraft converging on one point
  /// at one level (no single command separates them: the service searches, on its thread, while
  /// the samples are measured); 0: pairs only.
  std::size_t cluster_every = 3;
  std::uint64_t seed = 1;
  simulator::LatLon centre{30.0, 114.0};
};

/// The box and how the aircraft are split, derived from the settings.
struct LoadLayout {
  double box_m = 0.0;             ///< side of the square box
  std::size_t planted_pairs = 0;  ///< planted groups: pairs, and of them `clusters` of three
  std::size_t clusters = 0;
  std::size_t planted_aircraft = 0;
  std::size_t background = 0;
  double pair_life_s = 0.0;  ///< how long a planted pair reports before it is replaced
};
LoadLayout layout_of(const LoadSettings& settings);

/// Background levels (900 m apart, conflict-free by construction: one direction and one type
/// per level, 20 km or more between aircraft) and the planted pairs' levels halfway between.
inline constexpr double kBackgroundLevelsM[] = {6300, 7200, 8100, 9000, 9900, 10800, 11700};
inline constexpr double kPlantedLevelsM[] = {6750, 7650, 8550, 9450, 10350, 11250};
/// Seconds from a planted pair's first report to its closest approach (the loss comes a little
/// earlier): inside the 330 s within which the service advises, and more than 60 s ahead.
inline constexpr double kPlantedCpaMinS = 240.0;
inline constexpr double kPlantedCpaMaxS = 320.0;

/// What one slot publishes at its time.
struct SlotOutput {
  std::vector<icd::Track> ended_tracks;  ///< aircraft replaced now
  std::vector<icd::FlightPlan> ended_plans;
  std::vector<icd::FlightPlan> new_plans;  ///< their replacements' flight plans
  std::optional<icd::Track> track;         ///< this slot's report
};

/// The traffic. Slot i reports at (cycle + i / N) / update_hz. Not thread-safe.
class LoadTraffic {
 public:
  explicit LoadTraffic(const LoadSettings& settings, const simulator::PerformanceTable& table =
                                                         simulator::PerformanceTable::builtin());

  const LoadLayout& layout() const { return layout_; }
  std::size_t slots() const { return aircraft_.size(); }
  /// Data time of slot `slot` in cycle `cycle`, seconds.
  double slot_time_s(std::uint64_t cycle, std::size_t slot) const;
  /// Every aircraft's flight plan at time 0, of data time `epoch_ns` (publish before the first
  /// cycle).
  std::vector<icd::FlightPlan> initial_plans(std::int64_t epoch_ns) const;
  /// Flies slot `slot` to `t_s` (non-decreasing per slot) and says what to publish: the end of
  /// its planted aircraft once the pair's life is over, then the new pair's plans (it reports
  /// from its next cycle on), else its track report. `epoch_ns` is the data time of t = 0. Throws
  /// std::runtime_error when the integration fails.
  SlotOutput step(std::size_t slot, double t_s, std::int64_t epoch_ns);
  /// Planted groups (pairs and clusters) flown so far (the initial ones included).
  std::size_t pairs_planted() const { return pairs_planted_; }
  /// The call signs of the aircraft in a slot now, for tests.
  const std::string& callsign(std::size_t slot) const { return aircraft_[slot].callsign; }
  /// The state and intent of a slot's aircraft (as flown so far), for tests.
  const simulator::FlightIntegrator& flight(std::size_t slot) const {
    return aircraft_[slot].integrator;
  }
  /// The other slots of a planted aircraft's group (one for a pair, two for a cluster); empty
  /// for the background.
  std::vector<std::size_t> group(std::size_t slot) const;

 private:
  struct Aircraft {
    std::string callsign, type;
    simulator::FlightIntegrator integrator;
    double first_report_s = 0.0;
    std::optional<std::size_t> pair;  ///< index into pairs_
    std::optional<icd::Track> last_report;
    bool ended = false;  ///< its track and plan have ended (a planted aircraft being replaced)
  };
  struct Pair {
    std::vector<std::size_t> slots;  ///< two, or three for a cluster
    double replace_at_s = 0.0;
  };

  Aircraft background_aircraft(std::size_t index, std::size_t count);
  /// A new pair (or cluster) in its slots, flying from t_s, reporting from `first_report_s`.
  void plant(std::size_t pair, double t_s, double first_report_s);
  icd::FlightPlan plan_of(const Aircraft& a, std::int64_t time_ns) const;
  const simulator::AircraftPerformance& type_for(double level_m, std::size_t index) const;

  LoadSettings settings_;
  LoadLayout layout_;
  const simulator::PerformanceTable& table_;
  simulator::Rng rng_;
  std::vector<Aircraft> aircraft_;
  std::vector<Pair> pairs_;
  std::size_t pairs_planted_ = 0;
};

}  // namespace atc::service::latency
