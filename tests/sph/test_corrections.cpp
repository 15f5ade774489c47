// Patch tests of the accuracy corrections on an irregular cloud (jittered lattice, unequal
// masses and densities): kernel gradient correction reproduces the gradient of a linear field,
// and MLS re-initialisation reproduces a linear density field. Both are exact in exact
// arithmetic; the tolerances are round-off amplified by the conditioning of the small matrices.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <random>

#include "models.hpp"
#include "sph/constitutive/materials.hpp"
#include "sph/kernel_correction.hpp"
#include "sph/material_update.hpp"
#include "sph/mls_density.hpp"
#include "sph/pair_terms.hpp"

using namespace grit::sph;

namespace {

template <int D>
Particles<D> irregular_cloud(double dx, unsigned seed) {
  Particles<D> p = lattice_block<D>(Vec<D>::Zero(), Vec<D>::Constant(D == 2 ? 20 * dx : 9 * dx), dx, 1000.0);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int d = 0; d < D; ++d) p.position[i][d] += 0.2 * dx * u(rng);
    p.density[i] *= 1.0 + 0.1 * u(rng);
    p.mass[i] *= 1.0 + 0.1 * u(rng);
  }
  return p;
}

template <int D>
void kgc_reproduces_linear_gradient(KernelType kernel) {
  const double dx = 1e-3;
  auto model = test_models::elastic_model(1000.0, 1e9, 0.3, dx);
  model.numerics.kernel = kernel;
  Particles<D> p = irregular_cloud<D>(dx, 11);
  NeighbourGrid<D> grid;
  const double h = model.numerics.smoothing_length();
  grid.build(p.position, 2.0 * h);
  Array<Mat<D>> B;
  const std::size_t fallbacks = compute_gradient_correction(p, grid, model.numerics, B);
  EXPECT_LT(fallbacks, p.size() / 20) << "only corner particles may fall back";

  Vec<D> slope;
  for (int d = 0; d < D; ++d) slope[d] = 3.0 - 1.7 * d;
  auto f = [&](const Vec<D>& x) { return 2.5 + slope.dot(x); };
  std::size_t checked = 0;
  with_kernel<D>(kernel, [&](auto k) {
    using K = decltype(k);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (B[i] == Mat<D>::Identity()) continue;  // a fallback particle uses the plain gradient
      Vec<D> grad = Vec<D>::Zero();
      for (Index j : grid.neighbours(i)) {
        const Vec<D> xij = p.position[i] - p.position[j];
        const double r = xij.norm();
        // The weights of sph/kernel_correction.hpp: m_j / rho_i (the adjoint of the sigma/rho^2 pair).
        grad += p.mass[j] / p.density[i] * (f(p.position[j]) - f(p.position[i])) *
                (B[i] * (K::derivative(r, h) / r * xij));
      }
      ASSERT_LT((grad - slope).norm(), 1e-10 * slope.norm()) << "particle " << i;
      ++checked;
    }
  });
  EXPECT_GT(checked, p.size() / 2);
}

// The velocity gradient of the rate pass is exact for a linear velocity field with KGC, and the
// continuity equation gives drho/dt = -rho tr(L).
template <int D>
void velocity_gradient_exact_for_linear_field() {
  const double dx = 1e-3;
  auto model = test_models::elastic_model(1000.0, 1e9, 0.3, dx);
  model.effects.kernel_gradient_correction = true;
  Particles<D> p = irregular_cloud<D>(dx, 5);
  p.gradient_correction.resize(p.size());
  p.velocity_gradient.resize(p.size());
  p.deviatoric_stress.assign(p.size(), Mat<D>::Zero());  // the model has elasticity: the pass reads it
  Mat<D> G;
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) G(a, b) = 100.0 * (a + 1) - 37.0 * b * b;
  const Vec<D> v0 = Vec<D>::Constant(3.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.velocity[i] = v0 + G * p.position[i];
    p.acceleration[i].setZero();
  }
  NeighbourGrid<D> grid;
  grid.build(p.position, 2.0 * model.numerics.smoothing_length());
  compute_gradient_correction(p, grid, model.numerics, p.gradient_correction);
  compute_continuum_rates(p, grid, pair_settings<D>(model), 1e-9, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.gradient_correction[i] == Mat<D>::Identity()) continue;
    ASSERT_LT((p.velocity_gradient[i] - G).norm(), 1e-10 * G.norm()) << "particle " << i;
    ASSERT_NEAR(p.density_rate[i], -p.density[i] * G.trace(), 1e-10 * p.density[i] * G.norm());
  }
}

template <int D>
void mls_reproduces_linear_density(KernelType kernel) {
  const double dx = 1e-3;
  auto model = test_models::elastic_model(1000.0, 1e9, 0.3, dx);
  model.numerics.kernel = kernel;
  Particles<D> p = irregular_cloud<D>(dx, 3);
  Vec<D> slope;
  for (int d = 0; d < D; ++d) slope[d] = 2e4 * (d + 1);  // 2% to 6% change per mm
  auto rho = [&](const Vec<D>& x) { return 1000.0 + slope.dot(x); };
  // Each particle keeps its own (random) volume; its mass is what the linear field puts there.
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double volume = p.mass[i] / p.density[i];
    p.density[i] = rho(p.position[i]);
    p.mass[i] = p.density[i] * volume;
  }
  NeighbourGrid<D> grid;
  grid.build(p.position, 2.0 * model.numerics.smoothing_length());
  std::vector<double> scratch;
  const std::size_t fallbacks = reinitialise_density_mls(p, grid, model.numerics, scratch);
  EXPECT_EQ(fallbacks, 0u) << "every particle of a filled block has a well-posed MLS system";
  for (std::size_t i = 0; i < p.size(); ++i)
    ASSERT_NEAR(p.density[i], rho(p.position[i]), 1e-10 * 1000.0) << "particle " << i;
}

}  // namespace

TEST(KernelGradientCorrection, LinearFieldGradientExact2DCubic) { kgc_reproduces_linear_gradient<2>(KernelType::cubic_spline); }
TEST(KernelGradientCorrection, LinearFieldGradientExact2DWendland) { kgc_reproduces_linear_gradient<2>(KernelType::wendland_c2); }
TEST(KernelGradientCorrection, LinearFieldGradientExact3DCubic) { kgc_reproduces_linear_gradient<3>(KernelType::cubic_spline); }
TEST(KernelGradientCorrection, LinearFieldGradientExact3DWendland) { kgc_reproduces_linear_gradient<3>(KernelType::wendland_c2); }
TEST(KernelGradientCorrection, VelocityGradientAndContinuityExact2D) { velocity_gradient_exact_for_linear_field<2>(); }
TEST(KernelGradientCorrection, VelocityGradientAndContinuityExact3D) { velocity_gradient_exact_for_linear_field<3>(); }

// An isolated particle, or one with a single neighbour, has a singular correction matrix and must
// fall back to B = I rather than produce inf or NaN.
TEST(KernelGradientCorrection, IllConditionedFallsBackToIdentity) {
  auto model = test_models::elastic_model(1000.0, 1e9, 0.3, 1e-3);
  Particles<2> p;
  p.add(Vec<2>(0, 0), Vec<2>::Zero(), 1e-3, 1000.0);
  p.add(Vec<2>(1e-3, 0), Vec<2>::Zero(), 1e-3, 1000.0);
  p.add(Vec<2>(1.0, 1.0), Vec<2>::Zero(), 1e-3, 1000.0);  // isolated
  NeighbourGrid<2> grid;
  grid.build(p.position, 2.0 * model.numerics.smoothing_length());
  Array<Mat<2>> B;
  EXPECT_EQ(compute_gradient_correction(p, grid, model.numerics, B), 3u);
  for (const auto& b : B) EXPECT_EQ(b, Mat<2>::Identity());
}

// A flange one particle thick (a 3D lattice sheet, jittered across by +-0.2 dx): its support is full
// along the sheet and nearly empty across it, so M's normal eigenvalue is a few hundredths while the
// whole-matrix guards (fill and conditioning) pass on most of its particles. B must act as the plain gradient across the sheet
// (B n = n) and stay bounded, not amplify the normal gradient by 1/lambda, and still correct the
// in-plane gradient: a linear field in the sheet's plane is reproduced exactly.
TEST(KernelGradientCorrection, ASheetOneParticleThickTakesThePlainGradientAcrossIt) {
  const double dx = 1e-3;
  auto model = test_models::elastic_model(1000.0, 1e9, 0.3, dx);
  model.numerics.kgc_min_direction_fill = 0.1;
  Particles<3> p = lattice_block<3>(Vec<3>::Zero(), Vec<3>(11 * dx, dx, 11 * dx), dx, 1000.0);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) p.position[i][1] += 0.2 * dx * u(rng);
  NeighbourGrid<3> grid;
  const double h = model.numerics.smoothing_length();
  grid.build(p.position, 2.0 * h);
  Array<Mat<3>> B;
  compute_gradient_correction(p, grid, model.numerics, B);
  const Vec<3> n(0, 1, 0);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<3> xi = p.position[i];
    if (std::min({xi[0], xi[2], 11 * dx - xi[0], 11 * dx - xi[2]}) < 2.0 * h) continue;  // full in-plane support
    // The matrix the guards see: its normal eigenvalue is small, and the whole-matrix guards pass.
    Mat<3> M = Mat<3>::Zero();
    for (Index j : grid.neighbours(i)) {
      const Vec<3> xji = p.position[j] - xi;
      M += p.mass[j] / p.density[i] * (-gradient_factor<CubicSpline<3>>(xji.squaredNorm(), h)) * xji * xji.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Mat<3>> eigen(M);
    ASSERT_LT(eigen.eigenvalues().minCoeff(), model.numerics.kgc_min_direction_fill) << "the case must be a thin sheet";
    ASSERT_GE(M.trace() / 3, model.numerics.kgc_min_fill) << "and pass the whole-matrix fill guard";
    if (M.determinant() / std::pow(M.trace() / 3, 3) < model.numerics.kgc_min_conditioning) {
      EXPECT_EQ(B[i], Mat<3>::Identity()) << "the whole-matrix fallback";
      continue;
    }
    // Across the sheet (along M's weak eigenvector) B is the identity; nowhere does it amplify more
    // than 1 / kgc_min_direction_fill.
    const Vec<3> weak = eigen.eigenvectors().col(0);
    EXPECT_LT((B[i] * weak - weak).norm(), 1e-12) << "particle " << i;
    EXPECT_LE(B[i].operatorNorm(), 1.0 / model.numerics.kgc_min_direction_fill + 1e-12) << "particle " << i;
    EXPECT_GT(std::abs(weak.dot(n)), 0.9) << "the weak direction is the sheet's normal";
    // Along the sheet, M^-1: B M e = e for the other two eigenvectors.
    for (int k = 1; k < 3; ++k) {
      const Vec<3> e = eigen.eigenvectors().col(k);
      EXPECT_LT((B[i] * (M * e) - e).norm(), 1e-10) << "particle " << i;
    }
    ++checked;
  }
  EXPECT_GT(checked, 10u);
  // Off (the default), the same sheet keeps M^-1 and its amplification across it.
  model.numerics.kgc_min_direction_fill = 0.0;
  Array<Mat<3>> plain;
  compute_gradient_correction(p, grid, model.numerics, plain);
  double largest = 0.0;
  for (const Mat<3>& b : plain) largest = std::max(largest, b.operatorNorm());
  EXPECT_GT(largest, 1.0 / 0.1) << "what the option removes";
}

TEST(MlsDensity, LinearDensityExact2DCubic) { mls_reproduces_linear_density<2>(KernelType::cubic_spline); }
TEST(MlsDensity, LinearDensityExact2DWendland) { mls_reproduces_linear_density<2>(KernelType::wendland_c2); }
TEST(MlsDensity, LinearDensityExact3DCubic) { mls_reproduces_linear_density<3>(KernelType::cubic_spline); }

// Too few neighbours for the linear MLS system: Shepard keeps a uniform density exactly.
TEST(MlsDensity, ShepardFallbackKeepsUniformDensity) {
  auto model = test_models::elastic_model(1000.0, 1e9, 0.3, 1e-3);
  Particles<2> p;
  p.add(Vec<2>(0, 0), Vec<2>::Zero(), 1e-3, 1000.0);
  p.add(Vec<2>(1e-3, 0), Vec<2>::Zero(), 1e-3, 1000.0);
  NeighbourGrid<2> grid;
  grid.build(p.position, 2.0 * model.numerics.smoothing_length());
  std::vector<double> scratch;
  EXPECT_EQ(reinitialise_density_mls(p, grid, model.numerics, scratch), 2u);
  EXPECT_NEAR(p.density[0], 1000.0, 1e-9);
  EXPECT_NEAR(p.density[1], 1000.0, 1e-9);
}

// Failed and intact particles are separate phases (the damage cascade, docs/validation.md section 1):
// next to a failed region dilated to 0.9 rho0, the intact particles must keep rho0, and the failed ones
// their 0.9 rho0. Each phase holds a uniform density, which MLS (or Shepard at a sparse edge)
// reproduces exactly within its own phase; summing across the interface would mix the two (a step is
// not linear) and put the intact edge in tension, p = K (rho/rho0 - 1), without any work done.
// Tolerance: round-off of sums of ~30 terms of O(1): 1e-12 relative.
TEST(MlsDensity, FailedAndIntactParticlesAreSeparatePhases) {
  const double dx = 1e-3;
  auto model = test_models::elastic_model(1000.0, 1e9, 0.3, dx);
  Particles<2> p = lattice_block<2>(Vec<2>::Zero(), Vec<2>::Constant(20 * dx), dx, 1000.0);
  p.damage.assign(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.position[i].x() < 10 * dx) p.damage[i] = 1.0, p.density[i] = 900.0;  // same mass, larger volume
  NeighbourGrid<2> grid;
  grid.build(p.position, 2.0 * model.numerics.smoothing_length());
  std::vector<double> scratch;
  reinitialise_density_mls(p, grid, model.numerics, scratch);
  for (std::size_t i = 0; i < p.size(); ++i)
    ASSERT_NEAR(p.density[i], p.failed(i) ? 900.0 : 1000.0, 1e-12 * 1000.0) << "particle " << i;
}

// A softening band (past the damage criterion, not failed: a crack opening) is a phase of its own
// that keeps the continuity density: a band dilated to 0.8 rho0 between intact blocks must keep its
// 0.8 rho0 (a reset would average it with the intact rho0 and book that EOS energy as heat, the
// -12.8% of docs/energy.md 2b), and the intact particles beside it must keep rho0, not be pulled into
// tension. A failed block at 0.9 rho0 stays a phase of its own. Tolerance as above.
TEST(MlsDensity, SofteningParticlesKeepTheirContinuityDensity) {
  const double dx = 1e-3;
  auto model = test_models::elastic_model(1000.0, 1e9, 0.3, dx);
  Particles<2> p = lattice_block<2>(Vec<2>::Zero(), Vec<2>::Constant(24 * dx), dx, 1000.0);
  p.damage.assign(p.size(), 0.0);
  p.damage_initiation.assign(p.size(), 0.0);
  auto expected = [&](std::size_t i) {
    const double x = p.position[i].x();
    return x < 6 * dx ? 900.0 : (x > 11 * dx && x < 14 * dx) ? 800.0 + p.position[i].y() : 1000.0;
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.position[i].x();
    if (x < 6 * dx) p.damage[i] = 1.0, p.damage_initiation[i] = 1.3;
    if (x > 11 * dx && x < 14 * dx) p.damage[i] = 0.4, p.damage_initiation[i] = 1.0 + 0.1 * (x > 12.5 * dx);
    p.density[i] = expected(i);  // same mass, larger volume where dilated
  }
  NeighbourGrid<2> grid;
  grid.build(p.position, 2.0 * model.numerics.smoothing_length());
  std::vector<double> scratch;
  reinitialise_density_mls(p, grid, model.numerics, scratch);
  std::size_t softening = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    softening += p.softening(i);
    ASSERT_NEAR(p.density[i], expected(i), 1e-12 * 1000.0) << "particle " << i;
  }
  EXPECT_EQ(softening, 3u * 24u) << "three columns of the lattice soften";
}

// Under the instant law the criterion's sum reaching 1 is failure: no particle is softening.
TEST(MlsDensity, NoSofteningPhaseUnderTheInstantLaw) {
  Particles<2> p;
  p.add(Vec<2>(0, 0), Vec<2>::Zero(), 1e-3, 1000.0);
  p.add(Vec<2>(1e-3, 0), Vec<2>::Zero(), 1e-3, 1000.0);
  EXPECT_FALSE(p.softening(0)) << "without the damage fields nothing softens";
  p.damage = {1.0, 0.7};
  p.damage_initiation = {1.0, 0.7};
  EXPECT_TRUE(p.failed(0));
  EXPECT_FALSE(p.softening(0)) << "failed is not softening";
  EXPECT_FALSE(p.softening(1)) << "below the criterion is intact";
}

// The filter measures compression against each particle's zero-pressure density. A stress-free
// Al6061-T6 block (Mie-Grueneisen EOS) whose left half is hot (e = 1 MJ/kg: expanded at p = 0 by
// Gamma rho0 e / K: rho_0p is 0.937 rho0) and right half cold: every particle is at its own rho_0p(e), p = 0
// everywhere, and a reset must leave it so (to round-off, 1e-12 relative). The plain density filter
// smooths the 6% step across the interface and puts the hot edge in compression and the cold edge in
// tension, by GPa (the negative resets' heat of docs/energy.md 2b); checked too, so that the test
// shows what the reference is for.
TEST(MlsDensity, AHeatedBlockAtZeroPressureStaysAtZeroPressure) {
  const double dx = 1e-3;
  const Material al = al6061_t6();
  auto model = test_models::elastic_model(2703.0, 1e9, 0.3, dx);
  Particles<2> p = lattice_block<2>(Vec<2>::Zero(), Vec<2>::Constant(20 * dx), dx, 2703.0);
  p.specific_internal_energy.assign(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.position[i].x() < 10 * dx) p.specific_internal_energy[i] = 1e6;
  std::vector<double> reference;
  zero_pressure_densities(p, al, reference);
  for (std::size_t i = 0; i < p.size(); ++i) p.density[i] = reference[i];  // same mass, the volume of p = 0
  ASSERT_LT(reference.front(), 0.97 * reference.back()) << "the hot half is expanded by several per cent";
  const std::vector<double> before = p.density;
  NeighbourGrid<2> grid;
  grid.build(p.position, 2.0 * model.numerics.smoothing_length());
  std::vector<double> scratch;
  Particles<2> plain = p;
  reinitialise_density_mls(p, grid, model.numerics, scratch, &reference);
  for (std::size_t i = 0; i < p.size(); ++i)
    ASSERT_NEAR(p.density[i], before[i], 1e-12 * before[i]) << "particle " << i;
  reinitialise_density_mls(plain, grid, model.numerics, scratch);
  double largest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) largest = std::max(largest, std::abs(plain.density[i] / before[i] - 1.0));
  EXPECT_GT(largest, 0.01) << "the plain filter moves the interface's densities by more than 1%";
}

// The Shepard fallback filters the same ratio: two particles (too few for the linear system), one hot
// and one cold, each at its own zero-pressure density, keep their densities (the plain Shepard sum
// would give both the mean of the two, one compressed and one stretched).
TEST(MlsDensity, ShepardFallbackKeepsEachParticlesZeroPressureDensity) {
  const Material al = al6061_t6();
  auto model = test_models::elastic_model(2703.0, 1e9, 0.3, 1e-3);
  Particles<2> p;
  p.add(Vec<2>(0, 0), Vec<2>::Zero(), 2.703e-3, 2703.0);
  p.add(Vec<2>(1e-3, 0), Vec<2>::Zero(), 2.703e-3, 2703.0);
  p.specific_internal_energy = {1e6, 0.0};
  std::vector<double> reference;
  zero_pressure_densities(p, al, reference);
  p.density = reference;
  NeighbourGrid<2> grid;
  grid.build(p.position, 2.0 * model.numerics.smoothing_length());
  std::vector<double> scratch;
  EXPECT_EQ(reinitialise_density_mls(p, grid, model.numerics, scratch, &reference), 2u);
  EXPECT_NEAR(p.density[0], reference[0], 1e-12 * reference[0]);
  EXPECT_NEAR(p.density[1], reference[1], 1e-12 * reference[1]);
}
