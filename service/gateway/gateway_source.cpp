// The SOURCE arguments, and the SBS-1 sources' lines from a file or a TCP connection.
#include "gateway_source.hpp"

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <thread>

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
  if (starts_with(text, "sbs+tcp://")) {
    s.kind = SourceSpec::Kind::kSbsTcp;
    const std::string rest = text.substr(10);
    const std::size_t colon = rest.rfind(':');
    unsigned port = 0;
    const char* end = rest.data() + rest.size();
    if (colon == std::string::npos || colon == 0 ||
        std::from_chars(rest.data() + colon + 1, end, port).ptr != end || port == 0 || port > 65535)
      throw common::UsageError("source \"" + text +
                               "\": not sbs+tcp://HOST:PORT (PORT 1 to 65535)");
    s.host = rest.substr(0, colon);
    if (s.host.size() > 2 && s.host.front() == '[' && s.host.back() == ']')
      s.host = s.host.substr(1, s.host.size() - 2);  // an IPv6 address: [::1]
    s.port = static_cast<std::uint16_t>(port);
    return s;
  }
  for (const char* later : {"asterix+udp://", "pcap:", "opensky:"})
    if (starts_with(text, later))
      throw common::UsageError("source \"" + text + "\": this atc-gateway reads sbs:FILE and " +
                               "sbs+tcp://HOST:PORT sources; " + later + " is not read yet");
  throw common::UsageError("source \"" + text +
                           "\": not a source (sbs:FILE, sbs+tcp://HOST:PORT; docs/ICD.md)");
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

}  // namespace atc::gateway
