#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "sph/constitutive/damage.hpp"

namespace {

using grit::sph::JohnsonCookDamage;
using grit::sph::stress_triaxiality;

constexpr double kEps = std::numeric_limits<double>::epsilon();
// exp/log are within ~1 ulp; each failure strain is a handful of operations, and the cancellation in
// D1 + D2 exp(D3 sigma*) for Al (-0.77 + 1.24) amplifies relative errors by 1.24/0.47 < 3: 32 ulps.
constexpr double kRoundOff = 32 * kEps;

JohnsonCookDamage aluminium() {
  return {.D1 = -0.77, .D2 = 1.45, .D3 = -0.47, .D4 = 0.0, .D5 = 1.6, .reference_strain_rate = 1.0,
          .room_temperature = 293.0, .melt_temperature = 925.0};
}
JohnsonCookDamage copper() {
  return {.D1 = 0.54, .D2 = 4.89, .D3 = -3.03, .D4 = 0.014, .D5 = 1.12, .reference_strain_rate = 1.0,
          .room_temperature = 293.0, .melt_temperature = 1356.0};
}

// Al6061-T6 at sigma* = 1/3 (uniaxial tension): -0.77 + 1.45 exp(-0.47/3) = 0.469734061106216311 (30 digits);
// at sigma* = 0 (pure shear): -0.77 + 1.45 = 0.68.
TEST(JohnsonCookDamage, FailureStrainOfAluminiumMatchesHandValues) {
  const JohnsonCookDamage d = aluminium();
  EXPECT_NEAR(d.failure_strain(1.0 / 3.0, 1.0, 293.0), 0.469734061106216311, kRoundOff * 0.47);
  EXPECT_NEAR(d.failure_strain(0.0, 1.0, 293.0), 0.68, kRoundOff);
}

// Several unequal plastic increments at constant sigma* = 1/3: D = sum(depsp)/eps_f = 0.1/0.469734061106216311
// = 0.212886... Tolerance: kRoundOff for eps_f plus 1 ulp per addition (4 additions).
TEST(JohnsonCookDamage, ConstantTriaxialityPathAccumulatesStrainOverFailureStrain) {
  const JohnsonCookDamage d = aluminium();
  double damage = 0.0;
  for (const double depsp : {0.01, 0.035, 0.002, 0.043, 0.01}) damage += d.damage_increment(depsp, 1.0 / 3.0, 0.5, 250.0);
  const double expected = 0.1 / 0.469734061106216311;
  EXPECT_NEAR(damage, expected, (kRoundOff + 8 * kEps) * expected);
}

// Rate factor (Cu, D4 = 0.014): 1 + 0.014 ln 1000; temperature factor (Cu, D5 = 1.12) at T* = 0.5 (824.5 K): 1.56.
// Together with sigma* = 1/3: (0.54 + 4.89 exp(-1.01)) (1 + 0.014 ln 1000) 1.56 = 3.97097124799640735.
TEST(JohnsonCookDamage, RateAndTemperatureFactors) {
  const JohnsonCookDamage d = copper();
  const double base = 2.32103081010474903;  // 0.54 + 4.89 exp(-3.03/3)
  EXPECT_NEAR(d.failure_strain(1.0 / 3.0, 1.0, 293.0), base, kRoundOff * base);
  EXPECT_NEAR(d.failure_strain(1.0 / 3.0, 1e3, 293.0) / base, 1.0 + 0.014 * 6.90775527898213705, kRoundOff);
  EXPECT_NEAR(d.failure_strain(1.0 / 3.0, 1.0, 824.5) / base, 1.56, kRoundOff);
  EXPECT_NEAR(d.failure_strain(1.0 / 3.0, 1e3, 824.5), 3.97097124799640735, kRoundOff * 4.0);
  // Below the reference rate and below room temperature the factors are 1 (no log of < 1, no negative T*).
  EXPECT_NEAR(d.failure_strain(1.0 / 3.0, 1e-3, 100.0), base, kRoundOff * base);
  // Al: D5 = 1.6 at T* = 0.5 (609 K) gives 1.8 at sigma* = 0: 0.68 * 1.8 = 1.224.
  EXPECT_NEAR(aluminium().failure_strain(0.0, 1.0, 609.0), 1.224, kRoundOff * 1.224);
}

// Al's D1 < 0: the fit reaches zero at sigma* = ln(1.45/0.77)/0.47 = 1.34666 and is negative beyond, where the
// floor (default 0.01) holds. Below the crossing, at sigma* = 1.3, the fit -0.77 + 1.45 exp(-0.611) =
// 0.0170712951959697313 is above the floor and must come through unfloored; the cancellation leaves ~2 ulps
// of 0.787 as absolute error (3.5e-16), so the tolerance is 1e-15 absolute.
TEST(JohnsonCookDamage, FailureStrainIsFlooredAtHighTriaxiality) {
  JohnsonCookDamage d = aluminium();
  EXPECT_EQ(d.failure_strain(2.0, 1.0, 293.0), 0.01);
  EXPECT_EQ(d.failure_strain(1.3467, 1.0, 293.0), 0.01);
  EXPECT_NEAR(d.failure_strain(1.3, 1.0, 293.0), 0.0170712951959697313, 1e-15);
  EXPECT_DOUBLE_EQ(d.damage_increment(0.002, 5.0, 1.0, 293.0), 0.2);  // one division: within 4 ulps
  d.minimum_failure_strain = 0.05;
  EXPECT_EQ(d.failure_strain(2.0, 1.0, 293.0), 0.05);
}

// Beyond maximum_triaxiality the stress term is Rice-Tracey's exp(-3/2 (sigma* - max)) times the fit at max:
// continuous at max, positive everywhere (no floor reached), and the fit itself below max. Al at max = 1:
// eps_f(1) = -0.77 + 1.45 exp(-0.47) = 0.13627..., eps_f(2) = eps_f(1) exp(-1.5), eps_f(1.35) > 0 where the
// fit alone is 0.01 (floored). Each value is a few operations on O(1) numbers: 1e-15 relative.
TEST(JohnsonCookDamage, RiceTraceyContinuationBeyondTheFitsRange) {
  JohnsonCookDamage d = aluminium();
  d.maximum_triaxiality = 1.0;
  const double at_max = -0.77 + 1.45 * std::exp(-0.47);
  EXPECT_NEAR(d.failure_strain(1.0, 1.0, 293.0), at_max, 1e-15);
  EXPECT_NEAR(d.failure_strain(1.0 + 1e-9, 1.0, 293.0), at_max, 1e-9);  // continuous
  EXPECT_NEAR(d.failure_strain(2.0, 1.0, 293.0), at_max * std::exp(-1.5), 1e-15);
  EXPECT_NEAR(d.failure_strain(1.35, 1.0, 293.0), at_max * std::exp(-0.525), 1e-15);  // fit alone: the floor
  EXPECT_NEAR(d.failure_strain(0.5, 1.0, 293.0), -0.77 + 1.45 * std::exp(-0.235), 1e-15);  // the fit below
  // Far beyond, the exponential decays to the floor, never below it, never NaN.
  EXPECT_EQ(d.failure_strain(10.0, 1.0, 293.0), 0.01);
  EXPECT_EQ(d.failure_strain(1e300, 1.0, 293.0), 0.01);
  // Default (+inf): the fit everywhere, as before.
  EXPECT_EQ(aluminium().failure_strain(2.0, 1.0, 293.0), 0.01);
}

TEST(JohnsonCookDamage, ValidateRejectsARangeBeyondTheFitsZero) {
  JohnsonCookDamage d = aluminium();
  d.maximum_triaxiality = 1.0;
  EXPECT_NO_THROW(d.validate());
  d.maximum_triaxiality = 1.5;  // the fit is negative there: -0.77 + 1.45 exp(-0.705) < 0
  EXPECT_THROW(d.validate(), std::invalid_argument);
  d.maximum_triaxiality = -0.5;  // below the cutoff
  EXPECT_THROW(d.validate(), std::invalid_argument);
  d.maximum_triaxiality = std::nan("");
  EXPECT_THROW(d.validate(), std::invalid_argument);
}

// Bao-Wierzbicki cutoff: no damage at sigma* <= -1/3, damage just above it.
TEST(JohnsonCookDamage, NoDamageBelowTriaxialityCutoff) {
  const JohnsonCookDamage d = aluminium();
  EXPECT_EQ(d.damage_increment(0.1, -0.5, 1.0, 293.0), 0.0);
  EXPECT_EQ(d.damage_increment(0.1, -1.0 / 3.0, 1.0, 293.0), 0.0);
  EXPECT_GT(d.damage_increment(0.1, -0.3, 1.0, 293.0), 0.0);
  // At sigma* = -0.3: eps_f = -0.77 + 1.45 exp(0.141) = 0.899565739577878965 (30 digits), dD = 0.1 / eps_f.
  EXPECT_NEAR(d.damage_increment(0.1, -0.3, 1.0, 293.0), 0.1 / 0.899565739577878965, kRoundOff * 0.12);
}

// sigma* = -p/sigma_eq; sigma_eq = 0 gives 0 (no NaN), and the increment is then finite.
TEST(JohnsonCookDamage, TriaxialityIsFiniteAtZeroEquivalentStress) {
  EXPECT_EQ(stress_triaxiality(-100e6, 300e6), 1.0 / 3.0);
  EXPECT_EQ(stress_triaxiality(2e9, 0.0), 0.0);
  const JohnsonCookDamage d = aluminium();
  const double dd = d.damage_increment(0.0, stress_triaxiality(-1e9, 0.0), 1.0, 293.0);
  EXPECT_EQ(dd, 0.0);
  EXPECT_TRUE(std::isfinite(d.damage_increment(1e-3, stress_triaxiality(-1e9, 0.0), 0.0, 293.0)));
  // Huge triaxiality (near-hydrostatic tension): exp underflows to 0, floor applies, no NaN.
  EXPECT_EQ(d.failure_strain(stress_triaxiality(-1e9, 1e-300), 1.0, 293.0), 0.01);
}

TEST(JohnsonCookDamage, FailedStateHelpers) {
  EXPECT_FALSE(grit::sph::has_failed(0.999));
  EXPECT_TRUE(grit::sph::has_failed(1.0));
  EXPECT_EQ(grit::sph::failed_pressure(-5e8), 0.0);
  EXPECT_EQ(grit::sph::failed_pressure(5e8), 5e8);
}

TEST(JohnsonCookDamage, ValidateRejectsBadParameters) {
  JohnsonCookDamage d = aluminium();
  EXPECT_NO_THROW(d.validate());
  d.minimum_failure_strain = 0.0;
  EXPECT_THROW(d.validate(), std::invalid_argument);
  d = aluminium();
  d.melt_temperature = 0.0;  // D5 != 0 needs Tm > Tr
  EXPECT_THROW(d.validate(), std::invalid_argument);
  d = aluminium();
  d.triaxiality_cutoff = std::nan("");
  EXPECT_THROW(d.validate(), std::invalid_argument);
  d.triaxiality_cutoff = -std::numeric_limits<double>::infinity();  // cutoff off
  EXPECT_NO_THROW(d.validate());
}

}  // namespace
