// Real ASTERIX captures read through the pcap reader and the UAPs: Croatia Control's dual-LAN
// CAT034/CAT048 capture against its golden item-by-item decode and against Wireshark's decoder
// (tshark), both compared programmatically, and its pre-edition CAT062 capture, which must come
// out as counted errors, never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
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

// tshark's values of `fields` (asterix.048_...) in the capture's record order, each field's
// present values one after another (a record without the item has none), with every UDP port of
// the capture decoded as ASTERIX.
std::map<std::string, std::vector<std::string>> tshark_values(
    const std::string& pcap, const std::set<std::pair<std::string, int>>& groups,
    const std::vector<std::string>& fields) {
  std::string command = "tshark -r " + pcap;
  std::set<int> ports;
  for (const auto& g : groups) ports.insert(g.second);
  for (const int port : ports) command += " -d udp.port==" + std::to_string(port) + ",asterix";
  command += " -T fields -E occurrence=a -E aggregator=';' -E separator='|'";
  for (const std::string& f : fields) command += " -e asterix." + f;
  command += " 2> /dev/null";
  std::map<std::string, std::vector<std::string>> out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  std::string text;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) text += buffer;
  ::pclose(pipe);
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    std::size_t from = 0;
    for (const std::string& f : fields) {
      const std::size_t bar = std::min(line.find('|', from), line.size());
      const std::string column = line.substr(from, bar - from);
      from = bar + 1;
      std::size_t v = 0;
      while (v < column.size()) {
        const std::size_t semi = std::min(column.find(';', v), column.size());
        if (semi > v) out[f].push_back(column.substr(v, semi - v));
        v = semi + 1;
      }
    }
  }
  return out;
}

TEST(AsterixCapture, CroatiaCat048ReadsAsWiresharksDecoderReadsIt) {
  const std::string pcap = kCroatia + "/cat_034_048.pcap";
  if (!std::filesystem::exists(pcap)) GTEST_SKIP() << pcap << " is absent";
  if (std::system("command -v tshark > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "tshark is not installed (deploy/install-deps.sh installs it)";
  std::vector<std::vector<std::uint8_t>> keep;
  const Decoded d = decode_capture(pcap, keep);
  const auto theirs = tshark_values(pcap, d.groups,
                                    {"048_140_VALUE", "048_090_FL", "048_040_RHO", "048_040_THETA",
                                     "048_220_VALUE", "048_161_TRN"});
  ASSERT_EQ(theirs.count("048_140_VALUE"), 1U) << "tshark decoded no CAT048 record";
  std::map<std::string, std::vector<double>> ours;
  for (const Record& plot : d.plots) {
    const auto r = target_report(plot);
    ASSERT_TRUE(r);
    if (r->time_of_day_s) ours["048_140_VALUE"].push_back(*r->time_of_day_s);
    // tshark gives I048/090's FL whether or not V and G flag it; ours only a usable one.
    if (const auto fl = plot.number(Field::kFlightLevel)) ours["048_090_FL"].push_back(*fl);
    if (r->rho_m) ours["048_040_RHO"].push_back(*r->rho_m / 1852.0);
    if (r->theta_deg) ours["048_040_THETA"].push_back(*r->theta_deg);
    if (r->address) ours["048_220_VALUE"].push_back(*r->address);
    if (r->track_number) ours["048_161_TRN"].push_back(*r->track_number);
  }
  // Where they disagree: I048/090's flight level is two's complement (the CAT048 specification,
  // and the capture's golden decode: "FlightLevel: -4 (-1.0000000 FL)"); tshark 4.0 reads it
  // unsigned, so a level below 0 comes out 2^14 / 4 = 4096 FL higher. Ours is right.
  std::size_t below_zero = 0;
  for (const auto& [field, values] : ours) {
    const auto t = theirs.find(field);
    ASSERT_NE(t, theirs.end()) << field;
    ASSERT_EQ(t->second.size(), values.size()) << field;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::string& text = t->second[i];
      double v = text.rfind("0x", 0) == 0 ? static_cast<double>(std::stoul(text, nullptr, 16))
                                          : std::stod(text);
      if (field == "048_090_FL" && values[i] < 0.0) {
        ++below_zero;
        v -= 4096.0;
      }
      EXPECT_NEAR(v, values[i], 1e-6) << field << " record " << i;
    }
  }
  EXPECT_EQ(below_zero, 2U) << "the two plots at FL -1";
  EXPECT_EQ(ours.at("048_140_VALUE").size(), 128U);
  EXPECT_EQ(ours.at("048_220_VALUE").size(), 126U);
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
