// Waiting on the downstream programs' progress, as atm/health reports it.
#include "atc/dds/progress_pacer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "atc/common/log.hpp"

namespace atc::dds {
namespace {

// How long a wait goes on before it says so on stderr.
constexpr auto kWarnAfter = std::chrono::seconds(10);

}  // namespace

ProgressPacer::ProgressPacer(const Participant& participant, Settings settings,
                             std::function<bool()> stopping)
    : stopping_(std::move(stopping)),
      margin_ns_(std::llround(settings.margin_s * 1e9)),
      stall_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(settings.stall_s))) {
  for (const std::string& i : settings.instances) through_ns_[i] = -1;
  if (active()) health_.emplace(participant);
}

bool ProgressPacer::wait_for_all() {
  return wait([this] { return slowest_ns() >= 0; }, "to be heard on atm/health", false);
}

bool ProgressPacer::wait_until(std::int64_t time_ns) {
  if (first_ns_ < 0) first_ns_ = time_ns;
  return wait(
      [&] {
        const std::int64_t slowest = slowest_ns();
        return time_ns - std::max(slowest, first_ns_) <= margin_ns_ ||
               (last_sent_ns_ >= 0 && slowest >= last_sent_ns_);
      },
      "to process the data", true);
}

void ProgressPacer::sent(std::int64_t time_ns) { last_sent_ns_ = std::max(last_sent_ns_, time_ns); }

bool ProgressPacer::wait_processed(std::int64_t time_ns) {
  return wait([&] { return slowest_ns() >= time_ns; }, "to process the last data", true);
}

std::int64_t ProgressPacer::slowest_ns() const {
  std::int64_t out = std::numeric_limits<std::int64_t>::max();
  for (const auto& [instance, t] : through_ns_) out = std::min(out, t);
  return out;
}

bool ProgressPacer::take_progress() {
  bool moved = false;
  for (const auto& r : health_->take(std::chrono::milliseconds(100))) {
    if (!r.meta.valid_data) continue;
    const auto known = through_ns_.find(r.data.instance);
    if (known == through_ns_.end() || r.data.processed_through_ns <= known->second) continue;
    known->second = r.data.processed_through_ns;
    moved = true;
  }
  return moved;
}

template <typename Done>
bool ProgressPacer::wait(const Done& done, const char* what, bool may_stall) {
  const auto started = std::chrono::steady_clock::now();
  auto last_moved = started;
  bool warned = false;
  while (!done()) {
    if (stopping_()) return false;
    const auto now = std::chrono::steady_clock::now();
    if (take_progress()) last_moved = now;
    if (may_stall && stall_.count() > 0 && now - last_moved >= stall_) {
      ++stalls_;
      return true;
    }
    if (!warned && now - started >= kWarnAfter) {
      warned = true;
      for (const auto& [instance, t] : through_ns_)
        common::log_warn("waiting for {} {} (processed through {} ns)", instance, what, t);
    }
  }
  return true;
}

}  // namespace atc::dds
