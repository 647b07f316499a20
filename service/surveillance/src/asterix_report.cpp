// A CAT021, CAT048 or CAT062 record's target report, by the item choices its header states.
#include "atc/surveillance/asterix_report.hpp"

#include <cmath>

#include "atc/simulator/units.hpp"

namespace atc::surveillance::asterix {
namespace {

using simulator::fl_to_m;
using simulator::fpm_to_mps;
using simulator::ft_to_m;
using simulator::nm_to_m;

bool flag(const Record& r, Field f) { return r.number(f).value_or(0.0) != 0.0; }

void common_fields(const Record& r, TargetReport& out) {
  out.category = r.edition().category;
  out.sac = static_cast<std::uint8_t>(r.number(Field::kSac).value_or(0));
  out.sic = static_cast<std::uint8_t>(r.number(Field::kSic).value_or(0));
  if (const auto n = r.number(Field::kTrackNumber))
    out.track_number = static_cast<std::uint32_t>(*n);
  if (const auto m = r.number(Field::kMode3A)) out.mode3a = static_cast<std::uint16_t>(*m);
  out.simulated = flag(r, Field::kSimulated) || flag(r, Field::kTest);
}

void cat021(const Record& r, TargetReport& out) {
  out.time_of_day_s = r.number(Field::kTimeOfReceptionS);
  if (!out.time_of_day_s) out.time_of_day_s = r.number(Field::kTimeOfPositionS);
  out.lat_deg = r.number(Field::kLatHighResDeg);
  out.lon_deg = r.number(Field::kLonHighResDeg);
  if (!out.lat_deg || !out.lon_deg) {
    out.lat_deg = r.number(Field::kLatDeg);
    out.lon_deg = r.number(Field::kLonDeg);
  }
  if (const auto fl = r.number(Field::kFlightLevel)) out.alt_m = fl_to_m(*fl);
  const auto capability = r.number(Field::kAltitudeCapability);
  if (capability == 0.0) out.alt_quantum_m = ft_to_m(25.0);
  if (capability == 1.0) out.alt_quantum_m = ft_to_m(100.0);
  auto rate = r.number(Field::kBaroRateFpm);
  if (!rate) rate = r.number(Field::kGeoRateFpm);
  if (rate) out.vs_mps = fpm_to_mps(*rate);
  const auto gs = r.number(Field::kGroundSpeedNmps);
  const auto track = r.number(Field::kTrackAngleDeg);
  if (gs && track) {
    out.gs_mps = nm_to_m(*gs);
    out.track_deg = *track;
  }
  if (r.number(Field::kAddressType) == 0.0)
    if (const auto a = r.number(Field::kAddress)) out.address = static_cast<std::uint32_t>(*a);
  out.identification = r.text(Field::kTargetId).value_or("");
  out.on_ground = flag(r, Field::kGround);
}

void cat062(const Record& r, TargetReport& out) {
  out.time_of_day_s = r.number(Field::kTimeOfDayS);
  out.lat_deg = r.number(Field::kLatDeg);
  out.lon_deg = r.number(Field::kLonDeg);
  out.x_m = r.number(Field::kXM);
  out.y_m = r.number(Field::kYM);
  if (const auto fl = r.number(Field::kFlightLevel)) {
    out.alt_m = fl_to_m(*fl);
  } else if (r.number(Field::kFlightLevelQnh) == 0.0) {
    if (const auto cfl = r.number(Field::kCalculatedFlightLevel)) out.alt_m = fl_to_m(*cfl);
  }
  if (const auto rate = r.number(Field::kBaroRateFpm)) out.vs_mps = fpm_to_mps(*rate);
  const auto vx = r.number(Field::kVxMps);
  const auto vy = r.number(Field::kVyMps);
  if (vx && vy) {
    out.gs_mps = std::hypot(*vx, *vy);
    const double track = simulator::rad_to_deg(std::atan2(*vx, *vy));
    out.track_deg = track < 0.0 ? track + 360.0 : track;
  }
  if (const auto a = r.number(Field::kAddress)) out.address = static_cast<std::uint32_t>(*a);
  out.identification = r.text(Field::kTargetId).value_or("");
  if (out.identification.empty()) out.identification = r.text(Field::kCallsign).value_or("");
  out.track_end = flag(r, Field::kTrackEnd);
  out.coasting = flag(r, Field::kCoasting);
}

void cat048(const Record& r, TargetReport& out) {
  out.time_of_day_s = r.number(Field::kTimeOfDayS);
  if (const auto rho = r.number(Field::kRhoNm)) out.rho_m = nm_to_m(*rho);
  out.theta_deg = r.number(Field::kThetaDeg);
  const bool validated = r.number(Field::kFlightLevelValid) == 0.0;
  const bool garbled = flag(r, Field::kFlightLevelGarbled);
  if (const auto fl = r.number(Field::kFlightLevel); fl && validated && !garbled)
    out.alt_m = fl_to_m(*fl);
  out.alt_quantum_m = ft_to_m(r.number(Field::kAltitudeResolution) == 1.0 ? 25.0 : 100.0);
  const auto gs = r.number(Field::kGroundSpeedNmps);
  const auto heading = r.number(Field::kTrackAngleDeg);
  if (gs && heading) {
    out.gs_mps = nm_to_m(*gs);
    out.track_deg = *heading;
  }
  if (const auto a = r.number(Field::kAddress)) out.address = static_cast<std::uint32_t>(*a);
  out.identification = r.text(Field::kTargetId).value_or("");
}

}  // namespace

std::optional<TargetReport> target_report(const Record& record) {
  TargetReport out;
  switch (record.edition().category) {
    case 21:
      cat021(record, out);
      break;
    case 48:
      cat048(record, out);
      break;
    case 62:
      cat062(record, out);
      break;
    default:
      return std::nullopt;
  }
  common_fields(record, out);
  return out;
}

}  // namespace atc::surveillance::asterix
