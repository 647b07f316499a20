// Per-track alpha-beta tracker: smoothed position and velocity from surveillance fixes.
#pragma once

#include <cstdint>

#include "atc/simulator/geodesy.hpp"

namespace atc::service {

/// The filter's gains at the nominal interval of 1 s (ADS-B at 1 Hz).
///
/// They must be a steady-state Kalman pair (Kalata 1984, "The tracking index"):
/// beta = 2 (1 - sqrt(1 - alpha))^2, which check_gains() verifies to 0.5 %. The pair fixes the
/// tracking index lambda = beta / sqrt(1 - alpha) at 1 s; for another interval dt the index is
/// lambda dt^2 and both gains follow from it by Kalata's relations. A fixed beta / dt instead
/// would turn 40 m of noise on a fix 0.05 s after the previous one into a 29 m/s velocity jump
/// (with intervals drawn from 0.05 to 2 s: 159 m/s worst error instead of 12.5 m/s).
///
/// Why alpha 0.25: with sigma 40 m of position noise per axis at 1 Hz the steady-state velocity
/// noise is sigma sqrt(2 beta^2 / (alpha (4 - 2 alpha - beta))) = 2.18 m/s per axis (measured
/// 2.18 m/s, mean over 50 seeds), 26 times less than differencing two fixes (56.6 m/s), and about
/// what ADS-B reports of its own velocity (gs sigma 1 m/s; track sigma 0.5 deg is 2 m/s across
/// track at 230 m/s). The price is lag in manoeuvres: the velocity follows a change with a time
/// constant of about alpha / beta = 7 s. Measured over 50 seeds (noise RMS per axis / worst lag
/// in a rate-one turn): alpha 0.15: 0.93 / 148 m/s; 0.2: 1.49 / 111; 0.25: 2.18 / 90;
/// 0.3: 3.01 / 76; 0.4: 5.17 / 61.
struct AlphaBetaGains {
  double alpha = 0.25;   ///< position gain at 1 s, in (0, 1)
  double beta = 0.0359;  ///< velocity gain at 1 s: 2 (1 - sqrt(1 - alpha))^2 = 0.035898
};

/// The steady-state pair for a given alpha in (0, 1): beta = 2 (1 - sqrt(1 - alpha))^2.
AlphaBetaGains kalata_gains(double alpha) noexcept;

/// Throws std::invalid_argument naming the field when alpha is outside (0, 1) or beta is not
/// Kalata's beta for it within 0.5 % (a configuration error, found at start-up).
void check_gains(const AlphaBetaGains& gains);

/// The gains used for an interval of dt_s seconds (dt_s > 0; check_gains(nominal) passes).
AlphaBetaGains gains_at(const AlphaBetaGains& nominal, double dt_s) noexcept;

/// The default longest gap between fixes that is smoothed, data seconds; a longer one
/// re-initialises the filter from the new fix: nine lost 1 Hz ADS-B reports, while one scan of a
/// terminal (4-5 s) or en-route (up to 10 s) radar is still smoothed. After a longer gap the
/// smoothed velocity may be far off (a turn flown in the gap), while the reported ground speed
/// and track are good to 1-2 m/s. A feed of 12 s scans sets more (input.filter_max_gap_s).
inline constexpr double kMaxGapS = 10.0;
inline constexpr auto kMaxGapNs = static_cast<std::int64_t>(kMaxGapS * 1e9);

/// One surveillance fix as the filter uses it.
struct FilterFix {
  std::int64_t time_ns = 0;    ///< data time, ns since the Unix epoch
  simulator::LatLon position;  ///< WGS-84, degrees
  double alt_m = 0.0;          ///< pressure altitude, m
  double gs_mps = 0.0;         ///< reported ground speed, m/s (used to initialise only)
  double track_deg = 0.0;      ///< reported true track, degrees (used to initialise only)
  double vs_mps = 0.0;         ///< reported vertical speed, m/s, + up (used to initialise only)
};

/// An alpha-beta tracker of one aircraft: horizontal position and velocity in a local
/// east-north-up frame, altitude and vertical speed, for irregular intervals between fixes.
///
/// Frame: the state lives in the simulator's LocalFrame tangent at the current estimate (at its
/// altitude, so that east/north metres are metres at the aircraft, as ground speed is). The frame
/// is re-anchored at the new estimate after every update and the velocity carried over into it
/// exactly (through ECEF), so the frame never gets far from the aircraft: the flat-frame error
/// stays below a millimetre and the velocity is always east/north at the estimated position.
///
/// First fix and gaps: the position comes from the fix, the velocity from its reported
/// gs/track/vs; the same happens when a fix is more than the longest gap (kMaxGapS unless
/// given) after the previous one.
///
/// Tolerances with the default gains, 230 m/s at 9,000 m and ADS-B-like noise (sigma 40 m per
/// axis, altitudes in 25 ft steps, gs sigma 1 m/s, track sigma 0.5 deg; std::mt19937_64 seeds),
/// the worst of 50 seeds in brackets; alpha_beta_filter_test checks them with one fixed seed:
/// - straight and level at 1 Hz, from 60 s on: the horizontal velocity is within 12 m/s of the
///   truth at every fix (10.0), RMS 2.2 m/s per axis; the position within 100 m (92);
/// - the same with intervals drawn uniformly from 0.05 to 2 s: within 14 m/s (12.5), 110 m (98);
/// - climbing at 10 m/s: the vertical speed within 0.5 m/s;
/// - a rate-one turn (3 deg/s, 12 m/s^2 at 230 m/s): the velocity lags by up to 95 m/s (90),
///   about 22 deg of track, and is within 12 m/s of the truth again 40 s after roll-out (11.5).
///   Where the reported ground speed and track are good (ADS-B), they are the better velocity in
///   a manoeuvre; this filter smooths positions only.
///
/// Not thread-safe; value type. The hot path (update) is noexcept and allocation-free.
class AlphaBetaFilter {
 public:
  /// What an update did with the fix.
  enum class Update {
    kSmoothed,       ///< the fix was blended with the prediction
    kReinitialised,  ///< gap longer than the longest smoothed: the state restarted from the fix
  };

  /// Starts from `first`; a gap over `max_gap_s` (data s, > 0) re-initialises it. Precondition:
  /// check_gains(gains) passes (aborts otherwise).
  AlphaBetaFilter(const AlphaBetaGains& gains, const FilterFix& first,
                  double max_gap_s = kMaxGapS) noexcept;

  /// Predicts to fix.time_ns and blends the fix in, or re-initialises after a long gap.
  /// Precondition: fix.time_ns > time_ns() (aborts otherwise; the track picture rejects
  /// duplicates and times that run backwards before they get here).
  Update update(const FilterFix& fix) noexcept;

  /// Data time of the estimate (that of the last fix), ns since the Unix epoch.
  std::int64_t time_ns() const noexcept { return time_ns_; }
  /// Estimated position, WGS-84 degrees.
  simulator::LatLon position() const noexcept { return frame_.origin(); }
  /// Estimated pressure altitude, m.
  double alt_m() const noexcept { return alt_m_; }
  /// Estimated velocity, m/s: east, north (in the frame tangent at position()) and up.
  simulator::Enu velocity_enu_mps() const noexcept { return {east_mps_, north_mps_, up_mps_}; }
  /// Estimated ground speed, m/s.
  double gs_mps() const noexcept;
  /// Estimated true track, degrees in [0, 360).
  double track_deg() const noexcept;
  /// Fixes blended in since the last (re-)initialisation.
  std::uint64_t updates_since_start() const noexcept { return updates_; }

 private:
  void start(const FilterFix& fix) noexcept;

  AlphaBetaGains gains_;
  std::uint64_t max_gap_ns_ = static_cast<std::uint64_t>(kMaxGapNs);
  simulator::LocalFrame frame_;  ///< tangent at the estimate, at its altitude
  std::int64_t time_ns_ = 0;
  double alt_m_ = 0.0;
  double east_mps_ = 0.0;
  double north_mps_ = 0.0;
  double up_mps_ = 0.0;
  std::uint64_t updates_ = 0;
};

}  // namespace atc::service
