// A search's own copy of its picture: the neighbours of each what-if found by swept regions.
#include "atc/service/search_job.hpp"

namespace atc::service {

SearchJob::SearchJob(std::string conflict_id, std::uint64_t generation, ConflictPicture picture,
                     Advice pending,
                     std::vector<std::shared_ptr<const simulator::Trajectory>> shared,
                     std::deque<simulator::Trajectory> owned,
                     const std::vector<const simulator::Trajectory*>& around,
                     const simulator::SeparationMinima& minima)
    : conflict_id_(std::move(conflict_id)),
      generation_(generation),
      picture_(std::move(picture)),
      pending_(std::move(pending)),
      shared_(std::move(shared)),
      owned_(std::move(owned)),
      minima_(minima) {
  const double h = minima_.horizontal_m / 2.0, v = minima_.vertical_m / 2.0;
  for (const simulator::Trajectory* t : around)
    around_.emplace_back(t, SweptRegion::of(*t, picture_.t_s, picture_.window_end_s, h, v));
  picture_.neighbours_of = [this, h, v](const simulator::Trajectory& what_if) {
    const SweptRegion r = SweptRegion::of(what_if, picture_.t_s, picture_.window_end_s, h, v);
    std::vector<const simulator::Trajectory*> out;
    for (const auto& [t, region] : around_)
      if (t->id != what_if.id && region.overlaps(r)) out.push_back(t);
    return out;
  };
}

}  // namespace atc::service
