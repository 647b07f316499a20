// The UDP datagrams of a libpcap capture (the classic format, microsecond or nanosecond
// timestamps, either byte order), as a recorded ASTERIX feed is kept: Ethernet (with 802.1Q
// tags), Linux cooked (SLL), raw IPv4 and BSD loopback links; IPv4 only. A capture's timestamps
// give the date that ASTERIX times of day are joined to.
#pragma once

#include <array>
#include <cstdint>
#include <istream>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace atc::surveillance {

struct UdpDatagram {
  std::int64_t time_ns = 0;                             ///< the capture's timestamp, UTC ns
  std::array<std::uint8_t, 4> source{}, destination{};  ///< IPv4 addresses
  std::uint16_t source_port = 0, destination_port = 0;
  std::span<const std::uint8_t> payload;  ///< valid until the next call of next()
};

/// What a capture held besides its UDP datagrams.
struct PcapCounts {
  std::uint64_t packets = 0;
  std::uint64_t datagrams = 0;  ///< UDP over IPv4, whole
  std::uint64_t other = 0;      ///< not IPv4 or not UDP (ARP, IPv6, TCP, IGMP...)
  std::uint64_t fragments = 0;  ///< IPv4 fragments (not reassembled)
  std::uint64_t truncated = 0;  ///< captured shorter than its headers or lengths say
};

/// Not thread-safe.
class PcapReader {
 public:
  /// Reads the global header from `in`. Throws common::InputError naming `name` for a file that
  /// is not a classic pcap capture (a pcapng one included) or has an unknown link type.
  PcapReader(std::istream& in, std::string name);

  /// The next UDP datagram, or nullopt at the end. A record cut short by the end of the file
  /// ends it (counted as truncated).
  std::optional<UdpDatagram> next();

  const PcapCounts& counts() const { return counts_; }

 private:
  std::istream& in_;
  std::string name_;
  bool swapped_ = false;
  bool nanoseconds_ = false;
  std::uint32_t link_type_ = 0;
  std::vector<std::uint8_t> packet_;
  PcapCounts counts_;
};

}  // namespace atc::surveillance
