// ISA and airspeed conversions against shared/data/VALIDATION_flight_model.md.
#include "atc/simulator/isa.hpp"

#include <gtest/gtest.h>

#include "atc/simulator/performance.hpp"
#include "atc/simulator/units.hpp"

namespace atc::simulator {
namespace {

struct IsaRow {
  double h_m, t_k, p_pa, rho, a_mps;
};

TEST(Isa, TableValues) {
  // VALIDATION section 1 (USSA-1976 geopotential table), 1e-5 relative.
  const IsaRow rows[] = {{0, 288.15, 101325.0, 1.225000, 340.294},
                         {1000, 281.65, 89874.6, 1.111643, 336.434},
                         {11000, 216.65, 22632.0, 0.363918, 295.069},
                         {15000, 216.65, 12044.6, 0.193673, 295.069},
                         {20000, 216.65, 5474.9, 0.088035, 295.069}};
  for (const IsaRow& r : rows) {
    const Atmosphere a = isa(r.h_m);
    EXPECT_NEAR(a.temperature_k, r.t_k, 1e-5 * r.t_k) << r.h_m;
    EXPECT_NEAR(a.pressure_pa, r.p_pa, 1e-5 * r.p_pa) << r.h_m;
    EXPECT_NEAR(a.density_kgpm3, r.rho, 1e-5 * r.rho) << r.h_m;
    EXPECT_NEAR(a.speed_of_sound_mps, r.a_mps, 1e-5 * r.a_mps) << r.h_m;
  }
}

TEST(Isa, CasTasMachAtFlightLevels) {
  // VALIDATION section 2: 250 KCAS -> KTAS / M and M0.78 -> KCAS at FL100..FL390.
  struct Row {
    double fl, ktas_250, mach_250, kcas_m078;
  };
  const Row rows[] = {{100, 288.70, 0.4523, 436.92},
                      {250, 363.39, 0.6037, 328.51},
                      {290, 387.42, 0.6546, 302.03},
                      {350, 427.24, 0.7412, 264.42},
                      {390, 462.31, 0.8060, 241.02}};
  for (const Row& r : rows) {
    const double h = fl_to_m(r.fl);
    EXPECT_NEAR(mps_to_kt(cas_to_tas(kt_to_mps(250.0), h)), r.ktas_250, 0.01) << r.fl;
    EXPECT_NEAR(cas_to_mach(kt_to_mps(250.0), h), r.mach_250, 1e-4) << r.fl;
    EXPECT_NEAR(mps_to_kt(mach_to_cas(0.78, h)), r.kcas_m078, 0.01) << r.fl;
    // Round trip CAS -> TAS -> Mach -> CAS.
    const double tas = cas_to_tas(kt_to_mps(280.0), h);
    EXPECT_NEAR(mps_to_kt(mach_to_cas(tas_to_mach(tas, h), h)), 280.0, 1e-9) << r.fl;
    EXPECT_NEAR(tas_to_cas(tas, h), kt_to_mps(280.0), 1e-9) << r.fl;
  }
}

TEST(Isa, CrossoverAltitudes) {
  EXPECT_NEAR(m_to_ft(crossover_altitude_m(kt_to_mps(300.0), 0.78)), 29314.0, 1.0);
  EXPECT_NEAR(m_to_ft(crossover_altitude_m(kt_to_mps(280.0), 0.78)), 32464.0, 1.0);
  EXPECT_NEAR(crossover_altitude_m(150.0, 0.78), 9335.2, 0.1);
  EXPECT_NEAR(m_to_ft(crossover_altitude_m(kt_to_mps(250.0), 0.78)), 37426.0, 1.0);  // above 11 km
}

TEST(Isa, EnergyShareFactor) {
  // VALIDATION section 5, and the finite-difference definition f = [1 + (V/g0) dV/dh]^-1.
  EXPECT_NEAR(energy_share_factor(SpeedHold::kMach, 0.78, 9000.0), 1.0882, 1e-4);
  EXPECT_NEAR(energy_share_factor(SpeedHold::kCas, 0.78, 9000.0), 0.7751, 1e-4);
  EXPECT_NEAR(energy_share_factor(SpeedHold::kCas, 0.60, 12000.0), 0.8120, 1e-4);
  EXPECT_DOUBLE_EQ(energy_share_factor(SpeedHold::kMach, 0.78, 11500.0), 1.0);
  const double h = 8000.0, cas = 150.0, dh = 0.5;
  const double v = cas_to_tas(cas, h);
  const double dv_dh = (cas_to_tas(cas, h + dh) - cas_to_tas(cas, h - dh)) / (2 * dh);
  EXPECT_NEAR(energy_share_factor(SpeedHold::kCas, tas_to_mach(v, h), h),
              1.0 / (1.0 + v / kG0 * dv_dh), 1e-5);
}

TEST(Performance, TableHasTenTypesAndCalibratesWeakClimbers) {
  const PerformanceTable& table = PerformanceTable::builtin();
  EXPECT_GE(table.types().size(), 10u);
  EXPECT_EQ(table.find_or_fallback("ZZZZ").icao_type, "A320");
  EXPECT_EQ(table.find_or_fallback("").icao_type, "A320");
  // The A359 (roc_tem_fl330 0.77 m/s against a WRAP mean of 6.05) needs a calibration factor > 1.
  EXPECT_GT(table.find("A359")->climb_thrust_calibration, 1.1);
}

TEST(Performance, MalformedTableNamesLineAndColumn) {
  const std::string csv =
      "icao_type,mtow_kg\n"
      "A320,abc\n";
  try {
    (void)PerformanceTable::parse(csv, "perf.csv");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("perf.csv:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace atc::simulator
