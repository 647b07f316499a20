// atc-advisor as atc-latency's child process: started with its options, stopped with SIGTERM.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace atc::service::latency {

class AdvisorProcess {
 public:
  /// Starts `argv[0]` with the given arguments; its stdout goes to this process's stderr
  /// (stdout is kept for the --json report). Throws std::runtime_error when it cannot start.
  explicit AdvisorProcess(const std::vector<std::string>& argv);
  /// Kills the process if it is still running.
  ~AdvisorProcess();
  AdvisorProcess(const AdvisorProcess&) = delete;
  AdvisorProcess& operator=(const AdvisorProcess&) = delete;

  /// The exit code once it has exited (-1 for a signal), without waiting.
  std::optional<int> poll();
  /// SIGTERM, then waits up to `grace` (SIGKILL after it); the exit code, -1 if killed.
  int stop(std::chrono::milliseconds grace);

 private:
  int pid_ = -1;
  std::optional<int> exit_code_;
};

/// The atc-advisor beside this program's executable (/proc/self/exe), the default child.
std::string sibling_advisor_path();

}  // namespace atc::service::latency
