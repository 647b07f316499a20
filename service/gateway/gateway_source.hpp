// atc-gateway's sources as named on its command line (docs/ICD.md, "Surveillance sources"), the
// line readers of the SBS-1 ones (a file, or a TCP feed that reconnects) and the datagram reader
// of a live ASTERIX one (UDP, unicast or multicast).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "atc/surveillance/asterix_feed.hpp"

namespace atc::gateway {

/// How a source is read: the command line's options for every SOURCE argument, a [[source]]
/// table's keys for one the configuration names (docs/ICD.md, "Surveillance sources").
struct SourceSettings {
  // SBS-1 sources (alt_quantum_m: OpenSky files too):
  std::string sbs_timezone = "UTC";  ///< the receiver's time zone, an IANA name
  double max_velocity_age_s = 5.0;
  double alt_quantum_m = 7.62;  ///< SBS-1, OpenSky; ASTERIX where a record does not say
  // ASTERIX sources:
  /// Sources of one redundancy group drop a record another member received within the
  /// duplicate window (the same bytes, SAC/SIC included); "" for a group of its own.
  std::string group = "asterix";
  std::map<std::uint8_t, std::string> editions;  ///< by category; absent: the newest known
  std::map<std::uint16_t, surveillance::SensorPosition> sensors;   ///< by SAC * 256 + SIC
  std::map<std::uint16_t, surveillance::SystemReference> systems;  ///< by SAC * 256 + SIC
  double max_data_age_s = 10.0;                                    ///< an older report is stale
  std::uint16_t pcap_port = 0;  ///< pcap sources: only datagrams to this port (0: all)
  std::string multicast_interface = "0.0.0.0";  ///< where asterix+udp groups are joined
};

struct SourceSpec {
  enum class Kind { kSbsFile, kSbsTcp, kPcapFile, kAsterixUdp, kOpenSkyFile };
  Kind kind = Kind::kSbsFile;
  std::string text;  ///< as given
  std::string path;  ///< kSbsFile, kPcapFile, kOpenSkyFile
  std::string host;  ///< kSbsTcp; kAsterixUdp: the address to bind (a multicast group is joined)
  std::uint16_t port = 0;
  bool live() const { return kind == Kind::kSbsTcp || kind == Kind::kAsterixUdp; }
  bool asterix() const { return kind == Kind::kPcapFile || kind == Kind::kAsterixUdp; }
  SourceSettings settings;
};

/// Parses one SOURCE argument. @throws common::UsageError naming it.
SourceSpec parse_source(const std::string& text);

/// Lines of a file; one at a time.
class FileLines {
 public:
  /// @throws common::InputError if the file cannot be opened.
  explicit FileLines(const std::string& path);
  /// The next line (without its LF); false at the end of the file.
  bool next(std::string& line);

 private:
  std::ifstream in_;
};

/// Lines of a TCP feed (dump1090's port 30003), reconnecting once a second while it is down.
class TcpLines {
 public:
  TcpLines(std::string host, std::uint16_t port, const std::atomic<bool>& stop);
  ~TcpLines();
  TcpLines(const TcpLines&) = delete;
  TcpLines& operator=(const TcpLines&) = delete;

  /// The next line (without its LF); false once `stop` is set.
  bool next(std::string& line);
  /// Times the connection was made.
  std::uint64_t connections() const { return connections_; }

 private:
  bool connect_once();
  void close_socket();

  std::string host_;
  std::uint16_t port_;
  const std::atomic<bool>& stop_;
  int fd_ = -1;
  std::string buffer_;
  std::uint64_t connections_ = 0;
  std::optional<std::chrono::steady_clock::time_point> down_since_;
};

/// Datagrams received on a UDP port: `address` a local IPv4 address, 0.0.0.0, or a multicast
/// group (joined on `interface`, an IPv4 address of this host, 0.0.0.0 for the default).
class UdpDatagrams {
 public:
  /// @throws common::InputError if the socket cannot be bound or the group joined.
  UdpDatagrams(const std::string& address, std::uint16_t port, const std::string& interface,
               const std::atomic<bool>& stop);
  ~UdpDatagrams();
  UdpDatagrams(const UdpDatagrams&) = delete;
  UdpDatagrams& operator=(const UdpDatagrams&) = delete;

  /// The next datagram into `out`; false once `stop` is set.
  bool next(std::vector<std::uint8_t>& out);

 private:
  int fd_ = -1;
  const std::atomic<bool>& stop_;
};

}  // namespace atc::gateway
