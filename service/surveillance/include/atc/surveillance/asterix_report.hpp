// What one ASTERIX target report (a CAT021 ADS-B report, a CAT062 system track, a CAT048 radar
// plot) says of its aircraft, in SI units, with which item gave what fixed here:
//
// - time: I021/073 (time of reception for position), else I021/071; I062/070; I048/140. A time
//   of day (s since midnight UTC); joining it to a date is the caller's job.
// - position: I021/131, else I021/130; I062/105, else I062/100 (Cartesian: its SDPS's
//   configured reference point converts it); I048/040 polar (a configured sensor position
//   converts it).
// - altitude, barometric only: I021/145; I062/136, else I062/135 only with its QNH bit clear;
//   I048/090 only validated and not garbled. Never a geometric height (I021/140, I062/130).
// - its quantum: I021/040 ARC (25 or 100 ft); I048/230 ARC (25 ft, else 100 ft); unknown for
//   CAT062 (the caller's per-source setting).
// - vertical rate: I021/155 (barometric), else I021/157; I062/220; none in CAT048.
// - velocity: I021/160; I062/185; I048/200 (the radar track's ground speed and heading).
// - identity: the address I021/080 (only with I021/040 ATP 0, a 24-bit ICAO address), I062/380
//   ADR, I048/220; the identification I021/170, I062/380 ID, else I062/390's call sign, I048/240.
//   A squawk (Mode 3/A) is kept, never used as an identity.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "atc/surveillance/asterix_record.hpp"

namespace atc::surveillance::asterix {

struct TargetReport {
  std::uint8_t category = 0;
  std::uint8_t sac = 0, sic = 0;
  std::optional<std::uint32_t> track_number;
  std::optional<std::uint32_t> address;  ///< a 24-bit ICAO address
  std::string identification;            ///< trimmed; empty if none
  std::optional<std::uint16_t> mode3a;   ///< the squawk's octal digits' value
  std::optional<double> time_of_day_s;   ///< UTC, s since midnight
  std::optional<double> lat_deg, lon_deg;
  std::optional<double> x_m, y_m;          ///< I062/100, from the system's reference point
  std::optional<double> rho_m, theta_deg;  ///< I048/040, slant range and azimuth
  std::optional<double> alt_m;             ///< barometric (pressure altitude, 1013.25 hPa)
  std::optional<double> alt_quantum_m;     ///< the altitude's reporting resolution
  std::optional<double> vs_mps;
  std::optional<double> gs_mps, track_deg;
  bool on_ground = false;
  bool simulated = false;  ///< simulated or test target
  bool track_end = false;  ///< I062/080 TSE: the track's last report
  bool coasting = false;   ///< I062/080 CST
};

/// The report a CAT021, CAT048 or CAT062 record gives (nullopt for another category).
std::optional<TargetReport> target_report(const Record& record);

}  // namespace atc::surveillance::asterix
