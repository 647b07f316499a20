// One aircraft reported at once by three sources, an SBS-1 receiver, an ADS-B ground station
// (CAT021) and a radar (CAT048), all with its Mode S address: atc-gateway publishes one track,
// FUSED, its samples in time order, its positions ADS-B's (the radar's plots, placed far off
// here, never lead while ADS-B is fresh). Every sample the fusion lets out is published
// (--min-interval 0), so that a radar plot let out would be seen.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atc/dds/reader.hpp"
#include "atc/surveillance/asterix_encoder.hpp"
#include "pcap_file.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using namespace std::chrono_literals;
using surveillance::asterix::Field;
using surveillance::asterix::RecordWriter;

const std::vector<std::string> kEnv{"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR};
constexpr std::int64_t kS = 1'000'000'000;
constexpr std::int64_t kT0 = 1'798'106'400LL * kS;  // 2026-12-24 10:00:00 UTC
constexpr int kSeconds = 30;

// The aircraft's true position `t_s` seconds after kT0.
double lat_at(double t_s) { return 45.5 + 0.001 * t_s; }
double lon_at(double t_s) { return 16.0 + 0.002 * t_s; }

TEST(AtcGatewayFusion, OneAircraftFromThreeSourcesIsOneFusedTrackLedByAdsb) {
  const std::string dir = ::testing::TempDir();
  // SBS-1: a velocity and a position every whole second (UTC, the default zone).
  const std::string sbs = dir + "/fusion.sbs";
  {
    std::ofstream out(sbs);
    for (int k = 0; k < kSeconds; ++k) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "MSG,4,1,1,4CA7A8,1,2026/12/24,10:00:%02d.000,2026/12/24,10:00:%02d.000,,,447,"
                    "60,,,0,,0,0,0,0\r\n"
                    "MSG,3,1,1,4CA7A8,1,2026/12/24,10:00:%02d.000,2026/12/24,10:00:%02d.000,,37000,"
                    ",,%.6f,%.6f,,,0,0,0,0\r\n",
                    k, k, k, k, lat_at(k), lon_at(k));
      out << line;
    }
  }
  // ASTERIX: CAT021 at every half second past, a CAT048 plot every 4 s from radar 25/12, whose
  // range and azimuth put it far from where ADS-B says.
  std::vector<atc::test::CapturedDatagram> datagrams;
  const auto cat021 = *surveillance::asterix::find_edition(21, "2.6");
  const auto cat048 = *surveillance::asterix::find_edition(48, "1.31");
  for (int k = 0; k < kSeconds; ++k) {
    const double t_s = k + 0.5;
    if (k % 4 == 0) {
      RecordWriter plot(cat048);
      plot.set(Field::kSac, 25);
      plot.set(Field::kSic, 12);
      plot.set(Field::kTimeOfDayS, 36'000.0 + k + 0.7);  // after CAT021's, before SBS-1's next
      plot.set(Field::kRhoNm, 60.0);
      plot.set(Field::kThetaDeg, 10.0);
      plot.set(Field::kFlightLevel, 370.0);
      plot.set(Field::kAddress, 0x4CA7A8);
      plot.set(Field::kTrackNumber, 77);
      plot.set(Field::kGroundSpeedNmps, 230.0 / 1852.0);
      plot.set(Field::kTrackAngleDeg, 60.0);
      plot.set(Field::kAltitudeResolution, 1);
      datagrams.emplace_back(kT0 + (k * 1000 + 900) * 1'000'000LL,
                             surveillance::asterix::data_block(48, {plot.bytes()}));
    }
    RecordWriter adsb(cat021);
    adsb.set(Field::kSac, 25);
    adsb.set(Field::kSic, 201);
    adsb.set(Field::kAddressType, 0);
    adsb.set(Field::kTrackNumber, 5);
    adsb.set(Field::kTimeOfReceptionS, 36'000.0 + t_s);
    adsb.set(Field::kLatHighResDeg, lat_at(t_s));
    adsb.set(Field::kLonHighResDeg, lon_at(t_s));
    adsb.set(Field::kAddress, 0x4CA7A8);
    adsb.set(Field::kFlightLevel, 370.0);
    adsb.set(Field::kBaroRateFpm, 0.0);
    adsb.set(Field::kGroundSpeedNmps, 230.0 / 1852.0);
    adsb.set(Field::kTrackAngleDeg, 60.0);
    adsb.set(Field::kTargetId, "RYR174C");
    datagrams.emplace_back(kT0 + (k * 1000 + 800) * 1'000'000LL,
                           surveillance::asterix::data_block(21, {adsb.bytes()}));
  }
  std::sort(datagrams.begin(), datagrams.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::string pcap = dir + "/fusion.pcap";
  atc::test::write_udp_pcap(pcap, datagrams, 8600);

  const int domain = domain_id(kGatewayFusion);
  Participant p(local_options(domain));
  Reader<icd::Track> reader(p);
  Child gateway({ATC_GATEWAY_PATH, "--domain", std::to_string(domain), "--profile", "local",
                 "--rate", "10", "--min-interval", "0", "--wait-readers", "1", "--sensor",
                 "25/12=45.0,16.0,300", "--json", "sbs:" + sbs, "pcap:" + pcap},
                kEnv);
  std::vector<icd::Track> heard;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (!gateway.poll() && std::chrono::steady_clock::now() < deadline)
    for (const Received<icd::Track>& r : reader.take(10ms))
      if (r.meta.valid_data) heard.push_back(r.data);
  ASSERT_EQ(gateway.wait(10s), 0) << gateway.stderr_text();
  ASSERT_GE(heard.size(), 20U) << gateway.stderr_text();
  std::size_t fused = 0;
  for (std::size_t i = 0; i < heard.size(); ++i) {
    const icd::Track& t = heard[i];
    EXPECT_EQ(t.track_id, "4CA7A8") << "one aircraft, one track";
    if (i > 0) {
      EXPECT_GT(t.time_ns, heard[i - 1].time_ns) << "never back in time";
    }
    const double t_s = static_cast<double>(t.time_ns - kT0) / kS;
    EXPECT_NEAR(t.lat_deg, lat_at(t_s), 2e-6) << "ADS-B's position at " << t_s << " s";
    EXPECT_NEAR(t.lon_deg, lon_at(t_s), 2e-6) << t_s;
    if (t_s >= 0.5) {  // once CAT021 has given it
      EXPECT_EQ(t.callsign, "RYR174C") << "CAT021's identification, also on SBS-1's samples";
    }
    if (t.source == icd::TrackSource::kFused) ++fused;
  }
  EXPECT_GE(fused, heard.size() - 2) << "fused once a second source reported it";
  std::string line, last;
  while (gateway.read_line(line, 100ms)) last = line;
  const nlohmann::json summary = nlohmann::json::parse(last);
  EXPECT_EQ(summary.at("tracks"), 1);
  EXPECT_EQ(summary.at("sources").at(1).at("samples").get<int>() > 0, true) << last;
}

}  // namespace
}  // namespace atc::dds::test
