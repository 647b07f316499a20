// The frame of every program's main: the command line, --version, and the exit codes.
#include "atc/common/program.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "atc/common/input_error.hpp"

namespace atc::common {

namespace {

int fail(std::string_view name, int code, const char* message, const char* hint = "") noexcept {
  std::fprintf(stderr, "%.*s: %s%s\n", static_cast<int>(name.size()), name.data(), message, hint);
  return code;
}

}  // namespace

int run_program(std::string_view name, std::string_view description, ProgramVersion version,
                const std::function<int(CLI::App&)>& program) noexcept {
  std::unique_ptr<CLI::App> app;
  try {
    app = std::make_unique<CLI::App>(std::string(description), std::string(name));
    app->set_version_flag("--version", std::string(name) + " " + std::string(version.number) +
                                           " (" + std::string(version.revision) + ")");
    return program(*app);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0 && app) return app->exit(e);  // --help, --version
    return fail(name, 2, e.what(), " (see --help)");
  } catch (const UsageError& e) {
    return fail(name, 2, e.what(), " (see --help)");
  } catch (const InputError& e) {
    return fail(name, 2, e.what());
  } catch (const std::exception& e) {
    return fail(name, 1, e.what());
  } catch (...) {
    return fail(name, 1, "unknown error");
  }
}

}  // namespace atc::common
