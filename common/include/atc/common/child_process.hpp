// A program another runs (atc-loop: atc-sim, atc-advisor, atc-controller; atc-shadow: the
// gateway, the recorder, the replay, the advisor): started with its arguments,
// its standard streams piped or sent to a log file, stopped with SIGTERM.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace atc::common {

/// Where a child's standard streams go.
struct ChildStreams {
  bool pipe_stdin = false;   ///< stdin_fd() writes to its standard input (else /dev/null)
  bool pipe_stdout = false;  ///< stdout_fd() reads its standard output (else as stderr)
  std::string log_file;      ///< its stderr (and stdout unless piped) appended here; "": ours
};

/// The directory of this program's executable (/proc/self/exe), where the programs it runs are
/// installed beside it; "." if it cannot be read.
std::string executable_dir();

class ChildProcess {
 public:
  /// Starts argv[0] (a path) with argv[1..]. Throws std::runtime_error naming the program when
  /// it cannot start.
  ChildProcess(const std::vector<std::string>& argv, const ChildStreams& streams);
  /// Kills it (SIGKILL) if it is still running, and reaps it.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// The write end of its standard input, -1 when not piped or closed.
  int stdin_fd() const { return stdin_fd_; }
  /// The read end of its standard output, -1 when not piped.
  int stdout_fd() const { return stdout_fd_; }
  /// Closes its standard input (the child sees end of input).
  void close_stdin();
  /// Writes one line to its standard input; false if it cannot (closed, or the child gone).
  bool write_line(const std::string& line);

  /// The exit code once it has exited (128 + the signal for a signal), without waiting.
  std::optional<int> poll();
  /// Waits up to `timeout` for it to exit by itself; its exit code, or nullopt.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  /// SIGTERM, then waits up to `grace` (SIGKILL after it); the exit code.
  int stop(std::chrono::milliseconds grace);
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  pid_t pid_ = -1;
  int stdin_fd_ = -1, stdout_fd_ = -1;
  std::optional<int> exit_code_;
};

}  // namespace atc::common
