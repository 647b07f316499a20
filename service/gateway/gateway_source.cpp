// The SOURCE arguments, the SBS-1 sources' lines from a file or a TCP connection, and a live
// ASTERIX source's UDP datagrams.
#include "gateway_source.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <thread>
#include <utility>

#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"

namespace atc::gateway {
namespace {

constexpr std::chrono::milliseconds kPoll{200};
constexpr std::chrono::seconds kReconnect{1};
/// A feed's text longer than this without a LF is given as a line as it is (malformed).
constexpr std::size_t kMaxLine = std::size_t{64} * 1024;

bool starts_with(const std::string& s, std::string_view prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

SourceSpec parse_source(const std::string& text) {
  SourceSpec s;
  s.text = text;
  if (starts_with(text, "sbs:")) {
    s.kind = SourceSpec::Kind::kSbsFile;
    s.path = text.substr(4);
    if (s.path.empty()) throw common::UsageError("source \"" + text + "\": sbs:FILE names no file");
    return s;
  }
  for (const auto& [scheme, kind] :
       {std::pair{std::string_view("pcap:"), SourceSpec::Kind::kPcapFile},
        std::pair{std::string_view("opensky:"), SourceSpec::Kind::kOpenSkyFile}}) {
    if (!starts_with(text, scheme)) continue;
    s.kind = kind;
    s.path = text.substr(scheme.size());
    if (s.path.empty())
      throw common::UsageError("source \"" + text + "\": " + std::string(scheme) +
                               "FILE names no file");
    return s;
  }
  for (const auto& [scheme, kind] :
       {std::pair{std::string_view("sbs+tcp://"), SourceSpec::Kind::kSbsTcp},
        std::pair{std::string_view("asterix+udp://"), SourceSpec::Kind::kAsterixUdp}}) {
    if (!starts_with(text, scheme)) continue;
    s.kind = kind;
    const std::string rest = text.substr(scheme.size());
    const std::size_t colon = rest.rfind(':');
    unsigned port = 0;
    const char* end = rest.data() + rest.size();
    if (colon == std::string::npos || colon == 0 ||
        std::from_chars(rest.data() + colon + 1, end, port).ptr != end || port == 0 || port > 65535)
      throw common::UsageError("source \"" + text + "\": not " + std::string(scheme) +
                               (kind == SourceSpec::Kind::kSbsTcp ? "HOST" : "ADDR") +
                               ":PORT (PORT 1 to 65535)");
    s.host = rest.substr(0, colon);
    if (s.host.size() > 2 && s.host.front() == '[' && s.host.back() == ']')
      s.host = s.host.substr(1, s.host.size() - 2);  // an IPv6 address: [::1]
    in_addr ip{};
    if (kind == SourceSpec::Kind::kAsterixUdp && ::inet_pton(AF_INET, s.host.c_str(), &ip) != 1)
      throw common::UsageError("source \"" + text +
                               "\": ADDR must be an IPv4 address (a local "
                               "one, 0.0.0.0, or a multicast group)");
    s.port = static_cast<std::uint16_t>(port);
    return s;
  }
  throw common::UsageError("source \"" + text +
                           "\": not a source (sbs:FILE, sbs+tcp://HOST:PORT, pcap:FILE, "
                           "asterix+udp://ADDR:PORT, opensky:FILE; docs/ICD.md)");
}

FileLines::FileLines(const std::string& path) : in_(path, std::ios::binary) {
  if (!in_)
    throw common::InputError({path, 0, ""},
                             "cannot open the file: " + std::string(std::strerror(errno)));
}

bool FileLines::next(std::string& line) { return static_cast<bool>(std::getline(in_, line)); }

TcpLines::TcpLines(std::string host, std::uint16_t port, const std::atomic<bool>& stop)
    : host_(std::move(host)), port_(port), stop_(stop) {}

TcpLines::~TcpLines() { close_socket(); }

void TcpLines::close_socket() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  buffer_.clear();
}

bool TcpLines::connect_once() {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port_);
  if (const int rc = ::getaddrinfo(host_.c_str(), service.c_str(), &hints, &found); rc != 0) {
    common::log_warn("sbs+tcp://{}:{}: {}", host_, port_, ::gai_strerror(rc));
    return false;
  }
  for (addrinfo* a = found; a != nullptr && fd_ < 0; a = a->ai_next) {
    fd_ = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd_ < 0) continue;
    if (::connect(fd_, a->ai_addr, a->ai_addrlen) != 0) close_socket();
  }
  ::freeaddrinfo(found);
  if (fd_ < 0) return false;
  ++connections_;
  common::log_info("sbs+tcp://{}:{}: connected", host_, port_);
  down_since_.reset();
  return true;
}

bool TcpLines::next(std::string& line) {
  while (!stop_.load()) {
    if (const std::size_t lf = buffer_.find('\n'); lf != std::string::npos) {
      line.assign(buffer_, 0, lf);
      buffer_.erase(0, lf + 1);
      return true;
    }
    if (buffer_.size() > kMaxLine) {
      line.swap(buffer_);
      buffer_.clear();
      return true;
    }
    if (fd_ < 0 && !connect_once()) {
      if (!down_since_) {
        down_since_ = std::chrono::steady_clock::now();
        common::log_warn("sbs+tcp://{}:{}: cannot connect; trying again every {} s", host_, port_,
                         kReconnect.count());
      }
      std::this_thread::sleep_for(kReconnect);
      continue;
    }
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(kPoll.count()));
    if (ready <= 0) continue;  // nothing yet (or EINTR): look at stop again
    char chunk[8192];
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n > 0) {
      buffer_.append(chunk, static_cast<std::size_t>(n));
      continue;
    }
    common::log_warn(
        "sbs+tcp://{}:{}: connection {}", host_, port_,
        n == 0 ? std::string("closed by the feed") : std::string(std::strerror(errno)));
    close_socket();
  }
  return false;
}

UdpDatagrams::UdpDatagrams(const std::string& address, std::uint16_t port,
                           const std::string& interface, const std::atomic<bool>& stop)
    : stop_(stop) {
  const std::string where = "asterix+udp://" + address + ":" + std::to_string(port);
  in_addr group{};
  in_addr local{};
  if (::inet_pton(AF_INET, address.c_str(), &group) != 1 ||
      ::inet_pton(AF_INET, interface.c_str(), &local) != 1)
    throw common::InputError({where, 0, ""},
                             "not an IPv4 address: " + address + " or " + interface);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0)
    throw common::InputError({where, 0, ""}, std::string("socket: ") + std::strerror(errno));
  const int yes = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);  // several gateways may listen
  const int buffer = 8 * 1024 * 1024;  // a burst of a few thousand tracks must not overflow
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
  const bool multicast = (ntohl(group.s_addr) >> 28) == 0xE;
  sockaddr_in bind_to{};
  bind_to.sin_family = AF_INET;
  bind_to.sin_port = htons(port);
  bind_to.sin_addr = group;  // a group's address: only its datagrams
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&bind_to), sizeof bind_to) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw common::InputError({where, 0, ""}, "cannot bind: " + why);
  }
  if (multicast) {
    ip_mreq join{};
    join.imr_multiaddr = group;
    join.imr_interface = local;
    if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &join, sizeof join) != 0) {
      const std::string why = std::strerror(errno);
      ::close(fd_);
      throw common::InputError({where, 0, ""},
                               "cannot join the group on " + interface + ": " + why);
    }
  }
}

UdpDatagrams::~UdpDatagrams() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpDatagrams::next(std::vector<std::uint8_t>& out) {
  out.resize(65536);
  while (!stop_.load()) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(kPoll.count())) <= 0) continue;
    const ssize_t n = ::recv(fd_, out.data(), out.size(), 0);
    if (n < 0) continue;  // EINTR, or an ICMP error of no consequence: look at stop again
    out.resize(static_cast<std::size_t>(n));
    return true;
  }
  return false;
}

}  // namespace atc::gateway
