// Alpha-beta filter against noisy straight, climbing and turning truths, gaps and gain scaling.
#include "atc/service/alpha_beta_filter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/random.hpp"
#include "atc/simulator/uncertainty.hpp"
#include "atc/simulator/units.hpp"

namespace atc::service {
namespace {

using simulator::LatLon;

constexpr std::int64_t kT0Ns = 1'527'840'000'000'000'000;  // 2018-06-01T08:00:00Z
constexpr double kGsMps = 230.0;
constexpr double kAltM = 9000.0;

std::int64_t at_ns(double t_s) { return kT0Ns + std::llround(t_s * 1e9); }

/// The true state of the aircraft at one time.
struct Truth {
  double t_s = 0.0;
  LatLon position;
  double alt_m = kAltM;
  double track_deg = 0.0;  ///< true track at `position`
  double gs_mps = kGsMps;
  double vs_mps = 0.0;
};

/// Flies from `start` at `track_deg`, turning at `turn_dps` while `turning(t)` holds, in steps of
/// 0.05 s; samples the truth at `times_s`. Distances on the ellipsoid are scaled by R / (R + h):
/// ground speed is speed at the aircraft's height, as the simulator flies it.
std::vector<Truth> fly(LatLon start, double track_deg, double vs_mps,
                       const std::vector<double>& times_s, double turn_dps = 0.0,
                       double turn_from_s = 0.0, double turn_to_s = 0.0) {
  constexpr double kStepS = 0.05;
  std::vector<Truth> out;
  Truth now{0.0, start, kAltM, track_deg, kGsMps, vs_mps};
  for (const double t_s : times_s) {
    while (now.t_s < t_s - 1e-9) {
      const double step_s = std::min(kStepS, t_s - now.t_s);
      const bool turning = now.t_s >= turn_from_s && now.t_s < turn_to_s;
      const double scale = simulator::kMeanEarthRadius / (simulator::kMeanEarthRadius + now.alt_m);
      const LatLon next =
          simulator::destination(now.position, now.track_deg, now.gs_mps * step_s * scale);
      // The geodesic's azimuth at the new point, then the turn.
      now.track_deg = simulator::wrap_360(simulator::bearing_deg(next, now.position) + 180.0);
      if (turning) now.track_deg = simulator::wrap_360(now.track_deg + turn_dps * step_s);
      now.position = next;
      now.alt_m += vs_mps * step_s;
      now.t_s += step_s;
    }
    out.push_back(now);
  }
  return out;
}

std::vector<double> regular_times(double end_s, double dt_s) {
  std::vector<double> times;
  for (double t = 0.0; t <= end_s + 1e-9; t += dt_s) times.push_back(t);
  return times;
}

/// ADS-B-like error (the simulator's --noise): 40 m per axis, 25 ft altitude steps, gs 1 m/s,
/// track 0.5 deg.
FilterFix noisy_fix(const Truth& truth, simulator::Rng& rng) {
  const simulator::SurveilledState s = simulator::add_surveillance_error(
      {truth.position, truth.alt_m, truth.gs_mps, truth.track_deg}, rng);
  return {at_ns(truth.t_s), s.position, s.alt_m, s.gs_mps, s.track_deg, truth.vs_mps};
}

FilterFix exact_fix(const Truth& truth) {
  return {at_ns(truth.t_s), truth.position,  truth.alt_m,
          truth.gs_mps,     truth.track_deg, truth.vs_mps};
}

/// Horizontal velocity error of the filter against the truth at the same time, m/s.
double velocity_error_mps(const AlphaBetaFilter& f, const Truth& truth) {
  const double trk = simulator::deg_to_rad(truth.track_deg);
  const simulator::Enu v = f.velocity_enu_mps();
  return std::hypot(v[0] - truth.gs_mps * std::sin(trk), v[1] - truth.gs_mps * std::cos(trk));
}

/// Errors over a run, after a settling time.
struct RunErrors {
  double max_velocity_mps = 0.0;
  double rms_velocity_per_axis_mps = 0.0;
  double max_position_m = 0.0;
  double rms_position_per_axis_m = 0.0;
  double max_vs_mps = 0.0;
  std::size_t samples = 0;
};

RunErrors run_noisy(const std::vector<Truth>& truth, std::uint64_t seed, double settle_s) {
  simulator::Rng rng(seed);
  AlphaBetaFilter f(AlphaBetaGains{}, noisy_fix(truth.front(), rng));
  RunErrors e;
  double sum_v2 = 0.0, sum_p2 = 0.0;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    EXPECT_EQ(f.update(noisy_fix(truth[i], rng)), AlphaBetaFilter::Update::kSmoothed);
    if (truth[i].t_s < settle_s) continue;
    const double dv = velocity_error_mps(f, truth[i]);
    const double dp = simulator::distance_m(f.position(), truth[i].position);
    e.max_velocity_mps = std::max(e.max_velocity_mps, dv);
    e.max_position_m = std::max(e.max_position_m, dp);
    e.max_vs_mps = std::max(e.max_vs_mps, std::abs(f.velocity_enu_mps()[2] - truth[i].vs_mps));
    sum_v2 += dv * dv;
    sum_p2 += dp * dp;
    ++e.samples;
  }
  const auto n = static_cast<double>(e.samples);
  e.rms_velocity_per_axis_mps = std::sqrt(sum_v2 / (2.0 * n));
  e.rms_position_per_axis_m = std::sqrt(sum_p2 / (2.0 * n));
  return e;
}

TEST(AlphaBetaGains, DefaultsAreAKalataPair) {
  const AlphaBetaGains g;
  EXPECT_NO_THROW(check_gains(g));
  EXPECT_NEAR(kalata_gains(0.25).beta, 0.035898, 1e-6);
  // At the nominal interval the gains are the nominal ones.
  const AlphaBetaGains at_1s = gains_at(g, 1.0);
  EXPECT_NEAR(at_1s.alpha, 0.25, 1e-12);
  EXPECT_NEAR(at_1s.beta, kalata_gains(0.25).beta, 1e-12);
}

TEST(AlphaBetaGains, ScaleWithTheInterval) {
  const AlphaBetaGains g;
  const AlphaBetaGains short_gap = gains_at(g, 0.1);
  const AlphaBetaGains long_gap = gains_at(g, 5.0);
  EXPECT_LT(short_gap.alpha, 0.05);
  EXPECT_GT(long_gap.alpha, 0.6);
  EXPECT_LT(long_gap.alpha, 1.0);
  // Every interval's pair is itself on Kalata's curve.
  for (const double dt : {0.01, 0.1, 0.5, 2.0, 10.0}) {
    const AlphaBetaGains at = gains_at(g, dt);
    EXPECT_NEAR(at.beta, kalata_gains(at.alpha).beta, 1e-12) << dt;
    // Velocity gain per second, beta / dt, stays bounded on short intervals (no noise blow-up).
    EXPECT_LT(at.beta / dt, 0.5) << dt;
  }
}

TEST(AlphaBetaGains, RejectsPairsOffTheCurve) {
  EXPECT_THROW(check_gains({0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(check_gains({1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(check_gains({0.3, 0.05}), std::invalid_argument);  // Kalata: 0.05336
  EXPECT_THROW(check_gains({0.25, std::nan("")}), std::invalid_argument);
  EXPECT_NO_THROW(check_gains({0.3, 0.0534}));
}

TEST(AlphaBetaFilter, FirstFixInitialisesFromTheReport) {
  const LatLon p{30.0, 114.0};
  const AlphaBetaFilter f(AlphaBetaGains{}, {kT0Ns, p, 8900.0, 200.0, 90.0, -5.0});
  EXPECT_EQ(f.time_ns(), kT0Ns);
  EXPECT_NEAR(simulator::distance_m(f.position(), p), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(f.alt_m(), 8900.0);
  EXPECT_NEAR(f.velocity_enu_mps()[0], 200.0, 1e-9);
  EXPECT_NEAR(f.velocity_enu_mps()[1], 0.0, 1e-9);
  EXPECT_NEAR(f.velocity_enu_mps()[2], -5.0, 1e-12);
  EXPECT_NEAR(f.gs_mps(), 200.0, 1e-9);
  EXPECT_NEAR(f.track_deg(), 90.0, 1e-9);
  EXPECT_EQ(f.updates_since_start(), 0u);
}

TEST(AlphaBetaFilter, ExactFixesOfAStraightFlightAreFollowedExactly) {
  // Without noise the prediction meets every fix: residuals stay at the geometry's error.
  const auto truth = fly({30.0, 114.0}, 60.0, 0.0, regular_times(600.0, 1.0));
  AlphaBetaFilter f(AlphaBetaGains{}, exact_fix(truth.front()));
  for (std::size_t i = 1; i < truth.size(); ++i) f.update(exact_fix(truth[i]));
  EXPECT_LT(velocity_error_mps(f, truth.back()), 0.01);
  EXPECT_LT(simulator::distance_m(f.position(), truth.back().position), 0.1);
  EXPECT_NEAR(f.track_deg(), truth.back().track_deg, 0.01);
  EXPECT_EQ(f.updates_since_start(), 600u);
}

TEST(AlphaBetaFilter, StraightFlightWithAdsbNoiseMeetsTheStatedTolerance) {
  const auto truth = fly({30.0, 114.0}, 60.0, 0.0, regular_times(900.0, 1.0));
  const RunErrors e = run_noisy(truth, 20180601, 60.0);
  RecordProperty("rms_velocity_per_axis_mps", std::to_string(e.rms_velocity_per_axis_mps));
  RecordProperty("max_velocity_mps", std::to_string(e.max_velocity_mps));
  std::printf(
      "straight 1 Hz: velocity rms/axis %.2f max %.2f m/s; position rms/axis %.1f max %.1f m\n",
      e.rms_velocity_per_axis_mps, e.max_velocity_mps, e.rms_position_per_axis_m, e.max_position_m);
  // Theory (steady state): 40 m * sqrt(2 beta^2 / (alpha (4 - 2 alpha - beta))) = 2.18 m/s.
  EXPECT_NEAR(e.rms_velocity_per_axis_mps, 2.18, 0.4);
  EXPECT_LT(e.max_velocity_mps, 12.0);
  EXPECT_LT(e.max_position_m, 100.0);

  // Differencing two fixes (the raw velocity) is 26 times noisier: sqrt(2) * 40 = 56.6 m/s.
  simulator::Rng rng(20180601);
  double sum2 = 0.0;
  FilterFix prev = noisy_fix(truth.front(), rng);
  for (std::size_t i = 1; i < truth.size(); ++i) {
    const FilterFix fix = noisy_fix(truth[i], rng);
    const double d = simulator::distance_m(prev.position, fix.position);
    const double brg = simulator::deg_to_rad(simulator::bearing_deg(prev.position, fix.position));
    const double trk = simulator::deg_to_rad(truth[i].track_deg);
    sum2 += std::pow(d * std::sin(brg) - kGsMps * std::sin(trk), 2) +
            std::pow(d * std::cos(brg) - kGsMps * std::cos(trk), 2);
    prev = fix;
  }
  const double raw_rms = std::sqrt(sum2 / (2.0 * static_cast<double>(truth.size() - 1)));
  std::printf("raw differenced velocity rms/axis %.1f m/s: reduction %.1f\n", raw_rms,
              raw_rms / e.rms_velocity_per_axis_mps);
  EXPECT_NEAR(raw_rms, 56.6, 5.0);
  EXPECT_GT(raw_rms / e.rms_velocity_per_axis_mps, 20.0);
}

TEST(AlphaBetaFilter, IrregularIntervalsMeetTheSameTolerance) {
  simulator::Rng jitter(7);
  std::vector<double> times{0.0};
  while (times.back() < 900.0)
    times.push_back(times.back() + simulator::uniform(jitter, 0.05, 2.0));
  const auto truth = fly({-33.9, 151.2}, 200.0, 0.0, times);
  const RunErrors e = run_noisy(truth, 42, 60.0);
  std::printf("irregular: velocity rms/axis %.2f max %.2f m/s; position rms/axis %.1f max %.1f m\n",
              e.rms_velocity_per_axis_mps, e.max_velocity_mps, e.rms_position_per_axis_m,
              e.max_position_m);
  EXPECT_LT(e.max_velocity_mps, 14.0);
  EXPECT_LT(e.max_position_m, 110.0);
}

TEST(AlphaBetaFilter, ClimbWithQuantisedAltitudes) {
  const auto truth = fly({52.0, 4.0}, 300.0, 10.0, regular_times(300.0, 1.0));
  const RunErrors e = run_noisy(truth, 99, 60.0);
  std::printf("climb: vs max error %.3f m/s\n", e.max_vs_mps);
  EXPECT_LT(e.max_vs_mps, 0.5);
  EXPECT_LT(e.max_velocity_mps, 12.0);
}

TEST(AlphaBetaFilter, RateOneTurnLagsAndRecovers) {
  // 120 s straight, a 90 deg right turn at 3 deg/s (30 s), then straight.
  const auto truth = fly({30.0, 114.0}, 0.0, 0.0, regular_times(400.0, 1.0), 3.0, 120.0, 150.0);
  simulator::Rng rng(3);
  AlphaBetaFilter f(AlphaBetaGains{}, noisy_fix(truth.front(), rng));
  double max_in_turn = 0.0, max_after_recovery = 0.0;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    f.update(noisy_fix(truth[i], rng));
    const double t = truth[i].t_s;
    const double dv = velocity_error_mps(f, truth[i]);
    if (t >= 120.0 && t <= 150.0) max_in_turn = std::max(max_in_turn, dv);
    if (t >= 190.0) max_after_recovery = std::max(max_after_recovery, dv);
  }
  std::printf("turn: max velocity error %.1f m/s in the turn, %.2f from 40 s after roll-out\n",
              max_in_turn, max_after_recovery);
  EXPECT_NEAR(truth.back().track_deg, 90.0, 1.0);  // the truth did turn
  EXPECT_GT(max_in_turn, 50.0);                    // the lag is real (and stated)
  EXPECT_LT(max_in_turn, 95.0);
  EXPECT_LT(max_after_recovery, 12.0);
  EXPECT_NEAR(f.track_deg(), 90.0, 3.0);
}

TEST(AlphaBetaFilter, GapLongerThanTenSecondsReinitialises) {
  const auto before = fly({30.0, 114.0}, 90.0, 0.0, regular_times(60.0, 1.0));
  AlphaBetaFilter f(AlphaBetaGains{}, exact_fix(before.front()));
  for (std::size_t i = 1; i < before.size(); ++i) f.update(exact_fix(before[i]));
  AlphaBetaFilter g = f;
  // After the gap the aircraft reports heading north at 180 m/s from a point 2 km off.
  const LatLon there = simulator::destination(before.back().position, 60.0, 2000.0);
  const std::int64_t t_ns = at_ns(60.0) + kMaxGapNs;
  const FilterFix at_limit{t_ns, there, 9100.0, 180.0, 0.0, 2.0};
  FilterFix past_limit = at_limit;
  past_limit.time_ns = t_ns + 1;

  // Exactly kMaxGapS: still smoothed, so the velocity stays mostly eastward.
  EXPECT_EQ(f.update(at_limit), AlphaBetaFilter::Update::kSmoothed);
  EXPECT_GT(f.velocity_enu_mps()[0], 150.0);
  EXPECT_GT(simulator::distance_m(f.position(), there), 10.0);
  EXPECT_EQ(f.updates_since_start(), 61u);

  // 1 ns more: re-initialised from the fix and its report.
  EXPECT_EQ(g.update(past_limit), AlphaBetaFilter::Update::kReinitialised);
  EXPECT_EQ(g.time_ns(), t_ns + 1);
  EXPECT_LT(simulator::distance_m(g.position(), there), 1e-6);
  EXPECT_DOUBLE_EQ(g.alt_m(), 9100.0);
  EXPECT_NEAR(g.velocity_enu_mps()[0], 0.0, 1e-9);
  EXPECT_NEAR(g.velocity_enu_mps()[1], 180.0, 1e-9);
  EXPECT_DOUBLE_EQ(g.velocity_enu_mps()[2], 2.0);
  EXPECT_EQ(g.updates_since_start(), 0u);

  // And smooths again from there.
  FilterFix next = past_limit;
  next.time_ns += 1'000'000'000;
  next.position = simulator::destination(there, 0.0, 180.0);
  EXPECT_EQ(g.update(next), AlphaBetaFilter::Update::kSmoothed);
  EXPECT_NEAR(g.velocity_enu_mps()[1], 180.0, 0.5);
}

// A feed of 12 s radar scans: with the longest gap set to 15 s each scan is smoothed; with the
// default 10 s each restarts the filter.
TEST(AlphaBetaFilter, TheLongestSmoothedGapIsASetting) {
  const auto scans = fly({30.0, 114.0}, 90.0, 0.0, regular_times(120.0, 12.0));
  AlphaBetaFilter radar(AlphaBetaGains{}, exact_fix(scans.front()), 15.0);
  AlphaBetaFilter hertz(AlphaBetaGains{}, exact_fix(scans.front()));
  for (std::size_t i = 1; i < scans.size(); ++i) {
    EXPECT_EQ(radar.update(exact_fix(scans[i])), AlphaBetaFilter::Update::kSmoothed) << i;
    EXPECT_EQ(hertz.update(exact_fix(scans[i])), AlphaBetaFilter::Update::kReinitialised) << i;
  }
  EXPECT_EQ(radar.updates_since_start(), scans.size() - 1);
}

TEST(AlphaBetaFilterDeathTest, FixNotAfterTheEstimateAborts) {
  AlphaBetaFilter f(AlphaBetaGains{}, {kT0Ns, {30.0, 114.0}, 9000.0, 230.0, 0.0, 0.0});
  EXPECT_DEATH(f.update({kT0Ns, {30.0, 114.0}, 9000.0, 230.0, 0.0, 0.0}), "not after");
}

}  // namespace
}  // namespace atc::service
