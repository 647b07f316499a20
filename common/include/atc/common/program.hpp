// The frame of every program's main: the command line, --version, and the exit codes.
#pragma once

#include <functional>
#include <string_view>

namespace CLI {
class App;
}  // namespace CLI

namespace atc::common {

/// What --version prints after the program's name: "<number> (<revision>)".
struct ProgramVersion {
  std::string_view number;    ///< the project's version (ATC_VERSION)
  std::string_view revision;  ///< the git revision it was built from (ATC_GIT_REVISION)
};

/// Runs a program: starts its log ("<name>: <text>" on stderr, common/log.hpp), makes its
/// command line (`name`, `description`, --version, --log-level), and calls
/// `program`, which declares its options on it, parses `argv` with it (app.parse(argc, argv)),
/// runs, and returns the exit code. What escapes becomes the ICD's exit code with one line on
/// stderr, "<name>: <message>": 2 for a command-line error (CLI11's, or UsageError, followed by
/// " (see --help)") or bad input (InputError), 1 for anything else. --help and --version print
/// to stdout and give 0.
int run_program(std::string_view name, std::string_view description, ProgramVersion version,
                const std::function<int(CLI::App&)>& program) noexcept;

}  // namespace atc::common
