// atc-record under load: N aircraft at 1 Hz on atm/tracks for a set time, recorded by a real
// atc-record; every 10 s the rows committed against the samples written (the recorder's lag),
// at the end its samples received against its rows written, and the file's size per hour. A
// program with a --json report (not a ctest test).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "atc/dds/writer.hpp"
#include "atc/recording/recording_reader.hpp"
#include "test_support.hpp"

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr int kBatchesPerSecond = 100;

atc::icd::Track track(int a, std::int64_t t_ns) {
  atc::icd::Track t;
  t.track_id = "B" + std::to_string(100000 + a);
  t.callsign = "BEN" + std::to_string(1000 + a % 9000);
  t.icao24 = 0x400000U + static_cast<std::uint32_t>(a);
  t.aircraft_type = "A320";
  t.time_ns = t_ns;
  t.lat_deg = 40.0 + 0.002 * (a % 1000);
  const int column = a / 1000;  // aircraft in columns of 1,000, 0.01 degrees apart
  t.lon_deg = 5.0 + 0.01 * column + 1e-6 * static_cast<double>(t_ns / kNsPerS % 1000);
  t.alt_m = 6000.0 + 10.0 * (a % 800);
  t.alt_quantum_m = 7.62;
  t.gs_mps = 230.0;
  t.track_deg = a % 360;
  t.source = atc::icd::TrackSource::kAdsb;
  return t;
}

// The measurement; main() reports what escapes.
int run(int argc, char** argv) {
  CLI::App app{"atc-record at N aircraft, 1 Hz each, for a set time"};
  int aircraft = 5000;
  double duration_s = 600.0;
  int domain = 231;
  std::string record = "atc-record";
  std::string profiles;
  std::string out;
  bool json = false;
  app.add_option("--aircraft", aircraft)->check(CLI::Range(1, 30000))->capture_default_str();
  app.add_option("--duration", duration_s, "wall seconds")->capture_default_str();
  app.add_option("--domain", domain)->capture_default_str();
  app.add_option("--record", record, "the atc-record to measure")->capture_default_str();
  app.add_option("--profiles", profiles, "deploy/dds, for $ATC_DDS_PROFILES")->required();
  app.add_option("--out", out, "the recording (a new file; removed at the end)")->required();
  app.add_flag("--json", json, "one JSON object on the last stdout line");
  CLI11_PARSE(app, argc, argv);

  atc::dds::Participant participant(atc::dds::ParticipantOptions{
      .domain_id = domain, .profile = "local", .profile_file = profiles + "/local.xml"});
  atc::dds::Writer<atc::icd::Track> tracks(participant);
  atc::dds::test::Child recorder({record, "--out", out, "--domain", std::to_string(domain),
                                  "--profile", "local", "--topics", "atm/tracks", "--json"},
                                 {"ATC_DDS_PROFILES=" + profiles});
  std::string line;
  bool matched = false;
  while (!matched && recorder.read_error_line(line, std::chrono::seconds(15)))
    matched = line.find("atm/tracks: 1 writer matched") != std::string::npos;
  if (!matched || !tracks.wait_for_readers(1, std::chrono::seconds(15))) {
    std::cerr << "atc-record did not match the writer: " << recorder.stderr_text() << '\n';
    return 1;
  }

  const Clock::time_point start = Clock::now();
  const std::int64_t t0_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 std::chrono::system_clock::now().time_since_epoch())
                                 .count();
  std::uint64_t written = 0, max_lag = 0, checks = 0, refused = 0;
  Clock::time_point next_check = start + std::chrono::seconds(10);
  const auto batch = std::chrono::nanoseconds(kNsPerS / kBatchesPerSecond);
  for (std::int64_t b = 0;; ++b) {
    const Clock::time_point due = start + b * batch;
    if (due - start >= std::chrono::duration<double>(duration_s)) break;
    std::this_thread::sleep_until(due);
    const std::int64_t t_ns = t0_ns + b * (kNsPerS / kBatchesPerSecond);
    for (int a = static_cast<int>(b % kBatchesPerSecond); a < aircraft; a += kBatchesPerSecond) {
      if (tracks.write(track(a, t_ns)).ok()) {
        ++written;
      } else {
        ++refused;
      }
    }
    if (Clock::now() >= next_check) {
      const atc::recording::RecordingReader r(out);
      const std::uint64_t rows = r.count(atc::recording::table_schema<atc::icd::Track>(), {});
      max_lag = std::max(max_lag, written > rows ? written - rows : 0);
      ++checks;
      next_check += std::chrono::seconds(10);
    }
  }
  std::this_thread::sleep_for(std::chrono::seconds(1));
  recorder.signal(SIGINT);
  const int code = recorder.wait(std::chrono::seconds(30));
  std::string last;
  while (recorder.read_line(line, std::chrono::milliseconds(200))) last = line;
  if (code != 0 || last.empty()) {
    std::cerr << "atc-record exited " << code << ": " << recorder.stderr_text() << '\n';
    return 1;
  }
  const nlohmann::json summary = nlohmann::json::parse(last);
  const auto received = summary.at("topics").at("atm/tracks").at("received").get<std::uint64_t>();
  const auto rows = summary.at("topics").at("atm/tracks").at("rows").get<std::uint64_t>();
  const auto bytes = summary.at("file_bytes").get<double>();
  std::filesystem::remove(out);
  nlohmann::ordered_json report{
      {"aircraft", aircraft},
      {"duration_s", duration_s},
      {"written", written},
      {"refused", refused},
      {"received", received},
      {"rows", rows},
      {"rows_equal_received", rows == received},
      {"max_lag_rows", max_lag},
      {"lag_checks", checks},
      {"file_bytes", bytes},
      {"bytes_per_row", rows == 0 ? 0.0 : bytes / static_cast<double>(rows)},
      {"gb_per_hour", bytes / duration_s * 3600.0 / 1e9},
      {"recorder_wall_s", summary.at("wall_s")}};
  if (json) {
    std::cout << report.dump() << '\n';
  } else {
    std::cout << "record bench: " << report.dump(2) << '\n';
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "record bench: " << e.what() << '\n';
    return 1;
  }
}
