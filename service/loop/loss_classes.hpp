// The classes of a flown scenario's losses of separation (atc::shadow's ground truth): the
// loop's against the baseline's.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "atc/shadow/ground_truth.hpp"

namespace atc::service::loop {

using shadow::closest_approach;
using shadow::FlownSample;
using shadow::FlownTrack;
using shadow::Loss;
using shadow::losses_of;
using shadow::PairApproach;

/// The class of a loss of the loop flight (advice given) against the baseline (no advice).
enum class LossClass {
  kPresent,     ///< the baseline lost this pair too, too early to warn (see compare_losses())
  kUnresolved,  ///< the baseline lost this pair later: warnable, and the advice did not help
  kInduced,     ///< the baseline did not lose this pair then: the advice caused it
};

/// "present", "unresolved", "induced".
std::string_view to_string(LossClass loss_class) noexcept;

/// A loss of the loop flight, classed.
struct ClassedLoss {
  Loss loss;
  LossClass cls = LossClass::kInduced;
};

/// A loss of the baseline flight, and what the loop made of it.
struct BaselineLoss {
  Loss loss;
  bool resolvable = false;  ///< it began after the minimum warning time
  bool resolved = false;    ///< resolvable, and no loop loss of the pair overlaps it
};

/// The loop's losses classed against the baseline's, in the order given.
struct LossComparison {
  std::vector<ClassedLoss> loop;       ///< every loop loss, classed
  std::vector<BaselineLoss> baseline;  ///< every baseline loss
  /// Baseline losses that are resolvable.
  std::size_t resolvable() const noexcept;
  /// Baseline losses that are resolved.
  std::size_t resolved() const noexcept;
  /// Loop losses of class `loss_class`.
  std::size_t count(LossClass loss_class) const noexcept;
};

/// Classes the losses of the loop flight against the baseline flight of the same scenario (both
/// as losses_of() gives them; times in s from the scenario's start).
///
/// Two losses l and b of one pair *overlap within s seconds* when
/// b.begin_s <= l.end_s + s and l.begin_s <= b.end_s + s (s = overlap_slack_s, inclusive).
/// A loop loss is kPresent if an overlapping baseline loss of its pair began at or before
/// min_warning_s (begin_s <= min_warning_s); else kUnresolved if an overlapping baseline loss of
/// its pair began after min_warning_s; otherwise kInduced. A baseline loss is resolvable if it
/// began after min_warning_s, and resolved if resolvable and no loop loss of its pair overlaps it.
/// Pure; O(loop x baseline).
LossComparison compare_losses(const std::vector<Loss>& loop, const std::vector<Loss>& baseline,
                              double min_warning_s = 120.0, double overlap_slack_s = 30.0);

}  // namespace atc::service::loop
