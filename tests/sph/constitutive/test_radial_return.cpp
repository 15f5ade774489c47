#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Core>

#include "sph/constitutive/flow_stress.hpp"
#include "sph/constitutive/materials.hpp"
#include "sph/constitutive/jaumann.hpp"
#include "sph/constitutive/radial_return.hpp"

namespace {

using Eigen::Matrix3d;
using grit::sph::JohnsonCookFlow;
using grit::sph::PlasticReturn;
using grit::sph::radial_return;
using grit::sph::von_mises;
using RateLaw = JohnsonCookFlow::RateLaw;
using RateMeasure = JohnsonCookFlow::RateMeasure;

constexpr double kEps = std::numeric_limits<double>::epsilon();
const double kShearModulus = grit::sph::al6061_t6().elastic.shear_modulus();  // Al6061-T6, E/(2(1+nu)), 25.9 GPa

// Al6061-T6's preset flow (sph/constitutive/materials.cpp) with every term on.
JohnsonCookFlow aluminium() {
  JohnsonCookFlow flow = grit::sph::al6061_t6().flow;
  flow.strain_hardening = true;
  flow.rate_law = RateLaw::johnson_cook;
  flow.thermal_softening = true;
  return flow;
}

Matrix3d random_deviator(std::mt19937_64& rng, double equivalent_stress) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Matrix3d a;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a(i, j) = u(rng);
  Matrix3d s = grit::sph::deviator(0.5 * (a + a.transpose()));
  return s * (equivalent_stress / von_mises(s));
}

// Uniaxial strain, edot = diag(r, 0, 0), integrated in 2000 increments through the Jaumann update and the
// return. Closed form: the deviatoric strain stays on one ray, so radial return is exact for this path
// whatever the step (the scalar update q_{k+1} = q_k + 3G d(eps_eq) - 3G d(epsp) telescopes). With
// eps_eq = (2/3)|eps_xx| the state satisfies q = 3G (eps_eq - epsp) and, once yielded, q = sigma_y(epsp):
// epsp solves eps_eq - epsp - sigma_y(epsp)/(3G) = 0, solved here by plain bisection with an independent
// hand-written JC law. Tolerance 1e-10 relative: each of the N = 2000 steps adds a few ulps (an add, a
// scale) plus the solver's 1e-12 relative error in depsp, so the accumulated error is below
// N * 8 eps + 1e-12 ~ 5e-12; 1e-10 leaves a 20x margin. A wrong return (e.g. explicit or wrong 3G) is off by
// far more than that (the explicit return lags by the hardening over one step, H depsp / sigma_y ~ 2e-5 here).
void check_uniaxial_strain_path(double axial_rate) {
  const JohnsonCookFlow flow = aluminium();
  const double g = kShearModulus;
  const double dt = 5e-8;
  const int steps = 2000;  // |eps_xx| = 2000 * |r| dt = 0.1 at |r| = 1e3 s^-1
  const double temperature = 400.0;  // T* = 107/632, a thermal factor < 1 that stays fixed on this path
  const Matrix3d strain_rate = Eigen::Vector3d(axial_rate, 0.0, 0.0).asDiagonal();
  const double rate = grit::sph::equivalent_strain_rate(strain_rate);
  ASSERT_NEAR(rate, 2.0 / 3.0 * std::abs(axial_rate), 4 * kEps * std::abs(axial_rate));

  // Independent flow law: (A + B x^n)(1 + C ln(rate))(1 - T*^m), rate > epsdot0 = 1 here.
  const double factor = (1.0 + 0.002 * std::log(rate)) * (1.0 - std::pow((temperature - 293.0) / (925.0 - 293.0), 1.34));
  auto sigma_y = [&](double x) { return (324e6 + 114e6 * std::pow(x, 0.42)) * factor; };
  auto closed_form_plastic_strain = [&](double eps_eq) {
    if (3.0 * g * eps_eq <= sigma_y(0.0)) return 0.0;
    double lo = 0.0, hi = eps_eq;  // residual > 0 at lo, < 0 at hi
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (eps_eq - mid - sigma_y(mid) / (3.0 * g) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };

  Matrix3d s = Matrix3d::Zero();
  double plastic_strain = 0.0;
  int checked_plastic = 0;
  for (int k = 1; k <= steps; ++k) {
    grit::sph::update_deviatoric_stress(s, strain_rate, Matrix3d::Zero(), g, dt);
    const PlasticReturn r = radial_return(s, plastic_strain, rate, temperature, flow, g);
    plastic_strain += r.plastic_strain_increment;
    if (k % 100 == 0) {
      const double eps_eq = 2.0 / 3.0 * std::abs(axial_rate) * dt * k;
      const double epsp = closed_form_plastic_strain(eps_eq);
      const double q = 3.0 * g * (eps_eq - epsp);
      EXPECT_NEAR(von_mises(s), q, 1e-10 * q) << "step " << k;
      if (epsp > 0.0) {
        ++checked_plastic;
        EXPECT_NEAR(plastic_strain, epsp, 1e-10 * epsp) << "step " << k;
        EXPECT_NEAR(von_mises(s), sigma_y(epsp), 1e-10 * q) << "step " << k;
      } else {
        EXPECT_EQ(plastic_strain, 0.0) << "step " << k;
      }
      // The deviator stays uniaxial: s = s_xx diag(1, -1/2, -1/2), sign of the strain.
      EXPECT_NEAR(s(1, 1), -0.5 * s(0, 0), 8 * kEps * std::abs(s(0, 0)));
      EXPECT_GT(s(0, 0) * axial_rate, 0.0);
    }
  }
  EXPECT_GE(checked_plastic, 15);  // yield at eps_xx ~ 5e-3, so most samples are plastic
}

TEST(RadialReturn, UniaxialStrainInTensionFollowsClosedFormFlowCurve) { check_uniaxial_strain_path(1e3); }
TEST(RadialReturn, UniaxialStrainInCompressionFollowsClosedFormFlowCurve) { check_uniaxial_strain_path(-1e3); }

// The returned deviator lies on the yield surface: von_mises(s) = sigma_y(epsp + depsp) to round-off (8 ulps: a
// norm, a sqrt and a scaling), s keeps its direction, and the consistency equation q - 3G depsp = sigma_y holds
// to the solver tolerance: |residual| <= (3G + H) 1e-12 depsp + 8 eps q (round-off of q - 3G d - sigma_y).
TEST(RadialReturn, ReturnedStressLiesOnYieldSurface) {
  const JohnsonCookFlow flow = aluminium();
  std::mt19937_64 rng(12345);
  for (const double epsp : {0.0, 1e-6, 0.05, 1.0}) {
    for (const double overstress : {1.0 + 1e-9, 1.001, 1.5, 10.0, 1000.0}) {
      for (const double temperature : {293.0, 700.0}) {
        const double rate = 3e4;
        const double q_trial = overstress * flow.flow_stress(epsp, rate, temperature);
        const Matrix3d trial = random_deviator(rng, q_trial);
        Matrix3d s = trial;
        const PlasticReturn r = radial_return(s, epsp, rate, temperature, flow, kShearModulus);
        ASSERT_TRUE(r.yielded);
        ASSERT_GT(r.plastic_strain_increment, 0.0);
        const double q = von_mises(s);
        EXPECT_NEAR(q, r.flow_stress, 8 * kEps * q);
        EXPECT_EQ(r.flow_stress, flow.flow_stress(epsp + r.plastic_strain_increment, rate, temperature));
        EXPECT_LE((s - trial * (r.flow_stress / q_trial)).norm(), 8 * kEps * q);
        const double slope = flow.hardening_slope(epsp + r.plastic_strain_increment, rate, temperature);
        const double residual = q_trial - 3.0 * kShearModulus * r.plastic_strain_increment - r.flow_stress;
        EXPECT_LE(std::abs(residual),
                  (3.0 * kShearModulus + slope) * 1e-12 * r.plastic_strain_increment + 8 * kEps * q_trial)
            << "epsp " << epsp << " overstress " << overstress;
      }
    }
  }
}

// Below the yield surface the trial state is returned bit for bit.
TEST(RadialReturn, ElasticTrialIsUntouched) {
  const JohnsonCookFlow flow = aluminium();
  std::mt19937_64 rng(7);
  const Matrix3d trial = random_deviator(rng, 0.99 * 324e6);
  Matrix3d s = trial;
  const PlasticReturn r = radial_return(s, 0.0, 0.0, 293.0, flow, kShearModulus);
  EXPECT_FALSE(r.yielded);
  EXPECT_EQ(r.plastic_strain_increment, 0.0);
  EXPECT_EQ(r.flow_stress, 324e6);
  EXPECT_TRUE((s.array() == trial.array()).all());
}

// Perfectly plastic: depsp = (q - A)/(3G) in one step, exactly, and q_new = A.
TEST(RadialReturn, PerfectlyPlasticIsExactInOneStep) {
  JohnsonCookFlow flow = aluminium();
  flow.strain_hardening = false;
  flow.rate_law = RateLaw::none;
  flow.thermal_softening = false;
  std::mt19937_64 rng(3);
  const double q_trial = 500e6;
  Matrix3d s = random_deviator(rng, q_trial);
  const double q0 = von_mises(s);
  const PlasticReturn r = radial_return(s, 0.3, 0.0, 293.0, flow, kShearModulus);
  EXPECT_TRUE(r.yielded);
  EXPECT_EQ(r.flow_stress, 324e6);
  EXPECT_NEAR(r.plastic_strain_increment, (q0 - 324e6) / (3.0 * kShearModulus), 2 * kEps * 2.3e-3);
  EXPECT_NEAR(von_mises(s), 324e6, 8 * kEps * 324e6);
}

// Rate and temperature scale the returned stress by exactly their factors (perfectly plastic, so the
// hardening part is A at any depsp): JC at 1e3 s^-1, 1 + 0.002 ln 1000 = 1.01381551055796427; T* = 0.5,
// 1 - 0.5^1.34 = 0.604979344068311422 (hand values). Tolerance 16 ulps: log/pow plus the return's scaling.
TEST(RadialReturn, RateAndThermalTermsScaleReturnedStressByTheirFactor) {
  JohnsonCookFlow flow = aluminium();
  flow.strain_hardening = false;
  std::mt19937_64 rng(11);
  const Matrix3d trial = random_deviator(rng, 2e9);
  Matrix3d fast = trial;
  const PlasticReturn r_fast = radial_return(fast, 0.0, 1e3, 293.0, flow, kShearModulus);
  EXPECT_NEAR(von_mises(fast), 324e6 * 1.01381551055796427, 16 * kEps * 3.3e8);
  Matrix3d hot = trial;
  const PlasticReturn r_hot = radial_return(hot, 0.0, 1.0, 609.0, flow, kShearModulus);
  EXPECT_NEAR(von_mises(hot), 324e6 * 0.604979344068311422, 16 * kEps * 2e8);
  EXPECT_GT(r_hot.plastic_strain_increment, r_fast.plastic_strain_increment);

  // With hardening the factors multiply the hardened stress at the new plastic strain (independent law).
  flow.strain_hardening = true;
  Matrix3d s = trial;
  const PlasticReturn r = radial_return(s, 0.02, 1e3, 609.0, flow, kShearModulus);
  const double expected = (324e6 + 114e6 * std::pow(0.02 + r.plastic_strain_increment, 0.42)) *
                          1.01381551055796427 * 0.604979344068311422;
  EXPECT_NEAR(von_mises(s), expected, 16 * kEps * expected);
}

// Edge cases: start at epsp = 0 with n < 1 (infinite slope), and molten material (sigma_y = 0).
TEST(RadialReturn, InfiniteInitialSlopeAndZeroStrengthDoNotBreak) {
  JohnsonCookFlow flow = aluminium();
  flow.A = 0.0;  // pure power law: the root sits where the slope is steepest
  std::mt19937_64 rng(5);
  Matrix3d s = random_deviator(rng, 1e6);
  PlasticReturn r = radial_return(s, 0.0, 0.0, 293.0, flow, kShearModulus);
  EXPECT_TRUE(r.yielded);
  EXPECT_TRUE(std::isfinite(r.plastic_strain_increment));
  EXPECT_GT(r.plastic_strain_increment, 0.0);
  EXPECT_NEAR(von_mises(s), 114e6 * std::pow(r.plastic_strain_increment, 0.42), 16 * kEps * 1e6);
  // Consistency to the solver bound (3G + H) 1e-12 depsp + 8 eps q, as in ReturnedStressLiesOnYieldSurface.
  const double slope = flow.hardening_slope(r.plastic_strain_increment, 0.0, 293.0);
  EXPECT_NEAR(1e6 - 3.0 * kShearModulus * r.plastic_strain_increment, von_mises(s),
              (3.0 * kShearModulus + slope) * 1e-12 * r.plastic_strain_increment + 8 * kEps * 1e6);

  flow = aluminium();
  Matrix3d molten = random_deviator(rng, 1e8);
  r = radial_return(molten, 0.1, 0.0, 2000.0, flow, kShearModulus);
  EXPECT_TRUE(r.yielded);
  EXPECT_EQ(r.flow_stress, 0.0);
  EXPECT_EQ(molten.norm(), 0.0);
  EXPECT_NEAR(r.plastic_strain_increment, 1e8 / (3.0 * kShearModulus), 8 * kEps * 1.3e-3);
}

// --- The plastic strain rate as the rate measure (Johnson & Cook's definition). ---

// The root of q - 3G d = sigma_y(epsp + d, d / dt) by plain bisection on [0, q / 3G]: an independent
// solver for the return's Newton iteration.
double bisected_increment(double q, double epsp, double dt, double temperature, const JohnsonCookFlow& flow) {
  double lo = 0.0, hi = q / (3.0 * kShearModulus);
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    const double f = q - 3.0 * kShearModulus * mid - flow.flow_stress(epsp + mid, mid / dt, temperature);
    (f > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// With the plastic rate the yield test reads the static surface, and the return lands on
// sigma_y(epsp + d, d / dt), the root an independent bisection finds: JC and Cowper-Symonds, with
// hardening and heat. Tolerance: the solver's relative 1e-12 on d (the residual's slope is 3G + H + the
// rate term's, within 10 (3G) here), plus the scaling's ulps.
TEST(RadialReturnPlasticRate, LandsOnTheRateDependentSurfaceAtItsOwnRate) {
  std::mt19937_64 rng(17);
  for (const RateLaw law : {RateLaw::johnson_cook, RateLaw::cowper_symonds}) {
    JohnsonCookFlow flow = aluminium();
    flow.rate_law = law;
    flow.C = 0.05;  // a rate effect larger than the alloy's, so that a wrong rate shows
    flow.rate_measure = RateMeasure::plastic;
    for (const double dt : {1e-9, 1e-7}) {
      for (const double q_trial : {340e6, 600e6, 2e9}) {
        Matrix3d s = random_deviator(rng, q_trial);
        const double q = von_mises(s);
        const PlasticReturn r = radial_return(s, 0.05, 1e9, 400.0, flow, kShearModulus, 1.0, dt);
        ASSERT_TRUE(r.yielded);
        const double d = bisected_increment(q, 0.05, dt, 400.0, flow);
        EXPECT_NEAR(r.plastic_strain_increment, d, 1e-11 * d) << "dt " << dt << " q " << q_trial;
        const double expected = flow.flow_stress(0.05 + r.plastic_strain_increment, r.plastic_strain_increment / dt, 400.0);
        EXPECT_NEAR(von_mises(s), expected, 16 * kEps * expected);
        EXPECT_NEAR(r.flow_stress, expected, 8 * kEps * expected);
      }
    }
  }
}

// The static surface decides yield: a trial between sigma_y(epsp) and sigma_y at the total rate given
// yields under the plastic measure and not under the total one; below the static surface neither does.
TEST(RadialReturnPlasticRate, YieldTestReadsTheStaticSurface) {
  JohnsonCookFlow flow = aluminium();
  flow.thermal_softening = false;
  const double static_yield = flow.flow_stress(0.1, 0.0, 293.0);
  const double rate = 1e5;
  const double dynamic_yield = flow.flow_stress(0.1, rate, 293.0);
  ASSERT_GT(dynamic_yield, static_yield * (1.0 + 1e-3));
  std::mt19937_64 rng(23);
  const Matrix3d between = random_deviator(rng, 0.5 * (static_yield + dynamic_yield));
  Matrix3d total = between, plastic = between;
  EXPECT_FALSE(radial_return(total, 0.1, rate, 293.0, flow, kShearModulus).yielded);
  flow.rate_measure = RateMeasure::plastic;
  EXPECT_TRUE(radial_return(plastic, 0.1, rate, 293.0, flow, kShearModulus, 1.0, 1e-8).yielded);
  Matrix3d below = random_deviator(rng, 0.999 * static_yield);
  const Matrix3d before = below;
  EXPECT_FALSE(radial_return(below, 0.1, rate, 293.0, flow, kShearModulus, 1.0, 1e-8).yielded);
  EXPECT_EQ(below, before);
}

// Steady shear at a constant rate: the elastic rate dies out, the plastic rate becomes the total
// equivalent rate gamma_dot / sqrt(3), and the flow stress A (1 + C ln(rate)) of both measures (perfectly
// plastic, so the steady state is that value exactly; the transient relaxes geometrically).
TEST(RadialReturnPlasticRate, SteadyShearFlowsAtTheTotalRate) {
  JohnsonCookFlow flow = aluminium();
  flow.strain_hardening = false;
  flow.thermal_softening = false;
  flow.C = 0.05;
  flow.rate_measure = RateMeasure::plastic;
  const double shear_rate = 2e4, dt = 1e-8;
  const double equivalent_rate = shear_rate / std::sqrt(3.0);
  Matrix3d s = Matrix3d::Zero();
  double epsp = 0.0, first_yield = -1.0;
  for (int step = 0; step < 4000; ++step) {
    s(0, 1) += kShearModulus * shear_rate * dt;  // 2 G dt D_xy, D_xy = gamma_dot / 2
    s(1, 0) = s(0, 1);
    const PlasticReturn r = radial_return(s, epsp, equivalent_rate, 293.0, flow, kShearModulus, 1.0, dt);
    epsp += r.plastic_strain_increment;
    if (r.yielded && first_yield < 0.0) first_yield = von_mises(s);
  }
  const double steady = 324e6 * (1.0 + 0.05 * std::log(equivalent_rate));
  EXPECT_NEAR(von_mises(s), steady, 1e-9 * steady);
  // The first yield is at the static surface (within one step's elastic increment), not the dynamic one.
  EXPECT_LT(first_yield, 324e6 + 3.0 * kShearModulus * equivalent_rate * dt);
}

// Without a rate effect the two measures are the same return (to the solvers' tolerance).
TEST(RadialReturnPlasticRate, WithoutRateEffectMatchesTheTotalMeasure) {
  std::mt19937_64 rng(29);
  for (const RateLaw law : {RateLaw::none, RateLaw::johnson_cook}) {
    JohnsonCookFlow flow = aluminium();
    flow.rate_law = law;
    flow.C = 0.0;
    for (int k = 0; k < 20; ++k) {
      const Matrix3d trial = random_deviator(rng, 330e6 + 1e8 * k);
      Matrix3d total = trial, plastic = trial;
      const PlasticReturn a = radial_return(total, 0.02, 1e4, 350.0, flow, kShearModulus);
      JohnsonCookFlow viscoplastic = flow;
      viscoplastic.rate_measure = RateMeasure::plastic;
      const PlasticReturn b = radial_return(plastic, 0.02, 1e4, 350.0, viscoplastic, kShearModulus, 1.0, 1e-8);
      ASSERT_EQ(a.yielded, b.yielded);
      EXPECT_NEAR(a.plastic_strain_increment, b.plastic_strain_increment, 1e-11 * a.plastic_strain_increment);
      EXPECT_NEAR(von_mises(total), von_mises(plastic), 16 * kEps * von_mises(total));
    }
  }
}

// Without a time step the plastic measure has no rate to read: the static surface, with hardening,
// exactly the total-measure return at rate 0.
TEST(RadialReturnPlasticRate, WithoutATimeStepReadsTheStaticSurface) {
  std::mt19937_64 rng(31);
  JohnsonCookFlow flow = aluminium();
  JohnsonCookFlow viscoplastic = flow;
  viscoplastic.rate_measure = RateMeasure::plastic;
  const Matrix3d trial = random_deviator(rng, 700e6);
  Matrix3d a = trial, b = trial;
  const PlasticReturn ra = radial_return(a, 0.02, 0.0, 350.0, flow, kShearModulus);
  const PlasticReturn rb = radial_return(b, 0.02, 1e6, 350.0, viscoplastic, kShearModulus);
  EXPECT_EQ(ra.plastic_strain_increment, rb.plastic_strain_increment);
  EXPECT_EQ(a, b);
}

}  // namespace
