// The classes of losses of separation against the baseline's.
#include "loss_classes.hpp"

#include <algorithm>

namespace atc::service::loop {
namespace {

bool same_pair_overlap(const Loss& l, const Loss& b, double slack_s) {
  return l.pair == b.pair && b.begin_s <= l.end_s + slack_s && l.begin_s <= b.end_s + slack_s;
}

}  // namespace

std::string_view to_string(LossClass loss_class) noexcept {
  switch (loss_class) {
    case LossClass::kPresent:
      return "present";
    case LossClass::kUnresolved:
      return "unresolved";
    case LossClass::kInduced:
      return "induced";
  }
  return "induced";
}

std::size_t LossComparison::resolvable() const noexcept {
  return static_cast<std::size_t>(
      std::count_if(baseline.begin(), baseline.end(), [](const auto& b) { return b.resolvable; }));
}

std::size_t LossComparison::resolved() const noexcept {
  return static_cast<std::size_t>(
      std::count_if(baseline.begin(), baseline.end(), [](const auto& b) { return b.resolved; }));
}

std::size_t LossComparison::count(LossClass loss_class) const noexcept {
  return static_cast<std::size_t>(std::count_if(
      loop.begin(), loop.end(), [&](const ClassedLoss& l) { return l.cls == loss_class; }));
}

LossComparison compare_losses(const std::vector<Loss>& loop, const std::vector<Loss>& baseline,
                              double min_warning_s, double overlap_slack_s) {
  LossComparison out;
  out.loop.reserve(loop.size());
  for (const Loss& l : loop) {
    bool early = false, later = false;
    for (const Loss& b : baseline) {
      if (!same_pair_overlap(l, b, overlap_slack_s)) continue;
      if (b.begin_s <= min_warning_s) {
        early = true;
      } else {
        later = true;
      }
    }
    const LossClass cls = early   ? LossClass::kPresent
                          : later ? LossClass::kUnresolved
                                  : LossClass::kInduced;
    out.loop.push_back({l, cls});
  }
  out.baseline.reserve(baseline.size());
  for (const Loss& b : baseline) {
    const bool resolvable = b.begin_s > min_warning_s;
    const bool overlapped = std::any_of(loop.begin(), loop.end(), [&](const Loss& l) {
      return same_pair_overlap(l, b, overlap_slack_s);
    });
    out.baseline.push_back({b, resolvable, resolvable && !overlapped});
  }
  return out;
}

}  // namespace atc::service::loop
