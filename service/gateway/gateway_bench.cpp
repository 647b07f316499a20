// The decoding benchmarks: an SBS-1 feed of 200 aircraft made in memory (the mix of message types
// a dump1090 receiver sends), decoded line by line as atc-gateway decodes it.
#include "gateway_bench.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atc/surveillance/sbs_feed.hpp"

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
  }
  nlohmann::json out;
  out["sbs_lines"] = lines.size();
  out["sbs_samples"] = samples / static_cast<std::size_t>(repeats);
  out["sbs_rejected"] = rejected / static_cast<std::uint64_t>(repeats);
  out["sbs_lines_per_s"] = median(rates);
  out["repeats"] = repeats;
  return out.dump();
}

}  // namespace atc::gateway
