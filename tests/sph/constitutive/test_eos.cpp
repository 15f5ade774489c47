#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <variant>

#include "sph/constitutive/eos.hpp"

namespace {

using grit::sph::Eos;
using grit::sph::LinearEos;
using grit::sph::MieGruneisenEos;

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Al6061-T6 Grueneisen constants of method.md section 8.
constexpr MieGruneisenEos kAluminium{
    .reference_density = 2700.0, .bulk_sound_speed = 5240.0, .hugoniot_slope = 1.40, .gruneisen_gamma = 1.97};

// eta = rho/rho0 - 1 is computed from rho: rho/rho0 carries 1 ulp of 1 and the subtraction is exact, so
// eta = +-0.01 carries a relative error up to eps/0.01 = 2.2e-14. Pressure literals below are exact
// (30-digit) values at eta = +-0.01 exactly, so their tolerance is 1e-13 relative (4x that bound, plus a few
// ulps of the polynomial).
constexpr double kEtaTolerance = 1e-13;

TEST(LinearEos, PressureIsBulkModulusTimesVolumetricStrain) {
  constexpr LinearEos eos{.reference_density = 2700.0, .bulk_modulus = 70e9};
  // 70e9 * 0.01 = 7e8 in compression, -7e8 in tension; the energy argument is ignored.
  EXPECT_NEAR(eos.pressure(2727.0, 0.0), 7e8, kEtaTolerance * 7e8);
  EXPECT_NEAR(eos.pressure(2673.0, 0.0), -7e8, kEtaTolerance * 7e8);
  EXPECT_EQ(eos.pressure(2727.0, 1e6), eos.pressure(2727.0, 0.0));
  EXPECT_EQ(eos.pressure(2700.0, 0.0), 0.0);
}

TEST(LinearEos, SoundSpeedSquaredIsBulkModulusOverReferenceDensity) {
  constexpr LinearEos eos{.reference_density = 2700.0, .bulk_modulus = 70e9};
  // 70e9/2700 = 25925925.925..., one correctly rounded division.
  EXPECT_NEAR(eos.bulk_sound_speed_squared(2500.0, 5e5), 25925925.9259259259, kEps * 25925925.93);
  static_assert(LinearEos{.reference_density = 1.0, .bulk_modulus = 4.0}.bulk_sound_speed_squared(2.0, 0.0) == 4.0,
                "usable in constant expressions");
}

// Liu & Liu coefficients for Al: a0 = 2700 * 5240^2, b0 = 1.8 a0, c0 = 1.28 a0 (S - 1 = 0.4). Exact integers
// in double up to 1 ulp of the products 1.8 a0, 1.28 a0.
TEST(MieGruneisenEos, HugoniotCoefficientsOfAluminium) {
  EXPECT_EQ(kAluminium.a0(), 74135520000.0);
  EXPECT_NEAR(kAluminium.b0(), 133443936000.0, 4 * kEps * 133443936000.0);
  EXPECT_NEAR(kAluminium.c0(), 94893465600.0, 4 * kEps * 94893465600.0);
}

// eta = 0.01: p_H = a0 0.01 + b0 1e-4 + c0 1e-6 = 754794487.0656, p = (1 - 1.97*0.005) p_H = 747359761.36800384.
TEST(MieGruneisenEos, CompressionPressureOfAluminiumMatchesHandValue) {
  EXPECT_NEAR(kAluminium.pressure(2727.0, 0.0), 747359761.36800384, kEtaTolerance * 7.5e8);
}

// Tension (eta = -0.01): only the linear Hugoniot term, p = (1 + 1.97*0.005) a0 (-0.01) = -748657548.72.
TEST(MieGruneisenEos, TensionBranchIsLinearInEta) {
  EXPECT_NEAR(kAluminium.pressure(2673.0, 0.0), -748657548.72, kEtaTolerance * 7.5e8);
}

// Energy term Gamma0 rho e: at rho0 it is 1.97 * 2700 * 1e5 = 531900000 exactly (eta = 0 exactly);
// at eta = 0.01 it adds 1.97 * 2727 * 1e5 = 537219000 to the cold value.
TEST(MieGruneisenEos, EnergyTermIsGammaRhoE) {
  EXPECT_NEAR(kAluminium.pressure(2700.0, 1e5), 531900000.0, 4 * kEps * 531900000.0);
  EXPECT_NEAR(kAluminium.pressure(2727.0, 1e5), 1284578761.36800384, kEtaTolerance * 1.3e9);
}

// At rho0 and e = 0, c^2 = a0/rho0 = C0^2 (a few roundings of exact products).
TEST(MieGruneisenEos, SoundSpeedAtReferenceStateIsC0) {
  EXPECT_NEAR(kAluminium.bulk_sound_speed_squared(2700.0, 0.0), 5240.0 * 5240.0, 4 * kEps * 5240.0 * 5240.0);
}

// c^2 = dp/drho|_e + (p/rho^2) dp/de|_rho against central differences of pressure(). Step h = 1e-4 rho0
// (d eta = 1e-4). Truncation: (d eta)^2 |d3p/deta3| / (6 dp/deta); by hand d3p/deta3 = (1 - G eta/2) 6 c0
// - 3 (G/2)(2 b0 + 6 c0 eta), about -9 a0 at eta = 0.2 against dp/deta of about 1.5 a0, so the ratio is < 10
// and the truncation < 1.7e-8 (zero in tension, where p is quadratic in eta). Round-off: eps |p| / h over
// dp/drho < 1e-12. p is linear in e, so its difference is exact up to round-off. Tolerance 1e-7 relative
// (6x the truncation bound). The points avoid eta = 0, where p_H'' jumps.
TEST(MieGruneisenEos, SoundSpeedMatchesFiniteDifferenceOfPressure) {
  const double h = 1e-4 * kAluminium.reference_density;
  for (const double eta : {0.05, 0.2, -0.02, -0.1}) {
    for (const double e : {0.0, 2e5, 1e6}) {
      const double rho = kAluminium.reference_density * (1.0 + eta);
      const double dp_drho = (kAluminium.pressure(rho + h, e) - kAluminium.pressure(rho - h, e)) / (2.0 * h);
      const double de = 0.01 * (e + 1e5);
      const double dp_de = (kAluminium.pressure(rho, e + de) - kAluminium.pressure(rho, e - de)) / (2.0 * de);
      const double expected = dp_drho + kAluminium.pressure(rho, e) / (rho * rho) * dp_de;
      ASSERT_GT(expected, 0.0) << "test point must be above the floor";
      EXPECT_NEAR(kAluminium.bulk_sound_speed_squared(rho, e), expected, 1e-7 * expected)
          << "eta = " << eta << ", e = " << e;
    }
  }
}

// The isentrope through (rho0, e = 0): zero at rho0; its slope is p / rho^2 at its own e (a central
// difference of a converged integration, independent of the step count); the small-strain limit
// C0^2 eta^2 / 2 (the elastic energy K eta^2 / (2 rho0)); positive on both sides. RK4 is fourth
// order: halving the step divides the error by 16 (12-20 accepted) wherever it is above round-off,
// and the default step count is within 1e-7 of the converged value up to |eta| = 0.3 (3e-8 measured).
TEST(MieGruneisenEos, IsentropeEnergy) {
  const double rho0 = kAluminium.reference_density;
  const int n = MieGruneisenEos::isentrope_steps;
  EXPECT_EQ(kAluminium.isentrope_energy(rho0), 0.0);
  for (const double eta : {0.3, 0.1, 0.01, -0.01, -0.1, -0.3}) {
    const double rho = rho0 * (1.0 + eta);
    const double e = kAluminium.isentrope_energy(rho);
    EXPECT_GT(e, 0.0) << eta;
    const double converged = kAluminium.isentrope_energy(rho, 64 * n);
    const double h = 1e-4 * rho0;
    const double slope = (kAluminium.isentrope_energy(rho + h, 64 * n) - kAluminium.isentrope_energy(rho - h, 64 * n)) / (2 * h);
    const double expected = kAluminium.pressure(rho, converged) / (rho * rho);
    EXPECT_NEAR(slope, expected, 1e-6 * std::abs(expected)) << eta;
    EXPECT_NEAR(e, converged, 1e-7 * converged) << eta;
    const double coarse = std::abs(kAluminium.isentrope_energy(rho, n / 2) - converged);
    const double fine = std::abs(e - converged);
    if (fine > 1e-13 * converged) {
      EXPECT_GT(coarse / fine, 12.0) << eta;
      EXPECT_LT(coarse / fine, 20.0) << eta;
    }
  }
  const double c0 = kAluminium.bulk_sound_speed;
  EXPECT_NEAR(kAluminium.isentrope_energy(rho0 * 1.001), 0.5 * c0 * c0 * 1e-6, 0.01 * 0.5 * c0 * c0 * 1e-6);
}

TEST(LinearEos, IsentropeEnergyIsTheCompressionEnergy) {
  const LinearEos eos{.reference_density = 2700.0, .bulk_modulus = 70e9};
  for (const double rho : {2600.0, 2700.0, 2800.0}) EXPECT_EQ(eos.isentrope_energy(rho), eos.compression_energy(rho));
}

// In deep expansion the isentropic formula is negative (eta = -0.5: c^2/C0^2 = 1.985 - 2.94 < 0 by hand);
// the floor 1e-4 C0^2 = 2745.76 m^2/s^2 holds instead.
TEST(MieGruneisenEos, SoundSpeedIsFlooredInDeepExpansion) {
  EXPECT_NEAR(kAluminium.bulk_sound_speed_squared(1350.0, 0.0), 2745.76, 4 * kEps * 2745.76);
}

TEST(Eos, VariantDispatchAndValidation) {
  const Eos eos = kAluminium;
  EXPECT_EQ(grit::sph::reference_density(eos), 2700.0);
  const double p = std::visit([](const auto& model) { return model.pressure(2727.0, 0.0); }, eos);
  EXPECT_EQ(p, kAluminium.pressure(2727.0, 0.0));
  EXPECT_NO_THROW(grit::sph::validate(eos));
  EXPECT_THROW(grit::sph::validate(Eos{LinearEos{.reference_density = 2700.0, .bulk_modulus = -1.0}}),
               std::invalid_argument);
  MieGruneisenEos bad = kAluminium;
  bad.bulk_sound_speed = 0.0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

// The zero-pressure density holds a failed particle's density (sph/material_update.cpp): p must vanish
// there. The root is correctly rounded to a few ulps of rho0, and dp/drho ~ C0^2, so |p| stays under
// 1e-12 a0 (0.07 Pa); a wrong root is off by about C0^2 times its error (1e6 Pa and more).
TEST(MieGruneisenEos, PressureVanishesAtTheZeroPressureDensity) {
  const double a0 = kAluminium.a0();
  double previous = kAluminium.reference_density;
  for (const double e : {1e2, 1e4, 3e5, 1e6, 5e6}) {
    const double rho = kAluminium.zero_pressure_density(e);
    EXPECT_NEAR(kAluminium.pressure(rho, e), 0.0, 1e-12 * a0) << "e = " << e;
    EXPECT_LT(rho, previous) << "hotter material balances its thermal pressure by more expansion, e = " << e;
    previous = rho;
  }
  // Small x = Gamma0 e / C0^2 (0.0215 at 3e5 J/kg), from the quadratic:
  //   eta = -x + (1 + Gamma0/2) x^2 - (1 + Gamma0/2)(1 + Gamma0) x^3 + ...
  // The second-order term is 9.2e-4, the third 5.9e-5: 10 x^3 bounds what the expansion leaves out.
  const double e = 3e5, x = kAluminium.gruneisen_gamma * e / (5240.0 * 5240.0);
  const double second_order = -x + (1.0 + 0.5 * kAluminium.gruneisen_gamma) * x * x;
  EXPECT_NEAR(kAluminium.zero_pressure_density(e) / 2700.0 - 1.0, second_order, 10.0 * x * x * x);
  // Cold or cooled: rho0 (no expansion needed; p(rho0, e) = Gamma0 rho0 e <= 0).
  EXPECT_EQ(kAluminium.zero_pressure_density(0.0), 2700.0);
  EXPECT_EQ(kAluminium.zero_pressure_density(-1e4), 2700.0);
  constexpr LinearEos linear_eos{.reference_density = 2700.0, .bulk_modulus = 70e9};
  EXPECT_EQ(linear_eos.pressure(linear_eos.zero_pressure_density(1e6), 1e6), 0.0);
}

}  // namespace
