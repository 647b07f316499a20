// atc-gateway --emit: atm/tracks out as ASTERIX CAT062 (and CAT021 for ADS-B tracks) over UDP.
#include "gateway_emit.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <vector>

#include "atc/common/input_error.hpp"
#include "atc/common/log.hpp"
#include "atc/dds/participant.hpp"
#include "atc/dds/reader.hpp"
#include "atc/simulator/units.hpp"
#include "atc/surveillance/asterix_encoder.hpp"

namespace atc::gateway {
namespace {

using surveillance::asterix::Field;
using surveillance::asterix::RecordWriter;

constexpr std::int64_t kDayNs = 86'400'000'000'000LL;
/// A datagram carries at most this many bytes of blocks (one Ethernet frame, no fragments).
constexpr std::size_t kMaxDatagram = 1400;

double time_of_day_s(std::int64_t time_ns) {
  return static_cast<double>(((time_ns % kDayNs) + kDayNs) % kDayNs) * 1e-9;
}

// The UDP socket the datagrams go out on.
class UdpSender {
 public:
  UdpSender(const EmitOptions& e, const std::string& interface) {
    const std::string where = "--emit asterix+udp://" + e.address + ":" + std::to_string(e.port);
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0)
      throw common::InputError({where, 0, ""}, std::string("socket: ") + std::strerror(errno));
    to_.sin_family = AF_INET;
    to_.sin_port = htons(e.port);
    ::inet_pton(AF_INET, e.address.c_str(), &to_.sin_addr);
    if ((ntohl(to_.sin_addr.s_addr) >> 28) == 0xE) {
      const int ttl = e.multicast_ttl;
      ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
      in_addr local{};
      ::inet_pton(AF_INET, interface.c_str(), &local);
      ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_IF, &local, sizeof local);
    }
  }
  ~UdpSender() { ::close(fd_); }
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;
  bool send(const std::vector<std::uint8_t>& datagram) {
    return ::sendto(fd_, datagram.data(), datagram.size(), 0,
                    reinterpret_cast<const sockaddr*>(&to_),
                    sizeof to_) == static_cast<ssize_t>(datagram.size());
  }

 private:
  int fd_ = -1;
  sockaddr_in to_{};
};

// The records of one category gathered into datagrams of at most kMaxDatagram bytes.
class Batch {
 public:
  Batch(std::uint8_t category, UdpSender& out) : category_(category), out_(out) {}
  void add(std::vector<std::uint8_t> record) {
    if (bytes_ + record.size() + 3 > kMaxDatagram) flush();
    bytes_ += record.size();
    records_.push_back(std::move(record));
  }
  void flush() {
    if (records_.empty()) return;
    if (out_.send(surveillance::asterix::data_block(category_, records_))) {
      ++datagrams_;
      sent_ += records_.size();
    } else {
      ++failed_;
    }
    records_.clear();
    bytes_ = 0;
  }
  std::uint64_t datagrams() const { return datagrams_; }
  std::uint64_t sent() const { return sent_; }
  std::uint64_t failed() const { return failed_; }

 private:
  std::uint8_t category_;
  UdpSender& out_;
  std::vector<std::vector<std::uint8_t>> records_;
  std::size_t bytes_ = 0;
  std::uint64_t datagrams_ = 0, sent_ = 0, failed_ = 0;
};

// The track numbers given to track ids (1 to 4095, the range both I062/040 and I021/161 hold),
// freed when a track ends.
class TrackNumbers {
 public:
  std::optional<std::uint16_t> of(const std::string& id) {
    if (const auto at = numbers_.find(id); at != numbers_.end()) return at->second;
    for (int tries = 0; tries < 4095; ++tries) {
      next_ = static_cast<std::uint16_t>(next_ % 4095 + 1);
      if (used_.count(next_) == 0) {
        used_.insert(next_);
        numbers_[id] = next_;
        return next_;
      }
    }
    return std::nullopt;  // 4,095 tracks at once
  }
  void release(const std::string& id) {
    if (const auto at = numbers_.find(id); at != numbers_.end()) {
      used_.erase(at->second);
      numbers_.erase(at);
    }
  }

 private:
  std::map<std::string, std::uint16_t> numbers_;
  std::set<std::uint16_t> used_;
  std::uint16_t next_ = 0;
};

bool icao_text(const std::string& s) {
  if (s.size() > 8) return false;
  for (const char c : s)
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == ' ')) return false;
  return true;
}

std::vector<std::uint8_t> cat062_record(const surveillance::asterix::Edition& e,
                                        const EmitOptions& o, const icd::Track& t,
                                        std::uint16_t number, bool last) {
  RecordWriter w(e);
  w.set(Field::kSac, o.sac);
  w.set(Field::kSic, o.sic);
  w.set(Field::kTimeOfDayS, time_of_day_s(t.time_ns));
  w.set(Field::kLatDeg, t.lat_deg);
  w.set(Field::kLonDeg, t.lon_deg);
  const double track = simulator::deg_to_rad(t.track_deg);
  w.set(Field::kVxMps, t.gs_mps * std::sin(track));
  w.set(Field::kVyMps, t.gs_mps * std::cos(track));
  w.set(Field::kTrackNumber, number);
  w.set(Field::kSimulated, t.source == icd::TrackSource::kSimulated ? 1 : 0);
  w.set(Field::kTrackEnd, last ? 1 : 0);
  w.set(Field::kFlightLevel, simulator::m_to_ft(t.alt_m) / 100.0);
  w.set(Field::kBaroRateFpm, simulator::m_to_ft(t.vs_mps) * 60.0);
  if (t.icao24 != 0) w.set(Field::kAddress, t.icao24);
  if (icao_text(t.callsign)) w.set(Field::kTargetId, t.callsign);
  if (t.callsign.size() <= 7) w.set(Field::kCallsign, t.callsign);
  return w.bytes();
}

std::vector<std::uint8_t> cat021_record(const surveillance::asterix::Edition& e,
                                        const EmitOptions& o, const icd::Track& t,
                                        std::uint16_t number) {
  RecordWriter w(e);
  w.set(Field::kSac, o.sac);
  w.set(Field::kSic, o.sic);
  w.set(Field::kAddressType, t.icao24 != 0 ? 0 : 3);  // a 24-bit ICAO address, else anonymous
  w.set(Field::kAltitudeCapability, t.alt_quantum_m >= 30.0 ? 1 : 0);
  w.set(Field::kTrackNumber, number);
  w.set(Field::kTimeOfPositionS, time_of_day_s(t.time_ns));
  w.set(Field::kTimeOfReceptionS, time_of_day_s(t.time_ns));
  w.set(Field::kLatHighResDeg, t.lat_deg);
  w.set(Field::kLonHighResDeg, t.lon_deg);
  if (t.icao24 != 0) w.set(Field::kAddress, t.icao24);
  w.set(Field::kFlightLevel, simulator::m_to_ft(t.alt_m) / 100.0);
  w.set(Field::kBaroRateFpm, simulator::m_to_ft(t.vs_mps) * 60.0);
  w.set(Field::kGroundSpeedNmps, simulator::m_to_nm(t.gs_mps));
  w.set(Field::kTrackAngleDeg, t.track_deg);
  if (icao_text(t.callsign)) w.set(Field::kTargetId, t.callsign);
  return w.bytes();
}

}  // namespace

EmitOptions parse_emit_target(const std::string& text) {
  const SourceSpec s = parse_source(text);
  if (s.kind != SourceSpec::Kind::kAsterixUdp)
    throw common::UsageError("--emit \"" + text + "\": not asterix+udp://ADDR:PORT");
  EmitOptions e;
  e.address = s.host;
  e.port = s.port;
  return e;
}

std::string run_emit(const GatewayOptions& o, const EmitOptions& emit,
                     const std::atomic<bool>& stop) {
  const auto started = std::chrono::steady_clock::now();
  const auto cat062 = surveillance::asterix::find_edition(62, emit.cat062_edition);
  const auto cat021 = surveillance::asterix::find_edition(21, emit.cat021_edition);
  if (!cat062 || !cat021) throw common::UsageError("--emit: an edition not known");
  UdpSender sender(emit, emit.multicast_interface);
  dds::Participant participant(dds::participant_options(o.domain, o.profile));
  dds::Reader<icd::Track> tracks(participant);
  Batch out062(62, sender), out021(21, sender);
  TrackNumbers numbers;
  std::map<std::string, icd::Track> last;  // each track's last sample, for its end
  std::uint64_t samples = 0, ended = 0, unnumbered = 0;
  common::log_info("--emit asterix+udp://{}:{}: sending atm/tracks of domain {}", emit.address,
                   emit.port, o.domain);
  while (!stop.load()) {
    for (const dds::Received<icd::Track>& r : tracks.take(std::chrono::milliseconds(100))) {
      if (!r.known) continue;
      const icd::Track& t = r.data;
      if (!r.meta.valid_data) {
        // Ended: its last report once more, marked the track's last (I062/080 TSE).
        if (const auto at = last.find(t.track_id); at != last.end()) {
          if (const auto n = numbers.of(t.track_id))
            out062.add(cat062_record(*cat062, emit, at->second, *n, true));
          last.erase(at);
          ++ended;
        }
        numbers.release(t.track_id);
        continue;
      }
      const std::optional<std::uint16_t> n = numbers.of(t.track_id);
      if (!n) {
        ++unnumbered;
        continue;
      }
      ++samples;
      last[t.track_id] = t;
      out062.add(cat062_record(*cat062, emit, t, *n, false));
      if (t.source == icd::TrackSource::kAdsb) out021.add(cat021_record(*cat021, emit, t, *n));
    }
    out062.flush();
    out021.flush();
  }
  if (unnumbered != 0)
    common::log_warn("--emit: {} samples not sent: more than 4,095 tracks at once", unnumbered);
  nlohmann::json summary{
      {"samples", samples},
      {"ended", ended},
      {"cat062_records", out062.sent()},
      {"cat021_records", out021.sent()},
      {"datagrams", out062.datagrams() + out021.datagrams()},
      {"failed_datagrams", out062.failed() + out021.failed()},
      {"unnumbered", unnumbered},
      {"wall_s",
       std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()}};
  return summary.dump();
}

}  // namespace atc::gateway
