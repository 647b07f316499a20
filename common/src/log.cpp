// Logging through spdlog: one stderr sink, the pattern "<program>: <text>".
#include "atc/common/log.hpp"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>

namespace atc::common {

namespace {

std::atomic<LogLevel> g_level{LogLevel::kInfo};

spdlog::level::level_enum spdlog_level(LogLevel level) {
  switch (level) {
    case LogLevel::kError:
      return spdlog::level::err;
    case LogLevel::kWarn:
      return spdlog::level::warn;
    case LogLevel::kInfo:
      return spdlog::level::info;
    case LogLevel::kDebug:
      return spdlog::level::debug;
  }
  return spdlog::level::info;
}

// The logger (made on first use, remade by start_log), guarded for the swap.
std::mutex g_mutex;
std::shared_ptr<spdlog::logger> g_logger;

std::shared_ptr<spdlog::logger> make_logger(std::string_view program) {
  auto logger = std::make_shared<spdlog::logger>(std::string(program),
                                                 std::make_shared<spdlog::sinks::stderr_sink_mt>());
  logger->set_pattern("%n: %v");
  logger->set_level(spdlog::level::trace);  // filtered by logs(), before formatting
  logger->flush_on(spdlog::level::trace);   // every line reaches stderr at once
  return logger;
}

std::shared_ptr<spdlog::logger> logger() {
  const std::lock_guard<std::mutex> lock(g_mutex);
  if (!g_logger) g_logger = make_logger("atc");
  return g_logger;
}

}  // namespace

std::string_view log_level_name(LogLevel level) { return name_of<LogLevel>(kLogLevelNames, level); }

std::optional<LogLevel> parse_log_level(std::string_view name) {
  return value_named<LogLevel>(kLogLevelNames, name);
}

void start_log(std::string_view program) {
  std::shared_ptr<spdlog::logger> made = make_logger(program);
  const std::lock_guard<std::mutex> lock(g_mutex);
  g_logger = std::move(made);
}

void set_log_level(LogLevel level) { g_level.store(level); }

bool logs(LogLevel level) { return static_cast<int>(level) <= static_cast<int>(g_level.load()); }

void write_log(LogLevel level, std::string_view text) {
  logger()->log(spdlog_level(level), "{}", text);
}

}  // namespace atc::common
