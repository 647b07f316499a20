// Child programs: posix_spawn with the streams redirected, SIGTERM to stop.
#include "atc/common/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace atc::common {

namespace {

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const ChildStreams& streams)
    : name_(argv.empty() ? std::string() : argv.front()) {
  if (argv.empty()) throw std::runtime_error("no program to start");
  int in[2] = {-1, -1}, out[2] = {-1, -1};
  if (streams.pipe_stdin && ::pipe2(in, O_CLOEXEC) != 0)
    throw std::runtime_error("cannot make a pipe for " + name_ + ": " + std::strerror(errno));
  if (streams.pipe_stdout && ::pipe2(out, O_CLOEXEC) != 0)
    throw std::runtime_error("cannot make a pipe for " + name_ + ": " + std::strerror(errno));
  int log = -1;
  if (!streams.log_file.empty()) {
    log = ::open(streams.log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (log < 0)
      throw std::runtime_error("cannot open " + streams.log_file + ": " + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (streams.pipe_stdin) {
    posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  }
  if (streams.pipe_stdout) {
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  } else {
    posix_spawn_file_actions_adddup2(&actions, log >= 0 ? log : STDERR_FILENO, STDOUT_FILENO);
  }
  if (log >= 0) posix_spawn_file_actions_adddup2(&actions, log, STDERR_FILENO);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int rc = posix_spawn(&pid_, argv.front().c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (log >= 0) ::close(log);
  if (streams.pipe_stdin) ::close(in[0]);
  if (streams.pipe_stdout) ::close(out[1]);
  if (rc != 0) {
    if (streams.pipe_stdin) ::close(in[1]);
    if (streams.pipe_stdout) ::close(out[0]);
    throw std::runtime_error("cannot start " + name_ + ": " + std::strerror(rc));
  }
  stdin_fd_ = streams.pipe_stdin ? in[1] : -1;
  stdout_fd_ = streams.pipe_stdout ? out[0] : -1;
}

std::string executable_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

ChildProcess::~ChildProcess() {
  close_stdin();
  if (!poll()) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  if (stdout_fd_ >= 0) ::close(stdout_fd_);
}

void ChildProcess::close_stdin() {
  if (stdin_fd_ >= 0) ::close(stdin_fd_);
  stdin_fd_ = -1;
}

bool ChildProcess::write_line(const std::string& line) {
  if (stdin_fd_ < 0) return false;
  const std::string text = line + "\n";
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(stdin_fd_, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    written += static_cast<std::size_t>(n);
  }
  return true;
}

std::optional<int> ChildProcess::poll() {
  if (exit_code_ || pid_ < 0) return exit_code_;
  int status = 0;
  if (::waitpid(pid_, &status, WNOHANG) == pid_) exit_code_ = exit_code_of(status);
  return exit_code_;
}

std::optional<int> ChildProcess::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!poll() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return exit_code_;
}

int ChildProcess::stop(std::chrono::milliseconds grace) {
  if (poll()) return *exit_code_;
  ::kill(pid_, SIGTERM);
  if (wait(grace)) return *exit_code_;
  ::kill(pid_, SIGKILL);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  exit_code_ = exit_code_of(status);
  return *exit_code_;
}

}  // namespace atc::common
