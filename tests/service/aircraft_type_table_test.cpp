// The deployment's aircraft type table: rows of address and designator, every error named with
// its file and line.
#include "atc/service/aircraft_type_table.hpp"

#include <gtest/gtest.h>

#include <string>

#include "atc/common/input_error.hpp"

namespace atc::service {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_aircraft_type_table(text, "types.csv");
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(AircraftTypeTable, RowsGiveTypesByAddress) {
  const AircraftTypeTable table = parse_aircraft_type_table(
      "# from the operator's fleet list\nicao24,icao_type\n4b1803,B77W\n\n3C6444, glf6 \n"
      "4b1803,B77W\n",
      "types.csv");
  ASSERT_EQ(table.size(), 2U);
  EXPECT_EQ(table.at(0x4B1803), "B77W");
  EXPECT_EQ(table.at(0x3C6444), "GLF6") << "trimmed and in upper case";
}

TEST(AircraftTypeTable, EveryBadRowIsNamedWithItsLine) {
  EXPECT_EQ(error_of("address,type\n"),
            "types.csv:1: the header must be 'icao24,icao_type', got 'address,type'");
  EXPECT_EQ(error_of("icao24,icao_type\n4b1803\n"),
            "types.csv:2: expected two comma-separated fields, got '4b1803'");
  EXPECT_EQ(error_of("icao24,icao_type\n4b1803,B77W,x\n"),
            "types.csv:2: expected two comma-separated fields, got '4b1803,B77W,x'");
  EXPECT_EQ(error_of("icao24,icao_type\n4b18zz,B77W\n"),
            "types.csv:2: address '4b18zz' is not 1 to 6 hexadecimal digits");
  EXPECT_EQ(error_of("icao24,icao_type\n4b1803a,B77W\n"),
            "types.csv:2: address '4b1803a' is not 1 to 6 hexadecimal digits");
  EXPECT_EQ(error_of("icao24,icao_type\n4b1803,B-77\n"),
            "types.csv:2: type 'B-77' is not an ICAO designator (2 to 4 letters or digits)");
  EXPECT_EQ(error_of("icao24,icao_type\n4b1803,B77W\n4B1803,A320\n"),
            "types.csv:3: address '4B1803' is listed as B77W and as A320");
  EXPECT_EQ(error_of("# nothing\n"), "types.csv: no header 'icao24,icao_type'");
  EXPECT_EQ(error_of("icao24,icao_type\n"), "");
}

TEST(AircraftTypeTable, AFileThatCannotBeReadIsNamed) {
  try {
    read_aircraft_type_table("/nonexistent/types.csv");
    FAIL() << "read";
  } catch (const common::InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/types.csv: cannot be read");
  }
}

}  // namespace
}  // namespace atc::service
