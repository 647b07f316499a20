// Track picture: every rejection reason, the median data clock, stale tracks, plans and types.
#include "atc/service/track_picture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/random.hpp"

namespace atc::service {
namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr std::int64_t kT0Ns = 1'527'840'000'000'000'000;  // 2018-06-01T08:00:00Z
constexpr std::int64_t kWallNs = kT0Ns + 200 * kNsPerS;    // a live feed: wall just after data
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::int64_t at_ns(double t_s) { return kT0Ns + std::llround(t_s * 1e9); }

/// A valid ADS-B sample of `id` at kT0 + t_s, flying east at 230 m/s from 30N 114E.
TrackSample sample(const std::string& id, double t_s) {
  TrackSample s;
  s.track_id = id;
  s.callsign = "CCA1234";
  s.icao24 = 0x780A3B;
  s.aircraft_type = "A320";
  s.time_ns = at_ns(t_s);
  const simulator::LatLon p = simulator::destination({30.0, 114.0}, 90.0, 230.0 * t_s);
  s.lat_deg = p.lat_deg;
  s.lon_deg = p.lon_deg;
  s.alt_m = 9000.0;
  s.alt_quantum_m = 7.62;
  s.gs_mps = 230.0;
  s.track_deg = 90.0;
  s.vs_mps = 0.0;
  s.source = icd::TrackSource::kAdsb;
  s.arrival_ns = kWallNs;
  return s;
}

void accept(TrackPicture& picture, const TrackSample& s, std::int64_t wall_ns = kWallNs) {
  const OfferResult r = picture.offer(s, wall_ns);
  ASSERT_TRUE(r.is_accepted()) << s.track_id << " at " << s.time_ns << ": "
                               << to_string(r.reason());
}

RejectReason rejection(TrackPicture& picture, const TrackSample& s,
                       std::int64_t wall_ns = kWallNs) {
  const OfferResult r = picture.offer(s, wall_ns);
  EXPECT_FALSE(r.is_accepted()) << s.track_id << " at " << s.time_ns;
  return r.is_accepted() ? RejectReason::kTooLong : r.reason();
}

std::int64_t clock_ns(const TrackPicture& picture) {
  const auto t = picture.data_time_ns();
  EXPECT_TRUE(t.has_value());
  return t.value_or(0);
}

TEST(RejectReason, IcdNames) {
  const std::vector<std::string> names{"nan",        "latlon",         "altitude",
                                       "speed",      "time_backwards", "time_ahead",
                                       "wall_ahead", "empty_id",       "too_long"};
  ASSERT_EQ(kAllRejectReasons.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(to_string(kAllRejectReasons[i]), names[i]);
    EXPECT_EQ(static_cast<std::size_t>(kAllRejectReasons[i]), i);
  }
}

TEST(TrackPicture, AcceptsAndUpdatesATrack) {
  TrackPicture picture;
  EXPECT_TRUE(picture.empty());
  EXPECT_FALSE(picture.data_time_ns().has_value());

  const OfferResult first = picture.offer(sample("4CA7A8", 0.0), kWallNs);
  ASSERT_TRUE(first.is_accepted());
  EXPECT_TRUE(first.is_new());
  EXPECT_EQ(first.track().sample.track_id, "4CA7A8");
  EXPECT_EQ(first.track().accepted_samples, 1u);
  EXPECT_EQ(clock_ns(picture), at_ns(0.0));

  const OfferResult second = picture.offer(sample("4CA7A8", 1.0), kWallNs);
  ASSERT_TRUE(second.is_accepted());
  EXPECT_FALSE(second.is_new());
  EXPECT_EQ(second.track().accepted_samples, 2u);
  EXPECT_EQ(second.track().sample.time_ns, at_ns(1.0));
  // The filter took the sample.
  EXPECT_EQ(second.track().filter.time_ns(), at_ns(1.0));
  EXPECT_EQ(second.track().filter.updates_since_start(), 1u);
  EXPECT_NEAR(second.track().filter.gs_mps(), 230.0, 0.5);
  EXPECT_NEAR(second.track().filter.track_deg(), 90.0, 0.5);

  EXPECT_EQ(picture.size(), 1u);
  EXPECT_EQ(picture.received(), 2u);
  EXPECT_EQ(picture.accepted(), 2u);
  EXPECT_EQ(picture.rejected(), 0u);
  EXPECT_EQ(clock_ns(picture), at_ns(1.0));
  EXPECT_EQ(picture.find("4CA7A8"), &second.track());
  EXPECT_EQ(picture.find("4CA7A9"), nullptr);
}

/// One way to spoil the third sample of a track (at 2 s, after accepted ones at 0 and 1 s).
struct RejectCase {
  std::string name;
  std::function<void(TrackSample&, std::int64_t& wall_ns)> spoil;
  RejectReason reason;
};

std::vector<RejectCase> reject_cases() {
  using S = TrackSample;
  using W = std::int64_t;
  return {
      {"empty_id", [](S& s, W&) { s.track_id.clear(); }, RejectReason::kEmptyId},
      {"nan_lat", [](S& s, W&) { s.lat_deg = kNan; }, RejectReason::kNan},
      {"nan_lon", [](S& s, W&) { s.lon_deg = kNan; }, RejectReason::kNan},
      {"nan_alt", [](S& s, W&) { s.alt_m = kNan; }, RejectReason::kNan},
      {"nan_alt_quantum", [](S& s, W&) { s.alt_quantum_m = kNan; }, RejectReason::kNan},
      {"nan_gs", [](S& s, W&) { s.gs_mps = kNan; }, RejectReason::kNan},
      {"nan_track", [](S& s, W&) { s.track_deg = kNan; }, RejectReason::kNan},
      {"nan_vs", [](S& s, W&) { s.vs_mps = kNan; }, RejectReason::kNan},
      {"inf_lat", [](S& s, W&) { s.lat_deg = kInf; }, RejectReason::kNan},
      {"inf_gs", [](S& s, W&) { s.gs_mps = -kInf; }, RejectReason::kNan},
      {"inf_vs", [](S& s, W&) { s.vs_mps = kInf; }, RejectReason::kNan},
      {"lat_above_90", [](S& s, W&) { s.lat_deg = 90.000001; }, RejectReason::kLatLon},
      {"lat_below_minus_90", [](S& s, W&) { s.lat_deg = -90.5; }, RejectReason::kLatLon},
      {"lon_above_180", [](S& s, W&) { s.lon_deg = 180.0001; }, RejectReason::kLatLon},
      {"lon_below_minus_180", [](S& s, W&) { s.lon_deg = -181.0; }, RejectReason::kLatLon},
      {"alt_below_minus_500", [](S& s, W&) { s.alt_m = -500.01; }, RejectReason::kAltitude},
      {"alt_above_20000", [](S& s, W&) { s.alt_m = 20000.01; }, RejectReason::kAltitude},
      {"gs_negative", [](S& s, W&) { s.gs_mps = -0.01; }, RejectReason::kSpeed},
      {"gs_above_400", [](S& s, W&) { s.gs_mps = 400.01; }, RejectReason::kSpeed},
      {"time_before_last", [](S& s, W&) { s.time_ns = at_ns(0.5); }, RejectReason::kTimeBackwards},
      {"time_duplicate", [](S& s, W&) { s.time_ns = at_ns(1.0); }, RejectReason::kTimeBackwards},
      // The clock is 1 s (one track): 30 s + 1 ns ahead of it.
      {"time_ahead_of_clock", [](S& s, W&) { s.time_ns = at_ns(31.0) + 1; },
       RejectReason::kTimeAhead},
      // A wall clock 24 h + 1 ns behind the sample (and the data clock 1 s behind it).
      {"wall_ahead", [](S& s, W& wall) { wall = s.time_ns - 86400 * kNsPerS - 1; },
       RejectReason::kWallAhead},
  };
}

class TrackPictureRejects : public testing::TestWithParam<RejectCase> {};

TEST_P(TrackPictureRejects, ExactlyThisReasonAndTheTrackIsUntouched) {
  TrackPicture picture;
  accept(picture, sample("4CA7A8", 0.0));
  accept(picture, sample("4CA7A8", 1.0));
  const TrackState before = *picture.find("4CA7A8");
  const std::int64_t clock_before = clock_ns(picture);

  TrackSample bad = sample("4CA7A8", 2.0);
  std::int64_t wall_ns = kWallNs;
  GetParam().spoil(bad, wall_ns);
  EXPECT_EQ(rejection(picture, bad, wall_ns), GetParam().reason) << to_string(GetParam().reason);

  for (const RejectReason r : kAllRejectReasons)
    EXPECT_EQ(picture.rejected(r), r == GetParam().reason ? 1u : 0u) << to_string(r);
  EXPECT_EQ(picture.received(), 3u);
  EXPECT_EQ(picture.accepted(), 2u);
  EXPECT_EQ(picture.rejected(), 1u);
  EXPECT_EQ(picture.size(), 1u);
  EXPECT_EQ(clock_ns(picture), clock_before);
  const TrackState& after = *picture.find("4CA7A8");
  EXPECT_EQ(after.sample.time_ns, before.sample.time_ns);
  EXPECT_EQ(after.sample.lat_deg, before.sample.lat_deg);
  EXPECT_EQ(after.sample.lon_deg, before.sample.lon_deg);
  EXPECT_EQ(after.sample.gs_mps, before.sample.gs_mps);
  EXPECT_EQ(after.accepted_samples, 2u);
  EXPECT_EQ(after.filter.time_ns(), before.filter.time_ns());
  EXPECT_EQ(after.filter.position().lat_deg, before.filter.position().lat_deg);
  EXPECT_EQ(after.filter.velocity_enu_mps(), before.filter.velocity_enu_mps());

  // The next good sample is taken as if the bad one never came.
  accept(picture, sample("4CA7A8", 2.0));
  EXPECT_EQ(picture.find("4CA7A8")->accepted_samples, 3u);
}

TEST_P(TrackPictureRejects, ABadFirstSampleMakesNoTrack) {
  TrackPicture picture;
  accept(picture, sample("OTHER", 1.0));
  TrackSample bad = sample("4CA7A8", 2.0);
  std::int64_t wall_ns = kWallNs;
  GetParam().spoil(bad, wall_ns);
  if (GetParam().reason == RejectReason::kTimeBackwards) {
    // A new track has no last sample to run back from: the same sample starts it.
    EXPECT_TRUE(picture.offer(bad, wall_ns).is_accepted());
    EXPECT_EQ(picture.size(), 2u);
    return;
  }
  EXPECT_EQ(rejection(picture, bad, wall_ns), GetParam().reason);
  EXPECT_EQ(picture.find("4CA7A8"), nullptr);
  EXPECT_EQ(picture.size(), 1u);
  EXPECT_EQ(clock_ns(picture), at_ns(1.0));
}

INSTANTIATE_TEST_SUITE_P(EveryReason, TrackPictureRejects, testing::ValuesIn(reject_cases()),
                         [](const testing::TestParamInfo<RejectCase>& param_info) {
                           return param_info.param.name;
                         });

TEST(TrackPicture, BoundsAreInclusive) {
  const std::vector<std::function<void(TrackSample&)>> edges{
      [](TrackSample& s) { s.lat_deg = 90.0; },        [](TrackSample& s) { s.lat_deg = -90.0; },
      [](TrackSample& s) { s.lon_deg = 180.0; },       [](TrackSample& s) { s.lon_deg = -180.0; },
      [](TrackSample& s) { s.alt_m = -500.0; },        [](TrackSample& s) { s.alt_m = 20000.0; },
      [](TrackSample& s) { s.gs_mps = 0.0; },          [](TrackSample& s) { s.gs_mps = 400.0; },
      [](TrackSample& s) { s.time_ns = at_ns(31.0); },  // exactly 30 s ahead of the clock
  };
  for (std::size_t i = 0; i < edges.size(); ++i) {
    TrackPicture picture;
    accept(picture, sample("4CA7A8", 1.0));
    TrackSample s = sample("4CA7A8", 2.0);
    edges[i](s);
    const OfferResult r = picture.offer(s, kWallNs);
    EXPECT_TRUE(r.is_accepted()) << "edge " << i << ": "
                                 << (r.is_accepted() ? "" : to_string(r.reason()));
  }
  // Exactly 24 h ahead of the wall clock.
  TrackPicture picture;
  const TrackSample s = sample("4CA7A8", 0.0);
  EXPECT_TRUE(picture.offer(s, s.time_ns - 86400 * kNsPerS).is_accepted());
}

TEST(TrackPicture, ChecksInTheStatedOrder) {
  TrackPicture picture;
  accept(picture, sample("4CA7A8", 10.0));
  const auto both = [&](const std::function<void(TrackSample&)>& spoil, std::int64_t wall_ns) {
    TrackSample s = sample("4CA7A8", 11.0);
    spoil(s);
    return rejection(picture, s, wall_ns);
  };
  EXPECT_EQ(both(
                [](TrackSample& s) {
                  s.track_id.clear();
                  s.lat_deg = kNan;
                },
                kWallNs),
            RejectReason::kEmptyId);
  EXPECT_EQ(both(
                [](TrackSample& s) {
                  s.lat_deg = kNan;
                  s.alt_m = 1e6;
                },
                kWallNs),
            RejectReason::kNan);
  EXPECT_EQ(both(
                [](TrackSample& s) {
                  s.lat_deg = 95.0;
                  s.alt_m = 1e6;
                },
                kWallNs),
            RejectReason::kLatLon);
  EXPECT_EQ(both(
                [](TrackSample& s) {
                  s.alt_m = 1e6;
                  s.gs_mps = -1.0;
                },
                kWallNs),
            RejectReason::kAltitude);
  EXPECT_EQ(both(
                [](TrackSample& s) {
                  s.gs_mps = 500.0;
                  s.time_ns = at_ns(5.0);
                },
                kWallNs),
            RejectReason::kSpeed);
  EXPECT_EQ(both([](TrackSample& s) { s.time_ns = at_ns(5.0); }, at_ns(5.0) - 90000 * kNsPerS),
            RejectReason::kTimeBackwards);
  EXPECT_EQ(both([](TrackSample& s) { s.time_ns = at_ns(100.0); }, at_ns(0.0) - 90000 * kNsPerS),
            RejectReason::kTimeAhead);
}

TEST(TrackPicture, TimeAheadIsMeasuredFromTheMedianNotTheNewestTrack) {
  TrackPicture picture;
  accept(picture, sample("A", 100.0));
  accept(picture, sample("B", 100.0));
  accept(picture, sample("C", 125.0));
  EXPECT_EQ(clock_ns(picture), at_ns(100.0));
  // 6 s after its own last sample but 31 s ahead of the clock.
  EXPECT_EQ(rejection(picture, sample("C", 131.0)), RejectReason::kTimeAhead);
  // So is a new track there.
  EXPECT_EQ(rejection(picture, sample("D", 131.0)), RejectReason::kTimeAhead);
  accept(picture, sample("A", 120.0));
  accept(picture, sample("B", 120.0));
  EXPECT_EQ(clock_ns(picture), at_ns(120.0));
  accept(picture, sample("C", 131.0));
  accept(picture, sample("D", 131.0));
  EXPECT_EQ(picture.rejected(RejectReason::kTimeAhead), 2u);
}

TEST(TrackPicture, ReplayedHistoryFarBehindTheWallClockIsAccepted) {
  TrackPicture picture;
  const std::int64_t wall_2024_ns = 1'717'200'000'000'000'000;  // six years after the data
  for (int i = 0; i < 10; ++i) accept(picture, sample("4CA7A8", i), wall_2024_ns);
  EXPECT_EQ(picture.accepted(), 10u);
  EXPECT_EQ(clock_ns(picture), at_ns(9.0));
}

TEST(TrackPicture, TheFirstSampleSetsTheClockButMeetsTheWallBound) {
  TrackPicture picture;
  // No clock yet: only the wall bound applies.
  EXPECT_EQ(rejection(picture, sample("A", 0.0), at_ns(0.0) - 86400 * kNsPerS - 1),
            RejectReason::kWallAhead);
  accept(picture, sample("A", 0.0));
  EXPECT_EQ(clock_ns(picture), at_ns(0.0));
  // Emptied, the picture has no clock again: an hour later is a fresh start, not time_ahead.
  ASSERT_TRUE(picture.remove_track("A"));
  EXPECT_FALSE(picture.data_time_ns().has_value());
  accept(picture, sample("B", 3600.0), at_ns(3600.0));
  EXPECT_EQ(clock_ns(picture), at_ns(3600.0));
}

TEST(TrackPicture, CountsRejectionsMadeBeforeThePicture) {
  TrackPicture picture;
  picture.count_rejection(RejectReason::kTooLong);
  picture.count_rejection(RejectReason::kTooLong);
  EXPECT_EQ(picture.rejected(RejectReason::kTooLong), 2u);
  EXPECT_EQ(picture.rejected_by_reason()[static_cast<std::size_t>(RejectReason::kTooLong)], 2u);
  EXPECT_EQ(picture.rejected(), 2u);
  EXPECT_EQ(picture.received(), 2u);
  EXPECT_EQ(picture.accepted(), 0u);
  EXPECT_TRUE(picture.empty());
}

TEST(TrackPicture, DataClockIsTheMedianOfTheNewestTimes) {
  TrackPicture picture;
  accept(picture, sample("A", 100.0));
  EXPECT_EQ(clock_ns(picture), at_ns(100.0));  // 1 track
  accept(picture, sample("B", 120.0));
  EXPECT_EQ(clock_ns(picture), at_ns(120.0));  // 2: the upper middle of {100, 120}
  accept(picture, sample("C", 105.0));
  EXPECT_EQ(clock_ns(picture), at_ns(105.0));  // 3: {100, 105, 120}
  accept(picture, sample("D", 110.0));
  EXPECT_EQ(clock_ns(picture), at_ns(110.0));  // 4: the upper middle of {100, 105, 110, 120}
  accept(picture, sample("E", 95.0));
  EXPECT_EQ(clock_ns(picture), at_ns(105.0));  // 5: {95, 100, 105, 110, 120}

  // Under updates: only each track's newest time counts.
  accept(picture, sample("A", 125.0));  // {95, 105, 110, 120, 125}
  EXPECT_EQ(clock_ns(picture), at_ns(110.0));
  accept(picture, sample("E", 130.0));  // {105, 110, 120, 125, 130}
  EXPECT_EQ(clock_ns(picture), at_ns(120.0));
  accept(picture, sample("C", 106.0));  // {106, 110, 120, 125, 130}
  EXPECT_EQ(clock_ns(picture), at_ns(120.0));
  ASSERT_TRUE(picture.remove_track("B"));  // {106, 110, 125, 130}
  EXPECT_EQ(clock_ns(picture), at_ns(125.0));
  EXPECT_FALSE(picture.remove_track("B"));
}

TEST(DataClock, MatchesASortedCopyUnderRandomChanges) {
  // The two-multiset median against the definition (sorted[n / 2]) over 20,000 changes.
  simulator::Rng rng(11);
  DataClock clock;
  std::vector<std::int64_t> times;
  EXPECT_FALSE(clock.median_ns().has_value());
  for (int step = 0; step < 20000; ++step) {
    const auto op = simulator::uniform_int(rng, 0, times.size() < 50 ? 1 : 2);
    const std::int64_t t = simulator::uniform_int(rng, 0, 40);  // small range: many duplicates
    if (op == 0 || times.empty()) {
      clock.insert(t);
      times.push_back(t);
    } else {
      const auto i = static_cast<std::size_t>(
          simulator::uniform_int(rng, 0, static_cast<std::int64_t>(times.size()) - 1));
      if (op == 1) {
        clock.replace(times[i], t);
        times[i] = t;
      } else {
        clock.erase(times[i]);
        times.erase(times.begin() + static_cast<std::ptrdiff_t>(i));
      }
    }
    std::vector<std::int64_t> sorted = times;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_EQ(clock.size(), sorted.size());
    if (sorted.empty()) {
      ASSERT_FALSE(clock.median_ns().has_value());
    } else {
      ASSERT_EQ(clock.median_ns(), sorted[sorted.size() / 2]) << "step " << step;
    }
  }
}

TEST(TrackPicture, DropsTracksMoreThanTheTimeoutBehindTheClock) {
  TrackPicture picture;
  accept(picture, sample("A", 100.0));
  accept(picture, sample("B", 125.0));
  accept(picture, sample("C", 130.0));
  accept(picture, sample("D", 131.0));
  accept(picture, sample("E", 131.0));  // {100, 125, 130, 131, 131}: clock 130
  EXPECT_EQ(clock_ns(picture), at_ns(130.0));
  EXPECT_TRUE(picture.drop_stale().empty());  // A is exactly 30 s behind: kept
  EXPECT_EQ(picture.size(), 5u);

  TrackSample c = sample("C", 130.0);
  c.time_ns += 1;  // the clock moves 1 ns: A is now 30 s + 1 ns behind
  accept(picture, c);
  const std::vector<std::string> dropped = picture.drop_stale();
  EXPECT_EQ(dropped, std::vector<std::string>{"A"});
  EXPECT_EQ(picture.size(), 4u);
  EXPECT_EQ(picture.find("A"), nullptr);
  EXPECT_EQ(clock_ns(picture), at_ns(131.0));  // {125, 130+, 131, 131}
  // A returns as a new track.
  const OfferResult back = picture.offer(sample("A", 132.0), kWallNs);
  ASSERT_TRUE(back.is_accepted());
  EXPECT_TRUE(back.is_new());
}

TEST(TrackPicture, TheTimeoutIsASetting) {
  PictureSettings settings;
  settings.track_timeout_s = 5.0;
  TrackPicture picture(settings);
  accept(picture, sample("A", 100.0));
  accept(picture, sample("B", 106.0));
  accept(picture, sample("C", 106.0));
  const std::vector<std::string> dropped = picture.drop_stale();
  EXPECT_EQ(dropped, std::vector<std::string>{"A"});
  EXPECT_EQ(picture.size(), 2u);
}

// Real feeds report level aircraft at +-64 ft/min (0.325 m/s): inside the dead band a rate is
// level; outside it, and with no dead band, it is kept as reported.
TEST(TrackPicture, AVerticalRateInsideTheDeadBandIsLevel) {
  PictureSettings settings;
  settings.vertical_rate_dead_band_mps = 0.5;
  TrackPicture picture(settings);
  TrackSample s = sample("A", 100.0);
  s.vs_mps = -0.325;
  EXPECT_EQ(picture.offer(s, kWallNs).track().sample.vs_mps, 0.0);
  s = sample("A", 101.0);
  s.vs_mps = 0.65;
  EXPECT_EQ(picture.offer(s, kWallNs).track().sample.vs_mps, 0.65);
  TrackPicture without;
  s = sample("B", 100.0);
  s.vs_mps = 0.325;
  EXPECT_EQ(without.offer(s, kWallNs).track().sample.vs_mps, 0.325);
  PictureSettings negative;
  negative.vertical_rate_dead_band_mps = -0.1;
  EXPECT_THROW(TrackPicture{negative}, std::invalid_argument);
}

TEST(TrackPicture, RejectsUnusableSettings) {
  PictureSettings negative;
  negative.max_ahead_s = -1.0;
  EXPECT_THROW(TrackPicture{negative}, std::invalid_argument);
  PictureSettings nan;
  nan.track_timeout_s = kNan;
  EXPECT_THROW(TrackPicture{nan}, std::invalid_argument);
  PictureSettings gains;
  gains.gains.beta = 0.2;
  EXPECT_THROW(TrackPicture{gains}, std::invalid_argument);
}

TEST(TrackPicture, IteratesTracksById) {
  TrackPicture picture;
  for (const char* id : {"C", "A", "B"}) accept(picture, sample(id, 1.0));
  std::vector<std::string> ids;
  for (const auto& [id, track] : picture.tracks()) {
    EXPECT_EQ(id, track.sample.track_id);
    ids.push_back(id);
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"A", "B", "C"}));
  EXPECT_EQ(picture.size(), 3u);
}

icd::FlightPlan plan(const std::string& callsign) {
  icd::FlightPlan p;
  p.callsign = callsign;
  p.aircraft_type = "B738";
  p.route = {{"P1", 30.0, 113.0}, {"P2", 30.2, 116.0}};
  p.active_waypoint = 1;
  p.cleared_alt_m = 8900.0;
  p.cleared_cas_mps = 0.0;
  p.offset_m = 0.0;
  p.time_ns = at_ns(0.0);
  return p;
}

TEST(TrackPicture, JoinsFlightPlansByCallSign) {
  TrackPicture picture;
  EXPECT_FALSE(picture.set_flight_plan(plan("CCA1234")).has_value());
  EXPECT_FALSE(picture.set_flight_plan(plan("CES5678")).has_value());
  EXPECT_EQ(picture.flight_plan_count(), 2u);

  accept(picture, sample("4CA7A8", 0.0));  // call sign CCA1234
  TrackSample unidentified = sample("7801F0", 0.0);
  unidentified.callsign.clear();
  accept(picture, unidentified);
  TrackSample other = sample("780ABC", 0.0);
  other.callsign = "CSN3001";
  accept(picture, other);

  const icd::FlightPlan* joined = picture.flight_plan_of(*picture.find("4CA7A8"));
  ASSERT_NE(joined, nullptr);
  EXPECT_EQ(joined->callsign, "CCA1234");
  EXPECT_EQ(picture.flight_plan_of(*picture.find("7801F0")), nullptr);  // no call sign
  EXPECT_EQ(picture.flight_plan_of(*picture.find("780ABC")), nullptr);  // no plan

  // Replaced by a newer plan, then removed.
  icd::FlightPlan newer = plan("CCA1234");
  newer.cleared_alt_m = 9800.0;
  EXPECT_FALSE(picture.set_flight_plan(newer).has_value());
  EXPECT_EQ(picture.flight_plan_of(*picture.find("4CA7A8"))->cleared_alt_m, 9800.0);
  EXPECT_TRUE(picture.remove_flight_plan("CCA1234"));
  EXPECT_FALSE(picture.remove_flight_plan("CCA1234"));
  EXPECT_EQ(picture.flight_plan_of(*picture.find("4CA7A8")), nullptr);
  EXPECT_EQ(picture.flight_plan_count(), 1u);
}

TEST(TrackPicture, RefusesBadFlightPlansNamingTheField) {
  const std::vector<std::pair<std::string, std::function<void(icd::FlightPlan&)>>> cases{
      {"callsign", [](icd::FlightPlan& p) { p.callsign.clear(); }},
      {"route", [](icd::FlightPlan& p) { p.route.pop_back(); }},
      {"route", [](icd::FlightPlan& p) { p.route.clear(); }},
      {"route[1].lat_deg", [](icd::FlightPlan& p) { p.route[1].lat_deg = 91.0; }},
      {"route[0].lat_deg", [](icd::FlightPlan& p) { p.route[0].lat_deg = kNan; }},
      {"route[1].lon_deg", [](icd::FlightPlan& p) { p.route[1].lon_deg = -180.5; }},
      {"route[0].lon_deg", [](icd::FlightPlan& p) { p.route[0].lon_deg = kInf; }},
      {"active_waypoint", [](icd::FlightPlan& p) { p.active_waypoint = 2; }},
      {"cleared_alt_m", [](icd::FlightPlan& p) { p.cleared_alt_m = 20000.5; }},
      {"cleared_alt_m", [](icd::FlightPlan& p) { p.cleared_alt_m = -501.0; }},
      {"cleared_alt_m", [](icd::FlightPlan& p) { p.cleared_alt_m = kNan; }},
      {"cleared_cas_mps", [](icd::FlightPlan& p) { p.cleared_cas_mps = -0.1; }},
      {"cleared_cas_mps", [](icd::FlightPlan& p) { p.cleared_cas_mps = kNan; }},
      {"offset_m", [](icd::FlightPlan& p) { p.offset_m = kNan; }},
  };
  TrackPicture picture;
  ASSERT_FALSE(picture.set_flight_plan(plan("CCA1234")).has_value());
  std::uint64_t refused = 0;
  for (const auto& [field, spoil] : cases) {
    icd::FlightPlan bad = plan("CCA1234");
    spoil(bad);
    const std::optional<std::string> reason = picture.set_flight_plan(bad);
    ASSERT_TRUE(reason.has_value()) << field;
    EXPECT_EQ(reason->rfind(field + ":", 0), 0u) << *reason;
    EXPECT_EQ(picture.rejected_plans(), ++refused);
  }
  // The good plan stood through all of it; bad plans under new call signs were not stored.
  EXPECT_EQ(picture.flight_plan_count(), 1u);
  icd::FlightPlan fresh = plan("CES5678");
  fresh.active_waypoint = 7;
  EXPECT_TRUE(picture.set_flight_plan(fresh).has_value());
  EXPECT_EQ(picture.flight_plan_count(), 1u);
  accept(picture, sample("4CA7A8", 0.0));
  const icd::FlightPlan* kept = picture.flight_plan_of(*picture.find("4CA7A8"));
  ASSERT_NE(kept, nullptr);
  EXPECT_EQ(kept->cleared_alt_m, 8900.0);
  // Boundary values are fine.
  icd::FlightPlan edge = plan("CSN3001");
  edge.cleared_alt_m = 20000.0;
  edge.route[0] = {"N", 90.0, -180.0};
  edge.active_waypoint = 0;
  EXPECT_FALSE(picture.set_flight_plan(edge).has_value());
}

TEST(TrackPicture, PerformanceFromTrackThenPlanThenFallback) {
  const auto& table = simulator::PerformanceTable::builtin();
  ASSERT_TRUE(table.contains("B738"));
  ASSERT_TRUE(table.contains("B77W"));
  ASSERT_FALSE(table.contains("ZZZZ"));
  TrackPicture picture;
  const auto track_of_type = [&](const std::string& id, const std::string& type,
                                 const std::string& callsign) -> const TrackState& {
    TrackSample s = sample(id, 0.0);
    s.aircraft_type = type;
    s.callsign = callsign;
    accept(picture, s);
    return *picture.find(id);
  };

  const TrackPerformance none = picture.performance_of(track_of_type("T1", "", ""));
  EXPECT_TRUE(none.is_fallback());
  EXPECT_EQ(none.performance.icao_type, simulator::PerformanceTable::kFallbackType);
  const TrackPerformance unknown = picture.performance_of(track_of_type("T2", "ZZZZ", ""));
  EXPECT_EQ(unknown.source, TypeSource::kFallback);
  EXPECT_EQ(unknown.performance.icao_type, "A320");
  const TrackPerformance known = picture.performance_of(track_of_type("T3", "B738", ""));
  EXPECT_EQ(known.source, TypeSource::kTrack);
  EXPECT_FALSE(known.is_fallback());
  EXPECT_EQ(known.performance.icao_type, "B738");

  // The plan's type where the track's is empty or unknown; the track's own wins when known.
  icd::FlightPlan p = plan("CCA1234");
  p.aircraft_type = "B77W";
  ASSERT_FALSE(picture.set_flight_plan(p).has_value());
  const TrackPerformance from_plan = picture.performance_of(track_of_type("T4", "", "CCA1234"));
  EXPECT_EQ(from_plan.source, TypeSource::kFlightPlan);
  EXPECT_EQ(from_plan.performance.icao_type, "B77W");
  EXPECT_EQ(picture.performance_of(track_of_type("T5", "ZZZZ", "CCA1234")).performance.icao_type,
            "B77W");
  EXPECT_EQ(picture.performance_of(track_of_type("T6", "B738", "CCA1234")).source,
            TypeSource::kTrack);
  p.aircraft_type = "ZZZZ";
  ASSERT_FALSE(picture.set_flight_plan(p).has_value());
  EXPECT_TRUE(picture.performance_of(*picture.find("T4")).is_fallback());
}

// Real feeds seldom carry a type: the deployment's table names it by address, after the track's
// and the plan's own; the fallback flies what the table does not know, with its ceiling raised
// to the traffic's (business jets at FL470).
TEST(TrackPicture, TheTypeTableNamesATypeByAddressAndTheFallbackFliesTheRest) {
  PictureSettings settings;
  settings.types_by_address = {{0x4B1803, "B77W"}, {0x3C6444, "GLF6"}};
  settings.fallback_type = "B788";
  settings.fallback_ceiling_m = 14935.0;
  TrackPicture picture(settings);
  const auto track_with = [&](const std::string& id, std::uint32_t icao24,
                              const std::string& type) -> const TrackState& {
    TrackSample s = sample(id, 0.0);
    s.icao24 = icao24;
    s.aircraft_type = type;
    accept(picture, s);
    return *picture.find(id);
  };
  const TrackPerformance listed = picture.performance_of(track_with("T1", 0x4B1803, ""));
  EXPECT_EQ(listed.source, TypeSource::kTypeTable);
  EXPECT_EQ(listed.performance.icao_type, "B77W");
  EXPECT_EQ(listed.performance.ceiling_m, 13100.0) << "a known type keeps its own ceiling";
  EXPECT_EQ(picture.performance_of(track_with("T2", 0x4B1803, "A321")).source, TypeSource::kTrack);
  const TrackPerformance unlisted = picture.performance_of(track_with("T3", 0x3C6444, ""));
  EXPECT_TRUE(unlisted.is_fallback()) << "GLF6 is not in the performance table";
  EXPECT_EQ(unlisted.performance.icao_type, "B788");
  EXPECT_EQ(unlisted.performance.ceiling_m, 14935.0);
  EXPECT_EQ(simulator::PerformanceTable::builtin().find("B788")->ceiling_m, 13100.0)
      << "the table's own B788 is untouched";
  EXPECT_TRUE(picture.performance_of(track_with("T4", 0, "")).is_fallback());

  // A copy of the picture (a search's) flies the same figures, at the same address.
  const TrackPicture copy = picture;
  EXPECT_EQ(&copy.performance_of(*copy.find("T3")).performance, &unlisted.performance);

  settings.fallback_type = "ZZZZ";
  EXPECT_THROW(TrackPicture{settings}, std::invalid_argument);
}

TEST(TrackPictureDeathTest, AskingARejectionForItsTrackAborts) {
  TrackPicture picture;
  TrackSample s = sample("4CA7A8", 0.0);
  s.lat_deg = kNan;
  const OfferResult r = picture.offer(s, kWallNs);
  EXPECT_DEATH((void)r.track(), "rejected");
}

}  // namespace
}  // namespace atc::service
