// atc-gateway --emit: the output direction. Tracks read from atm/tracks go out as ASTERIX over
// UDP, CAT062 system tracks for every track and CAT021 reports for ADS-B ones as well, so that
// simulated traffic can be fed as a real system's would and legacy displays can show our tracks.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "gateway_run.hpp"

namespace atc::gateway {

struct EmitOptions {
  std::string address;  ///< an IPv4 address, unicast or a multicast group
  std::uint16_t port = 0;
  std::uint8_t sac = 0, sic = 1;  ///< I062/010 and I021/010 of what is sent
  std::string cat062_edition = "1.19";
  std::string cat021_edition = "2.6";
  int multicast_ttl = 1;  ///< hops a multicast datagram may take (1: this network only)
  std::string multicast_interface = "0.0.0.0";  ///< where multicast datagrams go out
};

/// Parses "asterix+udp://ADDR:PORT". @throws common::UsageError.
EmitOptions parse_emit_target(const std::string& text);

/// Sends until `stop`; returns the summary (docs/ICD.md, --emit --json).
std::string run_emit(const GatewayOptions& options, const EmitOptions& emit,
                     const std::atomic<bool>& stop);

}  // namespace atc::gateway
