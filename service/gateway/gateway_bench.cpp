// The decoding benchmarks: an SBS-1 feed of 200 aircraft made in memory (the mix of message types
// a dump1090 receiver sends), decoded line by line as atc-gateway decodes it; a CAT021 feed of
// 5,000 aircraft for 60 s made by the encoder, read datagram by datagram through the whole feed
// (blocks, records, the duplicate filter, reports, samples); and those samples, as three sensors
// report them, through the fusion.
#include "gateway_bench.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atc/surveillance/asterix_encoder.hpp"
#include "atc/surveillance/asterix_feed.hpp"
#include "atc/surveillance/sbs_feed.hpp"
#include "atc/surveillance/track_fusion.hpp"

namespace atc::gateway {
namespace {

constexpr int kAircraft = 200;
constexpr int kSeconds = 300;

// One feed: each aircraft each second sends two positions, two velocities, an altitude, a
// squawk and an all-call, and its identification every tenth second (as the Kansai capture's
// mix: MSG 3, 4, 5, 6, 8 and 1).
std::vector<std::string> feed_lines() {
  std::vector<std::string> lines;
  lines.reserve(static_cast<std::size_t>(kAircraft) * kSeconds * 8);
  for (int s = 0; s < kSeconds; ++s) {
    for (int a = 0; a < kAircraft; ++a) {
      const std::string hex = fmt::format("{:06X}", 0x780000 + a);
      // Each message at its own millisecond of the second (the two positions half a second apart).
      const auto head = [&](int ms) {
        const std::string when = fmt::format("2022/01/08,22:{:02}:{:02}.{:03}", s / 60, s % 60, ms);
        return "111,11111," + hex + ",111111," + when + "," + when;
      };
      const int ms = (a * 7) % 190;
      const double lat = 34.0 + a * 0.005 + s * 0.0005, lon = 135.0 + a * 0.004;
      if (s % 10 == 0)
        lines.push_back("MSG,1," + head(ms) + fmt::format(",JAL{:04}  ,,,,,,,,,,,0", a));
      for (int k = 0; k < 2; ++k) {
        lines.push_back("MSG,4," + head(ms + 500 * k) +
                        fmt::format(",,,{},{},,,{},,,,,0", 380 + a % 40, a % 360, -64 * (a % 5)));
        lines.push_back("MSG,3," + head(ms + 500 * k + 50) +
                        fmt::format(",,{},,,{:.5f},{:.5f},,,,,,0", 28000 + 100 * (a % 50),
                                    lat + k * 0.0002, lon));
      }
      lines.push_back("MSG,5," + head(ms + 600) +
                      fmt::format(",,{},,,,,,,0,,0,0", 28000 + 100 * (a % 50)));
      lines.push_back("MSG,6," + head(ms + 700) + ",,,,,,,,1234,0,0,0,0");
      lines.push_back("MSG,8," + head(ms + 800) + ",,,,,,,,,,,,0");
    }
  }
  return lines;
}

constexpr int kAsterixAircraft = 5000;
constexpr int kAsterixSeconds = 60;
constexpr std::int64_t kDayNs = 86'400'000'000'000LL;
constexpr std::int64_t kMidnightNs = 19'000 * kDayNs;
constexpr std::size_t kMaxDatagram = 1400;

struct Datagram {
  std::int64_t received_ns;
  std::vector<std::uint8_t> bytes;
};

// One CAT021 (2.6) report a second from each aircraft, gathered into datagrams as a ground
// station sends them, each received half a second after its reports' time.
std::vector<Datagram> cat021_feed(std::size_t& records) {
  using surveillance::asterix::Field;
  const auto edition = *surveillance::asterix::find_edition(21, "2.6");
  std::vector<Datagram> out;
  records = 0;
  for (int s = 0; s < kAsterixSeconds; ++s) {
    std::vector<std::vector<std::uint8_t>> batch;
    std::size_t bytes = 3;
    const double tod = 36'000.0 + s;
    const auto flush = [&] {
      if (batch.empty()) return;
      out.push_back({kMidnightNs + static_cast<std::int64_t>((tod + 0.5) * 1e9),
                     surveillance::asterix::data_block(21, batch)});
      batch.clear();
      bytes = 3;
    };
    for (int a = 0; a < kAsterixAircraft; ++a) {
      surveillance::asterix::RecordWriter w(edition);
      w.set(Field::kSac, 25);
      w.set(Field::kSic, 201);
      w.set(Field::kAddressType, 0);
      w.set(Field::kTrackNumber, a % 4096);
      w.set(Field::kTimeOfReceptionS, tod);
      w.set(Field::kLatHighResDeg, 40.0 + 0.001 * a + 0.0005 * s);
      w.set(Field::kLonHighResDeg, 10.0 + 0.002 * a);
      w.set(Field::kAddress, 0x400000 + a);
      w.set(Field::kFlightLevel, 300 + a % 100);
      w.set(Field::kBaroRateFpm, -64.0 * (a % 5));
      w.set(Field::kGroundSpeedNmps, 0.12);
      w.set(Field::kTrackAngleDeg, a % 360);
      w.set(Field::kTargetId, fmt::format("BEN{:04}", a));
      std::vector<std::uint8_t> r = w.bytes();
      if (bytes + r.size() > kMaxDatagram) flush();
      bytes += r.size();
      batch.push_back(std::move(r));
      ++records;
    }
    flush();
  }
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

std::string run_bench(int repeats) {
  const std::vector<std::string> lines = feed_lines();
  std::vector<double> rates;
  std::size_t samples = 0;
  std::uint64_t rejected = 0;
  for (int r = 0; r < repeats; ++r) {
    surveillance::SbsFeed feed("Asia/Tokyo", {});
    const auto start = std::chrono::steady_clock::now();
    for (const std::string& line : lines)
      if (feed.on_line(line, std::nullopt)) ++samples;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rates.push_back(static_cast<double>(lines.size()) / s);
    rejected += feed.counts().drops.total();
  }
  // ASTERIX CAT021 through the feed, then its samples through the fusion as three sensors.
  std::size_t records = 0;
  const std::vector<Datagram> datagrams = cat021_feed(records);
  std::vector<double> asterix_rates, fuse_rates;
  std::uint64_t asterix_samples = 0, asterix_rejected = 0, fused_out = 0;
  for (int r = 0; r < repeats; ++r) {
    surveillance::AsterixFeed feed({}, std::make_shared<surveillance::DuplicateFilter>(2.0));
    surveillance::AsterixOutput output;
    const auto start = std::chrono::steady_clock::now();
    for (const Datagram& d : datagrams) {
      output.clear();
      feed.on_datagram(d.bytes, d.received_ns, output);
    }
    (void)feed.take_data_ages();
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    asterix_rates.push_back(static_cast<double>(records) / s);
    asterix_samples = feed.counts().samples;
    asterix_rejected = feed.counts().drops.total();
  }
  // The feed's samples, gathered once outside the timing.
  std::vector<icd::Track> all_samples;
  {
    surveillance::AsterixFeed feed({}, std::make_shared<surveillance::DuplicateFilter>(2.0));
    surveillance::AsterixOutput output;
    for (const Datagram& d : datagrams) {
      output.clear();
      feed.on_datagram(d.bytes, d.received_ns, output);
      all_samples.insert(all_samples.end(), output.samples.begin(), output.samples.end());
    }
  }
  for (int r = 0; r < repeats; ++r) {
    surveillance::TrackFusion fusion(5.0);
    fused_out = 0;
    const auto start = std::chrono::steady_clock::now();
    for (const icd::Track& t : all_samples) {
      // The same report from an ADS-B station, a system track and a radar, in turn.
      for (std::uint64_t sensor = 0; sensor < 3; ++sensor)
        if (fusion.admit(t, sensor, static_cast<surveillance::SourceAccuracy>(sensor))) ++fused_out;
    }
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fuse_rates.push_back(static_cast<double>(all_samples.size() * 3) / s);
  }
  nlohmann::json out;
  out["asterix021_records"] = records;
  out["asterix021_samples"] = asterix_samples;
  out["asterix021_rejected"] = asterix_rejected;
  out["asterix021_records_per_s"] = median(asterix_rates);
  out["fuse_reports"] = all_samples.size() * 3;
  out["fuse_published"] = fused_out;
  out["fuse_reports_per_s"] = median(fuse_rates);
  out["sbs_lines"] = lines.size();
  out["sbs_samples"] = samples / static_cast<std::size_t>(repeats);
  out["sbs_rejected"] = rejected / static_cast<std::uint64_t>(repeats);
  out["sbs_lines_per_s"] = median(rates);
  out["repeats"] = repeats;
  return out.dump();
}

}  // namespace atc::gateway
