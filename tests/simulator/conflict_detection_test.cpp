// Trajectory-based conflict detection against closed forms, boundary geometry and brute force.
#include "atc/simulator/conflict_detection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "all_pairs.hpp"
#include "atc/simulator/random.hpp"
#include "atc/simulator/separation_check.hpp"
#include "atc/simulator/spatial_index.hpp"
#include "atc/simulator/units.hpp"

namespace atc::simulator {
namespace {

constexpr double kDt = 5.0;
constexpr double kMetre = 1.0;    // position tolerance against closed forms
constexpr double kTenthS = 0.1;   // time tolerance against closed forms
constexpr double kExactM = 1e-6;  // where the geometry is exact in binary
constexpr double kExactS = 1e-6;

/// A straight trajectory in the tangent plane x = a at (0 N, 0 E): ECEF y is east, z north, so
/// positions given in whole metres give exactly representable distances (exact boundaries).
Trajectory flat_line(const std::string& id, double t0_s, int n, double east0_m, double north0_m,
                     double ve_mps, double vn_mps, double alt0_m, double vs_mps,
                     double quantum_m = 0.0) {
  Trajectory t{id, quantum_m, t0_s, kDt, {}};
  for (int k = 0; k < n; ++k) {
    const double ts = t0_s + kDt * k;
    TrajectorySample s;
    s.t_s = ts;
    s.surface = {kWgs84A, east0_m + ve_mps * ts, north0_m + vn_mps * ts};
    s.position = to_geodetic(s.surface, nullptr);
    s.alt_m = alt0_m + vs_mps * ts;
    s.gs_mps = std::hypot(ve_mps, vn_mps);
    s.track_deg = wrap_360(rad_to_deg(std::atan2(ve_mps, vn_mps)));
    s.vs_mps = vs_mps;
    t.samples.push_back(s);
  }
  return t;
}

/// A straight line p0 + v t (ENU of `frame`, m) flown at 5 s samples, built with make_sample on
/// the ellipsoid below the plane.
Trajectory frame_line(const LocalFrame& frame, const std::string& id, double t0_s, int n,
                      double e0_m, double n0_m, double ve_mps, double vn_mps, double alt_m) {
  Trajectory t{id, 0.0, t0_s, kDt, {}};
  for (int k = 0; k < n; ++k) {
    const double ts = t0_s + kDt * k;
    double h = 0.0;
    const LatLon p = frame.to_geodetic({e0_m + ve_mps * ts, n0_m + vn_mps * ts, 0.0}, &h);
    t.samples.push_back(make_sample(ts, p, alt_m, std::hypot(ve_mps, vn_mps),
                                    wrap_360(rad_to_deg(std::atan2(ve_mps, vn_mps))), 0.0));
  }
  return t;
}

/// Closed-form 2-D encounter of relative position p0 + v t against the 10 km minimum.
struct ClosedForm {
  double t_cpa_s, d_cpa_m, t_in_s, t_out_s;
};
ClosedForm closed_form(double px, double py, double vx, double vy, double h_m = 10000.0) {
  const double a = vx * vx + vy * vy, b = px * vx + py * vy, c = px * px + py * py - h_m * h_m;
  const double t_cpa = -b / a;
  const double disc = std::sqrt(b * b - a * c);
  return {t_cpa, std::hypot(px + vx * t_cpa, py + vy * t_cpa), (-b - disc) / a, (-b + disc) / a};
}

TEST(ConflictDetection, ExactlyTenKilometresAbeamInFormationIsSeparated) {
  const Trajectory a = flat_line("A", 0, 121, 0, 0, 250, 0, 9000, 0);
  const Trajectory b = flat_line("B", 0, 121, 0, 10000, 250, 0, 9000, 0);
  const PairSeparation r = analyze_pair(a, b, 0, 600);
  EXPECT_FALSE(r.loss.has_value());
  EXPECT_FALSE(any_loss(a, b, 0, 600));
  ASSERT_TRUE(r.min_h_m.has_value());
  EXPECT_NEAR(*r.min_h_m, 10000.0, kExactM);
  EXPECT_FALSE(r.min_v_m.has_value());  // never horizontally within
}

TEST(ConflictDetection, ExactlyTenKilometresDiagonalInFormationIsSeparated) {
  // 6 km east and 8 km north: exactly 10 km, and no single axis clears it (the quadratic decides).
  const Trajectory a = flat_line("A", 0, 121, 0, 0, 200, 150, 9000, 0);
  const Trajectory b = flat_line("B", 0, 121, 6000, 8000, 200, 150, 9000, 0);
  EXPECT_FALSE(analyze_pair(a, b, 0, 600).loss.has_value());
  EXPECT_FALSE(any_loss(a, b, 0, 600));
  const Trajectory b_in = flat_line("B", 0, 121, 6000, 7999, 200, 150, 9000, 0);
  EXPECT_TRUE(analyze_pair(a, b_in, 0, 600).loss.has_value());
  EXPECT_TRUE(any_loss(a, b_in, 0, 600));
}

TEST(ConflictDetection, FormationInsideIsOneLossOverTheWholeWindow) {
  const Trajectory a = flat_line("A", 0, 121, 0, 0, 250, 0, 9000, 0);
  const Trajectory b = flat_line("B", 0, 121, 0, 9999, 250, 0, 9000, 0);
  const PairSeparation r = analyze_pair(a, b, 20, 580);
  ASSERT_TRUE(r.loss.has_value());
  EXPECT_NEAR(r.loss->los_t_s, 20.0, kExactS);
  EXPECT_NEAR(r.loss->los_end_t_s, 580.0, kExactS);
  EXPECT_NEAR(r.loss->cpa_t_s, 20.0, kExactS);  // constant distance: the earliest instant
  EXPECT_NEAR(r.loss->cpa_h_m, 9999.0, kExactM);
  EXPECT_NEAR(r.loss->cpa_v_m, 0.0, kExactM);
  EXPECT_EQ(r.loss->category, Category::kSame);
  EXPECT_TRUE(any_loss(a, b, 20, 580));
}

TEST(ConflictDetection, FormationFarOutsideHasNoLoss) {
  const Trajectory a = flat_line("A", 0, 121, 0, 0, 250, 0, 9000, 0);
  const Trajectory b = flat_line("B", 0, 121, 0, 25000, 250, 0, 9000, 0);
  EXPECT_FALSE(analyze_pair(a, b, 0, 600).loss.has_value());
  EXPECT_FALSE(any_loss(a, b, 0, 600));
}

TEST(ConflictDetection, ParallelOvertakingAtTenKilometresIsSeparatedAt9999IsNot) {
  // The relative path runs along the 10 km line: tangent to the circle for its whole length.
  const Trajectory a = flat_line("A", 0, 121, -20000, 0, 250, 0, 9000, 0);
  const Trajectory b_at = flat_line("B", 0, 121, 0, 10000, 200, 0, 9000, 0);
  EXPECT_FALSE(analyze_pair(a, b_at, 0, 600).loss.has_value());
  EXPECT_FALSE(any_loss(a, b_at, 0, 600));

  const Trajectory b_in = flat_line("B", 0, 121, 0, 9999, 200, 0, 9000, 0);
  const PairSeparation r = analyze_pair(a, b_in, 0, 600);
  ASSERT_TRUE(r.loss.has_value());
  const ClosedForm cf = closed_form(-20000, -9999, 50, 0);
  EXPECT_NEAR(r.loss->los_t_s, cf.t_in_s, kTenthS);
  EXPECT_NEAR(r.loss->los_end_t_s, cf.t_out_s, kTenthS);
  EXPECT_NEAR(r.loss->cpa_t_s, cf.t_cpa_s, kTenthS);
  EXPECT_NEAR(r.loss->cpa_h_m, 9999.0, kExactM);
}

TEST(ConflictDetection, TangentHeadOnPathIsSeparatedNearTangentIsBrief) {
  const Trajectory a = flat_line("A", 0, 121, -75000, 0, 250, 0, 9000, 0);
  const Trajectory b = flat_line("B", 0, 121, 75000, 10000, -250, 0, 9000, 0);
  const PairSeparation tangent = analyze_pair(a, b, 0, 600);
  EXPECT_FALSE(tangent.loss.has_value());
  EXPECT_FALSE(any_loss(a, b, 0, 600));
  ASSERT_TRUE(tangent.min_h_m.has_value());
  EXPECT_NEAR(*tangent.min_h_m, 10000.0, kExactM);

  const Trajectory b_in = flat_line("B", 0, 121, 75000, 9999, -250, 0, 9000, 0);
  const PairSeparation r = analyze_pair(a, b_in, 0, 600);
  ASSERT_TRUE(r.loss.has_value());
  const double half_s = std::sqrt(10000.0 * 10000.0 - 9999.0 * 9999.0) / 500.0;  // 0.283 s
  EXPECT_NEAR(r.loss->los_t_s, 300.0 - half_s, 1e-6);
  EXPECT_NEAR(r.loss->los_end_t_s, 300.0 + half_s, 1e-6);
  EXPECT_NEAR(r.loss->cpa_t_s, 300.0, 1e-6);
  EXPECT_NEAR(r.loss->cpa_h_m, 9999.0, kExactM);
  EXPECT_EQ(r.loss->category, Category::kReciprocal);
}

TEST(ConflictDetection, ExactlyThreeHundredMetresVerticalIsSeparated) {
  const Trajectory a = flat_line("A", 0, 121, -75000, 0, 250, 0, 9000, 0);
  const Trajectory b_at = flat_line("B", 0, 121, 75000, 0, -250, 0, 9300, 0);
  const PairSeparation r = analyze_pair(a, b_at, 0, 600);
  EXPECT_FALSE(r.loss.has_value());
  EXPECT_FALSE(any_loss(a, b_at, 0, 600));
  ASSERT_TRUE(r.min_v_m.has_value());
  EXPECT_NEAR(*r.min_v_m, 300.0, kExactM);
  EXPECT_FALSE(r.min_h_m.has_value());  // never vertically within

  const Trajectory b_in = flat_line("B", 0, 121, 75000, 0, -250, 0, 9299.5, 0);
  EXPECT_TRUE(analyze_pair(a, b_in, 0, 600).loss.has_value());
  EXPECT_TRUE(any_loss(a, b_in, 0, 600));
}

TEST(ConflictDetection, OppositeVerticalRatesCrossTheLevelBand) {
  // Co-located in formation; A descends at 2 m/s from 1000 m above B, B climbs at 2 m/s:
  // dh = 1000 - 4 t is within 300 m for 175 s < t < 325 s.
  const Trajectory a = flat_line("A", 0, 121, 0, 0, 250, 0, 9500, -2);
  const Trajectory b = flat_line("B", 0, 121, 0, 3000, 250, 0, 8500, 2);
  const PairSeparation r = analyze_pair(a, b, 0, 600);
  ASSERT_TRUE(r.loss.has_value());
  EXPECT_NEAR(r.loss->los_t_s, 175.0, kTenthS);
  EXPECT_NEAR(r.loss->los_end_t_s, 325.0, kTenthS);
  EXPECT_NEAR(r.loss->cpa_t_s, 175.0, kTenthS);
  EXPECT_NEAR(r.loss->cpa_v_m, 300.0, 1e-3);
  EXPECT_NEAR(r.loss->los_alt_m, 9000.0 - 0.0, 1e-3);
  ASSERT_TRUE(r.min_v_m.has_value());
  EXPECT_NEAR(*r.min_v_m, 0.0, kExactM);
  EXPECT_NEAR(*r.min_h_m, 3000.0, kExactM);

  // The same rates in a head-on encounter whose horizontal CPA (t = 250 s) is also the level
  // crossing: closest approach 2 km horizontally, 0 m vertically.
  const Trajectory c = flat_line("C", 0, 121, -62500, 0, 250, 0, 9500, -2);
  const Trajectory d = flat_line("D", 0, 121, 62500, 2000, -250, 0, 8500, 2);
  const PairSeparation s = analyze_pair(c, d, 0, 600);
  ASSERT_TRUE(s.loss.has_value());
  const ClosedForm cf = closed_form(-125000, -2000, 500, 0);
  EXPECT_NEAR(s.loss->los_t_s, std::max(175.0, cf.t_in_s), kTenthS);
  EXPECT_NEAR(s.loss->los_end_t_s, std::min(325.0, cf.t_out_s), kTenthS);
  EXPECT_NEAR(s.loss->cpa_t_s, 250.0, kTenthS);
  EXPECT_NEAR(s.loss->cpa_h_m, 2000.0, kMetre);
  EXPECT_NEAR(s.loss->cpa_v_m, 0.0, kMetre);
}

TEST(ConflictDetection, ModeCQuantumSeparatesAdjacentFeetLevelsReported975FtApart) {
  const double fl330 = fl_to_m(330), reported_a = fl330 + ft_to_m(975);  // 297.18 m above
  const double mode_c = ft_to_m(100);
  const Trajectory a = flat_line("A", 0, 121, 0, 0, 250, 0, reported_a, 0, mode_c);
  const Trajectory b = flat_line("B", 0, 121, 0, 2000, 250, 0, fl330, 0, mode_c);
  EXPECT_FALSE(analyze_pair(a, b, 0, 600).loss.has_value());
  EXPECT_FALSE(any_loss(a, b, 0, 600));
  // Exact altitudes 297.18 m apart are in conflict.
  const Trajectory a_exact = flat_line("A", 0, 121, 0, 0, 250, 0, reported_a, 0, 0.0);
  const Trajectory b_exact = flat_line("B", 0, 121, 0, 2000, 250, 0, fl330, 0, 0.0);
  EXPECT_TRUE(analyze_pair(a_exact, b_exact, 0, 600).loss.has_value());
  EXPECT_TRUE(any_loss(a_exact, b_exact, 0, 600));
}

TEST(ConflictDetection, AlreadyInLossAtWindowStart) {
  // Head-on, 5 km apart along track and 1 km abeam at t = 0, closing at 500 m/s.
  const Trajectory a = flat_line("A", 0, 121, 0, 0, 250, 0, 9000, 0);
  const Trajectory b = flat_line("B", 0, 121, 5000, 1000, -250, 0, 9000, 0);
  const PairSeparation r = analyze_pair(a, b, 0, 600);
  ASSERT_TRUE(r.loss.has_value());
  const ClosedForm cf = closed_form(-5000, -1000, 500, 0);
  EXPECT_NEAR(r.loss->los_t_s, 0.0, kExactS);
  EXPECT_NEAR(r.loss->los_end_t_s, cf.t_out_s, kTenthS);
  EXPECT_NEAR(r.loss->cpa_t_s, 10.0, kTenthS);
  EXPECT_NEAR(r.loss->cpa_h_m, 1000.0, kMetre);
  EXPECT_TRUE(any_loss(a, b, 0, 600));
  // A window ending inside the loss ends the loss.
  const PairSeparation cut = analyze_pair(a, b, 0, 7.5);
  ASSERT_TRUE(cut.loss.has_value());
  EXPECT_NEAR(cut.loss->los_end_t_s, 7.5, kExactS);
  EXPECT_NEAR(cut.loss->cpa_t_s, 7.5, kExactS);
  // A single instant in loss.
  const PairSeparation instant = analyze_pair(a, b, 12.5, 12.5);
  ASSERT_TRUE(instant.loss.has_value());
  EXPECT_NEAR(instant.loss->los_t_s, 12.5, kExactS);
  EXPECT_NEAR(instant.loss->los_end_t_s, 12.5, kExactS);
  // A window after the loss.
  EXPECT_FALSE(analyze_pair(a, b, 40, 600).loss.has_value());
  EXPECT_FALSE(any_loss(a, b, 40, 600));
}

struct Encounter {
  const char* name;
  double ea, na, vea, vna;  // A at t = 0 and its velocity, ENU m and m/s
  double eb, nb, veb, vnb;
  Category category;
};

TEST(ConflictDetection, AgreesWithClosedFormCpaOfStraightLineEncounters) {
  const LocalFrame frame({47.0, 8.0});
  // Both aircraft pass near the frame's origin around t = 300 s.
  const Encounter cases[] = {
      {"crossing", -75000, 0, 250, 0, 3000, -66000, 0, 220, Category::kCrossing},
      {"head-on offset", -75000, 0, 250, 0, 70000, 4000, -230, 0, Category::kReciprocal},
      {"converging 13 deg", -60000, -30000, 200, 100, -54000, -45000, 180, 150, Category::kSame},
      {"overtaking", -60000, 0, 240, 0, -50000, 6000, 200, 0, Category::kSame},
      {"oblique", -50000, 50000, 170, -170, 60000, 10000, -220, -30, Category::kCrossing},
  };
  for (const Encounter& c : cases) {
    SCOPED_TRACE(c.name);
    const Trajectory a = frame_line(frame, "A", 0, 145, c.ea, c.na, c.vea, c.vna, 10000);
    const Trajectory b = frame_line(frame, "B", 0, 145, c.eb, c.nb, c.veb, c.vnb, 10100);
    const ClosedForm cf = closed_form(c.ea - c.eb, c.na - c.nb, c.vea - c.veb, c.vna - c.vnb);
    ASSERT_LT(cf.d_cpa_m, 10000.0);
    ASSERT_GT(cf.t_in_s, 0.0);
    ASSERT_LT(cf.t_out_s, 720.0);
    const PairSeparation r = analyze_pair(a, b, 0, 720);
    ASSERT_TRUE(r.loss.has_value());
    EXPECT_NEAR(r.loss->cpa_t_s, cf.t_cpa_s, kTenthS);
    EXPECT_NEAR(r.loss->cpa_h_m, cf.d_cpa_m, kMetre);
    EXPECT_NEAR(r.loss->cpa_v_m, 100.0, 1e-6);
    EXPECT_NEAR(r.loss->los_t_s, cf.t_in_s, kTenthS);
    EXPECT_NEAR(r.loss->los_end_t_s, cf.t_out_s, kTenthS);
    EXPECT_NEAR(*r.min_h_m, cf.d_cpa_m, kMetre);
    EXPECT_NEAR(r.loss->los_alt_m, 10050.0, 1e-6);
    EXPECT_EQ(r.loss->category, c.category);
    // The midpoint at first loss, against the plane positions.
    const double t = r.loss->los_t_s;
    const Enu mid{0.5 * (c.ea + c.vea * t + c.eb + c.veb * t),
                  0.5 * (c.na + c.vna * t + c.nb + c.vnb * t), 0.0};
    double h = 0.0;
    const LatLon expect_mid = frame.to_geodetic(mid, &h);
    EXPECT_NEAR(distance_m(r.loss->los_position, expect_mid), 0.0, 2.0);
  }
}

void expect_same(const PairSeparation& x, const PairSeparation& y, double tol_s, double tol_m) {
  ASSERT_EQ(x.loss.has_value(), y.loss.has_value());
  ASSERT_EQ(x.min_h_m.has_value(), y.min_h_m.has_value());
  ASSERT_EQ(x.min_v_m.has_value(), y.min_v_m.has_value());
  if (x.min_h_m) {
    EXPECT_NEAR(*x.min_h_m, *y.min_h_m, tol_m);
  }
  if (x.min_v_m) {
    EXPECT_NEAR(*x.min_v_m, *y.min_v_m, tol_m);
  }
  if (!x.loss) return;
  EXPECT_NEAR(x.loss->los_t_s, y.loss->los_t_s, tol_s);
  EXPECT_NEAR(x.loss->los_end_t_s, y.loss->los_end_t_s, tol_s);
  EXPECT_NEAR(x.loss->cpa_t_s, y.loss->cpa_t_s, tol_s);
  EXPECT_NEAR(x.loss->cpa_h_m, y.loss->cpa_h_m, tol_m);
  EXPECT_NEAR(x.loss->cpa_v_m, y.loss->cpa_v_m, tol_m);
  EXPECT_NEAR(x.loss->los_alt_m, y.loss->los_alt_m, tol_m);
  EXPECT_NEAR(distance_m(x.loss->los_position, y.loss->los_position), 0.0, tol_m);
  EXPECT_EQ(x.loss->category, y.loss->category);
}

/// Random straight trajectories in a 200 km box around (30 N, 114 E), 8.4-9.6 km altitude, on a
/// common 5 s grid with random start times and lengths.
std::vector<Trajectory> random_traffic(Rng& rng, int n) {
  const LocalFrame frame({30.0, 114.0});
  std::vector<Trajectory> traffic;
  for (int i = 0; i < n; ++i) {
    const double t0 = kDt * static_cast<double>(uniform_int(rng, 0, 24));
    const int samples = static_cast<int>(uniform_int(rng, 1, 145));
    const double trk = uniform(rng, 0, 2 * 3.141592653589793), gs = uniform(rng, 180, 250);
    const double vs = uniform(rng, 0, 1) < 0.3 ? uniform(rng, -10, 10) : 0.0;
    const double e0 = uniform(rng, -100000, 100000), n0 = uniform(rng, -100000, 100000);
    const double alt0 = uniform(rng, 8400, 9600);
    Trajectory t{"T" + std::to_string(i), i % 3 == 0 ? ft_to_m(100) : 0.0, t0, kDt, {}};
    for (int k = 0; k < samples; ++k) {
      const double ts = t0 + kDt * k;
      double h = 0.0;
      const LatLon p =
          frame.to_geodetic({e0 + gs * std::sin(trk) * ts, n0 + gs * std::cos(trk) * ts, 0}, &h);
      t.samples.push_back(make_sample(ts, p, alt0 + vs * ts, gs, rad_to_deg(trk), vs));
    }
    traffic.push_back(std::move(t));
  }
  return traffic;
}

TEST(ConflictDetection, SymmetricInTheTwoAircraft) {
  Rng rng(11);
  const std::vector<Trajectory> traffic = random_traffic(rng, 60);
  int losses = 0;
  for (std::size_t i = 0; i < traffic.size(); ++i) {
    for (std::size_t j = i + 1; j < traffic.size(); ++j) {
      const PairSeparation ab = analyze_pair(traffic[i], traffic[j], 30, 700);
      const PairSeparation ba = analyze_pair(traffic[j], traffic[i], 30, 700);
      expect_same(ab, ba, 1e-9, 1e-6);
      EXPECT_EQ(any_loss(traffic[i], traffic[j], 30, 700),
                any_loss(traffic[j], traffic[i], 30, 700));
      losses += ab.loss ? 1 : 0;
    }
  }
  EXPECT_GT(losses, 5);
}

TEST(ConflictDetection, DifferentStartTimesAndLengthsUseTheOverlap) {
  // Head-on with CPA at 300 s; B's trajectory covers only 100..395 s of A's 0..600 s.
  const Trajectory a = flat_line("A", 0, 121, -75000, 0, 250, 0, 9000, 0);
  const Trajectory b_full = flat_line("B", 0, 121, 75000, 3000, -250, 0, 9000, 0);
  const Trajectory b = flat_line("B", 100, 60, 75000, 3000, -250, 0, 9000, 0);
  expect_same(analyze_pair(a, b, 0, 600), analyze_pair(a, b_full, 0, 600), 1e-9, 1e-6);
  // Starting inside the loss, B's first sample is the first loss; ending inside, its last.
  const Trajectory b_late = flat_line("B", 295, 30, 75000, 3000, -250, 0, 9000, 0);
  const PairSeparation late = analyze_pair(a, b_late, 0, 600);
  ASSERT_TRUE(late.loss.has_value());
  EXPECT_NEAR(late.loss->los_t_s, 295.0, kExactS);
  const Trajectory b_short = flat_line("B", 0, 62, 75000, 3000, -250, 0, 9000, 0);
  const PairSeparation early = analyze_pair(b_short, a, 0, 600);
  ASSERT_TRUE(early.loss.has_value());
  EXPECT_NEAR(early.loss->los_end_t_s, 305.0, kExactS);
  // No common span.
  const Trajectory b_gone = flat_line("B", 700, 10, 75000, 3000, -250, 0, 9000, 0);
  EXPECT_FALSE(analyze_pair(a, b_gone, 0, 1000).loss.has_value());
  EXPECT_FALSE(any_loss(a, b_gone, 0, 1000));
}

TEST(ConflictDetectionDeathTest, MisalignedGridsAbort) {
  const Trajectory a = flat_line("A", 0, 121, 0, 0, 250, 0, 9000, 0);
  const Trajectory b = flat_line("B", 2.5, 121, 0, 3000, 250, 0, 9000, 0);
  EXPECT_DEATH(analyze_pair(a, b, 0, 600), "'A'.*'B'.*not on one time grid");
  Trajectory c = flat_line("C", 0, 121, 0, 3000, 250, 0, 9000, 0);
  c.dt_s = 4.0;
  EXPECT_DEATH(any_loss(a, c, 0, 600), "not on one time grid");
}

TEST(ConflictDetection, AnyLossAgreesWithTheFullAnalysis) {
  Rng rng(5);
  const std::vector<Trajectory> traffic = random_traffic(rng, 80);
  int agreements_with_loss = 0;
  for (std::size_t i = 0; i < traffic.size(); ++i) {
    for (std::size_t j = i + 1; j < traffic.size(); ++j) {
      const double from = uniform(rng, 0, 300), to = from + uniform(rng, 0, 500);
      const bool full = analyze_pair(traffic[i], traffic[j], from, to).loss.has_value();
      ASSERT_EQ(any_loss(traffic[i], traffic[j], from, to), full) << i << " " << j;
      agreements_with_loss += full ? 1 : 0;
    }
  }
  EXPECT_GT(agreements_with_loss, 5);
}

TEST(ConflictDetection, AnyLossInvolvingSubjectsAgreesWithBruteForce) {
  Rng rng(17);
  const std::vector<Trajectory> traffic = random_traffic(rng, 120);
  int positives = 0;
  for (std::size_t s = 0; s + 1 < traffic.size(); s += 2) {
    const std::size_t subjects[] = {s, s + 1};
    const double from = uniform(rng, 0, 200), to = from + uniform(rng, 20, 200);
    bool brute = false;
    for (const std::size_t i : subjects) {
      for (std::size_t j = 0; j < traffic.size(); ++j) {
        if (j != i && analyze_pair(traffic[i], traffic[j], from, to).loss) brute = true;
      }
    }
    EXPECT_EQ(any_loss_involving(traffic, subjects, from, to), brute) << s;
    const Trajectory* subject_ptrs[] = {&traffic[s], &traffic[s + 1]};
    std::vector<const Trajectory*> all;
    all.reserve(traffic.size());
    for (const Trajectory& t : traffic) all.push_back(&t);  // includes the subjects themselves
    EXPECT_EQ(any_loss(subject_ptrs, all, from, to), brute) << s;
    positives += brute ? 1 : 0;
  }
  EXPECT_GT(positives, 3);
  EXPECT_LT(positives, 55);
}

TEST(ConflictDetection, SpatialIndexFindsTheSameConflictsAsAllPairs) {
  Rng rng(23);
  const std::vector<Trajectory> traffic = random_traffic(rng, 300);
  const std::vector<PairConflict> brute = test::all_pairs_in_loss(
      traffic.size(),
      [&](std::size_t i, std::size_t j) { return analyze_pair(traffic[i], traffic[j], 10, 700); });
  EXPECT_GT(brute.size(), 20u);
  test::expect_same_conflicts(detect_conflicts(traffic, 10, 700), brute);
}

TEST(SpatialIndex, OverlappingPairsEqualAllPairsBoxTest) {
  Rng rng(3);
  const std::size_t n = 400, slices = 5;
  std::vector<SweptBox> boxes(n * slices);
  for (SweptBox& b : boxes) {
    if (uniform(rng, 0, 1) < 0.1) continue;  // absent in this slice
    const double x = uniform(rng, -500e3, 500e3), y = uniform(rng, -500e3, 500e3);
    const double alt = uniform(rng, 6000, 12000);
    b.include(x, y, alt);
    b.include(x + uniform(rng, 0, 40e3), y + uniform(rng, 0, 40e3), alt + uniform(rng, 0, 600));
    b.inflate(5000, 150);
  }
  std::vector<IndexPair> brute;
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t j = i + 1; j < n; ++j) {
      for (std::size_t s = 0; s < slices; ++s) {
        if (boxes[s * n + i].overlaps(boxes[s * n + j])) {
          brute.push_back({i, j});
          break;
        }
      }
    }
  }
  EXPECT_GT(brute.size(), 50u);
  EXPECT_EQ(overlapping_pairs(boxes, n), brute);
}

// The pair check with two minima: the what-if (a) and the pair with each other at the first, the
// aircraft as predicted (b) with the neighbours at the second. C flies 10.3 km beside B.
TEST(SeparationCheck, TheAircraftAsPredictedMeetsTheNeighboursAtItsOwnMinima) {
  const LocalFrame frame({47.0, 8.0});
  const Trajectory a = frame_line(frame, "A", 0.0, 60, 0.0, 0.0, 0.0, 200.0, 9000.0);
  const Trajectory b = frame_line(frame, "B", 0.0, 60, 30000.0, 0.0, 0.0, 200.0, 9000.0);
  const Trajectory c = frame_line(frame, "C", 0.0, 60, 40300.0, 0.0, 0.0, 200.0, 9000.0);
  const std::vector<const Trajectory*> neighbours{&c};
  const SeparationMinima buffered{10500.0, 300.0}, detection{10000.0, 300.0};
  EXPECT_TRUE(check_pair_separation(a, b, neighbours, 0.0, 250.0, buffered, detection).separated);
  EXPECT_FALSE(check_pair_separation(a, b, neighbours, 0.0, 250.0, buffered, buffered).separated);
  EXPECT_FALSE(check_pair_separation(b, a, neighbours, 0.0, 250.0, buffered, detection).separated);
  EXPECT_FALSE(check_pair_separation(a, b, neighbours, 0.0, 250.0, buffered).separated);
}

}  // namespace
}  // namespace atc::simulator
