// Logging for every program and library: one line per message on stderr, "<program>: <text>",
// through spdlog, at the level --log-level (or a configuration) sets.
#pragma once

#include <fmt/format.h>

#include <array>
#include <optional>
#include <string_view>
#include <utility>

#include "atc/common/named.hpp"

namespace atc::common {

/// The levels of --log-level, the most severe first: a level shows its own messages and those
/// of the levels before it.
enum class LogLevel { kError, kWarn, kInfo, kDebug };

/// Their names, the most severe first.
inline constexpr std::array<Named<LogLevel>, 4> kLogLevelNames{{
    {"error", LogLevel::kError},
    {"warn", LogLevel::kWarn},
    {"info", LogLevel::kInfo},
    {"debug", LogLevel::kDebug},
}};

/// "error", "warn", "info" or "debug".
std::string_view log_level_name(LogLevel level);
/// The level of one of those names; nullopt for anything else.
std::optional<LogLevel> parse_log_level(std::string_view name);

/// Lines from now on read "<program>: <text>" (before the first call, "atc: <text>"). Plain
/// text, no time, no level, no colour: journald adds time and unit, and tests read the lines as
/// they are. run_program calls it.
void start_log(std::string_view program);
/// The level from now on (info until set).
void set_log_level(LogLevel level);
/// Whether messages of `level` are written.
bool logs(LogLevel level);

/// Writes one line at `level` (when that level is on).
void write_log(LogLevel level, std::string_view text);

template <typename... Args>
void log_at(LogLevel level, fmt::format_string<Args...> format, Args&&... args) {
  if (logs(level)) write_log(level, fmt::format(format, std::forward<Args>(args)...));
}
template <typename... Args>
void log_error(fmt::format_string<Args...> format, Args&&... args) {
  log_at(LogLevel::kError, format, std::forward<Args>(args)...);
}
template <typename... Args>
void log_warn(fmt::format_string<Args...> format, Args&&... args) {
  log_at(LogLevel::kWarn, format, std::forward<Args>(args)...);
}
template <typename... Args>
void log_info(fmt::format_string<Args...> format, Args&&... args) {
  log_at(LogLevel::kInfo, format, std::forward<Args>(args)...);
}
template <typename... Args>
void log_debug(fmt::format_string<Args...> format, Args&&... args) {
  log_at(LogLevel::kDebug, format, std::forward<Args>(args)...);
}

}  // namespace atc::common
