// Test support: UDP payloads written as a classic pcap capture.
#include "pcap_file.hpp"

#include <fstream>

namespace atc::test {

void write_udp_pcap(const std::string& path, const std::vector<CapturedDatagram>& datagrams,
                    std::uint16_t port) {
  std::ofstream out(path, std::ios::binary);
  const auto u32 = [&out](std::uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
  const auto u16 = [&out](std::uint16_t v) { out.write(reinterpret_cast<const char*>(&v), 2); };
  u32(0xA1B2C3D4U);  // microseconds, this machine's byte order
  u16(2);
  u16(4);
  u32(0);
  u32(0);
  u32(65535);
  u32(1);  // Ethernet
  for (const auto& [time_ns, p] : datagrams) {
    const std::size_t ip_length = 20 + 8 + p.size();
    std::vector<std::uint8_t> frame(14, 0);
    frame[12] = 0x08;  // IPv4
    const std::vector<std::uint8_t> ip{0x45,
                                       0,
                                       static_cast<std::uint8_t>(ip_length >> 8),
                                       static_cast<std::uint8_t>(ip_length),
                                       0,
                                       0,
                                       0x40,
                                       0,
                                       64,
                                       17,
                                       0,
                                       0,
                                       10,
                                       0,
                                       0,
                                       1,
                                       10,
                                       0,
                                       0,
                                       2};
    frame.insert(frame.end(), ip.begin(), ip.end());
    const std::size_t udp_length = 8 + p.size();
    const std::vector<std::uint8_t> udp{0x30,
                                        0x39,
                                        static_cast<std::uint8_t>(port >> 8),
                                        static_cast<std::uint8_t>(port),
                                        static_cast<std::uint8_t>(udp_length >> 8),
                                        static_cast<std::uint8_t>(udp_length),
                                        0,
                                        0};
    frame.insert(frame.end(), udp.begin(), udp.end());
    frame.insert(frame.end(), p.begin(), p.end());
    u32(static_cast<std::uint32_t>(time_ns / 1'000'000'000));
    u32(static_cast<std::uint32_t>(time_ns % 1'000'000'000 / 1000));
    u32(static_cast<std::uint32_t>(frame.size()));
    u32(static_cast<std::uint32_t>(frame.size()));
    out.write(reinterpret_cast<const char*>(frame.data()),
              static_cast<std::streamsize>(frame.size()));
  }
}

}  // namespace atc::test
