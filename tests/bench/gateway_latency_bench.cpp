// Datagram received to track written: N aircraft at 1 Hz in one CAT062 stream sent over loopback
// UDP to a real atc-gateway, whose atm/tracks this program reads; per sample, against the moment
// its datagram was sent (a loopback datagram is received within microseconds), the writer's
// source timestamp (the gateway's write: "written") and this reader's reception time
// ("delivered"). A program with a --json report (not a ctest test).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "atc/surveillance/asterix_encoder.hpp"
#include "test_support.hpp"

namespace {

using Clock = std::chrono::system_clock;
using atc::surveillance::asterix::Field;

constexpr int kSlotsPerSecond = 128;  // I062/070's resolution: a datagram's time is exact
constexpr std::size_t kMaxDatagram = 1400;
constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr int kFirstAddress = 0x400000;  ///< aircraft a's Mode S address is kFirstAddress + a
constexpr int kMaxAircraft = 4096 * 8;

// A report's key: its time (a multiple of 1/128 s) and aircraft.
std::int64_t sent_key(std::int64_t t_ns, int a) {
  return t_ns / (kNsPerS / kSlotsPerSecond) * kMaxAircraft + a;
}

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

// The CAT062 1.19 record of aircraft `a` at `t_ns` (a multiple of 1/128 s).
std::vector<std::uint8_t> record(const atc::surveillance::asterix::Edition& edition, int a,
                                 std::int64_t t_ns) {
  atc::surveillance::asterix::RecordWriter w(edition);
  const std::int64_t day_ns = t_ns % (86'400 * kNsPerS);
  w.set(Field::kSac, 25);
  w.set(Field::kSic, 100);
  w.set(Field::kTimeOfDayS, static_cast<double>(day_ns) / 1e9);
  w.set(Field::kLatDeg, 40.0 + 0.002 * (a % 1000));
  const int column = a / 1000;  // aircraft in columns of 1,000, 0.01 degrees apart
  w.set(Field::kLonDeg, 5.0 + 0.01 * column + 1e-6 * static_cast<double>(t_ns / kNsPerS % 1000));
  w.set(Field::kVxMps, 200.0);
  w.set(Field::kVyMps, 50.0);
  w.set(Field::kTrackNumber, a % 4096);
  w.set(Field::kFlightLevel, 200 + a % 200);
  w.set(Field::kBaroRateFpm, 0.0);
  w.set(Field::kAddress, kFirstAddress + a);
  return w.bytes();
}

// The measurement; main() reports what escapes.
int run(int argc, char** argv) {
  CLI::App app{
      "Datagram to track latency of atc-gateway over loopback (CAT062, 1 Hz per aircraft)"};
  int aircraft = 5000;
  double duration_s = 60.0;
  double warmup_s = 5.0;
  int domain = 231;
  int port = 47062;
  std::string gateway = "atc-gateway";
  std::string profiles;
  std::string profile = "local";
  bool json = false;
  app.add_option("--aircraft", aircraft)->check(CLI::Range(1, kMaxAircraft))->capture_default_str();
  app.add_option("--duration", duration_s, "wall seconds measured")->capture_default_str();
  app.add_option("--warmup", warmup_s, "wall seconds sent first, not measured")
      ->capture_default_str();
  app.add_option("--domain", domain)->capture_default_str();
  app.add_option("--port", port, "loopback UDP port")->capture_default_str();
  app.add_option("--gateway", gateway, "the atc-gateway to measure")->capture_default_str();
  app.add_option("--profiles", profiles, "deploy/dds, for $ATC_DDS_PROFILES")->required();
  app.add_option("--profile", profile, "the profile of both sides, a file PROFILES/NAME.xml")
      ->capture_default_str();
  app.add_flag("--json", json, "one JSON object on the last stdout line");
  CLI11_PARSE(app, argc, argv);

  const auto edition = *atc::surveillance::asterix::find_edition(62, "1.19");
  atc::dds::Participant participant(atc::dds::ParticipantOptions{
      .domain_id = domain, .profile = profile, .profile_file = profiles + "/" + profile + ".xml"});
  atc::dds::Reader<atc::icd::Track> tracks(participant, atc::dds::detail::kMaxHistoryDepth);
  atc::dds::test::Child child(
      {gateway, "--domain", std::to_string(domain), "--profile", profile, "--edition", "062=1.19",
       "--min-interval", "0.5", "asterix+udp://127.0.0.1:" + std::to_string(port)},
      {"ATC_DDS_PROFILES=" + profiles});
  if (!tracks.wait_for_writers(1, std::chrono::seconds(15))) {
    std::cerr << "no atc-gateway writer of atm/tracks after 15 s\n";
    return 1;
  }
  std::this_thread::sleep_for(atc::dds::kDiscoverySettle);

  // The reading side: every sample heard once the warm-up is over, timed after the run.
  struct Heard {
    std::int64_t report_key;  ///< sent_key's of the sample's report
    std::int64_t written_ns;
    std::int64_t delivered_ns;
  };
  std::atomic<bool> done{false};
  std::atomic<std::int64_t> measure_from_ns{0};
  std::vector<Heard> heard;
  std::thread reader([&] {
    while (!done.load()) {
      for (const auto& r : tracks.take(std::chrono::milliseconds(50))) {
        if (!r.meta.valid_data || r.data.time_ns < measure_from_ns.load()) continue;
        heard.push_back({sent_key(r.data.time_ns, static_cast<int>(r.data.icao24) - kFirstAddress),
                         r.meta.source_time_ns, r.meta.reception_time_ns});
      }
    }
  });

  const int sock = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const std::int64_t slot_ns = kNsPerS / kSlotsPerSecond;
  std::int64_t t_ns = (now_ns() / slot_ns + 2) * slot_ns;
  measure_from_ns = t_ns + static_cast<std::int64_t>(warmup_s * 1e9);
  const std::int64_t end_ns = measure_from_ns + static_cast<std::int64_t>(duration_s * 1e9);
  std::uint64_t sent = 0, datagrams = 0, late_sends = 0;
  std::unordered_map<std::int64_t, std::int64_t> sent_ns;  ///< by sent_key: its datagram's send
  for (std::int64_t slot = 0; t_ns < end_ns; ++slot, t_ns += slot_ns) {
    // The aircraft of this slot: a spread evenly over the second.
    std::vector<std::vector<std::uint8_t>> batch;
    std::size_t bytes = 3;
    std::vector<std::vector<std::uint8_t>> out;
    std::vector<std::vector<int>> out_aircraft;
    std::vector<int> batch_aircraft;
    const auto flush = [&] {
      if (batch.empty()) return;
      out.push_back(atc::surveillance::asterix::data_block(62, batch));
      out_aircraft.push_back(std::move(batch_aircraft));
      batch.clear();
      batch_aircraft.clear();
      bytes = 3;
    };
    const int in_slot = static_cast<int>(slot % kSlotsPerSecond);
    for (int a = in_slot; a < aircraft; a += kSlotsPerSecond) {
      std::vector<std::uint8_t> r = record(edition, a, t_ns);
      if (bytes + r.size() > kMaxDatagram) flush();
      bytes += r.size();
      batch.push_back(std::move(r));
      batch_aircraft.push_back(a);
      if (t_ns >= measure_from_ns) ++sent;
    }
    flush();
    const std::int64_t wait_ns = t_ns - now_ns();
    if (wait_ns > 0) {
      std::this_thread::sleep_for(std::chrono::nanoseconds(wait_ns));
    } else if (t_ns >= measure_from_ns) {
      ++late_sends;
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
      const std::int64_t send_ns = now_ns();
      ::sendto(sock, out[i].data(), out[i].size(), 0, reinterpret_cast<const sockaddr*>(&to),
               sizeof to);
      ++datagrams;
      if (t_ns >= measure_from_ns)
        for (const int a : out_aircraft[i]) sent_ns[sent_key(t_ns, a)] = send_ns;
    }
  }
  ::close(sock);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  done = true;
  reader.join();
  child.signal(SIGINT);
  child.wait(std::chrono::seconds(10));

  std::vector<std::int64_t> written_ns;
  std::vector<std::int64_t> delivered_ns;
  for (const Heard& h : heard) {
    const auto sent_at = sent_ns.find(h.report_key);
    if (sent_at == sent_ns.end()) throw std::runtime_error("a sample of a report never sent");
    written_ns.push_back(h.written_ns - sent_at->second);
    delivered_ns.push_back(h.delivered_ns - sent_at->second);
  }
  const auto quantiles_ms = [](std::vector<std::int64_t>& v) {
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) {
      if (v.empty()) return 0.0;
      return static_cast<double>(
                 v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))]) /
             1e6;
    };
    return nlohmann::ordered_json{
        {"p50_ms", at(0.50)}, {"p99_ms", at(0.99)}, {"p999_ms", at(0.999)}, {"max_ms", at(1.0)}};
  };
  nlohmann::ordered_json report{{"profile", profile},
                                {"aircraft", aircraft},
                                {"duration_s", duration_s},
                                {"sent", sent},
                                {"received", heard.size()},
                                {"dropped", sent > heard.size() ? sent - heard.size() : 0},
                                {"datagrams", datagrams},
                                {"late_sends", late_sends},
                                {"written", quantiles_ms(written_ns)},
                                {"delivered", quantiles_ms(delivered_ns)}};
  if (json) {
    std::cout << report.dump() << '\n';
  } else {
    std::cout << "gateway latency: " << report.dump(2) << '\n';
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "gateway latency bench: " << e.what() << '\n';
    return 1;
  }
}
