// What advisories instruct, and how commands and instructions compare.
#include "atc/service/advisory_update.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "atc/service/service_clock.hpp"

namespace atc::service {

bool same_command(const simulator::AtcCommand& a, const simulator::AtcCommand& b) {
  return a.kind == b.kind && std::abs(a.change - b.change) < 1e-3;
}

const PublishedResolution* verified_first(const AdvisoryUpdate& a) {
  return !a.ranked.empty() && a.ranked.front().resolution.verified ? &a.ranked.front() : nullptr;
}

Instructions instructions_of(const AdvisoryUpdate& a) {
  Instructions out;
  const PublishedResolution* first = verified_first(a);
  if (first == nullptr) return out;
  out.emplace_back(first->track_id, first->resolution.command);
  if (first->resolution.with)
    out.emplace_back(first->resolution.with->track_id, first->resolution.with->command);
  return out;
}

bool same_instructions(const Instructions& x, const Instructions& y) {
  return std::equal(x.begin(), x.end(), y.begin(), y.end(), [](const auto& a, const auto& b) {
    return a.first == b.first && a.second.kind == b.second.kind &&
           a.second.change == b.second.change;
  });
}

icd::Advisory advisory_message(const AdvisoryUpdate& update, std::int64_t epoch_ns) {
  icd::Advisory a;
  a.conflict_id = update.conflict_id;
  a.track_a = update.track_a;
  a.track_b = update.track_b;
  a.time_ns = data_time_ns(epoch_ns, update.t_s);
  a.los_time_ns = data_time_ns(epoch_ns, update.los_t_s);
  a.category = update.category;
  a.state = update.ended ? icd::ConflictState::kEnded : update.state;
  a.basis = update.basis;
  a.unverified = update.unverified;
  a.trigger_track_id = update.trigger.track_id;
  a.trigger_time_ns = update.trigger.time_ns;
  a.ranked.reserve(update.ranked.size());
  for (const PublishedResolution& p : update.ranked) {
    const Resolution& r = p.resolution;
    icd::Resolution x;
    x.track_id = p.track_id;
    x.callsign = p.callsign;
    x.kind = r.command.kind;
    x.change = r.command.change;
    x.target = r.target;
    x.waypoint = r.waypoint;
    x.waypoint_index = static_cast<std::uint16_t>(r.waypoint_index);
    x.q_value = std::isfinite(r.q_value) ? r.q_value : 0.0F;
    x.verified = r.verified;
    // Undefined (never vertically, or never horizontally, close): -1.
    x.min_h_sep_m = r.min_h_m.value_or(-1.0);
    x.min_v_sep_m = r.min_v_m.value_or(-1.0);
    x.text = published_text(r);
    a.ranked.push_back(std::move(x));
  }
  return a;
}

}  // namespace atc::service
