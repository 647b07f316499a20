// The ICD's written times: ISO 8601 UTC, "YYYY-MM-DDTHH:MM:SS[.fraction]Z" (scenario files'
// start_time, --from and --to), to and from nanoseconds since the Unix epoch.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace atc::icd {

/// int64 nanoseconds since 1970 span 1677-09-21 .. 2262-04-11: whole years inside that.
inline constexpr int kMinUtcYear = 1678;
inline constexpr int kMaxUtcYear = 2261;

/// "YYYY-MM-DDTHH:MM:SS[.fraction]Z" (1 to 9 fractional digits, years kMinUtcYear..kMaxUtcYear)
/// as ns since the Unix epoch; nullopt for anything else.
std::optional<std::int64_t> parse_utc(std::string_view text);

/// ns since the Unix epoch as "YYYY-MM-DDTHH:MM:SS[.fraction]Z", the fraction without trailing
/// zeros. Throws std::out_of_range outside the years kMinUtcYear..kMaxUtcYear.
std::string format_utc(std::int64_t time_ns);

}  // namespace atc::icd
