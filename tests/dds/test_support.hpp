// Helpers for DDS integration tests: per-test domain ids, loopback participants, child processes.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "atc/dds/participant.hpp"

namespace atc::dds::test {

/// Offsets added to ATC_TEST_DOMAIN_BASE, one per test (base + offset must stay <= 232).
/// Every DDS test takes an offset of its own from this list (add new ones at the end).
enum DomainOffset : int {
  kRoundTrip = 0,
  kTransientLocal = 1,
  kVolatile = 2,
  kReliabilityMatch = 3,
  kManyInstances = 4,
  kBounds = 5,
  kEndInstance = 6,
  kWriterGone = 7,
  kEcho = 8,
  kInterop = 9,
  kEchoSignal = 10,
  kSimRun = 11,
  kSimRunNoise = 12,
  kSimRunPlain = 13,
  kSimRunPerturbed = 14,
  kSimRunMany = 15,
  kController = 16,
  kControllerEnd = 17,
  kAdvisor = 18,
  kAdvisorStoppedFeed = 19,
  kAdvisorBadInput = 20,
  kAdvisorRestart = 21,
  kInteropAdvisorEnd = 22,
  kLatency = 23,
  kDisposeInstance = 24,
  kTooLong = 25,
  kTooLongAdvisor = 26,
  kInstalled = 27,  ///< tests/programs/install_test.sh: the installed atc-advisor
  kTooLongDisplay = 28,
  kTooLongController = 29,
  kLoop = 30,            ///< tests/programs/loop_cli_test.sh: atc-loop's run
  kSimPaced = 31,        ///< atc-sim run --paced-by
  kLoopSafety = 32,      ///< tests/programs/loop_safety_test.sh: atc-loop's two runs
  kSimPacedEnd = 33,     ///< atc-sim run --paced-by, a scenario's end
  kPlainTypes = 34,      ///< the ICD's plain types through Writer and Reader
  kPlainTooLong = 35,    ///< a plain sample over its bound refused by the Writer
  kTakeOrder = 36,       ///< several waiting samples taken in the order they arrived
  kGateway = 37,         ///< atc-gateway's SBS-1 file played onto atm/tracks
  kGatewayLive = 38,     ///< atc-gateway reading dump1090's SBS-1 port
  kGatewayHealth = 39,   ///< atc-gateway's health with a silent live feed
  kGatewayPcap = 40,     ///< atc-gateway playing an ASTERIX capture
  kGatewayUdp = 41,      ///< atc-gateway reading ASTERIX datagrams over UDP
  kEmitIn = 42,          ///< atc-gateway --emit: the tracks it sends
  kEmitOut = 43,         ///< the tracks a second gateway makes of them
  kEmitSim = 44,         ///< atc-sim's traffic sent as CAT062
  kEmitAdvised = 45,     ///< that traffic read back, and advised on
  kGatewayFusion = 46,   ///< one aircraft from SBS-1, CAT021 and CAT048 at once
  kRecord = 47,          ///< atc-record: samples written to atm topics, recorded
  kReplay = 48,          ///< atc-replay: a recording played back
  kRecordKilled = 49,    ///< atc-record killed while recording
  kGatewayConfig = 50,   ///< atc-gateway's sources from its configuration file
  kGatewayOpenSky = 51,  ///< atc-gateway playing an OpenSky file
  kInteropGateway = 52,  ///< a Cyclone DDS reader of atc-gateway's tracks
  kGatewayShm = 53,      ///< atc-gateway on the shared-memory-only profile
  kGatewaySystem = 54,   ///< atc-gateway placing I062/100 from a configured reference point
  kProgressPacer = 55,   ///< dds::ProgressPacer against a consumer's atm/health
  kGatewayPaced = 56,    ///< atc-gateway --fast --paced-by atc-record
  kShadowRun = 57,       ///< tests/programs/shadow_run_test.sh: atc-shadow run's domain
  kShadowCli = 58,       ///< tests/programs/shadow_cli_test.sh: a run refused by the gateway
  kReplayPaced = 59,     ///< atc-replay --paced-by a consumer keeping one sample per instance
  /// dds::ProgressPacer against a stalled consumer: not kProgressPacer's domain, whose test ctest
  /// may run at the same time (its consumer's progress moved this pacer's)
  kProgressPacerStall = 60,
  kOffsetsEnd = 61,  ///< one past the last: a run's base owns 73 ids (tests/CMakeLists.txt)

};

/// ATC_TEST_DOMAIN_BASE (a compile definition set by tests/CMakeLists.txt) + offset.
int domain_id(DomainOffset offset);

/// Options for a participant on `domain` with the `local` profile of this source tree.
ParticipantOptions local_options(int domain, const std::string& profile = "local");

/// The line atc-advisor logs at info when its reader of `topic` (e.g. "atm/tracks") has matched
/// one writer: the service's own side of discovery.
std::string advisor_matched_line(const std::string& topic);

/// Polls `done` every 2 ms until it is true or `timeout` passes; returns its last value.
bool eventually(const std::function<bool()>& done,
                std::chrono::milliseconds timeout = std::chrono::seconds(5));

/// A child process with its stdout (and stderr) read through pipes.
class Child {
 public:
  /// Starts `argv[0]` with the given arguments and extra environment entries ("K=V").
  /// Throws std::runtime_error when the process cannot be started.
  Child(const std::vector<std::string>& argv, const std::vector<std::string>& env = {});
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  /// Reads one line of the child's stdout (without '\n'); false at end of file or timeout.
  bool read_line(std::string& line, std::chrono::milliseconds timeout);
  /// Waits for the child to exit (kills it after `timeout`); returns its exit code, or -1 when
  /// it was killed or died of a signal.
  int wait(std::chrono::milliseconds timeout);
  /// The exit code if the child has exited (-1 for a signal), without waiting or killing it.
  std::optional<int> poll();
  /// Reads one line of the child's stderr (without '\n'); false at end of file or timeout.
  bool read_error_line(std::string& line, std::chrono::milliseconds timeout);
  /// Everything the child wrote on stderr, the lines read before included (call after wait()).
  std::string stderr_text();
  /// Sends a signal.
  void signal(int sig);

 private:
  int pid_ = -1;
  int out_fd_ = -1;
  int err_fd_ = -1;
  std::string out_buffer_;
  std::string err_buffer_;  ///< stderr not read as lines yet
  std::string err_read_;    ///< stderr read as lines
  bool exited_ = false;
  int exit_code_ = -1;
};

}  // namespace atc::dds::test
