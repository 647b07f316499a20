// The grid encoder: cells, level centring, features and bounds, roles, collisions, sparsity.
#include "atc/policy/grid_encoder.hpp"

#include <gtest/gtest.h>

#include <map>

namespace atc::policy {
namespace {

using simulator::destination;
using simulator::LatLon;

constexpr LatLon kCentre{30.0, 114.0};

Observation at(double east_m, double north_m, double alt_m, const char* type = "A320",
               double gs = 230.0, double track = 90.0, double vs = 0.0) {
  LatLon p = destination(kCentre, east_m >= 0 ? 90.0 : 270.0, std::abs(east_m));
  p = destination(p, north_m >= 0 ? 0.0 : 180.0, std::abs(north_m));
  return {p, alt_m, gs, track, vs, type};
}

// The features of one cell, by cell index.
std::map<std::uint32_t, std::vector<float>> cells(const SparseState& s) {
  std::map<std::uint32_t, std::vector<float>> out;
  for (std::size_t k = 0; k < s.index.size(); ++k) {
    out[s.index[k] / GridEncoder::kFeatures].push_back(s.value[k]);
  }
  return out;
}

std::uint32_t cell(int column, int row, int level) {
  return static_cast<std::uint32_t>((level * GridEncoder::kRows + row) * GridEncoder::kColumns +
                                    column);
}

TEST(GridEncoder, PairCellsAndFeaturesAsSpecified) {
  const GridEncoder encoder;
  // A 5 km west and B 5 km east of the centre at 9000 m: L = 9000 m, both in level cell 10.
  const std::vector<Observation> traffic{at(-5000, 0, 9000.0, "A320", 230.0, 90.0, 0.0),
                                         at(5000, 0, 9000.0, "B738", 210.0, 270.0, -5.0)};
  const SparseState s = encoder.encode(traffic, 0, 1);
  ASSERT_EQ(s.index.size(), 16u);
  EXPECT_TRUE(std::is_sorted(s.index.begin(), s.index.end()));
  const auto c = cells(s);
  ASSERT_TRUE(c.count(cell(9, 10, 10)));
  ASSERT_TRUE(c.count(cell(10, 10, 10)));
  const std::vector<float>& a = c.at(cell(9, 10, 10));
  const std::vector<float>& b = c.at(cell(10, 10, 10));
  EXPECT_FLOAT_EQ(a[0], 1.0f);         // role A
  EXPECT_FLOAT_EQ(b[0], 2.0f / 3.0f);  // role B
  const auto types = static_cast<double>(simulator::PerformanceTable::builtin().types().size());
  EXPECT_FLOAT_EQ(a[1], static_cast<float>(2.0 / (types + 1)));  // A320 is the 2nd type
  EXPECT_NEAR(a[2], 0.475, 1e-4);                                // x: (-5 km + 100 km) / 200 km
  EXPECT_NEAR(a[3], 0.5, 1e-4);                                  // y
  EXPECT_NEAR(a[4], (9000.0 - 5850.0) / 6000.0, 1e-6);
  EXPECT_FLOAT_EQ(a[5], 0.5f);  // vs 0
  EXPECT_NEAR(b[5], 15.0 / 40.0, 1e-6);
  EXPECT_NEAR(a[6], 130.0 / 220.0, 1e-6);
  EXPECT_NEAR(a[7], 0.25, 1e-6);
  EXPECT_NEAR(b[7], 0.75, 1e-6);
}

TEST(GridEncoder, LevelsAreCentredSoThatAltitudeNoiseDoesNotFlipCells) {
  const GridEncoder encoder;
  // The pair's mean altitude 9100 m rounds to L = 9000 m: 9140 m and 8860 m stay in L's cell,
  // 9160 m goes to the level above; a neighbour 300 m up lands one level cell higher. (Test
  // positions sit in the middle of cells: on an edge, the ellipsoid puts them either side.)
  for (const auto& [alt, level] : std::vector<std::pair<double, int>>{
           {9140.0, 10}, {8860.0, 10}, {9160.0, 11}, {9300.0, 11}}) {
    const std::vector<Observation> traffic{at(-5000, 0, 9100.0), at(5000, 0, 9100.0),
                                           at(5000, 35000, alt)};
    const auto c = cells(encoder.encode(traffic, 0, 1));
    EXPECT_TRUE(c.count(cell(10, 13, level))) << alt;
  }
}

TEST(GridEncoder, CollisionsKeepThePairMemberThenTheNearerAircraft) {
  const GridEncoder encoder;
  const std::vector<Observation> traffic{
      at(-5000, 0, 9000.0),
      at(5000, 0, 9000.0),
      at(-5500, 500, 9000.0, "E190"),    // same cell as A: A is kept
      at(42000, 42000, 9000.0, "A333"),  // two neighbours in one cell: nearer kept
      at(48000, 48000, 9000.0, "B77W"),
      at(150000, 0, 9000.0),              // outside the box
      at(5000, 25000, 11700.0, "ZZZZ")};  // unknown type, in the top level cell
  const SparseState s = encoder.encode(traffic, 0, 1);
  EXPECT_EQ(s.collisions, 2);
  EXPECT_EQ(s.outside, 1);
  const auto c = cells(s);
  EXPECT_FLOAT_EQ(c.at(cell(9, 10, 10))[0], 1.0f);
  const auto types = static_cast<double>(simulator::PerformanceTable::builtin().types().size());
  const std::size_t a333 = simulator::PerformanceTable::builtin().index_of("A333");
  EXPECT_FLOAT_EQ(c.at(cell(14, 14, 10))[1],
                  static_cast<float>(static_cast<double>(a333 + 1) / (types + 1)));
  EXPECT_FLOAT_EQ(c.at(cell(10, 12, 19))[1], 1.0f) << "unknown type";
  EXPECT_EQ(s.index.size(), 4u * GridEncoder::kFeatures);
  for (float v : s.value) {
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
  }
}

TEST(GridEncoder, ThirtyAircraftGiveAtMost240NonZerosOf64000) {
  const GridEncoder encoder;
  std::vector<Observation> traffic;
  traffic.reserve(30);
  for (int i = 0; i < 30; ++i)
    traffic.push_back(at(-90000 + 6000.0 * i, 3000.0 * (i % 7), 6000.0 + 200.0 * i));
  const SparseState s = encoder.encode(traffic, 0, 1);
  EXPECT_EQ(GridEncoder::kSize, 64000u);
  EXPECT_LE(s.index.size(), 240u);
  EXPECT_EQ(
      s.index.size() / GridEncoder::kFeatures + static_cast<std::size_t>(s.collisions + s.outside),
      30u);
  for (std::uint32_t i : s.index) EXPECT_LT(i, GridEncoder::kSize);
}

}  // namespace
}  // namespace atc::policy
