// What keeps a published advisory steady: hysteresis on its order, and republishing only what a
// controller would see change (issue "Stability").
#pragma once

#include <vector>

#include "atc/service/resolution_advisor.hpp"

namespace atc::service {

/// The new ranking, with each pair of neighbouring resolutions put back in their published order
/// when they are both in `published`, both verified or both not, and their Q-values differ by
/// less than `hysteresis_q`: a negligible Q difference does not reorder what the controller
/// sees. Everything else keeps the new order.
std::vector<Resolution> keep_published_order(const std::vector<Resolution>& published,
                                             std::vector<Resolution> fresh, double hysteresis_q);

/// Whether two rankings say the same to a controller: the same aircraft, kind, change, waypoint
/// and verified mark for each resolution, in the same order (Q-values, predicted separations
/// and times may differ).
bool same_content(const std::vector<Resolution>& a, const std::vector<Resolution>& b);

}  // namespace atc::service
