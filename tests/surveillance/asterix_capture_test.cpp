// Real ASTERIX captures read through the pcap reader and the UAPs: Croatia Control's dual-LAN
// CAT034/CAT048 capture against its golden item-by-item decode (compared programmatically), and
// its pre-edition CAT062 capture, which must come out as counted errors, never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "atc/surveillance/asterix_record.hpp"
#include "atc/surveillance/asterix_report.hpp"
#include "atc/surveillance/pcap_reader.hpp"

namespace atc::surveillance::asterix {
namespace {

using surveillance::PcapReader;
const std::string kCroatia = std::string(ATC_SHARED_DIR) + "/realdata/asterix_croatiacontrol";

// One CAT048 record of the golden text decode.
struct GoldenPlot {
  int sac = -1, sic = -1;
  double time_s = -1, rho_nm = -1, theta_deg = -1, fl = -1e9, gs_kt = -1, heading_deg = -1;
  int track_number = -1, arc = -1;
  std::string address, id;
};

// The golden decode's CAT048 records, in the capture's order.
std::vector<GoldenPlot> golden_plots(const std::string& path) {
  std::ifstream in(path);
  std::vector<GoldenPlot> out;
  int category = 0;
  bool in_record = false;
  const std::regex number(R"(\(([-0-9.]+) )");
  const auto value_in_brackets = [&](const std::string& line) {
    std::smatch m;
    return std::regex_search(line, m, number) ? std::stod(m[1]) : -1.0;
  };
  const auto after = [](const std::string& line, const std::string& key) {
    return line.substr(line.find(key) + key.size());
  };
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("Category: ", 0) == 0) category = std::stoi(line.substr(10));
    if (line.rfind("Data Block", 0) == 0) in_record = false;
    if (line.rfind("Data Record", 0) == 0) {
      in_record = category == 48;
      if (in_record) out.emplace_back();
      continue;
    }
    if (!in_record) continue;
    GoldenPlot& p = out.back();
    if (line.find("System Area Code: ") != std::string::npos)
      p.sac = std::stoi(after(line, "System Area Code: "));
    else if (line.find("System Identification Code: ") != std::string::npos)
      p.sic = std::stoi(after(line, "System Identification Code: "));
    else if (line.find("\tTime Of Day: ") != std::string::npos)
      p.time_s = value_in_brackets(line);
    else if (line.find("\tRHO: ") != std::string::npos)
      p.rho_nm = value_in_brackets(line);
    else if (line.find("\tTHETA: ") != std::string::npos)
      p.theta_deg = value_in_brackets(line);
    else if (line.find("\tFlightLevel: ") != std::string::npos)
      p.fl = value_in_brackets(line);
    else if (line.find("AircraftAddress: ") != std::string::npos)
      p.address = after(line, "AircraftAddress: ");
    else if (line.find("defining target identification: ") != std::string::npos)
      p.id = after(line, "defining target identification: ");
    else if (line.find("\tTrack Number: ") != std::string::npos)
      p.track_number = std::stoi(after(line, "Track Number: "));
    else if (line.find("Calculated groundspeed: ") != std::string::npos)
      p.gs_kt = value_in_brackets(line);
    else if (line.find("Calculated heading: ") != std::string::npos)
      p.heading_deg = value_in_brackets(line);
    else if (line.find("Altitude reporting capability: ") != std::string::npos)
      p.arc = std::stoi(after(line, "Altitude reporting capability: "));
  }
  for (GoldenPlot& p : out)
    while (!p.id.empty() && p.id.back() == ' ') p.id.pop_back();
  return out;
}

struct Decoded {
  std::vector<Record> plots;  // CAT048 records, in order
  std::vector<std::vector<std::uint8_t>> plot_bytes;
  int service_blocks = 0;  // CAT034
  int malformed = 0;
  std::set<std::pair<std::string, int>> groups;  // destination address and port
};

Decoded decode_capture(const std::string& path, std::vector<std::vector<std::uint8_t>>& keep) {
  std::ifstream file(path, std::ios::binary);
  PcapReader capture(file, path);
  Decoded d;
  const Edition e = *find_edition(48, "1.31");
  while (const auto datagram = capture.next()) {
    d.groups.insert({std::to_string(datagram->destination[0]) + "." +
                         std::to_string(datagram->destination[1]) + "." +
                         std::to_string(datagram->destination[2]) + "." +
                         std::to_string(datagram->destination[3]),
                     datagram->destination_port});
    keep.emplace_back(datagram->payload.begin(), datagram->payload.end());
    BlockReader blocks(keep.back());
    while (const auto block = blocks.next()) {
      if (is_service_category(block->category)) {
        ++d.service_blocks;
        continue;
      }
      if (block->category != 48) {
        ++d.malformed;
        continue;
      }
      std::size_t at = 0;
      while (at < block->records.size()) {
        Record r;
        if (read_record(e, block->records, at, r) != Malformed::kNone) {
          ++d.malformed;
          break;
        }
        d.plots.push_back(r);
        d.plot_bytes.emplace_back(r.bytes().begin(), r.bytes().end());
      }
    }
    if (blocks.error() != Malformed::kNone) ++d.malformed;
  }
  return d;
}

TEST(AsterixCapture, CroatiaCat048ReadsToItsGoldenDecodeRecordByRecord) {
  const std::string pcap = kCroatia + "/cat_034_048.pcap";
  const std::string text = kCroatia + "/expected_cat_034_048.txt";
  if (!std::filesystem::exists(pcap) || !std::filesystem::exists(text))
    GTEST_SKIP() << pcap << " or its golden decode is absent";
  const std::vector<GoldenPlot> golden = golden_plots(text);
  std::vector<std::vector<std::uint8_t>> keep;
  const Decoded d = decode_capture(pcap, keep);
  EXPECT_EQ(d.malformed, 0);
  EXPECT_EQ(d.service_blocks, 34);
  ASSERT_EQ(d.plots.size(), golden.size());
  ASSERT_EQ(golden.size(), 128U);
  std::size_t with_fl = 0, with_address = 0;
  for (std::size_t i = 0; i < golden.size(); ++i) {
    const GoldenPlot& g = golden[i];
    const auto r = target_report(d.plots[i]);
    ASSERT_TRUE(r) << i;
    EXPECT_EQ(r->sac, g.sac) << i;
    EXPECT_EQ(r->sic, g.sic) << i;
    EXPECT_NEAR(r->time_of_day_s.value_or(-1), g.time_s, 1e-6) << i;
    if (g.rho_nm >= 0) {
      EXPECT_NEAR(r->rho_m.value_or(-1) / 1852.0, g.rho_nm, 1e-6) << i;
      EXPECT_NEAR(r->theta_deg.value_or(-1), g.theta_deg, 1e-6) << i;
    }
    if (g.fl > -1e9) {
      ++with_fl;
      EXPECT_NEAR(r->alt_m.value_or(-1) / 30.48, g.fl, 1e-9) << i;
    } else {
      EXPECT_FALSE(r->alt_m) << i;
    }
    if (!g.address.empty()) {
      ++with_address;
      EXPECT_EQ(r->address, std::stoul(g.address, nullptr, 16)) << i;
    }
    EXPECT_EQ(r->identification, g.id) << i;
    if (g.track_number >= 0) {
      EXPECT_EQ(r->track_number, static_cast<unsigned>(g.track_number)) << i;
    }
    if (g.gs_kt >= 0) {
      EXPECT_NEAR(r->gs_mps.value_or(-1) * 3600.0 / 1852.0, g.gs_kt, 1e-6) << i;
      EXPECT_NEAR(r->track_deg.value_or(-1), g.heading_deg, 1e-6) << i;
    }
    if (g.arc >= 0) {
      EXPECT_NEAR(*r->alt_quantum_m, g.arc == 1 ? 7.62 : 30.48, 1e-9) << i;
    }
  }
  EXPECT_EQ(with_fl, 126U);
  EXPECT_EQ(with_address, 126U);
  // Dual LAN: two multicast groups, and every plot twice, byte for byte.
  std::map<std::vector<std::uint8_t>, int> copies;
  for (const auto& b : d.plot_bytes) ++copies[b];
  EXPECT_EQ(copies.size(), 64U);
  for (const auto& [bytes, n] : copies) EXPECT_EQ(n, 2);
  EXPECT_GE(d.groups.size(), 2U);
}

// A CAT062 capture of an edition before 1.x (tshark marks 64 of its 100 datagrams malformed):
// whatever it holds is read as far as the length rules allow, the rest counted, never a crash
// or a read past the end (the sanitizer builds check the second).
TEST(AsterixCapture, APreEditionCat062CaptureIsCountedAsErrorsWithoutACrash) {
  const std::string pcap = kCroatia + "/asterix.pcap";
  if (!std::filesystem::exists(pcap)) GTEST_SKIP() << pcap << " is absent";
  std::ifstream file(pcap, std::ios::binary);
  PcapReader capture(file, pcap);
  const Edition e = *find_edition(62, "1.19");
  int datagrams = 0, records = 0, malformed = 0, implausible = 0;
  while (const auto datagram = capture.next()) {
    ++datagrams;
    BlockReader blocks(datagram->payload);
    while (const auto block = blocks.next()) {
      if (block->category != 62) continue;
      std::size_t at = 0;
      while (at < block->records.size()) {
        Record r;
        if (read_record(e, block->records, at, r) != Malformed::kNone) {
          ++malformed;
          break;
        }
        ++records;
        const auto report = target_report(r);
        if (report && report->lat_deg && std::abs(*report->lat_deg) > 90) ++implausible;
      }
    }
    if (blocks.error() != Malformed::kNone) ++malformed;
  }
  EXPECT_EQ(datagrams, 100);
  EXPECT_GT(malformed, 0) << "an edition this decoder does not know is not read as if it were";
  std::printf("asterix.pcap: %d datagrams, %d records read, %d malformed, %d implausible\n",
              datagrams, records, malformed, implausible);
}

}  // namespace
}  // namespace atc::surveillance::asterix
