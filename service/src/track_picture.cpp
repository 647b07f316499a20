// Track picture: sample validation, the median data clock, stale tracks, plans and types.
#include "atc/service/track_picture.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "atc/common/contract.hpp"
#include "atc/icd/limits.hpp"

namespace atc::service {
namespace {

[[noreturn]] void picture_contract_failure(const char* what) noexcept {
  common::contract_failure("atc::service track picture", what);
}

/// a + b, saturated to the int64 range (times from outside may be anything).
std::int64_t add_saturated(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t sum = 0;
  if (!__builtin_add_overflow(a, b, &sum)) return sum;
  return b > 0 ? std::numeric_limits<std::int64_t>::max()
               : std::numeric_limits<std::int64_t>::min();
}

/// A setting in seconds as nanoseconds; throws std::invalid_argument naming it when unusable.
std::int64_t setting_ns(double seconds, const char* name) {
  if (!std::isfinite(seconds) || seconds < 0.0 || seconds > 1e9)
    throw std::invalid_argument(std::string("track picture: ") + name +
                                " must be in [0, 1e9] s, is " + std::to_string(seconds));
  return std::llround(seconds * 1e9);
}

bool finite_numbers(const TrackSample& s) noexcept {
  return std::isfinite(s.lat_deg) && std::isfinite(s.lon_deg) && std::isfinite(s.alt_m) &&
         std::isfinite(s.alt_quantum_m) && std::isfinite(s.gs_mps) && std::isfinite(s.track_deg) &&
         std::isfinite(s.vs_mps);
}

bool valid_lat_lon(double lat_deg, double lon_deg) noexcept {
  return lat_deg >= icd::kMinLatDeg && lat_deg <= icd::kMaxLatDeg && lon_deg >= icd::kMinLonDeg &&
         lon_deg <= icd::kMaxLonDeg;
}

FilterFix fix_of(const TrackSample& s) noexcept {
  return {s.time_ns, {s.lat_deg, s.lon_deg}, s.alt_m, s.gs_mps, s.track_deg, s.vs_mps};
}

std::string number_problem(const std::string& field, double value, double lo, double hi) {
  if (!std::isfinite(value)) return field + ": NaN or infinite";
  if (value < lo || value > hi)
    return field + ": " + std::to_string(value) + " outside [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "]";
  return {};
}

}  // namespace

std::string_view to_string(RejectReason reason) noexcept {
  switch (reason) {
    case RejectReason::kNan:
      return "nan";
    case RejectReason::kLatLon:
      return "latlon";
    case RejectReason::kAltitude:
      return "altitude";
    case RejectReason::kSpeed:
      return "speed";
    case RejectReason::kTimeBackwards:
      return "time_backwards";
    case RejectReason::kTimeAhead:
      return "time_ahead";
    case RejectReason::kWallAhead:
      return "wall_ahead";
    case RejectReason::kEmptyId:
      return "empty_id";
    case RejectReason::kTooLong:
      return "too_long";
  }
  picture_contract_failure("RejectReason out of range");
}

std::vector<icd::ReasonCount> reason_counts(const RejectionCounts& counts) {
  std::vector<icd::ReasonCount> out;
  for (const RejectReason reason : kAllRejectReasons) {
    const std::uint64_t n = counts.at(static_cast<std::size_t>(reason));
    if (n != 0) out.push_back({std::string(to_string(reason)), n});
  }
  return out;
}

std::optional<std::string> flight_plan_error(const icd::FlightPlan& plan) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (plan.callsign.empty()) return "callsign: empty";
  if (plan.route.size() < 2)
    return "route: " + std::to_string(plan.route.size()) + " points, at least 2 needed";
  for (std::size_t i = 0; i < plan.route.size(); ++i) {
    const std::string where = "route[" + std::to_string(i) + "]";
    if (auto p = number_problem(where + ".lat_deg", plan.route[i].lat_deg, icd::kMinLatDeg,
                                icd::kMaxLatDeg);
        !p.empty())
      return p;
    if (auto p = number_problem(where + ".lon_deg", plan.route[i].lon_deg, icd::kMinLonDeg,
                                icd::kMaxLonDeg);
        !p.empty())
      return p;
  }
  if (plan.active_waypoint >= plan.route.size())
    return "active_waypoint: " + std::to_string(plan.active_waypoint) + " not in a route of " +
           std::to_string(plan.route.size()) + " points";
  if (auto p = number_problem("cleared_alt_m", plan.cleared_alt_m, icd::kMinAltM, icd::kMaxAltM);
      !p.empty())
    return p;
  if (auto p = number_problem("cleared_cas_mps", plan.cleared_cas_mps, 0.0, kInf); !p.empty())
    return p;
  if (auto p = number_problem("offset_m", plan.offset_m, -kInf, kInf); !p.empty()) return p;
  return std::nullopt;
}

void DataClock::insert(std::int64_t time_ns) {
  if (high_.empty() || time_ns >= *high_.begin())
    high_.insert(time_ns);
  else
    low_.insert(time_ns);
  rebalance();
}

void DataClock::erase(std::int64_t time_ns) noexcept {
  if (auto it = high_.find(time_ns); it != high_.end())
    high_.erase(it);
  else if (auto jt = low_.find(time_ns); jt != low_.end())
    low_.erase(jt);
  else
    picture_contract_failure("data clock: erasing a time it does not hold");
  rebalance();
}

void DataClock::replace(std::int64_t old_ns, std::int64_t new_ns) noexcept {
  auto node = high_.extract(old_ns);
  if (node.empty()) node = low_.extract(old_ns);
  if (node.empty()) picture_contract_failure("data clock: replacing a time it does not hold");
  node.value() = new_ns;
  if (high_.empty() || new_ns >= *high_.begin())
    high_.insert(std::move(node));
  else
    low_.insert(std::move(node));
  rebalance();
}

void DataClock::rebalance() noexcept {
  // Invariants: max(low_) <= min(high_), |high_| - |low_| in {0, 1}. One change moves at most
  // one element, but loop for clarity.
  while (low_.size() > high_.size()) high_.insert(low_.extract(std::prev(low_.end())));
  while (high_.size() > low_.size() + 1) low_.insert(high_.extract(high_.begin()));
}

std::optional<std::int64_t> DataClock::median_ns() const noexcept {
  if (high_.empty()) return std::nullopt;
  return *high_.begin();
}

const TrackState& OfferResult::track() const noexcept {
  if (track_ == nullptr) picture_contract_failure("OfferResult::track() of a rejected sample");
  return *track_;
}

RejectReason OfferResult::reason() const noexcept {
  if (track_ != nullptr) picture_contract_failure("OfferResult::reason() of an accepted sample");
  return reason_;
}

TrackPicture::TrackPicture(PictureSettings settings, const simulator::PerformanceTable& table)
    : settings_(settings),
      table_(&table),
      max_ahead_ns_(setting_ns(settings.max_ahead_s, "max_ahead_s")),
      max_wall_ahead_ns_(setting_ns(settings.max_wall_ahead_s, "max_wall_ahead_s")),
      track_timeout_ns_(setting_ns(settings.track_timeout_s, "track_timeout_s")) {
  check_gains(settings.gains);
  if (!(settings.vertical_rate_dead_band_mps >= 0.0 &&
        settings.vertical_rate_dead_band_mps <= 10.0))
    throw std::invalid_argument("track picture: vertical_rate_dead_band_mps must be in [0, 10]");
  if (!(settings.filter_max_gap_s > 0.0 && settings.filter_max_gap_s <= 3600.0))
    throw std::invalid_argument("track picture: filter_max_gap_s must be in (0, 3600]");
  const simulator::AircraftPerformance* fallback = table.find(settings.fallback_type);
  if (fallback == nullptr)
    throw std::invalid_argument("track picture: the fallback type " + settings.fallback_type +
                                " is not in the performance table");
  if (!(settings.fallback_ceiling_m >= 0.0))
    throw std::invalid_argument("track picture: fallback_ceiling_m must not be negative");
  simulator::AircraftPerformance flown = *fallback;
  flown.ceiling_m = std::max(flown.ceiling_m, settings.fallback_ceiling_m);
  fallback_ = std::make_shared<const simulator::AircraftPerformance>(std::move(flown));
}

std::optional<RejectReason> TrackPicture::check(const TrackSample& s, const TrackState* track,
                                                std::int64_t wall_now_ns) const noexcept {
  if (s.track_id.empty()) return RejectReason::kEmptyId;
  if (!finite_numbers(s)) return RejectReason::kNan;
  if (!valid_lat_lon(s.lat_deg, s.lon_deg)) return RejectReason::kLatLon;
  if (s.alt_m < icd::kMinAltM || s.alt_m > icd::kMaxAltM) return RejectReason::kAltitude;
  if (s.gs_mps < 0.0 || s.gs_mps > icd::kMaxGsMps) return RejectReason::kSpeed;
  if (track != nullptr && s.time_ns <= track->sample.time_ns) return RejectReason::kTimeBackwards;
  if (const auto clock_ns = clock_.median_ns();
      clock_ns && s.time_ns > add_saturated(*clock_ns, max_ahead_ns_))
    return RejectReason::kTimeAhead;
  if (s.time_ns > add_saturated(wall_now_ns, max_wall_ahead_ns_)) return RejectReason::kWallAhead;
  return std::nullopt;
}

OfferResult TrackPicture::offer(const TrackSample& offered, std::int64_t wall_now_ns) noexcept {
  const auto it = tracks_.find(offered.track_id);
  TrackState* track = it == tracks_.end() ? nullptr : &it->second;
  if (const auto reason = check(offered, track, wall_now_ns)) {
    ++rejected_by_reason_[static_cast<std::size_t>(*reason)];
    return OfferResult::rejected(*reason);
  }
  ++accepted_;
  TrackSample sample = offered;
  if (std::abs(sample.vs_mps) < settings_.vertical_rate_dead_band_mps) sample.vs_mps = 0.0;
  if (track == nullptr) {
    const auto new_it = tracks_
                            .try_emplace(sample.track_id,
                                         TrackState{sample,
                                                    AlphaBetaFilter(settings_.gains, fix_of(sample),
                                                                    settings_.filter_max_gap_s),
                                                    1, sample.time_ns})
                            .first;
    clock_.insert(sample.time_ns);
    by_time_.emplace(sample.time_ns, std::string_view(new_it->first));
    return OfferResult::accepted(new_it->second, true);
  }
  const std::int64_t old_ns = track->sample.time_ns;
  clock_.replace(old_ns, sample.time_ns);
  auto node = by_time_.extract({old_ns, std::string_view(it->first)});
  if (node.empty()) picture_contract_failure("time index out of step with the tracks");
  node.value().first = sample.time_ns;
  by_time_.insert(std::move(node));
  track->sample = sample;
  track->filter.update(fix_of(sample));
  ++track->accepted_samples;
  return OfferResult::accepted(*track, false);
}

void TrackPicture::count_rejection(RejectReason reason) noexcept {
  ++rejected_by_reason_[static_cast<std::size_t>(reason)];
}

std::uint64_t TrackPicture::rejected() const noexcept {
  std::uint64_t total = 0;
  for (const std::uint64_t n : rejected_by_reason_) total += n;
  return total;
}

std::vector<std::string> TrackPicture::drop_stale() {
  std::vector<std::string> dropped;
  const auto clock_ns = clock_.median_ns();
  if (!clock_ns) return dropped;
  // Stale: clock - t > timeout, i.e. t < clock - timeout (saturated: -timeout never overflows).
  const std::int64_t oldest_kept_ns = add_saturated(*clock_ns, -track_timeout_ns_);
  while (!by_time_.empty() && by_time_.begin()->first < oldest_kept_ns) {
    const auto [time_ns, id] = *by_time_.begin();
    dropped.emplace_back(id);
    by_time_.erase(by_time_.begin());
    clock_.erase(time_ns);
    tracks_.erase(tracks_.find(dropped.back()));
  }
  return dropped;
}

bool TrackPicture::remove_track(std::string_view track_id) {
  const auto it = tracks_.find(track_id);
  if (it == tracks_.end()) return false;
  const std::int64_t time_ns = it->second.sample.time_ns;
  by_time_.erase({time_ns, std::string_view(it->first)});
  clock_.erase(time_ns);
  tracks_.erase(it);
  return true;
}

const TrackState* TrackPicture::find(std::string_view track_id) const noexcept {
  const auto it = tracks_.find(track_id);
  return it == tracks_.end() ? nullptr : &it->second;
}

std::optional<std::string> TrackPicture::set_flight_plan(icd::FlightPlan plan) {
  if (auto error = flight_plan_error(plan)) {
    ++rejected_plans_;
    return error;
  }
  std::string callsign = plan.callsign;
  plans_.insert_or_assign(std::move(callsign), std::move(plan));
  return std::nullopt;
}

bool TrackPicture::remove_flight_plan(std::string_view callsign) {
  const auto it = plans_.find(callsign);
  if (it == plans_.end()) return false;
  plans_.erase(it);
  return true;
}

const icd::FlightPlan* TrackPicture::flight_plan(std::string_view callsign) const noexcept {
  const auto it = plans_.find(callsign);
  return it == plans_.end() ? nullptr : &it->second;
}

const icd::FlightPlan* TrackPicture::flight_plan_of(const TrackState& track) const noexcept {
  return track.sample.callsign.empty() ? nullptr : flight_plan(track.sample.callsign);
}

TrackPerformance TrackPicture::performance_of(const TrackState& track) const noexcept {
  if (const auto* own = table_->find(track.sample.aircraft_type)) return {*own, TypeSource::kTrack};
  if (const icd::FlightPlan* plan = flight_plan_of(track))
    if (const auto* planned = table_->find(plan->aircraft_type))
      return {*planned, TypeSource::kFlightPlan};
  if (const auto listed = settings_.types_by_address.find(track.sample.icao24);
      track.sample.icao24 != 0 && listed != settings_.types_by_address.end())
    if (const auto* typed = table_->find(listed->second)) return {*typed, TypeSource::kTypeTable};
  return {*fallback_, TypeSource::kFallback};
}

}  // namespace atc::service
