// ICAO standard atmosphere (troposphere and tropopause) and CAS / TAS / Mach conversions.
#pragma once

namespace atc::simulator {

inline constexpr double kIsaT0 = 288.15;    ///< K
inline constexpr double kIsaP0 = 101325.0;  ///< Pa
inline constexpr double kIsaRho0 = 1.225;   ///< kg/m^3
inline constexpr double kIsaA0 = 340.294;   ///< m/s
inline constexpr double kIsaR = 287.05287;  ///< J/(kg K)
inline constexpr double kIsaKappa = 1.4;
inline constexpr double kIsaLapse = -0.0065;     ///< K/m, troposphere
inline constexpr double kTropopauseM = 11000.0;  ///< m
inline constexpr double kIsaT11 = 216.65;        ///< K
inline constexpr double kIsaP11 = 22632.04;      ///< Pa

/// The atmosphere at one pressure altitude.
struct Atmosphere {
  double temperature_k;
  double pressure_pa;
  double density_kgpm3;
  double speed_of_sound_mps;
};

/// ISA at geopotential pressure altitude h (m), valid from -500 m to 20,000 m (the isothermal
/// layer above 11 km is continued up to 20 km; no wind, no temperature deviation).
Atmosphere isa(double h_m);

double cas_to_tas(double cas_mps, double h_m);
/// CAS to TAS in a known atmosphere (saves re-evaluating the ISA in hot loops).
double cas_to_tas(double cas_mps, const Atmosphere& atm);
double tas_to_cas(double tas_mps, double h_m);
double mach_to_tas(double mach, double h_m);
double tas_to_mach(double tas_mps, double h_m);
double cas_to_mach(double cas_mps, double h_m);
double mach_to_cas(double mach, double h_m);
/// Altitude (m) where the given CAS and Mach give the same TAS (ISA-consistent across 11 km).
double crossover_altitude_m(double cas_mps, double mach);

/// Which speed is held during a climb or descent.
enum class SpeedHold { kMach, kCas };
/// Energy-share factor f = [1 + (V/g0) dV/dh]^-1 of the total-energy model for the held speed.
double energy_share_factor(SpeedHold hold, double mach, double h_m);

}  // namespace atc::simulator
