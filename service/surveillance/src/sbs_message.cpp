// The SBS-1 line decoder: fields split in place, numbers by std::from_chars, nothing allocated
// but a call sign over the small-string size (none are).
#include "atc/surveillance/sbs_message.hpp"

#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <system_error>

#include "atc/icd/limits.hpp"
#include "atc/simulator/units.hpp"

namespace atc::surveillance {
namespace {

constexpr std::size_t kFields = 22;
using Fields = std::array<std::string_view, kFields>;

// Splits `line` into exactly 22 fields; false if it has another number of them.
bool split(std::string_view line, Fields& out) {
  std::size_t n = 0;
  for (;;) {
    const std::size_t comma = line.find(',');
    if (n == kFields) return false;
    out.at(n++) = line.substr(0, comma);
    if (comma == std::string_view::npos) break;
    line.remove_prefix(comma + 1);
  }
  return n == kFields;
}

template <class T>
bool whole(std::string_view s, T& value, int base = 10) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, value, base);
  return r.ec == std::errc{} && r.ptr == end;
}

bool whole_double(std::string_view s, double& value) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, value);
  return r.ec == std::errc{} && r.ptr == end;
}

// A number field: absent if empty; false if it is not a number.
bool number(std::string_view s, std::optional<double>& out) {
  out.reset();
  if (s.empty()) return true;
  double v = 0.0;
  if (!whole_double(s, v)) return false;
  out = v;
  return true;
}

// A flag field: -1 or 1 set, 0 clear, empty absent.
bool flag(std::string_view s, std::optional<bool>& out) {
  out.reset();
  if (s.empty()) return true;
  if (s == "-1" || s == "1") {
    out = true;
  } else if (s == "0") {
    out = false;
  } else {
    return false;
  }
  return true;
}

// "YYYY/MM/DD" (also with '-') to days since 1970-01-01, for the years 1970 to 2199 (a data
// time in nanoseconds reaches 2262).
bool civil_date(std::string_view s, std::int64_t& days) {
  if (s.size() != 10 || (s[4] != '/' && s[4] != '-') || s[7] != s[4]) return false;
  int y = 0;
  unsigned m = 0, d = 0;
  if (!whole(s.substr(0, 4), y) || !whole(s.substr(5, 2), m) || !whole(s.substr(8, 2), d))
    return false;
  if (y < 1970 || y > 2199) return false;
  const std::chrono::year_month_day ymd{std::chrono::year{y}, std::chrono::month{m},
                                        std::chrono::day{d}};
  if (!ymd.ok()) return false;
  days = std::chrono::sys_days{ymd}.time_since_epoch().count();
  return true;
}

// "HH:MM:SS" with an optional fraction of up to 9 digits, to ns since midnight.
bool time_of_day(std::string_view s, std::int64_t& ns) {
  if (s.size() < 8 || s[2] != ':' || s[5] != ':') return false;
  int h = 0, m = 0, sec = 0;
  if (!whole(s.substr(0, 2), h) || !whole(s.substr(3, 2), m) || !whole(s.substr(6, 2), sec))
    return false;
  if (h > 23 || m > 59 || sec > 60) return false;  // 60: a leap second as a receiver may show it
  std::int64_t fraction_ns = 0;
  if (s.size() > 8) {
    const std::string_view digits = s.substr(9);
    if (s[8] != '.' || digits.empty() || digits.size() > 9) return false;
    std::int64_t f = 0;
    if (!whole(digits, f) || f < 0) return false;
    for (std::size_t i = digits.size(); i < 9; ++i) f *= 10;
    fraction_ns = f;
  }
  ns = ((h * 60LL + m) * 60LL + sec) * 1'000'000'000LL + fraction_ns;
  return true;
}

bool civil_time(std::string_view date, std::string_view time, std::optional<CivilTime>& out) {
  out.reset();
  if (date.empty() && time.empty()) return true;
  CivilTime t;
  if (!civil_date(date, t.days) || !time_of_day(time, t.ns_of_day)) return false;
  out = t;
  return true;
}

bool is_other_type(std::string_view type) {
  return type == "SEL" || type == "ID" || type == "AIR" || type == "STA" || type == "CLK";
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

SbsLine dropped(Drop why, int field) { return {SbsLineKind::kDropped, why, field}; }

// The values checked against the ICD's limits (the field of the first that is not plausible).
SbsLine checked(const SbsMessage& m) {
  for (const auto& [value, field] : {std::pair{&m.alt_ft, 12},
                                     {&m.gs_kt, 13},
                                     {&m.track_deg, 14},
                                     {&m.lat_deg, 15},
                                     {&m.lon_deg, 16},
                                     {&m.vr_fpm, 17}})
    if (*value && !std::isfinite(**value)) return dropped(Drop::kNan, field);
  if (m.lat_deg && (*m.lat_deg < icd::kMinLatDeg || *m.lat_deg > icd::kMaxLatDeg))
    return dropped(Drop::kLatLon, 15);
  if (m.lon_deg && (*m.lon_deg < icd::kMinLonDeg || *m.lon_deg > icd::kMaxLonDeg))
    return dropped(Drop::kLatLon, 16);
  if (m.alt_ft) {
    const double alt_m = simulator::ft_to_m(*m.alt_ft);
    if (alt_m < icd::kMinAltM || alt_m > icd::kMaxAltM) return dropped(Drop::kAltitude, 12);
  }
  if (m.gs_kt && (*m.gs_kt < 0.0 || simulator::kt_to_mps(*m.gs_kt) > icd::kMaxGsMps))
    return dropped(Drop::kSpeed, 13);
  if (m.track_deg && (*m.track_deg < 0.0 || *m.track_deg > 360.0)) return dropped(Drop::kSpeed, 14);
  return {SbsLineKind::kMessage, Drop::kMalformed, 0};
}

}  // namespace

SbsLine parse_sbs_line(std::string_view line, SbsMessage& m) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  if (line.empty()) return {SbsLineKind::kBlank, Drop::kMalformed, 0};
  Fields f;
  if (!split(line, f)) {
    const std::string_view type = line.substr(0, line.find(','));
    // Other message types carry fewer fields in some feeds: known, and nothing for us.
    if (is_other_type(type)) return {SbsLineKind::kOther, Drop::kMalformed, 0};
    return dropped(Drop::kMalformed, 0);
  }
  if (f[0] != "MSG") {
    if (is_other_type(f[0])) return {SbsLineKind::kOther, Drop::kMalformed, 0};
    return dropped(Drop::kMalformed, 1);
  }
  if (!whole(f[1], m.type) || m.type < 1 || m.type > 8) return dropped(Drop::kMalformed, 2);
  std::string_view hex = f[4];
  m.non_icao = !hex.empty() && hex.front() == '~';
  if (m.non_icao) hex.remove_prefix(1);
  if (hex.size() != 6 || !whole(hex, m.address, 16)) return dropped(Drop::kMalformed, 5);
  if (!civil_time(f[6], f[7], m.time)) return dropped(Drop::kMalformed, 7);
  if (!m.time && !civil_time(f[8], f[9], m.time)) return dropped(Drop::kMalformed, 9);
  const std::string_view callsign = trimmed(f[10]);
  if (callsign.size() > icd::kCallsignChars) return dropped(Drop::kTooLong, 11);
  m.callsign.assign(callsign);
  for (const auto& [value, field] : {std::pair{&m.alt_ft, 11},
                                     {&m.gs_kt, 12},
                                     {&m.track_deg, 13},
                                     {&m.lat_deg, 14},
                                     {&m.lon_deg, 15},
                                     {&m.vr_fpm, 16}})
    if (!number(f.at(static_cast<std::size_t>(field)), *value))
      return dropped(Drop::kMalformed, field + 1);
  const std::string_view squawk = f[17];
  if (!squawk.empty()) {
    unsigned code = 0;
    if (squawk.size() != 4 || !whole(squawk, code, 8)) return dropped(Drop::kMalformed, 18);
  }
  m.squawk.assign(squawk);
  for (const auto& [value, field] :
       {std::pair{&m.alert, 18}, {&m.emergency, 19}, {&m.spi, 20}, {&m.on_ground, 21}})
    if (!flag(f.at(static_cast<std::size_t>(field)), *value))
      return dropped(Drop::kMalformed, field + 1);
  return checked(m);
}

}  // namespace atc::surveillance
