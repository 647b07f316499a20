// The OpenSky Switzerland day (../shared/realdata): how far apart real altimetry reads aircraft
// level on adjacent levels, and that with the Europe example's minima and altimetry tolerance
// (deploy/config/advisor-europe.toml) none of those pairs is a loss of the ground truth, while a
// pair planted 600 ft apart at 3 km is.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "atc/shadow/ground_truth.hpp"
#include "atc/shadow/recorded_traffic.hpp"
#include "atc/simulator/geodesy.hpp"
#include "atc/surveillance/opensky_file.hpp"

namespace atc::shadow {
namespace {

constexpr double kFt = 0.3048;
const std::string kSwissDay =
    std::string(ATC_SHARED_DIR) + "/realdata/opensky_switzerland_2018/switzerland.json.gz";

std::vector<FlownTrack> swiss_tracks() {
  const surveillance::OpenSkyFile file = surveillance::read_opensky(kSwissDay, 7.62);
  std::map<std::string, FlownTrack> by_id;
  const std::int64_t epoch_ns = file.samples.front().time_ns;
  for (const icd::Track& t : file.samples) {
    FlownTrack& track = by_id[t.track_id];
    track.id = t.track_id;
    track.alt_quantum_m = t.alt_quantum_m;
    track.samples.push_back(
        {static_cast<double>(t.time_ns - epoch_ns) * 1e-9, {t.lat_deg, t.lon_deg}, t.alt_m});
  }
  std::vector<FlownTrack> tracks;
  for (auto& [id, track] : by_id) tracks.push_back(std::move(track));
  return tracks;
}

// The Europe example's minima and tolerance, from the file itself.
simulator::SeparationMinima europe_minima() {
  const toml::table file =
      toml::parse_file(std::string(ATC_PROJECT_DIR) + "/deploy/config/advisor-europe.toml");
  return {file.at_path("separation.horizontal_m").value_or(0.0),
          file.at_path("separation.vertical_m").value_or(0.0),
          file.at_path("separation.altimetry_tolerance_m").value_or(0.0)};
}

TEST(SwissDay, NoPairOnAdjacentLevelsIsALossWithTheEuropeanTolerance) {
  if (!std::filesystem::exists(kSwissDay)) GTEST_SKIP() << kSwissDay << " is absent";
  const std::vector<FlownTrack> tracks = swiss_tracks();
  const simulator::SeparationMinima europe = europe_minima();
  ASSERT_DOUBLE_EQ(europe.vertical_m, 1000 * kFt);
  ASSERT_DOUBLE_EQ(europe.altimetry_tolerance_m, 100 * kFt);
  // The pairs level on adjacent levels within 10 NM: how near real altimetry reads them.
  std::vector<LevelPair> pairs =
      adjacent_level_pairs(tracks, europe, 2 * europe.horizontal_m, 60.0, 1.0, kMaxGapS);
  std::sort(pairs.begin(), pairs.end(),
            [](const LevelPair& a, const LevelPair& b) { return a.dh_m < b.dh_m; });
  ASSERT_EQ(pairs.size(), 840U);
  EXPECT_NEAR(pairs.front().dh_m / kFt, 905.0, 0.01);
  EXPECT_NEAR(pairs[pairs.size() / 100].dh_m / kFt, 925.0, 0.01);  // p1
  EXPECT_NEAR(pairs[pairs.size() / 20].dh_m / kFt, 950.0, 0.01);   // p5
  // By the quantised threshold alone (975 ft) there are losses, every one of them such a pair
  // 900 to 967.5 ft apart; with the tolerance, none.
  simulator::SeparationMinima quantum_only = europe;
  quantum_only.altimetry_tolerance_m = 0.0;
  const std::vector<Loss> nuisance = losses_of(tracks, quantum_only, 1.0, kMaxGapS);
  EXPECT_EQ(nuisance.size(), 50U);
  for (const Loss& l : nuisance) {
    EXPECT_GE(l.min_v_m, 900 * kFt - 1e-6) << l.pair;
    EXPECT_LT(l.min_v_m, 975 * kFt) << l.pair;
  }
  EXPECT_TRUE(losses_of(tracks, europe, 1.0, kMaxGapS).empty());
  // The default 10 km / 300 m (metric levels, no tolerance) counts such pairs too: its threshold
  // with 25 ft reports is 292.4 m, 959 ft.
  const std::vector<Loss> metric = losses_of(tracks, simulator::SeparationMinima{}, 1.0, kMaxGapS);
  EXPECT_EQ(metric.size(), 53U);
  for (const Loss& l : metric) {
    EXPECT_GE(l.min_v_m, 900 * kFt - 1e-6) << l.pair;
    EXPECT_LT(l.min_v_m, 959 * kFt) << l.pair;
  }
  // A pair planted 600 ft apart 3 km from each other, level, is still a loss.
  const FlownTrack& real = tracks.front();
  FlownTrack planted{"PLANTED", real.alt_quantum_m, real.samples};
  for (FlownSample& s : planted.samples) {
    s.position = simulator::destination(s.position, 0.0, 3000.0);
    s.alt_m += 600 * kFt;
  }
  EXPECT_FALSE(losses_of({real, planted}, europe, 1.0, kMaxGapS).empty());
}

// Level aircraft report vertical rates in the feed's 64 ft/min steps: under the Europe example's
// dead band (150 ft/min) in 99.5 % of their samples.
TEST(SwissDay, LevelAircraftReportRatesInsideTheDeadBand) {
  if (!std::filesystem::exists(kSwissDay)) GTEST_SKIP() << kSwissDay << " is absent";
  const toml::table file =
      toml::parse_file(std::string(ATC_PROJECT_DIR) + "/deploy/config/advisor-europe.toml");
  const double dead_band_mps = file.at_path("input.vertical_rate_dead_band_mps").value_or(0.0);
  ASSERT_NEAR(dead_band_mps / kFt * 60.0, 150.0, 0.01);
  const surveillance::OpenSkyFile day = surveillance::read_opensky(kSwissDay, 7.62);
  std::map<std::string, std::vector<const icd::Track*>> by_id;
  for (const icd::Track& t : day.samples) by_id[t.track_id].push_back(&t);
  std::size_t level = 0, inside = 0, within_64 = 0;
  for (const auto& [id, samples] : by_id)
    for (std::size_t i = 3; i + 3 < samples.size(); ++i) {
      // Level: the altitude within 25 ft over the three samples either side (a minute).
      double lo = samples[i]->alt_m, hi = lo;
      for (std::size_t j = i - 3; j <= i + 3; ++j) {
        lo = std::min(lo, samples[j]->alt_m);
        hi = std::max(hi, samples[j]->alt_m);
      }
      if (hi - lo > 25 * kFt + 1e-6) continue;
      ++level;
      const double rate = std::abs(samples[i]->vs_mps);
      if (rate < dead_band_mps) ++inside;
      if (rate <= 64 * kFt / 60.0 + 1e-6) ++within_64;
    }
  ASSERT_GT(level, 100'000U);
  EXPECT_NEAR(static_cast<double>(within_64) / static_cast<double>(level), 0.979, 0.001);
  EXPECT_NEAR(static_cast<double>(inside) / static_cast<double>(level), 0.995, 0.001);
}

}  // namespace
}  // namespace atc::shadow
