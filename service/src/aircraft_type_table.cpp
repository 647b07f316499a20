// The aircraft type table: CSV rows of address and ICAO designator, checked line by line.
#include "atc/service/aircraft_type_table.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>

#include "atc/common/input_error.hpp"

namespace atc::service {
namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())) != 0) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())) != 0) s.remove_suffix(1);
  return s;
}

}  // namespace

AircraftTypeTable parse_aircraft_type_table(std::string_view text, const std::string& source) {
  AircraftTypeTable table;
  std::size_t line_no = 0;
  bool header_seen = false;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view raw = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    ++line_no;
    const std::string_view line = trimmed(raw);
    if (line.empty() || line.front() == '#') continue;
    const auto fail = [&](const std::string& problem) {
      throw common::InputError({source, line_no, {}}, problem);
    };
    const std::size_t comma = line.find(',');
    if (comma == std::string_view::npos || line.find(',', comma + 1) != std::string_view::npos)
      fail("expected two comma-separated fields, got '" + std::string(line) + "'");
    const std::string_view address = trimmed(line.substr(0, comma));
    const std::string_view type = trimmed(line.substr(comma + 1));
    if (!header_seen) {
      if (address != "icao24" || type != "icao_type")
        fail("the header must be 'icao24,icao_type', got '" + std::string(line) + "'");
      header_seen = true;
      continue;
    }
    std::uint32_t icao24 = 0;
    const auto [at, error] =
        std::from_chars(address.data(), address.data() + address.size(), icao24, 16);
    if (address.empty() || address.size() > 6 || error != std::errc() ||
        at != address.data() + address.size())
      fail("address '" + std::string(address) + "' is not 1 to 6 hexadecimal digits");
    if (type.size() < 2 || type.size() > 4 || !std::all_of(type.begin(), type.end(), [](char ch) {
          return std::isalnum(static_cast<unsigned char>(ch)) != 0;
        }))
      fail("type '" + std::string(type) + "' is not an ICAO designator (2 to 4 letters or digits)");
    std::string designator(type);
    std::transform(designator.begin(), designator.end(), designator.begin(),
                   [](char ch) { return static_cast<char>(std::toupper(ch)); });
    const auto [known, inserted] = table.emplace(icao24, designator);
    if (!inserted && known->second != designator)
      fail("address '" + std::string(address) + "' is listed as " + known->second + " and as " +
           designator);
  }
  if (!header_seen) throw common::InputError({source, 0, {}}, "no header 'icao24,icao_type'");
  return table;
}

AircraftTypeTable read_aircraft_type_table(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw common::InputError({path, 0, {}}, "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_aircraft_type_table(text.str(), path);
}

}  // namespace atc::service
