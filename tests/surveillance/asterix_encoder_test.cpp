// ASTERIX records written by the edition tables: every field of every edition, random but valid,
// written and read back to the same value (a property test over thousands of records); and
// Wireshark's own decoder (tshark) reads the CAT021 and CAT062 records we write to the values we
// wrote, item by item, where it is installed.
#include "atc/surveillance/asterix_encoder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "atc/surveillance/asterix_record.hpp"
#include "pcap_file.hpp"

namespace atc::surveillance::asterix {
namespace {

bool is_text(Coding c) { return c == Coding::kIcaoChars || c == Coding::kAsciiChars; }

TEST(AsterixEncoder, EveryFieldOfEveryEditionReadsBackAsWritten) {
  std::mt19937_64 rng(20261224);
  std::size_t records = 0, fields_checked = 0;
  for (const std::uint8_t category : {std::uint8_t{21}, std::uint8_t{48}, std::uint8_t{62}}) {
    for (const std::string& name : known_editions(category)) {
      const Edition e = *find_edition(category, name);
      for (int n = 0; n < 300; ++n) {
        RecordWriter w(e);
        std::map<Field, double> numbers;
        std::map<Field, std::string> texts;
        for (const FieldFormat& f : e.fields) {
          if (std::uniform_real_distribution<double>(0, 1)(rng) < 0.3) continue;
          if (is_text(f.coding)) {
            const bool icao = f.coding == Coding::kIcaoChars;
            const std::string set = icao ? "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789 " : "ABCXYZ019 -/";
            std::string t;
            const std::size_t chars = std::size_t{f.bits} / (icao ? 6U : 8U);
            const std::size_t length = std::uniform_int_distribution<std::size_t>(0, chars)(rng);
            for (std::size_t i = 0; i < length; ++i)
              t.push_back(set[std::uniform_int_distribution<std::size_t>(0, set.size() - 1)(rng)]);
            ASSERT_TRUE(w.set(f.field, t)) << int{category} << " " << name << " " << t;
            while (!t.empty() && t.back() == ' ') t.pop_back();
            texts[f.field] = t;
            continue;
          }
          const std::uint64_t max = (std::uint64_t{1} << f.bits) - 1;
          const std::uint64_t raw = std::uniform_int_distribution<std::uint64_t>(0, max)(rng);
          double value = 0;
          if (f.coding == Coding::kUnsigned) value = static_cast<double>(raw) * f.lsb;
          if (f.coding == Coding::kOctal) value = static_cast<double>(raw);
          if (f.coding == Coding::kSigned)
            value = (static_cast<double>(raw) - std::ldexp(1.0, f.bits - 1)) * f.lsb;
          ASSERT_TRUE(w.set(f.field, value)) << int{category} << " " << name << " " << value;
          numbers[f.field] = value;
        }
        const std::vector<std::uint8_t> bytes = w.bytes();
        const std::vector<std::uint8_t> block = data_block(category, {bytes, bytes});
        BlockReader blocks(block);
        const auto b = blocks.next();
        ASSERT_TRUE(b);
        std::size_t at = 0;
        for (int copy = 0; copy < 2; ++copy) {
          Record r;
          ASSERT_EQ(read_record(e, b->records, at, r), Malformed::kNone)
              << int{category} << " " << name;
          for (const auto& [field, v] : numbers) {
            ASSERT_TRUE(r.number(field)) << int{category} << " " << name;
            EXPECT_NEAR(*r.number(field), v, std::abs(v) * 1e-12);
            ++fields_checked;
          }
          for (const auto& [field, t] : texts) EXPECT_EQ(r.text(field), t);
        }
        EXPECT_EQ(at, b->records.size()) << "each record ends where it is written to";
        ++records;
      }
    }
  }
  EXPECT_EQ(records, 15U * 300U);
  EXPECT_GT(fields_checked, 100'000U);
}

TEST(AsterixEncoder, AValueThatDoesNotFitItsBitsIsRefused) {
  RecordWriter w(*find_edition(62, "1.19"));
  EXPECT_FALSE(w.set(Field::kFlightLevel, 9000.0)) << "16 bits of 1/4 FL reach 8191.75";
  EXPECT_TRUE(w.set(Field::kFlightLevel, -15.0));
  EXPECT_FALSE(w.set(Field::kTrackNumber, 70000.0));
  EXPECT_FALSE(w.set(Field::kTargetId, "TOOLONGID"));
  EXPECT_FALSE(w.set(Field::kTargetId, "abc")) << "lower case is not an ICAO character";
  EXPECT_FALSE(w.set(Field::kRhoNm, 10.0)) << "CAT062 has no polar position";
  EXPECT_FALSE(w.set(Field::kLatDeg, std::nan("")));
}

// tshark's decode of `path` as JSON fields "asterix.<name>": every value it printed, by name,
// in the order of the records.
std::multimap<std::string, std::string> tshark_fields(const std::string& path,
                                                      const std::string& options) {
  const std::string out = path + ".json";
  const std::string command = "tshark -r " + path + " -d udp.port==8601,asterix " + options +
                              " -T json > " + out + " 2> /dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::multimap<std::string, std::string> fields;
  std::ifstream in(out);
  std::string line;
  // tshark's JSON repeats keys ("asterix.FX"), which a JSON object cannot hold: read it as
  // "key": "value" lines.
  while (std::getline(in, line)) {
    const std::size_t k = line.find("\"asterix.");
    if (k == std::string::npos) continue;
    const std::size_t k_end = line.find('"', k + 1);
    const std::size_t v = line.find('"', k_end + 1);
    if (v == std::string::npos) continue;
    const std::size_t v_end = line.find('"', v + 1);
    fields.emplace(line.substr(k + 9, k_end - k - 9), line.substr(v + 1, v_end - v - 1));
  }
  return fields;
}

double number_of(const std::multimap<std::string, std::string>& f, const std::string& key) {
  const auto at = f.find(key);
  EXPECT_NE(at, f.end()) << key;
  if (at == f.end()) return std::nan("");
  return at->second.rfind("0x", 0) == 0 ? static_cast<double>(std::stoul(at->second, nullptr, 16))
                                        : std::stod(at->second);
}

TEST(AsterixEncoder, TsharkReadsOurCat021AndCat062ToTheValuesWeWrote) {
  if (std::system("command -v tshark > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "tshark is not installed (deploy/install-deps.sh installs it)";
  const std::string dir = ::testing::TempDir();
  for (const char* edition : {"2.4", "2.5", "2.6"}) {
    RecordWriter w(*find_edition(21, edition));
    w.set(Field::kSac, 25);
    w.set(Field::kSic, 201);
    w.set(Field::kAddressType, 0);
    w.set(Field::kTrackNumber, 1234);
    w.set(Field::kTimeOfPositionS, 58043.3203125);
    w.set(Field::kTimeOfReceptionS, 58043.5);
    w.set(Field::kLatHighResDeg, 37.0927299745381);
    w.set(Field::kLonHighResDeg, -13.7892400659621);
    w.set(Field::kAddress, 0x4D2023);
    w.set(Field::kGeometricHeightFt, 23150);
    w.set(Field::kFlightLevel, 227.25);
    w.set(Field::kBaroRateFpm, -1918.75);
    w.set(Field::kGroundSpeedNmps, 0.10748291015625);
    w.set(Field::kTrackAngleDeg, 157.999877929688);
    w.set(Field::kTargetId, "AMC421");
    w.set(Field::kMode3A, 07106);
    const std::string pcap = dir + "/cat021_" + edition + ".pcap";
    test::write_udp_pcap(pcap, {{1'700'000'000LL * 1'000'000'000, data_block(21, {w.bytes()})}},
                         8601);
    const std::string version =
        std::string("-o asterix.i021_version:") + (std::string(edition) == "2.4"   ? "2_4"
                                                   : std::string(edition) == "2.5" ? "2_5"
                                                                                   : "2_6");
    const auto f = tshark_fields(pcap, version);
    ASSERT_FALSE(f.empty()) << "tshark decoded nothing of " << pcap;
    EXPECT_EQ(number_of(f, "category"), 21);
    EXPECT_EQ(number_of(f, "021_010_SAC"), 25);
    EXPECT_EQ(number_of(f, "021_010_SIC"), 201);
    EXPECT_EQ(number_of(f, "021_040_ATP"), 0);
    EXPECT_EQ(number_of(f, "021_161_TRNUM"), 1234);
    EXPECT_DOUBLE_EQ(number_of(f, "021_071_VALUE"), 58043.3203125);
    EXPECT_DOUBLE_EQ(number_of(f, "021_073_VALUE"), 58043.5);
    EXPECT_NEAR(number_of(f, "021_131_LAT"), 37.0927299745381, 180.0 / 1073741824.0);
    EXPECT_NEAR(number_of(f, "021_131_LON"), -13.7892400659621, 180.0 / 1073741824.0);
    EXPECT_EQ(number_of(f, "021_080_VALUE"), 0x4D2023);
    EXPECT_EQ(number_of(f, "021_140_VALUE"), 23150);
    EXPECT_EQ(number_of(f, "021_145_VALUE"), 227.25);
    EXPECT_EQ(number_of(f, "021_155_BVR"), -1918.75);
    EXPECT_NEAR(number_of(f, "021_160_GS"), 0.10748291015625, 1e-12);
    EXPECT_NEAR(number_of(f, "021_160_TA"), 157.999877929688, 1e-9);
    EXPECT_EQ(f.find("021_170_VALUE")->second, "AMC421  ");
  }
  for (const char* edition : {"1.17", "1.18", "1.19"}) {
    RecordWriter w(*find_edition(62, edition));
    w.set(Field::kSac, 25);
    w.set(Field::kSic, 100);
    w.set(Field::kTimeOfDayS, 45827.3984375);
    w.set(Field::kLatDeg, 41.1671233);
    w.set(Field::kLonDeg, 15.7088667);
    w.set(Field::kVxMps, 228.75);
    w.set(Field::kVyMps, -47.25);
    w.set(Field::kMode3A, 01275);
    w.set(Field::kAddress, 0x4CA7A8);
    w.set(Field::kTargetId, "RYR174C");
    w.set(Field::kTrackNumber, 4713);
    w.set(Field::kTrackEnd, 1);
    w.set(Field::kFlightLevel, 390);
    w.set(Field::kBaroRateFpm, -1500);
    w.set(Field::kCallsign, "RYR174C");
    const std::string pcap = dir + "/cat062_" + edition + ".pcap";
    test::write_udp_pcap(pcap, {{1'700'000'000LL * 1'000'000'000, data_block(62, {w.bytes()})}},
                         8601);
    const std::string version =
        std::string("-o asterix.i062_version:") + (std::string(edition) == "1.17"   ? "1_17"
                                                   : std::string(edition) == "1.18" ? "1_18"
                                                                                    : "1_19");
    const auto f = tshark_fields(pcap, version);
    ASSERT_FALSE(f.empty()) << "tshark decoded nothing of " << pcap;
    EXPECT_EQ(number_of(f, "category"), 62);
    EXPECT_EQ(number_of(f, "062_010_SAC"), 25);
    EXPECT_EQ(number_of(f, "062_010_SIC"), 100);
    EXPECT_DOUBLE_EQ(number_of(f, "062_070_VALUE"), 45827.3984375);
    EXPECT_NEAR(number_of(f, "062_105_LAT"), 41.1671233, 180.0 / 33554432.0);
    EXPECT_NEAR(number_of(f, "062_105_LON"), 15.7088667, 180.0 / 33554432.0);
    EXPECT_EQ(number_of(f, "062_185_VX"), 228.75);
    EXPECT_EQ(number_of(f, "062_185_VY"), -47.25);
    EXPECT_EQ(number_of(f, "062_040_VALUE"), 4713);
    EXPECT_EQ(number_of(f, "062_080_TSE"), 1);
    EXPECT_EQ(number_of(f, "062_136_VALUE"), 390);
    EXPECT_EQ(number_of(f, "062_220_VALUE"), -1500);
    EXPECT_EQ(number_of(f, "062_380_ADR_VALUE"), 0x4CA7A8);
    EXPECT_EQ(f.find("062_380_ID_VALUE")->second, "RYR174C ");
    EXPECT_EQ(f.find("062_390_CS_VALUE")->second, "RYR174C");
  }
}

}  // namespace
}  // namespace atc::surveillance::asterix
