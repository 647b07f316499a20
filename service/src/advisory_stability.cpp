// Hysteresis on an advisory's order, and what counts as a change of its content.
#include "atc/service/advisory_stability.hpp"

#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>

namespace atc::service {

namespace {

bool same_resolution(const Resolution& a, const Resolution& b) {
  return a.member == b.member && a.command.kind == b.command.kind &&
         a.command.change == b.command.change && a.waypoint == b.waypoint;
}

std::optional<std::size_t> position_in(const std::vector<Resolution>& ranking,
                                       const Resolution& r) {
  for (std::size_t i = 0; i < ranking.size(); ++i)
    if (same_resolution(ranking[i], r)) return i;
  return std::nullopt;
}

}  // namespace

std::vector<Resolution> keep_published_order(const std::vector<Resolution>& published,
                                             std::vector<Resolution> fresh, double hysteresis_q) {
  // Insertion sort of the swaps hysteresis allows: each step moves a resolution back in front of
  // its neighbour only if the published order had it there and the Q difference is negligible.
  for (std::size_t i = 1; i < fresh.size(); ++i) {
    for (std::size_t j = i; j > 0; --j) {
      const Resolution& before = fresh[j - 1];
      const Resolution& after = fresh[j];
      const std::optional<std::size_t> p_before = position_in(published, before);
      const std::optional<std::size_t> p_after = position_in(published, after);
      const bool restore =
          p_before && p_after && *p_after < *p_before && before.verified == after.verified &&
          static_cast<double>(std::abs(before.q_value - after.q_value)) < hysteresis_q;
      if (!restore) break;
      std::swap(fresh[j - 1], fresh[j]);
    }
  }
  return fresh;
}

bool same_content(const std::vector<Resolution>& a, const std::vector<Resolution>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_resolution(a[i], b[i]) || a[i].verified != b[i].verified) return false;
  return true;
}

}  // namespace atc::service
