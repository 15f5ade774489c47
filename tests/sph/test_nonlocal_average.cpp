// The nonlocal average of sph/nonlocal_average.hpp and the nonlocal damage criterion built on it.
// What must hold: a uniform field is its own average (interior and free surface); the average is a
// second-order quadrature of the continuum one (x^2 averages to x0^2 + R^2/8 in 2D with the bell
// weight, converging as dx shrinks); nothing beyond R and no failed particle counts; and under
// uniform flow the nonlocal criterion sums exactly what the local one sums, while a single
// flowing particle's increment is spread over R instead of met at that particle alone.
#include <gtest/gtest.h>

#include <cmath>

#include "models.hpp"
#include "sph/constitutive/materials.hpp"
#include "sph/material_update.hpp"
#include "sph/nonlocal_average.hpp"

using namespace grit::sph;

namespace {

// A square lattice of (2k+1)^2 particles of spacing dx centred on the origin, density rho.
Particles<2> lattice(int k, double dx, double rho = 2700.0) {
  Particles<2> p;
  for (int i = -k; i <= k; ++i)
    for (int j = -k; j <= k; ++j) p.add(Vec<2>(i * dx, j * dx), Vec<2>::Zero(), rho * dx * dx, rho);
  return p;
}

std::size_t centre_of(const Particles<2>& p) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
    if (p.position[i].norm() < p.position[best].norm()) best = i;
  return best;
}

}  // namespace

TEST(NonlocalAverage, BellWeightIsOneAtTheCentreAndVanishesAtTheRadius) {
  EXPECT_EQ(bell_weight(0.0, 4.0), 1.0);
  EXPECT_DOUBLE_EQ(bell_weight(1.0, 4.0), 0.5625);  // (1 - 1/4)^2
  EXPECT_EQ(bell_weight(4.0, 4.0), 0.0);
  EXPECT_EQ(bell_weight(9.0, 4.0), 0.0);
}

TEST(NonlocalAverage, UniformFieldIsItsOwnAverageAtTheSurfaceToo) {
  const double dx = 50e-6, R = 150e-6;
  Particles<2> p = lattice(6, dx);
  NonlocalAverage<2> avg;
  avg.build(p.position, R, 0.0);
  std::vector<double>& f = avg.local(p.size());
  std::fill(f.begin(), f.end(), 0.37);
  const std::vector<double>& a = avg.average(p);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(a[i], 0.37, 1e-13 * 0.37) << "particle " << i;
}

TEST(NonlocalAverage, QuadraticFieldConvergesToTheContinuumAverage) {
  // Continuum: the bell-weighted mean of x^2 over a disc of radius R is R^2/8 (2D). The lattice sum
  // is a quadrature of it; its error must fall as dx/R does.
  const double R = 200e-6, exact = R * R / 8.0;
  double previous_error = 1.0;
  for (const double ratio : {3.0, 6.0, 12.0}) {
    const double dx = R / ratio;
    Particles<2> p = lattice(static_cast<int>(ratio) + 2, dx);
    NonlocalAverage<2> avg;
    avg.build(p.position, R, 0.0);
    std::vector<double>& f = avg.local(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) f[i] = p.position[i].x() * p.position[i].x();
    const double error = std::abs(avg.average(p)[centre_of(p)] / exact - 1.0);
    std::printf("  R/dx = %4.1f: mean of x^2 = %.5f R^2/8\n", ratio, avg.average(p)[centre_of(p)] / exact);
    EXPECT_LT(error, previous_error) << "R/dx = " << ratio;
    previous_error = error;
  }
  // A C1 weight on a lattice: second order in dx/R with a small constant (measured 1.3e-4 at R/dx = 12).
  EXPECT_LT(previous_error, 1e-3) << "at R/dx = 12 the quadrature is within 0.1 %";
}

TEST(NonlocalAverage, NeighboursWeighByTheirVolume) {
  // Three particles on a line, the outer two at R/2 (w = (1 - 1/4)^2 = 9/16), of twice and half the
  // centre's volume (densities rho/2 and 2 rho at equal mass): the centre's average is
  // (V f0 + 2V w f1 + V/2 w f2) / (V + 2V w + V/2 w).
  const double R = 100e-6, rho = 2700.0, m = rho * 2.5e-9;
  Particles<2> p;
  p.add(Vec<2>(0.0, 0.0), Vec<2>::Zero(), m, rho);
  p.add(Vec<2>(-0.5 * R, 0.0), Vec<2>::Zero(), m, 0.5 * rho);
  p.add(Vec<2>(0.5 * R, 0.0), Vec<2>::Zero(), m, 2.0 * rho);
  NonlocalAverage<2> avg;
  avg.build(p.position, R, 0.0);
  std::vector<double>& f = avg.local(3);
  f = {1.0, 3.0, 5.0};
  const double w = 9.0 / 16.0;
  EXPECT_NEAR(avg.average(p)[0], (1.0 + 2.0 * w * 3.0 + 0.5 * w * 5.0) / (1.0 + 2.0 * w + 0.5 * w), 1e-15);
}

TEST(NonlocalAverage, NothingBeyondTheRadiusAndNoFailedParticleCounts) {
  const double dx = 50e-6, R = 120e-6;
  Particles<2> p = lattice(5, dx);
  p.damage.assign(p.size(), 0.0);
  NonlocalAverage<2> avg;
  avg.build(p.position, R, 2 * dx);  // a skin lists pairs beyond R: the weight must drop them
  std::vector<double>& f = avg.local(p.size());
  const std::size_t c = centre_of(p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.position[i].norm();
    f[i] = r >= R ? 1e6 : 1.0;  // beyond R: a value that would show
    if (std::abs(r - dx) < 1e-9 && p.position[i].x() > 0.0) p.damage[i] = 1.0, f[i] = 1e6;  // failed, in range
  }
  const std::vector<double>& a = avg.average(p);
  EXPECT_NEAR(a[c], 1.0, 1e-12);
}

TEST(NonlocalDamage, UniformFlowSumsWhatTheLocalCriterionSums) {
  Material m = al6061_t6();
  m.damage.nonlocal_radius = 150e-6;
  const double dx = 50e-6;
  Particles<2> local = lattice(4, dx), nonlocal = lattice(4, dx);
  for (Particles<2>* p : {&local, &nonlocal}) {
    const std::size_t n = p->size();
    p->deviatoric_stress.assign(n, Mat<2>{{0.0, 1.5e8}, {1.5e8, 0.0}});
    p->stress_zz.assign(n, 0.0);
    p->velocity_gradient.assign(n, Mat<2>{{0.0, 1e4}, {0.0, 0.0}});
    p->plastic_strain.assign(n, 0.1);
    p->plastic_strain_increment.assign(n, 1e-3);
    p->damage.assign(n, 0.0);
    p->fracture_energy.assign(n, 0.0);
    p->damage_initiation.assign(n, 0.0);
    p->temperature.assign(n, 293.0);
  }
  accumulate_damage(local, m, dx, 1e-8);
  NonlocalAverage<2> avg;
  avg.build(nonlocal.position, m.damage.nonlocal_radius, 0.0);
  accumulate_damage(nonlocal, m, dx, 1e-8, &avg);
  const double expected = local.damage_initiation[0];
  ASSERT_GT(expected, 0.0);
  for (std::size_t i = 0; i < local.size(); ++i) {
    EXPECT_EQ(local.damage_initiation[i], expected);
    EXPECT_NEAR(nonlocal.damage_initiation[i], expected, 1e-13 * expected) << "particle " << i;
  }
}

TEST(NonlocalDamage, OneFlowingParticleSpreadsItsIncrementOverTheRadius) {
  // Only the centre flows (a strain concentration of one particle's width). Locally it meets the
  // criterion alone at its own increment; nonlocally its increment is shared, in proportion V w,
  // with the material within R: the centre gets V / sum V_j w_j of it, elastic neighbours get their
  // share too (and would soften only once they flow), particles beyond R get nothing.
  Material m = al6061_t6();
  m.damage.nonlocal_radius = 150e-6;
  const double dx = 50e-6, R = m.damage.nonlocal_radius;
  Particles<2> p = lattice(5, dx);
  const std::size_t n = p.size(), c = centre_of(p);
  p.deviatoric_stress.assign(n, Mat<2>{{0.0, 1.5e8}, {1.5e8, 0.0}});
  p.stress_zz.assign(n, 0.0);
  p.velocity_gradient.assign(n, Mat<2>{{0.0, 1e4}, {0.0, 0.0}});
  p.plastic_strain.assign(n, 0.1);
  p.plastic_strain_increment.assign(n, 0.0);
  p.plastic_strain_increment[c] = 1e-3;
  p.damage.assign(n, 0.0);
  p.fracture_energy.assign(n, 0.0);
  p.damage_initiation.assign(n, 0.0);
  p.temperature.assign(n, 293.0);
  Particles<2> q = p;
  accumulate_damage(q, m, dx, 1e-8);  // local
  const double own = q.damage_initiation[c];
  ASSERT_GT(own, 0.0);
  NonlocalAverage<2> avg;
  avg.build(p.position, R, 0.0);
  accumulate_damage(p, m, dx, 1e-8, &avg);
  double weights = 0.0;  // sum over the disc of w (equal volumes)
  for (std::size_t j = 0; j < n; ++j) weights += bell_weight(p.position[j].squaredNorm(), R * R);
  EXPECT_NEAR(p.damage_initiation[c], own / weights, 1e-12 * own);
  for (std::size_t j = 0; j < n; ++j) {
    const double r2 = p.position[j].squaredNorm();
    if (r2 >= R * R) {
      EXPECT_EQ(p.damage_initiation[j], 0.0) << "beyond R";
    } else if (j != c) {
      EXPECT_GT(p.damage_initiation[j], 0.0) << "within R";
      EXPECT_EQ(p.damage[j], 0.0) << "no softening without flow";
    }
  }
}
