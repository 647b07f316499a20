// The log: one plain line per message, "<program>: <text>", filtered by level; --log-level on
// every program; a contract failure logged before the abort.
#include "atc/common/log.hpp"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "atc/common/contract.hpp"
#include "atc/common/program.hpp"

namespace atc::common {
namespace {

// What the messages logged by `body` wrote on stderr.
template <typename Body>
std::string logged(Body body) {
  testing::internal::CaptureStderr();
  body();
  return testing::internal::GetCapturedStderr();
}

TEST(Log, ALineIsTheProgramsNameAndTheTextPlain) {
  start_log("atc-test");
  set_log_level(LogLevel::kInfo);
  EXPECT_EQ(logged([] { log_info("atm/tracks: {} writer{} matched", 1, ""); }),
            "atc-test: atm/tracks: 1 writer matched\n");
  EXPECT_EQ(logged([] { log_warn("{:.1f} s", 2.25); }), "atc-test: 2.2 s\n");
}

TEST(Log, ALevelShowsItselfAndTheMoreSevere) {
  start_log("atc-test");
  const auto all = [] {
    log_debug("debug");
    log_info("info");
    log_warn("warn");
    log_error("error");
  };
  set_log_level(LogLevel::kWarn);
  EXPECT_EQ(logged(all), "atc-test: warn\natc-test: error\n");
  set_log_level(LogLevel::kError);
  EXPECT_EQ(logged(all), "atc-test: error\n");
  set_log_level(LogLevel::kDebug);
  EXPECT_EQ(logged(all), "atc-test: debug\natc-test: info\natc-test: warn\natc-test: error\n");
  EXPECT_FALSE(logs(LogLevel::kDebug) && !logs(LogLevel::kError));
  set_log_level(LogLevel::kInfo);
  EXPECT_FALSE(logs(LogLevel::kDebug));
  EXPECT_TRUE(logs(LogLevel::kInfo));
}

TEST(Log, LevelNamesReadBack) {
  for (const LogLevel l : {LogLevel::kError, LogLevel::kWarn, LogLevel::kInfo, LogLevel::kDebug})
    EXPECT_EQ(parse_log_level(log_level_name(l)), l);
  EXPECT_EQ(log_level_name(LogLevel::kWarn), "warn");
  EXPECT_FALSE(parse_log_level("warning").has_value());
  EXPECT_FALSE(parse_log_level("").has_value());
}

int run_logging(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"atc-test"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  return run_program("atc-test", "a test program", {"1.2.3", "abcdef123456"}, [&](CLI::App& app) {
    app.parse(static_cast<int>(argv.size()), argv.data());
    log_info("info");
    log_warn("warn");
    return 0;
  });
}

TEST(Log, EveryProgramTakesLogLevel) {
  set_log_level(LogLevel::kInfo);
  int code = -1;
  EXPECT_EQ(logged([&] { code = run_logging({"--log-level", "warn"}); }), "atc-test: warn\n");
  EXPECT_EQ(code, 0);
  const std::string err = logged([&] { code = run_logging({"--log-level", "loud"}); });
  EXPECT_EQ(code, 2);
  EXPECT_EQ(err.rfind("atc-test: --log-level: ", 0), 0U) << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
  set_log_level(LogLevel::kInfo);
}

TEST(LogDeathTest, AContractFailureIsLoggedThenAborts) {
  start_log("atc-test");
  EXPECT_DEATH(contract_failure("atm_sim spatial index", "cell out of range"),
               "atc-test: atm_sim spatial index: cell out of range");
}

}  // namespace
}  // namespace atc::common
