// atc-sim run --controlled's standard output as atc-loop reads it: each scenario's start, the
// true state of every aircraft at each of its samples, and its end.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "loss_classes.hpp"

namespace atc::service::loop {

/// One scenario as atc-sim flew it.
struct ScenarioFlown {
  std::string id;
  std::int64_t start_ns = 0;
  std::optional<std::int64_t> end_ns;  ///< set once atc-sim has ended it
  /// The true states by call sign, t_s from start_ns.
  std::map<std::string, FlownTrack> truth;
};

/// Reads the lines "start ID T_NS", "state CALLSIGN T_NS LAT LON ALT_M" and "end ID T_NS" from
/// `fd` on a thread of its own until the end of input. A line of another shape is an error
/// (error() says which), and ends the reading. Thread safe; destroying it stops the reading
/// within 100 ms, whether or not atc-sim has ended its output.
class SimStream {
 public:
  explicit SimStream(int fd);
  ~SimStream();
  SimStream(const SimStream&) = delete;
  SimStream& operator=(const SimStream&) = delete;

  /// The start time of scenario `id` once its start line has come, waiting up to `timeout_ms`.
  std::optional<std::int64_t> wait_start(const std::string& id, int timeout_ms);
  /// The scenario once its end line has come (taken out of the stream), waiting up to
  /// `timeout_ms`.
  std::optional<ScenarioFlown> wait_end(const std::string& id, int timeout_ms);
  /// The data time of the newest state line (0 before the first).
  std::int64_t newest_ns() const;
  /// The end of input came (atc-sim exited or closed its output).
  bool closed() const;
  /// The first malformed line, if one came.
  std::optional<std::string> error() const;

 private:
  void read(int fd);
  void on_line(const std::string& line);

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, ScenarioFlown> scenarios_;  ///< by id, until taken
  std::string current_;                             ///< the scenario flying
  std::int64_t newest_ns_ = 0;
  bool closed_ = false;
  std::optional<std::string> error_;
  std::atomic<bool> stopping_{false};
  std::thread reader_;
};

}  // namespace atc::service::loop
