// Alpha-beta tracking with interval-dependent (Kalata) gains in a frame that follows the aircraft.
#include "atc/service/alpha_beta_filter.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "atc/common/contract.hpp"
#include "atc/simulator/units.hpp"

namespace atc::service {
namespace {

/// Relative tolerance on beta against Kalata's beta for the given alpha.
constexpr double kBetaTolerance = 0.005;

[[noreturn]] void filter_contract_failure(const char* what) noexcept {
  common::contract_failure("atc::service::AlphaBetaFilter", what);
}

bool gains_valid(const AlphaBetaGains& g) noexcept {
  if (!(g.alpha > 0.0 && g.alpha < 1.0) || !std::isfinite(g.beta)) return false;
  const double kalata_beta = kalata_gains(g.alpha).beta;
  return std::abs(g.beta - kalata_beta) <= kBetaTolerance * kalata_beta;
}

/// Kalata's tracking index of the pair (lambda^2 = beta^2 / (1 - alpha)), taking beta as
/// Kalata's for alpha so that the nominal interval gives alpha exactly.
double tracking_index(double alpha) noexcept {
  return kalata_gains(alpha).beta / std::sqrt(1.0 - alpha);
}

}  // namespace

AlphaBetaGains kalata_gains(double alpha) noexcept {
  const double s = 1.0 - std::sqrt(1.0 - alpha);
  return {alpha, 2.0 * s * s};
}

void check_gains(const AlphaBetaGains& gains) {
  if (!(gains.alpha > 0.0 && gains.alpha < 1.0))
    throw std::invalid_argument("alpha-beta gains: alpha must be in (0, 1), is " +
                                std::to_string(gains.alpha));
  if (!gains_valid(gains))
    throw std::invalid_argument("alpha-beta gains: beta must be 2 (1 - sqrt(1 - alpha))^2 = " +
                                std::to_string(kalata_gains(gains.alpha).beta) + " for alpha " +
                                std::to_string(gains.alpha) + ", is " + std::to_string(gains.beta));
}

AlphaBetaGains gains_at(const AlphaBetaGains& nominal, double dt_s) noexcept {
  const double lambda = tracking_index(nominal.alpha) * dt_s * dt_s;
  const double root = std::sqrt(lambda * lambda + 8.0 * lambda);
  const double alpha = (-lambda * lambda - 8.0 * lambda + (lambda + 4.0) * root) / 8.0;
  return kalata_gains(alpha);
}

AlphaBetaFilter::AlphaBetaFilter(const AlphaBetaGains& gains, const FilterFix& first,
                                 double max_gap_s) noexcept
    : gains_(gains), frame_(first.position, first.alt_m) {
  if (!gains_valid(gains)) filter_contract_failure("gains fail check_gains()");
  if (!(max_gap_s > 0.0 && max_gap_s <= 3600.0))
    filter_contract_failure("max gap not in (0, 3600] s");
  max_gap_ns_ = static_cast<std::uint64_t>(std::llround(max_gap_s * 1e9));
  start(first);
}

void AlphaBetaFilter::start(const FilterFix& fix) noexcept {
  const double track_rad = simulator::deg_to_rad(fix.track_deg);
  frame_ = simulator::LocalFrame(fix.position, fix.alt_m);
  time_ns_ = fix.time_ns;
  alt_m_ = fix.alt_m;
  east_mps_ = fix.gs_mps * std::sin(track_rad);
  north_mps_ = fix.gs_mps * std::cos(track_rad);
  up_mps_ = fix.vs_mps;
  updates_ = 0;
}

AlphaBetaFilter::Update AlphaBetaFilter::update(const FilterFix& fix) noexcept {
  if (fix.time_ns <= time_ns_) filter_contract_failure("fix not after the estimate");
  // Exact even for times far apart: the difference of two's-complement values modulo 2^64.
  const std::uint64_t dt_ns =
      static_cast<std::uint64_t>(fix.time_ns) - static_cast<std::uint64_t>(time_ns_);
  if (dt_ns > max_gap_ns_) {
    start(fix);
    return Update::kReinitialised;
  }
  const double dt_s = static_cast<double>(dt_ns) * 1e-9;
  const AlphaBetaGains g = gains_at(gains_, dt_s);

  // Horizontal, in the frame tangent at the previous estimate (which is its origin).
  const simulator::Enu z = frame_.to_enu(fix.position, fix.alt_m);
  const double pred_east_m = east_mps_ * dt_s;
  const double pred_north_m = north_mps_ * dt_s;
  const double res_east_m = z[0] - pred_east_m;
  const double res_north_m = z[1] - pred_north_m;
  const double east_m = pred_east_m + g.alpha * res_east_m;
  const double north_m = pred_north_m + g.alpha * res_north_m;
  const double east_mps = east_mps_ + g.beta / dt_s * res_east_m;
  const double north_mps = north_mps_ + g.beta / dt_s * res_north_m;

  // Vertical.
  const double pred_alt_m = alt_m_ + up_mps_ * dt_s;
  const double res_alt_m = fix.alt_m - pred_alt_m;
  alt_m_ = pred_alt_m + g.alpha * res_alt_m;
  up_mps_ += g.beta / dt_s * res_alt_m;

  // Re-anchor at the new estimate; carry the velocity over as the difference of two points
  // 1 s apart (the map between the frames is a rotation through ECEF, so this is exact).
  double h_m = 0.0;
  const simulator::LatLon position = frame_.to_geodetic({east_m, north_m, 0.0}, &h_m);
  double ahead_h_m = 0.0;
  const simulator::LatLon ahead =
      frame_.to_geodetic({east_m + east_mps, north_m + north_mps, 0.0}, &ahead_h_m);
  frame_ = simulator::LocalFrame(position, alt_m_);
  const simulator::Enu here = frame_.to_enu(position, h_m);
  const simulator::Enu there = frame_.to_enu(ahead, ahead_h_m);
  east_mps_ = there[0] - here[0];
  north_mps_ = there[1] - here[1];

  time_ns_ = fix.time_ns;
  ++updates_;
  return Update::kSmoothed;
}

double AlphaBetaFilter::gs_mps() const noexcept { return std::hypot(east_mps_, north_mps_); }

double AlphaBetaFilter::track_deg() const noexcept {
  return simulator::wrap_360(simulator::rad_to_deg(std::atan2(east_mps_, north_mps_)));
}

}  // namespace atc::service
