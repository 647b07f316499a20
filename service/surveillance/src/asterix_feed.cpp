// One ASTERIX source's datagrams into ICD track samples.
#include "atc/surveillance/asterix_feed.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "atc/common/input_error.hpp"
#include "atc/icd/limits.hpp"
#include "atc/simulator/units.hpp"
#include "atc/surveillance/sbs_tracker.hpp"

namespace atc::surveillance {
namespace {

constexpr std::int64_t kDayNs = 86'400'000'000'000LL;

// WGS-84.
constexpr double kSemiMajorM = 6378137.0;
constexpr double kEccentricitySquared = 0.00669437999014;

// "CAT021": a category as the specifications name it.
std::string cat_name(std::uint8_t category) {
  char name[8];
  std::snprintf(name, sizeof name, "CAT%03u", static_cast<unsigned>(category));
  return name;
}

// Identities as numbers: a sensor (category, SAC, SIC) in the top bits, then an address (with
// kAddressBit) or a track number.
constexpr std::uint64_t kAddressBit = std::uint64_t{1} << 32;

std::uint64_t origin_bits(const asterix::TargetReport& r) {
  return (std::uint64_t{r.category} << 56) | (std::uint64_t{r.sac} << 48) |
         (std::uint64_t{r.sic} << 40);
}

// What the report is known by: its address, else its track number (one of them is present).
std::uint64_t ident_of(const asterix::TargetReport& r) {
  return r.address ? kAddressBit | *r.address : *r.track_number;
}

// The ICD track id of an identity of r's sensor: the address in hex, else SAC/SIC/number.
std::string track_id_of(const asterix::TargetReport& r, std::uint64_t ident) {
  if ((ident & kAddressBit) != 0) return sbs_track_id(static_cast<std::uint32_t>(ident), false);
  char id[24];
  std::snprintf(id, sizeof id, "%u/%u/%u", static_cast<unsigned>(r.sac),
                static_cast<unsigned>(r.sic), static_cast<unsigned>(ident));
  return id;
}

}  // namespace

std::int64_t join_time_of_day(double tod_s, std::int64_t reference_ns) {
  const std::int64_t day =
      reference_ns >= 0 ? reference_ns / kDayNs : (reference_ns + 1) / kDayNs - 1;
  std::int64_t t = day * kDayNs + std::llround(tod_s * 1e9);
  if (t - reference_ns > kDayNs / 2) t -= kDayNs;
  if (reference_ns - t > kDayNs / 2) t += kDayNs;
  return t;
}

std::optional<std::pair<double, double>> polar_to_wgs84(const SensorPosition& radar, double rho_m,
                                                        double theta_deg, double alt_m) {
  using simulator::deg_to_rad;
  using simulator::rad_to_deg;
  const double phi0 = deg_to_rad(radar.lat_deg);
  const double s = std::sin(phi0);
  const double w = 1.0 - kEccentricitySquared * s * s;
  const double n = kSemiMajorM / std::sqrt(w);
  const double m = kSemiMajorM * (1.0 - kEccentricitySquared) / (w * std::sqrt(w));
  const double earth = std::sqrt(m * n);
  // The central angle between radar and target from the triangle (centre, radar, target).
  const double a = earth + radar.height_m;
  const double b = earth + alt_m;
  const double cos_gamma = (a * a + b * b - rho_m * rho_m) / (2.0 * a * b);
  if (!(cos_gamma >= -1.0 && cos_gamma <= 1.0)) return std::nullopt;
  const double gamma = std::acos(cos_gamma);
  const double bearing = deg_to_rad(theta_deg);
  const double lat = std::asin(std::sin(phi0) * std::cos(gamma) +
                               std::cos(phi0) * std::sin(gamma) * std::cos(bearing));
  const double lon =
      deg_to_rad(radar.lon_deg) + std::atan2(std::sin(bearing) * std::sin(gamma) * std::cos(phi0),
                                             std::cos(gamma) - std::sin(phi0) * std::sin(lat));
  double lon_deg = rad_to_deg(lon);
  if (lon_deg >= 180.0) lon_deg -= 360.0;
  if (lon_deg < -180.0) lon_deg += 360.0;
  return std::pair{rad_to_deg(lat), lon_deg};
}

AsterixFeed::AsterixFeed(AsterixFeedSettings settings, std::shared_ptr<DuplicateFilter> duplicates)
    : settings_(std::move(settings)), duplicates_(std::move(duplicates)) {
  for (const auto& [sensor, reference] : settings_.systems) {
    if (!(std::abs(reference.lat_deg) < 90.0 && std::abs(reference.lon_deg) <= 180.0))
      throw common::InputError({"", 0, "system"},
                               "a system reference point must be within (-90, 90) degrees of "
                               "latitude and [-180, 180] of longitude");
    system_planes_.emplace(sensor, ObliqueStereographic({reference.lat_deg, reference.lon_deg}));
  }
  for (const std::uint8_t category : {std::uint8_t{21}, std::uint8_t{48}, std::uint8_t{62}}) {
    const auto chosen = settings_.editions.find(category);
    const std::string name = chosen != settings_.editions.end()
                                 ? chosen->second
                                 : std::string(asterix::default_edition(category));
    const auto edition = asterix::find_edition(category, name);
    if (!edition) {
      std::string known;
      for (const std::string& e : asterix::known_editions(category))
        known += (known.empty() ? "" : ", ") + e;
      throw common::InputError({"", 0, cat_name(category) + ".edition"},
                               "edition " + name + " is not known (known: " + known + ")");
    }
    editions_.emplace(category, *edition);
  }
  for (const auto& [category, name] : settings_.editions)
    if (editions_.count(category) == 0)
      throw common::InputError({"", 0, cat_name(category) + ".edition"},
                               "a category atc-gateway does not read (CAT021, CAT048 and CAT062 "
                               "are read)");
}

void AsterixFeed::on_datagram(std::span<const std::uint8_t> datagram, std::int64_t received_ns,
                              AsterixOutput& out) {
  ++counts_.datagrams;
  asterix::BlockReader blocks(datagram);
  while (const auto block = blocks.next()) {
    ++counts_.blocks;
    if (asterix::is_service_category(block->category)) {
      ++counts_.service_blocks;
      continue;
    }
    const auto edition = editions_.find(block->category);
    if (edition == editions_.end()) {
      counts_.drops.add(Drop::kUnknownCategory);
      last_error_ = "a block of " + cat_name(block->category);
      continue;
    }
    std::size_t at = 0;
    asterix::Record record;
    while (at < block->records.size()) {
      if (const asterix::Malformed m =
              asterix::read_record(edition->second, block->records, at, record);
          m != asterix::Malformed::kNone) {
        counts_.drops.add(Drop::kMalformed);  // the block's rest cannot be delimited
        last_error_ = cat_name(block->category) + " record " + std::to_string(counts_.records + 1) +
                      ": " + asterix::malformed_name(m);
        break;
      }
      ++counts_.records;
      if (duplicates_ && duplicates_->seen(block->category, record.bytes(), received_ns)) {
        counts_.drops.add(Drop::kDuplicate);
        continue;
      }
      if (const auto report = asterix::target_report(record)) {
        ++counts_.reports;
        on_report(*report, received_ns, out);
      }
    }
  }
  if (blocks.error() != asterix::Malformed::kNone) {
    counts_.drops.add(Drop::kMalformed);
    last_error_ = "datagram " + std::to_string(counts_.datagrams) + ": " +
                  asterix::malformed_name(blocks.error());
  }
  forget_silent(received_ns);
}

void AsterixFeed::on_report(const asterix::TargetReport& r, std::int64_t received_ns,
                            AsterixOutput& out) {
  // Identity: the address, else the source's track number.
  if (!r.address && !r.track_number) {
    counts_.drops.add(Drop::kNoIdentity);
    return;
  }
  const std::uint64_t origin = origin_bits(r);
  const std::uint64_t ident = ident_of(r);
  const std::uint64_t key = origin | ident;
  icd::Track t;
  t.track_id = track_id_of(r, ident);
  if (r.address) t.icao24 = *r.address;
  // A track number now under another identity (it acquired an address, or the number was reused
  // for another aircraft): its old instance ends.
  if (r.track_number) {
    const auto [at, first] = numbered_.try_emplace(origin | *r.track_number, ident);
    const std::uint64_t before = at->second;
    if (!first && before != ident) {
      out.ended.push_back(track_id_of(r, before));
      out.ended_origins.push_back({r.category, r.sac, r.sic});
      ++counts_.ended;
      // An address acquired: the same aircraft, whose last altitude still gives its rate. A
      // number reused: another aircraft.
      const auto old = tracks_.find(origin | before);
      if (old != tracks_.end() && r.address && (before & kAddressBit) == 0)
        tracks_.try_emplace(key, old->second);
      if (old != tracks_.end()) tracks_.erase(old);
    }
    at->second = ident;
  }
  if (!r.time_of_day_s) {
    counts_.drops.add(Drop::kNoTime);
    return;
  }
  if (settings_.date_ns) {
    t.time_ns = *settings_.date_ns + std::llround(*r.time_of_day_s * 1e9);
  } else {
    t.time_ns = join_time_of_day(*r.time_of_day_s, received_ns);
    const double age_s = static_cast<double>(received_ns - t.time_ns) * 1e-9;
    ages_s_.push_back(age_s);
    if (age_s > settings_.max_data_age_s) {
      counts_.drops.add(Drop::kStale);
      return;
    }
    if (-age_s > settings_.max_ahead_s) {
      counts_.drops.add(Drop::kTimeAhead);
      return;
    }
  }
  if (r.on_ground) {
    counts_.drops.add(Drop::kOnGround);
    return;
  }
  if (!r.alt_m) {
    counts_.drops.add(Drop::kNoAltitude);
    return;
  }
  // Position: WGS-84 as reported, else a system track's Cartesian position from its SDPS's
  // configured reference point, else a radar plot from its configured radar.
  const auto sensor = static_cast<std::uint16_t>(r.sac * 256 + r.sic);
  if (r.lat_deg && r.lon_deg) {
    t.lat_deg = *r.lat_deg;
    t.lon_deg = *r.lon_deg;
  } else if (r.x_m && r.y_m) {
    const auto plane = system_planes_.find(sensor);
    if (plane == system_planes_.end()) {
      counts_.drops.add(Drop::kNoPosition);
      return;
    }
    std::tie(t.lat_deg, t.lon_deg) = plane->second.to_geodetic({*r.x_m, *r.y_m});
  } else if (r.rho_m && r.theta_deg) {
    const auto radar = settings_.sensors.find(sensor);
    const auto p = radar == settings_.sensors.end()
                       ? std::nullopt
                       : polar_to_wgs84(radar->second, *r.rho_m, *r.theta_deg, *r.alt_m);
    if (!p) {
      counts_.drops.add(Drop::kNoPosition);
      return;
    }
    std::tie(t.lat_deg, t.lon_deg) = *p;
  } else {
    counts_.drops.add(Drop::kNoPosition);
    return;
  }
  if (!(t.lat_deg >= icd::kMinLatDeg && t.lat_deg <= icd::kMaxLatDeg &&
        t.lon_deg >= icd::kMinLonDeg && t.lon_deg <= icd::kMaxLonDeg)) {
    counts_.drops.add(Drop::kLatLon);
    return;
  }
  t.alt_m = *r.alt_m;
  if (!(t.alt_m >= icd::kMinAltM && t.alt_m <= icd::kMaxAltM)) {
    counts_.drops.add(Drop::kAltitude);
    return;
  }
  if (!r.gs_mps || !r.track_deg) {
    counts_.drops.add(Drop::kNoVelocity);
    return;
  }
  t.gs_mps = *r.gs_mps;
  t.track_deg = std::fmod(*r.track_deg, 360.0);
  if (!(t.gs_mps >= 0.0 && t.gs_mps <= icd::kMaxGsMps)) {
    counts_.drops.add(Drop::kSpeed);
    return;
  }
  // The vertical rate as reported, else from the track's previous altitude (a radar plot).
  const auto previous = tracks_.find(key);
  if (previous != tracks_.end() && t.time_ns < previous->second.time_ns) {
    counts_.drops.add(Drop::kTimeBackwards);
    return;
  }
  if (r.vs_mps) {
    t.vs_mps = *r.vs_mps;
  } else if (previous != tracks_.end() && t.time_ns > previous->second.time_ns &&
             static_cast<double>(t.time_ns - previous->second.time_ns) * 1e-9 <= 30.0) {
    t.vs_mps = (t.alt_m - previous->second.alt_m) /
               (static_cast<double>(t.time_ns - previous->second.time_ns) * 1e-9);
  } else {
    tracks_[key] = {t.time_ns, t.alt_m};  // the next plot's rate starts from this one
    counts_.drops.add(Drop::kNoVelocity);
    return;
  }
  if (r.identification.size() > icd::kCallsignChars) {
    counts_.drops.add(Drop::kTooLong);
    return;
  }
  t.callsign = r.identification;
  t.alt_quantum_m = r.alt_quantum_m.value_or(settings_.alt_quantum_m);
  t.source = r.category == 21 ? icd::TrackSource::kAdsb : icd::TrackSource::kRadar;
  tracks_[key] = {t.time_ns, t.alt_m};
  ++counts_.samples;
  out.samples.push_back(std::move(t));
  out.origins.push_back({r.category, r.sac, r.sic});
  if (r.track_end) {
    out.ended.push_back(out.samples.back().track_id);
    out.ended_origins.push_back({r.category, r.sac, r.sic});
    ++counts_.ended;
    tracks_.erase(key);
    if (r.track_number) numbered_.erase(origin | *r.track_number);
  }
}

void AsterixFeed::forget_silent(std::int64_t now_ns) {
  const auto after_ns = static_cast<std::int64_t>(settings_.forget_after_s * 1e9);
  if (now_ns - forgot_ns_ < after_ns / 10) return;
  forgot_ns_ = now_ns;
  std::erase_if(tracks_, [&](const auto& e) { return now_ns - e.second.time_ns > after_ns; });
}

std::vector<double> AsterixFeed::take_data_ages() {
  std::vector<double> out;
  out.swap(ages_s_);
  return out;
}

}  // namespace atc::surveillance
