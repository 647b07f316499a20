// Test support: a classic pcap capture written from UDP payloads (Ethernet, IPv4, UDP from
// 10.0.0.1:12345 to 10.0.0.2:port), for feeding the gateway and tshark records we made.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace atc::test {

/// One datagram: its capture time (UTC ns) and payload.
using CapturedDatagram = std::pair<std::int64_t, std::vector<std::uint8_t>>;

/// Writes `datagrams` to `path` (microsecond timestamps), each to UDP port `port`.
void write_udp_pcap(const std::string& path, const std::vector<CapturedDatagram>& datagrams,
                    std::uint16_t port);

}  // namespace atc::test
