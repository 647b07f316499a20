// run_program: the exit codes of the ICD and one line on stderr for each error.
#include "atc/common/program.hpp"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "atc/common/input_error.hpp"

namespace atc::common {
namespace {

constexpr ProgramVersion kVersion{"1.2.3", "abcdef123456"};

struct Outcome {
  int code;
  std::string out, err;
};

// Runs a program with one option, --n, and the given arguments; `then` runs after parsing.
Outcome run(const std::vector<std::string>& args, const std::function<int(int)>& then) {
  std::vector<const char*> argv{"atc-test"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int code = run_program("atc-test", "a test program", kVersion, [&](CLI::App& app) {
    int n = 0;
    app.add_option("--n", n, "a number");
    app.parse(static_cast<int>(argv.size()), argv.data());
    return then(n);
  });
  std::string out = testing::internal::GetCapturedStdout();
  return {code, out, testing::internal::GetCapturedStderr()};
}

TEST(RunProgram, ReturnsTheProgramsExitCode) {
  const Outcome o = run({"--n", "7"}, [](int n) { return n == 7 ? 0 : 3; });
  EXPECT_EQ(o.code, 0);
  EXPECT_EQ(o.err, "");
  EXPECT_EQ(run({"--n", "5"}, [](int n) { return n; }).code, 5);
}

TEST(RunProgram, ACommandLineErrorIsExitTwoWithOneLine) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--bogus"}, {"--n", "seven"}, {"--n"}}) {
    const Outcome o = run(args, [](int) { return 0; });
    EXPECT_EQ(o.code, 2) << args.front();
    EXPECT_EQ(o.err.rfind("atc-test: ", 0), 0U) << o.err;
    EXPECT_EQ(o.err.find('\n'), o.err.size() - 1) << "one line: " << o.err;
    EXPECT_NE(o.err.find("(see --help)"), std::string::npos) << o.err;
    EXPECT_EQ(o.out, "");
  }
}

TEST(RunProgram, UsageAndInputErrorsAreExitTwoAnythingElseOne) {
  Outcome o = run({}, [](int) -> int { throw UsageError("--n: must be odd"); });
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "atc-test: --n: must be odd (see --help)\n");
  o = run({}, [](int) -> int { throw InputError({"a.jsonl", 3, "id"}, "given twice"); });
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "atc-test: a.jsonl:3: id: given twice\n");
  o = run({}, [](int) -> int { throw std::runtime_error("the writer failed"); });
  EXPECT_EQ(o.code, 1);
  EXPECT_EQ(o.err, "atc-test: the writer failed\n");
  o = run({}, [](int) -> int { throw 42; });
  EXPECT_EQ(o.code, 1);
  EXPECT_EQ(o.err, "atc-test: unknown error\n");
}

TEST(RunProgram, HelpAndVersionPrintToStdoutAndExitZero) {
  Outcome o = run({"--version"}, [](int) { return 9; });
  EXPECT_EQ(o.code, 0);
  EXPECT_EQ(o.out, "atc-test 1.2.3 (abcdef123456)\n");
  EXPECT_EQ(o.err, "");
  o = run({"--help"}, [](int) { return 9; });
  EXPECT_EQ(o.code, 0);
  EXPECT_NE(o.out.find("a test program"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("--n"), std::string::npos) << o.out;
}

}  // namespace
}  // namespace atc::common
