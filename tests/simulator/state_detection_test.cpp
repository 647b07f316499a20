// State-based conflict detection against closed forms, boundary geometry and brute force.
#include "atc/simulator/state_detection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "all_pairs.hpp"
#include "atc/simulator/random.hpp"
#include "atc/simulator/units.hpp"

namespace atc::simulator {
namespace {

constexpr double kMetre = 1.0;
constexpr double kTenthS = 0.1;
constexpr double kExactS = 1e-6;

StateVector state(LatLon p, double track_deg, double gs_mps, double alt_m, double vs_mps = 0.0,
                  double quantum_m = 0.0, double t_s = 0.0) {
  return {t_s, p, alt_m, quantum_m, gs_mps, track_deg, vs_mps};
}

/// On the equator the two aircraft at longitudes -lon and +lon are exactly symmetric in ECEF:
/// their distance is 2 y(lon), computed here the way the detector computes it.
double equator_chord_m(double lon_deg) {
  return to_ecef({0.0, lon_deg}, 0.0)[1] - to_ecef({0.0, -lon_deg}, 0.0)[1];
}
double equator_lon_for_chord_deg(double chord_m) {
  return rad_to_deg(std::asin(0.5 * chord_m / kWgs84A));
}

TEST(StateDetection, ExactlyAtTheMinimumInFormationIsSeparated) {
  const double lon = equator_lon_for_chord_deg(10000.0);
  const SeparationMinima at_chord{equator_chord_m(lon), 300.0};
  const StateVector a = state({0.0, -lon}, 0.0, 230.0, 9000.0);
  const StateVector b = state({0.0, lon}, 0.0, 230.0, 9000.0);
  const PairSeparation r = analyze_state_pair(a, b, 0.0, 600.0, at_chord);
  EXPECT_FALSE(r.loss.has_value());
  ASSERT_TRUE(r.min_h_m.has_value());
  EXPECT_NEAR(*r.min_h_m, at_chord.horizontal_m, 1e-6);
  EXPECT_FALSE(r.min_v_m.has_value());
  // One millimetre more minimum: in loss over the whole horizon, closest at its start.
  const PairSeparation in =
      analyze_state_pair(a, b, 0.0, 600.0, {at_chord.horizontal_m + 1e-3, 300.0});
  ASSERT_TRUE(in.loss.has_value());
  EXPECT_NEAR(in.loss->los_t_s, 0.0, kExactS);
  EXPECT_NEAR(in.loss->los_end_t_s, 600.0, kExactS);
  EXPECT_NEAR(in.loss->cpa_t_s, 0.0, kExactS);
  EXPECT_EQ(in.loss->category, Category::kSame);
}

TEST(StateDetection, FormationAt9999MetresIsInLossAtTenKilometresIsNot) {
  const double lon_in = equator_lon_for_chord_deg(9999.0);
  EXPECT_TRUE(analyze_state_pair(state({0.0, -lon_in}, 0.0, 230.0, 9000.0),
                                 state({0.0, lon_in}, 0.0, 230.0, 9000.0), 0.0)
                  .loss.has_value());
  const double lon_out = equator_lon_for_chord_deg(10001.0);
  EXPECT_FALSE(analyze_state_pair(state({0.0, -lon_out}, 0.0, 230.0, 9000.0),
                                  state({0.0, lon_out}, 0.0, 230.0, 9000.0), 0.0)
                   .loss.has_value());
}

TEST(StateDetection, TangentRelativePathIsSeparatedNearTangentMatchesClosedForm) {
  // Overtaking on parallel meridians whose chord is the minimum: the relative path runs along
  // the circle's tangent. A (250 m/s) draws abeam of B (200 m/s) at t = 0; window from -100 s.
  const double lon = equator_lon_for_chord_deg(10000.0);
  const double h = equator_chord_m(lon);
  const StateVector a = state({0.0, -lon}, 0.0, 250.0, 9000.0);
  const StateVector b = state({0.0, lon}, 0.0, 200.0, 9000.0);
  const PairSeparation tangent = analyze_state_pair(a, b, -100.0, 600.0, {h, 300.0});
  EXPECT_FALSE(tangent.loss.has_value());
  ASSERT_TRUE(tangent.min_h_m.has_value());
  EXPECT_NEAR(*tangent.min_h_m, h, 1e-6);

  const double h_in = h + 1.0;
  const PairSeparation r = analyze_state_pair(a, b, -100.0, 600.0, {h_in, 300.0});
  ASSERT_TRUE(r.loss.has_value());
  const double half_s = std::sqrt(h_in * h_in - h * h) / 50.0;  // 2.83 s
  EXPECT_NEAR(r.loss->los_t_s, -half_s, 1e-6);
  EXPECT_NEAR(r.loss->los_end_t_s, half_s, 1e-6);
  EXPECT_NEAR(r.loss->cpa_t_s, 0.0, 1e-6);
  EXPECT_NEAR(r.loss->cpa_h_m, h, 1e-6);
  EXPECT_EQ(r.loss->category, Category::kSame);
}

TEST(StateDetection, ExactlyThreeHundredMetresVerticalIsSeparated) {
  const double lon = equator_lon_for_chord_deg(2000.0);
  const StateVector a = state({0.0, -lon}, 0.0, 230.0, 9000.0);
  const PairSeparation r = analyze_state_pair(a, state({0.0, lon}, 0.0, 230.0, 9300.0), 0.0);
  EXPECT_FALSE(r.loss.has_value());
  ASSERT_TRUE(r.min_v_m.has_value());
  EXPECT_NEAR(*r.min_v_m, 300.0, 1e-9);
  EXPECT_FALSE(r.min_h_m.has_value());
  EXPECT_TRUE(analyze_state_pair(a, state({0.0, lon}, 0.0, 230.0, 9299.9), 0.0).loss.has_value());
}

TEST(StateDetection, OppositeVerticalRatesCrossTheLevelBand) {
  const double lon = equator_lon_for_chord_deg(2000.0);
  const StateVector a = state({0.0, -lon}, 0.0, 230.0, 9500.0, -2.0);
  const StateVector b = state({0.0, lon}, 0.0, 230.0, 8500.0, 2.0);
  const PairSeparation r = analyze_state_pair(a, b, 0.0);
  ASSERT_TRUE(r.loss.has_value());
  EXPECT_NEAR(r.loss->los_t_s, 175.0, kTenthS);
  EXPECT_NEAR(r.loss->los_end_t_s, 325.0, kTenthS);
  EXPECT_NEAR(r.loss->cpa_t_s, 175.0, kTenthS);
  EXPECT_NEAR(r.loss->cpa_v_m, 300.0, 1e-6);
  EXPECT_NEAR(r.loss->los_alt_m, 9000.0, 1e-6);
  EXPECT_NEAR(*r.min_v_m, 0.0, 1e-9);
}

TEST(StateDetection, ModeCQuantumSeparatesAdjacentFeetLevelsReported975FtApart) {
  const double lon = equator_lon_for_chord_deg(2000.0);
  const double fl330 = fl_to_m(330), mode_c = ft_to_m(100);
  const StateVector a = state({0.0, -lon}, 90.0, 230.0, fl330 + ft_to_m(975), 0.0, mode_c);
  const StateVector b = state({0.0, lon}, 90.0, 230.0, fl330, 0.0, mode_c);
  EXPECT_FALSE(analyze_state_pair(a, b, 0.0).loss.has_value());
  StateVector a_exact = a, b_exact = b;
  a_exact.alt_quantum_m = b_exact.alt_quantum_m = 0.0;
  EXPECT_TRUE(analyze_state_pair(a_exact, b_exact, 0.0).loss.has_value());
}

// Europe's minima (5 NM, 1000 ft), 25 ft reports: adjacent levels read 900 ft apart are a loss
// by the quantised threshold alone (975 ft) and separated with a 100 ft altimetry tolerance
// (875 ft); a pair 600 ft apart is a loss either way (docs/ICD.md "Separation").
TEST(StateDetection, TheAltimetryToleranceSeparatesAdjacentLevelsReportedNearerThanTheyAre) {
  const double lon = equator_lon_for_chord_deg(2000.0);
  const double fl380 = fl_to_m(380), mode_s = ft_to_m(25);
  const StateVector b = state({0.0, lon}, 90.0, 230.0, fl380, 0.0, mode_s);
  const StateVector a900 = state({0.0, -lon}, 90.0, 230.0, fl380 + ft_to_m(900), 0.0, mode_s);
  const StateVector a600 = state({0.0, -lon}, 90.0, 230.0, fl380 + ft_to_m(600), 0.0, mode_s);
  const SeparationMinima europe{9260.0, ft_to_m(1000), 0.0};
  const SeparationMinima tolerant{9260.0, ft_to_m(1000), ft_to_m(100)};
  EXPECT_TRUE(analyze_state_pair(a900, b, 0.0, 600.0, europe).loss.has_value());
  EXPECT_FALSE(analyze_state_pair(a900, b, 0.0, 600.0, tolerant).loss.has_value());
  EXPECT_TRUE(analyze_state_pair(a600, b, 0.0, 600.0, tolerant).loss.has_value());
  EXPECT_NEAR(vertical_threshold_m(tolerant, mode_s, mode_s), ft_to_m(875), 1e-9);
}

TEST(StateDetection, AlreadyInLossAtStartHeadOnAlongTheEquator) {
  const double lon = equator_lon_for_chord_deg(5000.0);
  const double gs = 250.0;
  const StateVector a = state({0.0, -lon}, 90.0, gs, 9000.0);
  const StateVector b = state({0.0, lon}, 270.0, gs, 9000.0);
  const PairSeparation r = analyze_state_pair(a, b, 0.0);
  ASSERT_TRUE(r.loss.has_value());
  // Both lines lie in the equatorial plane; relative motion is along ECEF y.
  const double dy0 = -equator_chord_m(lon), vy = 2.0 * gs * std::cos(deg_to_rad(lon));
  EXPECT_NEAR(r.loss->los_t_s, 0.0, kExactS);
  EXPECT_NEAR(r.loss->los_end_t_s, (10000.0 - dy0) / vy, kTenthS);
  EXPECT_NEAR(r.loss->cpa_t_s, -dy0 / vy, kTenthS);
  EXPECT_NEAR(r.loss->cpa_h_m, 0.0, kMetre);
  EXPECT_NEAR(r.loss->los_position.lon_deg, 0.0, 1e-9);
}

TEST(StateDetection, StatesAreProjectedFromTheirOwnTimesAndTheHorizonClips) {
  // Head-on with closest approach 300 s after t_from = 100 s; B's state is 20 s old.
  const LocalFrame frame({40.0, -3.0});
  double h = 0.0;
  const StateVector a =
      state(frame.to_geodetic({-75000.0, 0.0, 0.0}, &h), 90.0, 250.0, 9000.0, 0.0, 0.0, 100.0);
  const StateVector b_now =
      state(frame.to_geodetic({80000.0, 2000.0, 0.0}, &h), 270.0, 250.0, 9000.0, 0.0, 0.0, 80.0);
  const PairSeparation r = analyze_state_pair(a, b_now, 100.0);
  ASSERT_TRUE(r.loss.has_value());
  EXPECT_NEAR(r.loss->cpa_t_s, 400.0, 1.0);
  // The same encounter over a horizon that ends inside the loss.
  const PairSeparation cut = analyze_state_pair(a, b_now, 100.0, 300.0);
  ASSERT_TRUE(cut.loss.has_value());
  EXPECT_NEAR(cut.loss->los_t_s, r.loss->los_t_s, 1e-9);
  EXPECT_NEAR(cut.loss->los_end_t_s, 400.0, 1e-9);
  // A horizon that ends before the loss.
  EXPECT_FALSE(analyze_state_pair(a, b_now, 100.0, 250.0).loss.has_value());
  // Starting later on the same lines changes nothing but the window.
  const PairSeparation later = analyze_state_pair(a, b_now, 200.0, 500.0);
  ASSERT_TRUE(later.loss.has_value());
  EXPECT_NEAR(later.loss->los_t_s, r.loss->los_t_s, 1e-6);
  EXPECT_NEAR(later.loss->cpa_t_s, r.loss->cpa_t_s, 1e-6);
  EXPECT_NEAR(later.loss->cpa_h_m, r.loss->cpa_h_m, 1e-6);
}

struct Encounter {
  const char* name;
  double ea, na, vea, vna;  // ENU position at t = 0 (m) and velocity (m/s) in the plane
  double eb, nb, veb, vnb;
};

/// A state at `start` (ENU) aimed along the geodesic through the plane point it reaches at
/// t = 120 s, at the speed that gets it there.
StateVector aimed(const LocalFrame& frame, double e, double n, double ve, double vn, double alt) {
  double h = 0.0;
  const LatLon start = frame.to_geodetic({e, n, 0.0}, &h);
  const LatLon target = frame.to_geodetic({e + 120.0 * ve, n + 120.0 * vn, 0.0}, &h);
  return state(start, bearing_deg(start, target), distance_m(start, target) / 120.0, alt);
}

TEST(StateDetection, AgreesWithClosedFormCpaOfStraightLineEncounters) {
  const LocalFrame frame({47.0, 8.0});
  const Encounter cases[] = {
      {"crossing", -30000, 0, 250, 0, 2000, -26400, 0, 220},
      {"head-on offset", -30000, 0, 250, 0, 27600, 4000, -230, 0},
      {"converging 30 deg", -30000, 0, 250, 0, -25980, -12000, 216.5, 125},
      {"oblique", -20000, 20000, 170, -170, 26400, 3600, -220, -30},
  };
  for (const Encounter& c : cases) {
    SCOPED_TRACE(c.name);
    const StateVector a = aimed(frame, c.ea, c.na, c.vea, c.vna, 10000);
    const StateVector b = aimed(frame, c.eb, c.nb, c.veb, c.vnb, 10000);
    const double px = c.ea - c.eb, py = c.na - c.nb, vx = c.vea - c.veb, vy = c.vna - c.vnb;
    const double qa = vx * vx + vy * vy, qb = px * vx + py * vy;
    const double t_cpa = -qb / qa, d_cpa = std::hypot(px + vx * t_cpa, py + vy * t_cpa);
    const double half = std::sqrt((1e8 - d_cpa * d_cpa) / qa);
    ASSERT_GT(t_cpa - half, 0.0);
    const PairSeparation r = analyze_state_pair(a, b, 0.0, 600.0);
    ASSERT_TRUE(r.loss.has_value());
    EXPECT_NEAR(r.loss->cpa_t_s, t_cpa, kTenthS);
    EXPECT_NEAR(r.loss->cpa_h_m, d_cpa, kMetre);
    EXPECT_NEAR(r.loss->los_t_s, t_cpa - half, kTenthS);
    EXPECT_NEAR(r.loss->los_end_t_s, t_cpa + half, kTenthS);
    EXPECT_NEAR(*r.min_h_m, d_cpa, kMetre);
  }
}

std::vector<StateVector> random_states(Rng& rng, int n, double box_m) {
  const LocalFrame frame({35.0, 100.0});
  std::vector<StateVector> states;
  for (int i = 0; i < n; ++i) {
    double h = 0.0;
    const LatLon p = frame.to_geodetic(
        {uniform(rng, -box_m / 2, box_m / 2), uniform(rng, -box_m / 2, box_m / 2), 0.0}, &h);
    const double vs = uniform(rng, 0, 1) < 0.3 ? uniform(rng, -12, 12) : 0.0;
    states.push_back(state(p, uniform(rng, 0, 360), uniform(rng, 200, 250),
                           uniform(rng, fl_to_m(200), fl_to_m(400)), vs,
                           i % 4 == 0 ? ft_to_m(25) : 0.0, -uniform(rng, 0, 5)));
  }
  return states;
}

TEST(StateDetection, SymmetricInTheTwoAircraft) {
  Rng rng(41);
  const std::vector<StateVector> states = random_states(rng, 80, 150000);
  int losses = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    for (std::size_t j = i + 1; j < states.size(); ++j) {
      const PairSeparation ab = analyze_state_pair(states[i], states[j], 0.0);
      const PairSeparation ba = analyze_state_pair(states[j], states[i], 0.0);
      ASSERT_EQ(ab.loss.has_value(), ba.loss.has_value());
      ASSERT_EQ(ab.min_h_m.has_value(), ba.min_h_m.has_value());
      ASSERT_EQ(ab.min_v_m.has_value(), ba.min_v_m.has_value());
      if (ab.min_h_m) {
        EXPECT_NEAR(*ab.min_h_m, *ba.min_h_m, 1e-6);
      }
      if (ab.min_v_m) {
        EXPECT_NEAR(*ab.min_v_m, *ba.min_v_m, 1e-6);
      }
      if (!ab.loss) continue;
      ++losses;
      EXPECT_NEAR(ab.loss->los_t_s, ba.loss->los_t_s, 1e-9);
      EXPECT_NEAR(ab.loss->los_end_t_s, ba.loss->los_end_t_s, 1e-9);
      EXPECT_NEAR(ab.loss->cpa_t_s, ba.loss->cpa_t_s, 1e-9);
      EXPECT_NEAR(ab.loss->cpa_h_m, ba.loss->cpa_h_m, 1e-6);
      EXPECT_EQ(ab.loss->category, ba.loss->category);
    }
  }
  EXPECT_GT(losses, 5);
}

TEST(StateDetection, SpatialIndexFindsTheSameConflictsAsAllPairs) {
  Rng rng(43);
  const std::vector<StateVector> states = random_states(rng, 600, 400000);
  const std::vector<PairConflict> brute = test::all_pairs_in_loss(
      states.size(),
      [&](std::size_t i, std::size_t j) { return analyze_state_pair(states[i], states[j], 0.0); });
  EXPECT_GT(brute.size(), 50u);
  test::expect_same_conflicts(detect_state_conflicts(states, 0.0), brute);
}

}  // namespace
}  // namespace atc::simulator
