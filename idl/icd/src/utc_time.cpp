// ISO 8601 UTC times to and from ns since the Unix epoch.
#include "atc/icd/utc_time.hpp"

#include <chrono>
#include <stdexcept>

namespace atc::icd {
namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr std::size_t kMaxFractionDigits = 9;

/// Reads the digits text[pos, pos + count) as a non-negative number.
std::optional<int> digits(std::string_view text, std::size_t pos, std::size_t count) {
  if (pos + count > text.size()) return std::nullopt;
  int value = 0;
  for (char c : text.substr(pos, count)) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + (c - '0');
  }
  return value;
}

void append_padded(std::string& out, std::int64_t value, std::size_t width) {
  const std::string digits_text = std::to_string(value);
  if (digits_text.size() < width) out.append(width - digits_text.size(), '0');
  out += digits_text;
}

}  // namespace

/// "YYYY-MM-DDTHH:MM:SS[.fraction]Z" (up to 9 fractional digits) to ns since the Unix epoch.
std::optional<std::int64_t> parse_utc(std::string_view text) {
  constexpr std::size_t kSecondsEnd = 19;  // length of "YYYY-MM-DDTHH:MM:SS"
  if (text.size() < kSecondsEnd + 1 || text[4] != '-' || text[7] != '-' || text[10] != 'T' ||
      text[13] != ':' || text[16] != ':' || text.back() != 'Z') {
    return std::nullopt;
  }
  const auto y = digits(text, 0, 4);
  const auto mo = digits(text, 5, 2);
  const auto d = digits(text, 8, 2);
  const auto h = digits(text, 11, 2);
  const auto mi = digits(text, 14, 2);
  const auto s = digits(text, 17, 2);
  if (!y || !mo || !d || !h || !mi || !s || *y < kMinUtcYear || *y > kMaxUtcYear || *h > 23 ||
      *mi > 59 || *s > 59) {
    return std::nullopt;
  }
  const std::chrono::year_month_day date{std::chrono::year{*y},
                                         std::chrono::month{static_cast<unsigned>(*mo)},
                                         std::chrono::day{static_cast<unsigned>(*d)}};
  if (!date.ok()) return std::nullopt;

  std::int64_t fraction_ns = 0;
  const std::size_t fraction_digits = text.size() - kSecondsEnd - 1;
  if (fraction_digits > 0) {
    if (text[kSecondsEnd] != '.' || fraction_digits < 2 ||
        fraction_digits - 1 > kMaxFractionDigits) {
      return std::nullopt;
    }
    const std::size_t count = fraction_digits - 1;
    const auto fraction = digits(text, kSecondsEnd + 1, count);
    if (!fraction) return std::nullopt;
    fraction_ns = *fraction;
    for (std::size_t i = count; i < kMaxFractionDigits; ++i) fraction_ns *= 10;
  }
  const std::int64_t day_count = std::chrono::sys_days{date}.time_since_epoch().count();
  const std::int64_t seconds_of_day = std::int64_t{*h} * 3600 + std::int64_t{*mi} * 60 + *s;
  const std::int64_t seconds = day_count * 86400 + seconds_of_day;
  return seconds * kNsPerS + fraction_ns;
}

/// ns since the Unix epoch as "YYYY-MM-DDTHH:MM:SS[.fraction]Z", the fraction without trailing
/// zeros.
std::string format_utc(std::int64_t time_ns) {
  using std::chrono::nanoseconds;
  const std::chrono::sys_time<nanoseconds> time{nanoseconds{time_ns}};
  const auto day = std::chrono::floor<std::chrono::days>(time);
  const std::chrono::year_month_day date{day};
  const int year = static_cast<int>(date.year());
  if (year < kMinUtcYear || year > kMaxUtcYear) {
    throw std::out_of_range(std::to_string(time_ns) + " ns is outside the years 1678..2261");
  }
  const std::chrono::hh_mm_ss<nanoseconds> clock{time - day};
  std::string out;
  append_padded(out, year, 4);
  out += '-';
  append_padded(out, static_cast<unsigned>(date.month()), 2);
  out += '-';
  append_padded(out, static_cast<unsigned>(date.day()), 2);
  out += 'T';
  append_padded(out, clock.hours().count(), 2);
  out += ':';
  append_padded(out, clock.minutes().count(), 2);
  out += ':';
  append_padded(out, clock.seconds().count(), 2);
  if (const std::int64_t fraction_ns = clock.subseconds().count(); fraction_ns != 0) {
    std::string fraction;
    append_padded(fraction, fraction_ns, kMaxFractionDigits);
    out += '.';
    out += fraction.substr(0, fraction.find_last_not_of('0') + 1);
  }
  out += 'Z';
  return out;
}

}  // namespace atc::icd
