// atc-echo as a child process: one track in, one JSON line out; usage errors exit 2.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "atc/dds/writer.hpp"
#include "samples.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using namespace std::chrono_literals;

TEST(AtcEcho, PrintsOneTrackAsAJsonLine) {
  const int domain = domain_id(kEcho);
  Child echo({ATC_ECHO_PATH, "atm/tracks", "--domain", std::to_string(domain), "--count", "1",
              "--duration", "20"},
             {"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR});
  Participant p(local_options(domain));
  Writer<atm::Track> writer(p);
  ASSERT_TRUE(writer.wait_for_readers(1, 10s)) << echo.stderr_text();

  atm::Track t = make_track("4CA7A8");
  t.source(atm::SOURCE_ADSB);
  std::string line;
  bool got = false;
  for (int i = 0; i < 40 && !got; ++i) {  // best effort: repeat until echo prints
    ASSERT_TRUE(writer.write(t).ok());
    got = echo.read_line(line, 100ms);
  }
  ASSERT_TRUE(got) << echo.stderr_text();
  const nlohmann::json j = nlohmann::json::parse(line);
  EXPECT_EQ(j.size(), 13U) << line;
  EXPECT_EQ(j.at("track_id"), "4CA7A8");
  EXPECT_EQ(j.at("callsign"), "CCA1234");
  EXPECT_EQ(j.at("aircraft_type"), "A320");
  EXPECT_EQ(j.at("icao24"), 0x4CA7A8);
  EXPECT_EQ(j.at("source"), "SOURCE_ADSB");
  EXPECT_DOUBLE_EQ(j.at("lat_deg").get<double>(), 30.5);
  EXPECT_DOUBLE_EQ(j.at("alt_quantum_m").get<double>(), 7.62);
  // 64-bit integers are printed as integers, with every digit.
  EXPECT_TRUE(j.at("time_ns").is_number_integer());
  EXPECT_NE(line.find("\"time_ns\":1527840000123456789"), std::string::npos) << line;
  EXPECT_EQ(echo.wait(10s), 0) << echo.stderr_text();
}

TEST(AtcEcho, UnknownTopicIsAUsageError) {
  Child echo({ATC_ECHO_PATH, "atm/nonsense"});
  EXPECT_EQ(echo.wait(10s), 2);
  const std::string err = echo.stderr_text();
  EXPECT_NE(err.find("unknown topic 'atm/nonsense'"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
  std::string line;
  EXPECT_FALSE(echo.read_line(line, 100ms)) << "nothing on stdout";
}

TEST(AtcEcho, EndsOnSigterm) {
  Child echo({ATC_ECHO_PATH, "atm/health", "--domain", std::to_string(domain_id(kEchoSignal))},
             {"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR});
  std::this_thread::sleep_for(500ms);
  echo.signal(SIGTERM);
  EXPECT_EQ(echo.wait(5s), 0) << echo.stderr_text();
}

}  // namespace
}  // namespace atc::dds::test
