// A classic libpcap capture's UDP datagrams.
#include "atc/surveillance/pcap_reader.hpp"

#include <algorithm>
#include <utility>

#include "atc/common/input_error.hpp"

namespace atc::surveillance {
namespace {

constexpr std::uint32_t kMagicMicro = 0xA1B2C3D4U;
constexpr std::uint32_t kMagicNano = 0xA1B23C4DU;
constexpr std::uint32_t kPcapngMagic = 0x0A0D0D0AU;
constexpr std::uint32_t kLinkNull = 0;  // BSD loopback: a 4-byte address family
constexpr std::uint32_t kLinkEthernet = 1;
constexpr std::uint32_t kLinkRaw = 101;       // raw IP
constexpr std::uint32_t kLinkLinuxSll = 113;  // Linux cooked capture
constexpr std::uint32_t kLinkIpv4 = 228;
// A record longer than this is not a packet: the capture is damaged.
constexpr std::uint32_t kMaxPacket = 262144;

std::uint32_t swap32(std::uint32_t v) {
  return ((v & 0xFFU) << 24) | ((v & 0xFF00U) << 8) | ((v >> 8) & 0xFF00U) | (v >> 24);
}

std::uint32_t read_u32(const std::uint8_t* p, bool swapped) {
  const std::uint32_t v = std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) |
                          (std::uint32_t{p[2]} << 16) | (std::uint32_t{p[3]} << 24);
  return swapped ? swap32(v) : v;
}

std::uint16_t be16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>((std::uint16_t{p[0]} << 8) | p[1]);
}

}  // namespace

PcapReader::PcapReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {
  std::array<std::uint8_t, 24> header{};
  if (!in_.read(reinterpret_cast<char*>(header.data()), header.size()))
    throw common::InputError({name_, 0, ""}, "not a pcap capture: shorter than its header");
  const std::uint32_t magic = read_u32(header.data(), false);
  if (magic == kPcapngMagic)
    throw common::InputError({name_, 0, ""},
                             "a pcapng capture: convert it to pcap (editcap -F pcap IN OUT)");
  if (magic == kMagicMicro || magic == kMagicNano) {
    swapped_ = false;
  } else if (swap32(magic) == kMagicMicro || swap32(magic) == kMagicNano) {
    swapped_ = true;
  } else {
    throw common::InputError({name_, 0, ""}, "not a pcap capture (unknown magic number)");
  }
  nanoseconds_ = (swapped_ ? swap32(magic) : magic) == kMagicNano;
  link_type_ = read_u32(header.data() + 20, swapped_) & 0x0FFFFFFFU;
  if (link_type_ != kLinkNull && link_type_ != kLinkEthernet && link_type_ != kLinkRaw &&
      link_type_ != kLinkLinuxSll && link_type_ != kLinkIpv4)
    throw common::InputError({name_, 0, ""}, "pcap link type " + std::to_string(link_type_) +
                                                 " is not read (Ethernet, Linux cooked, raw IP"
                                                 " and BSD loopback are)");
}

std::optional<UdpDatagram> PcapReader::next() {
  while (true) {
    std::array<std::uint8_t, 16> record{};
    if (!in_.read(reinterpret_cast<char*>(record.data()), record.size())) {
      if (in_.gcount() != 0) ++counts_.truncated;
      return std::nullopt;
    }
    const std::uint32_t seconds = read_u32(record.data(), swapped_);
    const std::uint32_t fraction = read_u32(record.data() + 4, swapped_);
    const std::uint32_t captured = read_u32(record.data() + 8, swapped_);
    const std::uint32_t original = read_u32(record.data() + 12, swapped_);
    if (captured > kMaxPacket) {
      ++counts_.truncated;
      return std::nullopt;
    }
    packet_.resize(captured);
    if (!in_.read(reinterpret_cast<char*>(packet_.data()), captured)) {
      ++counts_.truncated;
      return std::nullopt;
    }
    ++counts_.packets;
    if (captured < original) {
      ++counts_.truncated;
      continue;
    }
    // The link layer, down to an IPv4 header.
    const std::uint8_t* p = packet_.data();
    std::size_t left = captured;
    std::uint16_t ether_type = 0x0800;
    if (link_type_ == kLinkEthernet) {
      if (left < 14) {
        ++counts_.truncated;
        continue;
      }
      ether_type = be16(p + 12);
      p += 14;
      left -= 14;
      while (ether_type == 0x8100 || ether_type == 0x88A8) {  // 802.1Q / 802.1ad tags
        if (left < 4) break;
        ether_type = be16(p + 2);
        p += 4;
        left -= 4;
      }
    } else if (link_type_ == kLinkLinuxSll) {
      if (left < 16) {
        ++counts_.truncated;
        continue;
      }
      ether_type = be16(p + 14);
      p += 16;
      left -= 16;
    } else if (link_type_ == kLinkNull) {
      if (left < 4) {
        ++counts_.truncated;
        continue;
      }
      const std::uint32_t family = read_u32(p, swapped_);
      ether_type = family == 2 ? 0x0800 : 0;
      p += 4;
      left -= 4;
    }
    if (ether_type != 0x0800 || left < 20 || (p[0] >> 4) != 4) {
      ++counts_.other;
      continue;
    }
    const std::size_t ihl = std::size_t{p[0] & 0x0FU} * 4;
    const std::size_t total = be16(p + 2);
    if (ihl < 20 || total < ihl || total > left) {
      ++counts_.truncated;
      continue;
    }
    if (p[9] != 17) {  // not UDP
      ++counts_.other;
      continue;
    }
    if ((be16(p + 6) & 0x3FFFU) != 0) {  // more fragments, or a fragment offset
      ++counts_.fragments;
      continue;
    }
    const std::uint8_t* udp = p + ihl;
    if (total - ihl < 8) {
      ++counts_.truncated;
      continue;
    }
    const std::size_t udp_length = be16(udp + 4);
    if (udp_length < 8 || udp_length > total - ihl) {
      ++counts_.truncated;
      continue;
    }
    UdpDatagram d;
    d.time_ns = static_cast<std::int64_t>(seconds) * 1000000000LL +
                static_cast<std::int64_t>(fraction) * (nanoseconds_ ? 1 : 1000);
    std::copy(p + 12, p + 16, d.source.begin());
    std::copy(p + 16, p + 20, d.destination.begin());
    d.source_port = be16(udp);
    d.destination_port = be16(udp + 2);
    d.payload = std::span<const std::uint8_t>(udp + 8, udp_length - 8);
    ++counts_.datagrams;
    return d;
  }
}

}  // namespace atc::surveillance
