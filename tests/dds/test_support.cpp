// Per-test domain ids, loopback participant options and a minimal child-process runner.
#include "test_support.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#ifndef ATC_TEST_DOMAIN_BASE
#error "ATC_TEST_DOMAIN_BASE must be defined by tests/CMakeLists.txt"
#endif

extern char** environ;

namespace atc::dds::test {

int domain_id(DomainOffset offset) { return ATC_TEST_DOMAIN_BASE + static_cast<int>(offset); }

ParticipantOptions local_options(int domain, const std::string& profile) {
  return ParticipantOptions{
      .domain_id = domain,
      .profile = profile,
      .profile_file = std::string(ATC_DDS_PROFILE_DIR) + "/" + profile + ".xml"};
}

std::string advisor_matched_line(const std::string& topic) {
  return "atc-advisor: " + topic + ": 1 writer matched";
}

bool eventually(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) {
      return done();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

Child::Child(const std::vector<std::string>& argv, const std::vector<std::string>& env) {
  int out[2];
  int err[2];
  if (pipe(out) != 0 || pipe(err) != 0) {
    throw std::runtime_error("pipe failed");
  }
  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) {
    env_strings.emplace_back(*e);
  }
  env_strings.insert(env_strings.end(), env.begin(), env.end());
  std::vector<char*> c_argv;
  c_argv.reserve(argv.size() + 1);
  for (const std::string& a : argv) {
    c_argv.push_back(const_cast<char*>(a.c_str()));
  }
  c_argv.push_back(nullptr);
  std::vector<char*> c_env;
  c_env.reserve(env_strings.size() + 1);
  for (const std::string& e : env_strings) {
    c_env.push_back(const_cast<char*>(e.c_str()));
  }
  c_env.push_back(nullptr);

  pid_ = fork();
  if (pid_ < 0) {
    throw std::runtime_error("fork failed");
  }
  if (pid_ == 0) {
    dup2(out[1], STDOUT_FILENO);
    dup2(err[1], STDERR_FILENO);
    close(out[0]);
    close(out[1]);
    close(err[0]);
    close(err[1]);
    execve(c_argv[0], c_argv.data(), c_env.data());
    _exit(127);
  }
  close(out[1]);
  close(err[1]);
  out_fd_ = out[0];
  err_fd_ = err[0];
}

Child::~Child() {
  if (!exited_ && pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  if (out_fd_ >= 0) {
    close(out_fd_);
  }
  if (err_fd_ >= 0) {
    close(err_fd_);
  }
}

namespace {

// Moves one line (without '\n') of `fd` into `line`, reading into `buffer` for up to `timeout`;
// false at end of file or timeout.
bool next_line(int fd, std::string& buffer, std::string& line, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (auto nl = buffer.find('\n'); nl != std::string::npos) {
      line = buffer.substr(0, nl);
      buffer.erase(0, nl + 1);
      return true;
    }
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd pfd{fd, POLLIN, 0};
    if (::poll(&pfd, 1, static_cast<int>(std::max<std::int64_t>(left.count(), 0))) <= 0) {
      if (left.count() <= 0) {
        return false;
      }
      continue;
    }
    char buf[4096];
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n <= 0) {
      return false;
    }
    buffer.append(buf, static_cast<std::size_t>(n));
  }
}

}  // namespace

bool Child::read_line(std::string& line, std::chrono::milliseconds timeout) {
  return next_line(out_fd_, out_buffer_, line, timeout);
}

bool Child::read_error_line(std::string& line, std::chrono::milliseconds timeout) {
  if (!next_line(err_fd_, err_buffer_, line, timeout)) {
    return false;
  }
  err_read_ += line + '\n';
  return true;
}

std::optional<int> Child::poll() {
  if (!exited_) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) != pid_) return std::nullopt;
    exited_ = true;
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  return exit_code_;
}

int Child::wait(std::chrono::milliseconds timeout) {
  if (exited_) {
    return exit_code_;
  }
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      break;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &status, 0);
      exited_ = true;
      exit_code_ = -1;
      return exit_code_;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  exited_ = true;
  exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return exit_code_;
}

std::string Child::stderr_text() {
  char buf[4096];
  fcntl(err_fd_, F_SETFL, O_NONBLOCK);
  for (;;) {
    const ssize_t n = read(err_fd_, buf, sizeof buf);
    if (n <= 0) {
      break;
    }
    err_buffer_.append(buf, static_cast<std::size_t>(n));
  }
  return err_read_ + err_buffer_;
}

void Child::signal(int sig) {
  if (!exited_) {
    kill(pid_, sig);
  }
}

}  // namespace atc::dds::test
