// A recording's tracks read as the ground truth reads them: one track per id in data time, the
// coarsest quantum of a fused track, disposes not samples, flight hours without the gaps.
#include "atc/shadow/recorded_traffic.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "atc/recording/recording_writer.hpp"

namespace atc::shadow {
namespace {

constexpr std::int64_t kS = 1'000'000'000;
constexpr std::int64_t kT0 = 1'533'099'600 * kS;  // 2018-08-01T05:00:00Z

icd::Track track(const std::string& id, std::int64_t t_ns, double alt_m, double quantum_m) {
  icd::Track t;
  t.track_id = id;
  t.time_ns = t_ns;
  t.lat_deg = 47.0;
  t.lon_deg = 8.0 + static_cast<double>(t_ns - kT0) * 1e-12;
  t.alt_m = alt_m;
  t.alt_quantum_m = quantum_m;
  t.gs_mps = 230.0;
  return t;
}

TEST(RecordedTraffic, TracksComeOutByIdInDataTimeWithTheirCoarsestQuantum) {
  const std::string path = std::filesystem::temp_directory_path() /
                           ("atc-shadow-traffic-" + std::to_string(::getpid()) + ".db");
  std::filesystem::remove(path);
  {
    recording::RecordingWriter w(path, {"test", "0", "", "{}", {"atm/tracks"}, kT0});
    w.append(track("4B1805", kT0 + 10 * kS, 11'582.4, 7.62), kT0, false);
    w.append(track("3C6444", kT0 + 12 * kS, 10'972.8, 7.62), kT0, false);
    w.append(track("4B1805", kT0 + 20 * kS, 11'582.4, 30.48), kT0, false);  // a Mode C radar
    w.append(track("4B1805", kT0 + 80 * kS, 11'582.4, 7.62), kT0, false);   // 60 s later
    w.append(track("3C6444", kT0 + 22 * kS, 10'972.8, 7.62), kT0, true);    // its end
    w.commit(kT0 + 100 * kS);
  }
  const recording::RecordingReader reader(path);
  const RecordedTraffic traffic = read_traffic(reader);
  EXPECT_EQ(traffic.epoch_ns, kT0 + 10 * kS);
  EXPECT_EQ(traffic.track_samples, 4U) << "a dispose is not a sample";
  ASSERT_EQ(traffic.tracks.size(), 2U);
  EXPECT_EQ(traffic.tracks[0].id, "3C6444");
  EXPECT_EQ(traffic.tracks[1].id, "4B1805");
  EXPECT_DOUBLE_EQ(traffic.tracks[1].alt_quantum_m, 30.48);
  ASSERT_EQ(traffic.tracks[1].samples.size(), 3U);
  EXPECT_DOUBLE_EQ(traffic.tracks[1].samples[0].t_s, 0.0);
  EXPECT_DOUBLE_EQ(traffic.tracks[1].samples[2].t_s, 70.0);
  EXPECT_DOUBLE_EQ(traffic.tracks[0].samples[0].t_s, 2.0);
  // 4B1805: 10 s seen, then a 60 s gap not counted; 3C6444: one sample, no time.
  EXPECT_DOUBLE_EQ(flight_hours(traffic.tracks), 10.0 / 3600.0);
  EXPECT_DOUBLE_EQ(flight_hours(traffic.tracks, 60.0), 70.0 / 3600.0);
  const RecordedTraffic later = read_traffic(reader, {kT0 + 15 * kS, std::nullopt});
  EXPECT_EQ(later.track_samples, 2U);
  std::filesystem::remove(path);
  std::filesystem::remove(path + "-wal");
  std::filesystem::remove(path + "-shm");
}

}  // namespace
}  // namespace atc::shadow
