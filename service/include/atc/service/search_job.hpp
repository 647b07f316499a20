// A conflict's search with everything it reads held by it, so that it runs on the search thread
// while the engine goes on with newer samples (DESIGN.md: the search "on its own thread").
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "atc/service/resolution_advisor.hpp"
#include "atc/service/swept_region.hpp"
#include "atc/simulator/separation_minima.hpp"
#include "atc/simulator/trajectory.hpp"

namespace atc::service {

/// One search: the picture it searches (its trajectories held here: the monitor's predictions
/// shared, instructed aircraft's flights owned), what advise() left (kPending), and its result.
/// Made on the engine's thread, run on the search thread, read back on the engine's; never
/// touched by two threads at once. Not copyable or movable: the picture points into it.
class SearchJob {
 public:
  /// `picture`'s trajectories must be among `shared` or `owned`, and so must `around`: the
  /// aircraft a what-if may meet (those near the pair and partners, with a margin for the
  /// commands' reach), which the picture's neighbours_of gives for each what-if by the regions
  /// they sweep from the picture's time to the window's end.
  SearchJob(std::string conflict_id, std::uint64_t generation, ConflictPicture picture,
            Advice pending, std::vector<std::shared_ptr<const simulator::Trajectory>> shared,
            std::deque<simulator::Trajectory> owned,
            const std::vector<const simulator::Trajectory*>& around,
            const simulator::SeparationMinima& minima);
  SearchJob(const SearchJob&) = delete;
  SearchJob& operator=(const SearchJob&) = delete;

  const std::string& conflict_id() const { return conflict_id_; }
  /// The engine's count of advice computations for the conflict when the search began: a result
  /// replaces the advisory only if it is still the latest.
  std::uint64_t generation() const { return generation_; }
  double t_los_s() const { return picture_.t_los_s; }
  const ConflictPicture& picture() const { return picture_; }
  const Advice& pending() const { return pending_; }

  /// Runs the search with `advisor` (the search thread's); the result is kept.
  void run(ResolutionAdvisor& advisor) { result_ = advisor.search(picture_, pending_); }
  const Advice& result() const { return result_; }

 private:
  std::string conflict_id_;
  std::uint64_t generation_;
  ConflictPicture picture_;
  Advice pending_;
  std::vector<std::shared_ptr<const simulator::Trajectory>> shared_;
  std::deque<simulator::Trajectory> owned_;
  std::vector<std::pair<const simulator::Trajectory*, SweptRegion>> around_;
  simulator::SeparationMinima minima_;
  Advice result_;
};

}  // namespace atc::service
