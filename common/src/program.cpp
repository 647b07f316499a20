// The frame of every program's main: the command line, --version, and the exit codes.
#include "atc/common/program.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"

namespace atc::common {

namespace {

int fail(int code, const char* message, const char* hint = "") noexcept {
  write_log(LogLevel::kError, std::string(message) + hint);
  return code;
}

}  // namespace

int run_program(std::string_view name, std::string_view description, ProgramVersion version,
                const std::function<int(CLI::App&)>& program) noexcept {
  std::unique_ptr<CLI::App> app;
  try {
    start_log(name);
    app = std::make_unique<CLI::App>(std::string(description), std::string(name));
    app->add_option_function<std::string>(
           "--log-level",
           [](const std::string& level) {
             if (const std::optional<LogLevel> l = parse_log_level(level)) set_log_level(*l);
           },
           "what goes to stderr: error, warn, info (the default) or debug")
        ->check(CLI::IsMember({"error", "warn", "info", "debug"}));
    app->set_version_flag("--version", std::string(name) + " " + std::string(version.number) +
                                           " (" + std::string(version.revision) + ")");
    return program(*app);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0 && app) return app->exit(e);  // --help, --version
    return fail(2, e.what(), " (see --help)");
  } catch (const UsageError& e) {
    return fail(2, e.what(), " (see --help)");
  } catch (const InputError& e) {
    return fail(2, e.what());
  } catch (const std::exception& e) {
    return fail(1, e.what());
  } catch (...) {
    return fail(1, "unknown error");
  }
}

}  // namespace atc::common
