// Bad input given to a program, and where it was found: the one base every library's input error
// derives from, which every program maps to exit code 2.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace atc::common {

/// Where bad input was found; each part may be unknown (empty, or line 0).
struct InputLocation {
  std::string file;      ///< the file as named to the program, or an environment variable
  std::size_t line = 0;  ///< 1-based; 0 when the problem is not about one line
  std::string key;       ///< the offending key or value's path ("advice.k", "aircraft[2].lat_deg")
};

/// A file, a configuration value, a scenario, a model, an environment variable that cannot be used.
/// what() reads "file:line: key: problem", leaving out the parts not known.
class InputError : public std::runtime_error {
 public:
  /// The message as given (it names where, if anywhere).
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  InputError(InputLocation where, const std::string& problem)
      : std::runtime_error(message_of(where, problem)), where_(std::move(where)) {}

  const InputLocation& where() const noexcept { return where_; }

 private:
  static std::string message_of(const InputLocation& where, const std::string& problem) {
    std::string out = where.file;
    if (where.line != 0) out += (out.empty() ? "line " : ":") + std::to_string(where.line);
    if (!out.empty()) out += ": ";
    if (!where.key.empty()) out += where.key + ": ";
    return out + problem;
  }

  InputLocation where_;
};

/// A configuration value that cannot be used (a file's key, an environment variable, a DDS domain
/// id or profile): what() reads "file:line: table.key = value: problem" (the parts known).
class ConfigError : public InputError {
 public:
  using InputError::InputError;
};

/// A wrong option or argument on the command line; programs add "(see --help)".
class UsageError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace atc::common
