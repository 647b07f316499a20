// OpenSky state vector files: the Switzerland day in JSON (the traffic library's export: ft, kt,
// ft/min) and its CSV copy give the same samples; OpenSky's own CSV columns in SI; gzip or not;
// each refused row counted by its reason; files that are neither refused naming what is wrong.
#include "atc/surveillance/opensky_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <tuple>

#include "atc/common/input_error.hpp"

namespace atc::surveillance {
namespace {

const std::string kDir = std::string(ATC_SHARED_DIR) + "/realdata/opensky_switzerland_2018";
constexpr double kFt = 0.3048;
constexpr double kKt = 1852.0 / 3600.0;
constexpr double kFpm = 0.3048 / 60.0;

class OpenSky : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("atc-opensky-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text, bool gzip = false) {
    std::string path = (dir_ / name).string();
    if (gzip) {
      gzFile out = gzopen(path.c_str(), "wb");
      gzwrite(out, text.data(), static_cast<unsigned>(text.size()));
      gzclose(out);
    } else {
      std::ofstream(path) << text;
    }
    return path;
  }
  std::filesystem::path dir_;
};

TEST_F(OpenSky, TheSwitzerlandDayReadsTheSameFromItsJsonAndItsCsv) {
  const std::string json = kDir + "/switzerland.json.gz";
  const std::string csv = kDir + "/switzerland_tracks_derived.csv.gz";
  if (!std::filesystem::exists(json) || !std::filesystem::exists(csv))
    GTEST_SKIP() << "no OpenSky Switzerland files in " << kDir;
  OpenSkyFile a = read_opensky(json, 7.62);
  OpenSkyFile b = read_opensky(csv, 7.62);
  EXPECT_EQ(a.format, "json");
  EXPECT_EQ(b.format, "csv");
  EXPECT_EQ(a.rows, 139'098U);
  EXPECT_EQ(a.drops.total(), 0U);
  ASSERT_EQ(a.samples.size(), 139'098U);
  EXPECT_TRUE(std::is_sorted(a.samples.begin(), a.samples.end(),
                             [](const auto& x, const auto& y) { return x.time_ns < y.time_ns; }));
  std::set<std::string> ids, callsigns;
  for (const icd::Track& t : a.samples) {
    ids.insert(t.track_id);
    callsigns.insert(t.callsign);
    EXPECT_EQ(t.time_ns % 10'000'000'000, 0) << "the 10 s grid";
  }
  EXPECT_EQ(ids.size(), 842U);
  EXPECT_EQ(callsigns.size(), 1'243U);
  // The same rows (the CSV has the JSON's, time-sorted; within one time another order).
  const auto key = [](const icd::Track& t) { return std::tie(t.time_ns, t.track_id); };
  const auto by_key = [&](const icd::Track& x, const icd::Track& y) { return key(x) < key(y); };
  std::sort(a.samples.begin(), a.samples.end(), by_key);
  std::sort(b.samples.begin(), b.samples.end(), by_key);
  ASSERT_EQ(b.samples.size(), a.samples.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const icd::Track& x = a.samples[i];
    const icd::Track& y = b.samples[i];
    // The CSV holds 5 decimals of a degree (about 1 m), 1 of a knot and a degree (359.97 is
    // 360.0 there, 0 once read), whole feet and ft/min (some of the JSON's values are
    // interpolated, from its resampling to 10 s: 34975.51 ft, -1.6 ft/min).
    if (x.track_id != y.track_id || x.time_ns != y.time_ns || x.callsign != y.callsign ||
        std::abs(x.lat_deg - y.lat_deg) > 1e-5 || std::abs(x.lon_deg - y.lon_deg) > 1e-5 ||
        std::abs(x.alt_m - y.alt_m) > 0.5 * kFt + 1e-9 ||
        std::abs(x.gs_mps - y.gs_mps) > 0.06 * kKt ||
        std::abs(std::remainder(x.track_deg - y.track_deg, 360.0)) > 0.06 ||
        std::abs(x.vs_mps - y.vs_mps) > 0.5 * kFpm + 1e-9) {
      if (++differ <= 3)
        ADD_FAILURE() << x.track_id << " at " << x.time_ns << ": " << x.callsign << "/"
                      << y.callsign << " " << x.lat_deg - y.lat_deg << " " << x.lon_deg - y.lon_deg
                      << " " << x.alt_m - y.alt_m << " " << x.gs_mps - y.gs_mps << " "
                      << x.track_deg << "/" << y.track_deg << " " << x.vs_mps - y.vs_mps;
    }
  }
  EXPECT_EQ(differ, 0U);
  // Its first CSV row: 1533099600,4067f2,TOM2XE,46.67923,10.20218,38000,438.1,292.4,0.
  const auto first = std::find_if(b.samples.begin(), b.samples.end(), [](const icd::Track& t) {
    return t.track_id == "4067F2" && t.time_ns == 1'533'099'600'000'000'000;
  });
  ASSERT_NE(first, b.samples.end());
  EXPECT_EQ(first->callsign, "TOM2XE");
  EXPECT_EQ(first->icao24, 0x4067F2U);
  EXPECT_DOUBLE_EQ(first->lat_deg, 46.67923);
  EXPECT_DOUBLE_EQ(first->alt_m, 38'000 * kFt);
  EXPECT_DOUBLE_EQ(first->gs_mps, 438.1 * kKt);
  EXPECT_DOUBLE_EQ(first->track_deg, 292.4);
  EXPECT_DOUBLE_EQ(first->alt_quantum_m, 7.62);
  EXPECT_EQ(first->source, icd::TrackSource::kAdsb);
}

TEST_F(OpenSky, OpenSkysOwnColumnsAreSiAndEveryRefusalHasItsReason) {
  const std::string text =
      "time,icao24,lat,lon,velocity,heading,vertrate,callsign,onground,alert,spi,squawk,"
      "baroaltitude,geoaltitude,lastposupdate,lastcontact\n"
      "1533110410,4b1806,47.1,8.5,230.5,91.0,-5.2,SWR12   ,false,false,false,1000,10972.8,"
      "11100,1533110409.9,1533110410.0\n"
      "1533110400,4b1806,47.0,8.4,230.0,90.0,-5.0,SWR12   ,false,false,false,1000,10980.4,"
      "11100,1533110399.9,1533110400.0\n"
      "1533110400,4b1807,47.0,8.4,0,90.0,0,SWR13,true,false,false,1000,400,400,1,1\n"
      "1533110400,4b1808,47.0,8.4,230.0,90.0,,SWR14,false,false,false,1000,10980.4,,1,1\n"
      "1533110400,4b1809,123.0,8.4,230.0,90.0,0,SWR15,false,false,false,1000,10980.4,,1,1\n"
      "1533110400,xyz,47.0,8.4,230.0,90.0,0,SWR16,false,false,false,1000,10980.4,,1,1\n"
      "1533110400,4b180a,nan,8.4,230.0,90.0,0,SWR17,false,false,false,1000,10980.4,,1,1\n"
      "1533110400,4b180b,47.0,8.4,230.0,90.0,0,SWR18,false,false,false,1000,,,1,1\n"
      "1533110400,4b180c,47.0,8.4,230.0,90.0,0,ABCDEFGHIJ,false,false,false,1000,10000,,1,1\n"
      "1533110400,4b180d,47.0,8.4,500.0,90.0,0,SWR19,false,false,false,1000,10000,,1,1\n"
      ",4b180e,47.0,8.4,230.0,90.0,0,SWR20,false,false,false,1000,10000,,1,1\n"
      "1533110400,4b180f,,8.4,230.0,90.0,0,SWR21,false,false,false,1000,10000,,1,1\n"
      "1533110400,4b1810,47.0\n";
  for (const bool gzip : {false, true}) {
    const OpenSkyFile f = read_opensky(write(gzip ? "s.csv.gz" : "s.csv", text, gzip), 30.48);
    EXPECT_EQ(f.format, "csv");
    EXPECT_EQ(f.rows, 13U);
    ASSERT_EQ(f.samples.size(), 2U);
    const icd::Track& t = f.samples[0];  // the earlier row, though it comes second
    EXPECT_EQ(t.track_id, "4B1806");
    EXPECT_EQ(t.callsign, "SWR12");
    EXPECT_EQ(t.time_ns, 1'533'110'400'000'000'000);
    EXPECT_DOUBLE_EQ(t.alt_m, 10980.4);
    EXPECT_DOUBLE_EQ(t.gs_mps, 230.0);
    EXPECT_DOUBLE_EQ(t.vs_mps, -5.0);
    EXPECT_DOUBLE_EQ(t.alt_quantum_m, 30.48);
    EXPECT_EQ(f.samples[1].time_ns, 1'533'110'410'000'000'000);
    EXPECT_EQ(f.drops[Drop::kOnGround], 1U);
    EXPECT_EQ(f.drops[Drop::kNoVelocity], 1U);
    EXPECT_EQ(f.drops[Drop::kLatLon], 1U);
    EXPECT_EQ(f.drops[Drop::kMalformed], 2U);  // the address xyz, the short last row
    EXPECT_EQ(f.drops[Drop::kNan], 1U);
    EXPECT_EQ(f.drops[Drop::kNoAltitude], 1U);
    EXPECT_EQ(f.drops[Drop::kTooLong], 1U);
    EXPECT_EQ(f.drops[Drop::kSpeed], 1U);
    EXPECT_EQ(f.drops[Drop::kNoTime], 1U);
    EXPECT_EQ(f.drops[Drop::kNoPosition], 1U);
    EXPECT_EQ(f.first_refusal, "row 3: on_ground");
  }
}

TEST_F(OpenSky, JsonOfTheTrafficLibraryInItsUnitsWithIsoOrMillisecondTimes) {
  const std::string text =
      R"([{"timestamp": 1533110400000, "icao24": "4b1806", "callsign": "SWR12", )"
      R"("latitude": 47.0, "longitude": 8.4, "altitude": 36000, "groundspeed": 450, )"
      R"("track": 90.5, "vertical_rate": -640},)"
      R"({"timestamp": "2018-08-01 08:00:10+00:00", "icao24": "4b1806", "callsign": null, )"
      R"("latitude": 47.01, "longitude": 8.41, "altitude": 36000, "groundspeed": 450, )"
      R"("track": 90.5, "vertical_rate": 0, "onground": false},)"
      R"({"timestamp": 1533110400000, "icao24": 4, "latitude": 47.0, "longitude": 8.4},)"
      R"(17])";
  const OpenSkyFile f = read_opensky(write("t.json", text), 7.62);
  EXPECT_EQ(f.format, "json");
  EXPECT_EQ(f.rows, 4U);
  ASSERT_EQ(f.samples.size(), 2U);
  EXPECT_DOUBLE_EQ(f.samples[0].alt_m, 36'000 * kFt);
  EXPECT_DOUBLE_EQ(f.samples[0].gs_mps, 450 * kKt);
  EXPECT_DOUBLE_EQ(f.samples[0].vs_mps, -640 * kFpm);
  EXPECT_EQ(f.samples[1].time_ns, 1'533'110'410'000'000'000);
  EXPECT_EQ(f.samples[1].callsign, "");
  EXPECT_EQ(f.drops[Drop::kMalformed], 2U);  // an address that is a number; a row not an object
}

TEST_F(OpenSky, FilesThatAreNotStateVectorsAreRefusedNamingWhatIsWrong) {
  const auto refusal = [&](const std::string& path) {
    try {
      (void)read_opensky(path, 7.62);
    } catch (const common::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string absent = (dir_ / "absent.csv").string();
  EXPECT_EQ(refusal(absent), absent + ": cannot open the file");
  const std::string no_columns = write("n.csv", "a,b,c\n1,2,3\n");
  EXPECT_NE(refusal(no_columns).find(no_columns + ":1: the header names no time"),
            std::string::npos)
      << refusal(no_columns);
  const std::string broken = write("b.json", "[{\"icao24\": ");
  EXPECT_NE(refusal(broken).find(broken + ": malformed JSON"), std::string::npos)
      << refusal(broken);
  const std::string object = write("o.json", "   [ ]");
  EXPECT_EQ(read_opensky(object, 7.62).rows, 0U);
  const std::string empty = write("e.csv", "");
  EXPECT_EQ(refusal(empty), empty + ": empty: no header line");
}

}  // namespace
}  // namespace atc::surveillance
