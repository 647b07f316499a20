// Event-driven conflict detection over predicted trajectories (DESIGN.md: "each track sample
// updates that aircraft's prediction and is checked against its neighbours at once"; "a spatial
// index keeps it far from O(N^2)").
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "atc/icd/types.hpp"
#include "atc/service/swept_region.hpp"
#include "atc/simulator/conflict_detection.hpp"
#include "atc/simulator/separation_minima.hpp"
#include "atc/simulator/trajectory.hpp"

namespace atc::service {

/// How a prediction was made (the ICD's Method): the flight plan's intent, or a straight line
/// from the track's state where no plan is known.
using DetectionMethod = icd::Method;

struct MonitorSettings {
  double detect_horizon_s = 600.0;  ///< conflicts are looked for from now to now + this
  simulator::SeparationMinima minima;
  double cell_m = 100e3;  ///< edge of the spatial hash's cubes (ECEF, m)
};

/// A predicted loss of separation between two aircraft.
struct DetectedConflict {
  std::string id;    ///< the two ids in sorted order joined by '~' (ICD conflict_id)
  std::string a, b;  ///< the two ids, a < b
  simulator::LossOfSeparation loss;
  double min_h_m = 0.0, min_v_m = 0.0;                ///< as simulator::PairConflict
  DetectionMethod method = DetectionMethod::kIntent;  ///< kState if either is a straight line
  double detected_t_s = 0.0;                          ///< when it was first predicted
};

/// What an update did to a conflict.
enum class ConflictChange {
  kAppeared,  ///< newly predicted
  kChanged,   ///< materially changed (DESIGN.md): method or category, the first loss moved by
              ///< more than 5 s, the closest approach by more than 500 m horizontally or 50 m
              ///< vertically
  kCleared,   ///< no longer predicted (the aircraft's new prediction, or the aircraft gone)
};

struct ConflictEvent {
  ConflictChange change = ConflictChange::kAppeared;
  DetectedConflict conflict;  ///< for kCleared, the conflict as it was last predicted
};

/// The conflict ids of ICD Conflict: "A~B" with A < B.
std::string conflict_id(const std::string& x, const std::string& y);

/// Keeps every aircraft's latest prediction and the conflicts among them. Each update checks
/// the new prediction against the aircraft whose predicted region may come within the minima
/// (a spatial hash, in cubes of cell_m, of the ECEF boxes the predictions sweep from their
/// update to their end) with simulator::analyze_pair over [now, now + detect_horizon_s]. All
/// predictions must share one time grid (same dt_s, t0_s on its multiples: TrajectoryPredictor with
/// PredictionSettings::on_grid). Not thread-safe.
class ConflictMonitor {
 public:
  explicit ConflictMonitor(MonitorSettings settings);

  /// The aircraft's new prediction, made at data time t_now_s. Returns the conflicts involving
  /// it that appeared, changed materially or cleared.
  /// @throws std::invalid_argument if the prediction is empty or off the shared time grid.
  std::vector<ConflictEvent> update(const std::string& id, simulator::Trajectory prediction,
                                    DetectionMethod method, double t_now_s);
  /// The aircraft is gone (its track dropped): its conflicts clear.
  std::vector<ConflictEvent> remove(const std::string& id);

  const simulator::Trajectory* prediction_of(const std::string& id) const;
  /// The same, shared: it stays valid after the aircraft is predicted again (a search on
  /// another thread holds it). Null if unknown.
  std::shared_ptr<const simulator::Trajectory> shared_prediction_of(const std::string& id) const;
  /// The predictions whose swept region over [t_from_s, t_to_s] comes within the minima (and
  /// `margin_h_m`, `margin_v_m` more) of the region `subject` sweeps then, except those of the
  /// ids in `exclude`: the neighbours a what-if of `subject` is checked against.
  std::vector<const simulator::Trajectory*> near(const simulator::Trajectory& subject,
                                                 double t_from_s, double t_to_s,
                                                 const std::vector<std::string>& exclude,
                                                 double margin_h_m = 0.0,
                                                 double margin_v_m = 0.0) const;
  const std::map<std::string, DetectedConflict>& conflicts() const { return conflicts_; }
  std::size_t aircraft() const { return slots_.size(); }

 private:
  struct Entry {
    std::string id;
    std::shared_ptr<const simulator::Trajectory> prediction;
    DetectionMethod method = DetectionMethod::kIntent;
    SweptRegion region;
    std::vector<std::int64_t> cells;
  };
  using CellKey = std::int64_t;

  /// Grown by half the minima, and the margins.
  SweptRegion region_of(const simulator::Trajectory& t, double t_from_s, double t_to_s,
                        double margin_h_m = 0.0, double margin_v_m = 0.0) const;
  std::vector<CellKey> cells_of(const SweptRegion& r) const;
  void unregister(std::uint32_t slot);
  std::vector<std::uint32_t> candidates(const SweptRegion& r, std::uint32_t self) const;

  MonitorSettings settings_;
  std::optional<double> grid_dt_s_;
  std::unordered_map<std::string, std::uint32_t> slots_;  ///< id -> index into entries_
  std::vector<std::optional<Entry>> entries_;
  std::vector<std::uint32_t> free_;
  std::unordered_map<CellKey, std::vector<std::uint32_t>> cells_;
  std::map<std::string, DetectedConflict> conflicts_;
};

}  // namespace atc::service
