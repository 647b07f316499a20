// ICAO standard atmosphere and airspeed conversions (ICAO Doc 7488 formulas).
#include "atc/simulator/isa.hpp"

#include <cmath>

#include "atc/simulator/units.hpp"

namespace atc::simulator {

Atmosphere isa(double h_m) {
  double t = 0.0, p = 0.0;
  if (h_m <= kTropopauseM) {
    t = kIsaT0 + kIsaLapse * h_m;
    p = kIsaP0 * std::pow(t / kIsaT0, -kG0 / (kIsaLapse * kIsaR));
  } else {
    t = kIsaT11;
    p = kIsaP11 * std::exp(-kG0 * (h_m - kTropopauseM) / (kIsaR * kIsaT11));
  }
  return {t, p, p / (kIsaR * t), std::sqrt(kIsaKappa * kIsaR * t)};
}

namespace {
double impact_pressure_from_cas(double cas_mps) {
  return kIsaP0 * (std::pow(1.0 + kIsaRho0 * cas_mps * cas_mps / (7.0 * kIsaP0), 3.5) - 1.0);
}
double cas_from_impact_pressure(double qc) {
  return std::sqrt(7.0 * kIsaP0 / kIsaRho0 * (std::pow(1.0 + qc / kIsaP0, 2.0 / 7.0) - 1.0));
}
}  // namespace

double cas_to_tas(double cas_mps, double h_m) { return cas_to_tas(cas_mps, isa(h_m)); }

double cas_to_tas(double cas_mps, const Atmosphere& a) {
  const double qc = impact_pressure_from_cas(cas_mps);
  return std::sqrt(7.0 * a.pressure_pa / a.density_kgpm3 *
                   (std::pow(1.0 + qc / a.pressure_pa, 2.0 / 7.0) - 1.0));
}

double tas_to_cas(double tas_mps, double h_m) {
  return mach_to_cas(tas_to_mach(tas_mps, h_m), h_m);
}

double mach_to_tas(double mach, double h_m) { return mach * isa(h_m).speed_of_sound_mps; }

double tas_to_mach(double tas_mps, double h_m) { return tas_mps / isa(h_m).speed_of_sound_mps; }

double cas_to_mach(double cas_mps, double h_m) {
  return tas_to_mach(cas_to_tas(cas_mps, h_m), h_m);
}

double mach_to_cas(double mach, double h_m) {
  const double p = isa(h_m).pressure_pa;
  const double qc = p * (std::pow(1.0 + 0.2 * mach * mach, 3.5) - 1.0);
  return cas_from_impact_pressure(qc);
}

double crossover_altitude_m(double cas_mps, double mach) {
  // qc(CAS) = p(h) [(1 + 0.2 M^2)^3.5 - 1]: solve for p, then invert the ISA pressure law.
  const double qc = impact_pressure_from_cas(cas_mps);
  const double p = qc / (std::pow(1.0 + 0.2 * mach * mach, 3.5) - 1.0);
  const double p11 = isa(kTropopauseM).pressure_pa;
  if (p >= p11) {
    const double t = kIsaT0 * std::pow(p / kIsaP0, -kIsaLapse * kIsaR / kG0);
    return (t - kIsaT0) / kIsaLapse;
  }
  return kTropopauseM - kIsaR * kIsaT11 / kG0 * std::log(p / p11);
}

double energy_share_factor(SpeedHold hold, double mach, double h_m) {
  constexpr double k = kIsaKappa * kIsaR * kIsaLapse / (2.0 * kG0);  // -0.13318
  const double m2 = mach * mach;
  const bool troposphere = h_m < kTropopauseM;
  if (hold == SpeedHold::kMach) return troposphere ? 1.0 / (1.0 + k * m2) : 1.0;
  const double x = 1.0 + 0.2 * m2;
  const double cas_term = std::pow(x, -2.5) * (std::pow(x, 3.5) - 1.0);
  return troposphere ? 1.0 / (1.0 + k * m2 + cas_term) : 1.0 / (1.0 + cas_term);
}

}  // namespace atc::simulator
