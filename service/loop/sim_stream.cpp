// The lines of atc-sim run --controlled, read on a thread and kept per scenario.
#include "sim_stream.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <sstream>

namespace atc::service::loop {

SimStream::SimStream(int fd) : reader_([this, fd] { read(fd); }) {}

SimStream::~SimStream() {
  stopping_ = true;
  if (reader_.joinable()) reader_.join();
}

void SimStream::read(int fd) {
  std::string pending;
  char buffer[65536];
  while (!stopping_) {
    // Waits at most 100 ms at a time, so that the stream can be let go while atc-sim still runs.
    pollfd ready{fd, POLLIN, 0};
    const int polled = ::poll(&ready, 1, 100);
    if (polled < 0 && errno != EINTR) break;
    if (polled <= 0) continue;
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    pending.append(buffer, static_cast<std::size_t>(n));
    std::size_t begin = 0;
    for (std::size_t nl = pending.find('\n'); nl != std::string::npos;
         nl = pending.find('\n', begin)) {
      on_line(pending.substr(begin, nl - begin));
      begin = nl + 1;
    }
    pending.erase(0, begin);
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  closed_ = true;
  changed_.notify_all();
}

void SimStream::on_line(const std::string& line) {
  std::istringstream in(line);
  std::string word, name;
  long long t_ns = 0;
  in >> word >> name >> t_ns;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (error_) return;
  if (!in || name.empty()) {
    error_ = "atc-sim wrote a line atc-loop does not understand: \"" + line + "\"";
  } else if (word == "start") {
    ScenarioFlown& s = scenarios_[name];
    s.id = name;
    s.start_ns = t_ns;
    current_ = name;
  } else if (word == "end") {
    scenarios_[name].end_ns = t_ns;
    current_.clear();
  } else if (word == "state") {
    FlownSample sample;
    in >> sample.position.lat_deg >> sample.position.lon_deg >> sample.alt_m;
    const auto flying = scenarios_.find(current_);
    if (!in || flying == scenarios_.end()) {
      error_ = "atc-sim wrote a state line atc-loop cannot place: \"" + line + "\"";
    } else {
      sample.t_s = static_cast<double>(t_ns - flying->second.start_ns) * 1e-9;
      FlownTrack& track = flying->second.truth[name];
      track.id = name;
      track.samples.push_back(sample);
      newest_ns_ = t_ns;
    }
  } else {
    error_ = "atc-sim wrote a line atc-loop does not understand: \"" + line + "\"";
  }
  changed_.notify_all();
}

std::optional<std::int64_t> SimStream::wait_start(const std::string& id, int timeout_ms) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                    [&] { return scenarios_.count(id) != 0 || closed_ || error_; });
  const auto s = scenarios_.find(id);
  if (s == scenarios_.end()) return std::nullopt;
  return s->second.start_ns;
}

std::optional<ScenarioFlown> SimStream::wait_end(const std::string& id, int timeout_ms) {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto ended = [&] {
    const auto s = scenarios_.find(id);
    return s != scenarios_.end() && s->second.end_ns.has_value();
  };
  changed_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                    [&] { return ended() || closed_ || error_; });
  if (!ended()) return std::nullopt;
  const auto s = scenarios_.find(id);
  ScenarioFlown out = std::move(s->second);
  scenarios_.erase(s);
  return out;
}

std::int64_t SimStream::newest_ns() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return newest_ns_;
}

bool SimStream::closed() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return closed_;
}

std::optional<std::string> SimStream::error() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

}  // namespace atc::service::loop
