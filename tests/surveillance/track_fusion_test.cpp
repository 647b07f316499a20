// Samples of one Mode S address from several sources: the most accurate fresh source leads, the
// others take over when it falls silent, the track is FUSED while more than one reports it, its
// samples never go back in time, and its instance ends only when no source reports it.
#include "atc/surveillance/track_fusion.hpp"

#include <gtest/gtest.h>

namespace atc::surveillance {
namespace {

constexpr std::int64_t kS = 1'000'000'000;

icd::Track sample(std::int64_t t_s, icd::TrackSource source, const std::string& callsign = "") {
  icd::Track t;
  t.track_id = "4CA7A8";
  t.icao24 = 0x4CA7A8;
  t.callsign = callsign;
  t.time_ns = t_s * kS;
  t.source = source;
  return t;
}

constexpr std::uint64_t kAdsbSource = 0, kRadarSource = 1, kSystemSource = 2;

TEST(TrackFusion, TheMostAccurateFreshSourceLeadsAndTheTrackIsFused) {
  TrackFusion fusion(5.0);
  // The radar alone: its plot goes out as it is.
  auto out = fusion.admit(sample(100, icd::TrackSource::kRadar, "RYR174C"), kRadarSource,
                          SourceAccuracy::kRadarPlot);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->source, icd::TrackSource::kRadar);
  // ADS-B joins: it leads, the track is fused, the call sign kept from the radar.
  out = fusion.admit(sample(101, icd::TrackSource::kAdsb), kAdsbSource, SourceAccuracy::kAdsb);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->source, icd::TrackSource::kFused);
  EXPECT_EQ(out->callsign, "RYR174C");
  // The radar's next plot stands by while ADS-B is fresh; so does a system track's.
  EXPECT_FALSE(fusion.admit(sample(104, icd::TrackSource::kRadar), kRadarSource,
                            SourceAccuracy::kRadarPlot));
  EXPECT_FALSE(fusion.admit(sample(104, icd::TrackSource::kRadar), kSystemSource,
                            SourceAccuracy::kSystemTrack));
  out = fusion.admit(sample(105, icd::TrackSource::kAdsb), kAdsbSource, SourceAccuracy::kAdsb);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->source, icd::TrackSource::kFused);
  // ADS-B falls silent: after the window the system track leads (fused with the radar), and
  // then, the system track silent too, the radar alone.
  EXPECT_FALSE(
      fusion.admit(sample(109, icd::TrackSource::kRadar), kRadarSource, SourceAccuracy::kRadarPlot))
      << "the system track (104) is fresher and more accurate than a plot";
  out = fusion.admit(sample(111, icd::TrackSource::kRadar), kSystemSource,
                     SourceAccuracy::kSystemTrack);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->source, icd::TrackSource::kFused) << "the radar's 109 is within the window";
  out =
      fusion.admit(sample(118, icd::TrackSource::kRadar), kRadarSource, SourceAccuracy::kRadarPlot);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->source, icd::TrackSource::kRadar);
}

TEST(TrackFusion, AFusedTracksSamplesNeverGoBackInTime) {
  TrackFusion fusion(5.0);
  ASSERT_TRUE(
      fusion.admit(sample(100, icd::TrackSource::kAdsb), kAdsbSource, SourceAccuracy::kAdsb));
  // A second ADS-B receiver, a little behind: equals, but not newer.
  EXPECT_FALSE(fusion.admit(sample(99, icd::TrackSource::kAdsb), 3, SourceAccuracy::kAdsb));
  EXPECT_FALSE(fusion.admit(sample(100, icd::TrackSource::kAdsb), 3, SourceAccuracy::kAdsb));
  const auto out = fusion.admit(sample(101, icd::TrackSource::kAdsb), 3, SourceAccuracy::kAdsb);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->source, icd::TrackSource::kFused);
}

TEST(TrackFusion, ATrackWithoutAnAddressPassesAsItIs) {
  TrackFusion fusion(5.0);
  icd::Track t = sample(100, icd::TrackSource::kRadar);
  t.track_id = "25/100/4713";
  t.icao24 = 0;
  const auto out = fusion.admit(t, kRadarSource, SourceAccuracy::kRadarPlot);
  ASSERT_TRUE(out);
  EXPECT_EQ(*out, t);
  EXPECT_EQ(fusion.tracks(), 0U);
}

TEST(TrackFusion, ATrackEndsOnlyWhenNoOtherSourceReportsIt) {
  TrackFusion fusion(5.0);
  ASSERT_TRUE(fusion.admit(sample(100, icd::TrackSource::kRadar), kSystemSource,
                           SourceAccuracy::kSystemTrack));
  ASSERT_TRUE(
      fusion.admit(sample(101, icd::TrackSource::kAdsb), kAdsbSource, SourceAccuracy::kAdsb));
  EXPECT_FALSE(fusion.end("4CA7A8", kSystemSource)) << "ADS-B reports it still";
  EXPECT_TRUE(fusion.end("4CA7A8", kAdsbSource));
  EXPECT_EQ(fusion.tracks(), 0U);
  EXPECT_TRUE(fusion.end("4CA7A8", kAdsbSource)) << "an unknown track: nothing goes on";
}

}  // namespace
}  // namespace atc::surveillance
