// The low-dissipation limiter of the viscosity's linear term (numerics.viscosity_limiter_mach,
// sph/effects.hpp): alpha scaled by min(w / (M c), 1), w the pair's approach speed. It must give the
// plain viscosity from w = M c up and with M = 0, scale the linear term by w / (M c) below, so that a
// weak jump is damped as w^2, keep the forces equal and opposite, and heat, never cool.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "models.hpp"
#include "sph/neighbour_grid.hpp"
#include "sph/pair_terms.hpp"

using namespace grit::sph;

namespace {

constexpr double dx = 1e-4, rho0 = 2700.0, c0 = 5000.0, h = 1.3 * dx;

PairSettings settings(double alpha, double beta, double mach) {
  PairSettings p;
  p.smoothing_length = h;
  p.viscosity = true;
  p.viscosity_switch = ViscositySwitch::none;
  p.alpha = alpha;
  p.beta = beta;
  p.limiter_mach = mach;
  return p;
}

// Two particles at rest density and zero pressure, dx apart along a skew direction e, approaching
// at w: the viscosity is the only force.
Particles<3> approaching_pair(double w) {
  const Vec<3> e = Vec<3>(1.0, 2.0, -0.5).normalized();
  const double m = rho0 * dx * dx * dx;
  Particles<3> p;
  p.add(Vec<3>::Zero(), 0.5 * w * e, m, rho0);
  p.add(dx * e, -0.5 * w * e, m, rho0);
  p.sound_speed.assign(2, c0);
  return p;
}

template <int D>
Array<Vec<D>> viscous_acceleration(Particles<D> p, const PairSettings& s) {
  p.viscosity_gradient.clear();
  NeighbourGrid<D> grid;
  grid.build(p.position, 2.0 * h);
  compute_momentum_rate(p, grid, s);
  return p.acceleration;
}

}  // namespace

// Below M c the linear term is the plain one times w / (M c), exactly; the pair's forces stay equal
// and opposite, along the separation.
TEST(ViscosityLimiter, BelowTheMachNumberTheLinearTermScalesWithTheApproach) {
  const double mach = 1.0 / 3.0;
  for (double w : {5.0, 50.0, 500.0}) {  // m/s: w / c 0.001, 0.01, 0.1
    const Particles<3> p = approaching_pair(w);
    const Vec<3> plain = viscous_acceleration(p, settings(1.0, 0.0, 0.0))[0];
    const Array<Vec<3>> limited = viscous_acceleration(p, settings(1.0, 0.0, mach));
    ASSERT_GT(plain.norm(), 0.0);
    const double ratio = w / (mach * c0);
    EXPECT_NEAR(limited[0].norm() / plain.norm(), ratio, 1e-12 * ratio) << "w = " << w;
    EXPECT_LT((limited[0] / limited[0].norm() - plain / plain.norm()).norm(), 1e-12);
    EXPECT_LT((limited[0] + limited[1]).norm(), 1e-12 * limited[0].norm());  // equal masses: a_0 = -a_1
  }
}

// So a weak jump's linear term is quadratic in w: doubling the approach quadruples the force, as the
// quadratic term alone does; without the limiter it doubles.
TEST(ViscosityLimiter, AWeakJumpIsDampedAsTheSquareOfTheApproach) {
  const double w = 20.0;
  const auto force = [](double approach, double mach) {
    return viscous_acceleration(approaching_pair(approach), settings(1.0, 0.0, mach))[0].norm();
  };
  EXPECT_NEAR(force(2 * w, 1.0 / 3.0) / force(w, 1.0 / 3.0), 4.0, 1e-10);
  EXPECT_NEAR(force(2 * w, 0.0) / force(w, 0.0), 2.0, 1e-10);
}

// From w = M c up, and with M = 0, the viscosity is the plain one to the bit, quadratic term included.
TEST(ViscosityLimiter, AtAShockAndWithoutItTheViscosityIsThePlainOne) {
  const double mach = 0.1;
  for (double w : {mach * c0, 2.0 * mach * c0}) {
    const Particles<3> p = approaching_pair(w);
    EXPECT_EQ(viscous_acceleration(p, settings(1.0, 1.0, mach))[0], viscous_acceleration(p, settings(1.0, 1.0, 0.0))[0]);
  }
  // A lattice with random velocities: every pair, approaching or not, as without the key.
  Particles<2> p = lattice_block<2>(Vec<2>::Zero(), Vec<2>(12 * dx, 10 * dx), dx, rho0);
  p.pressure.assign(p.size(), 0.0);
  p.sound_speed.assign(p.size(), c0);
  std::mt19937 rng(7);
  std::normal_distribution<double> v(0.0, 30.0);
  for (auto& u : p.velocity) u = Vec<2>(v(rng), v(rng));
  const Array<Vec<2>> plain = viscous_acceleration(p, settings(1.0, 1.0, 0.0));
  const Array<Vec<2>> full = viscous_acceleration(p, settings(1.0, 1.0, 1e-9));  // every w above 1e-9 c
  double largest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(plain[i], full[i]) << "particle " << i;
    largest = std::max(largest, plain[i].norm());
  }
  EXPECT_GT(largest, 1e5);  // m/s^2: the test sees a viscosity
}

// In a shaken elastic block with the limiter every particle's viscous heat is >= 0, the ledger books
// every increment of internal energy, and the heat is a small part of the plain viscosity's: the field
// is smooth (|grad v| ~ 3 speed / L = 9e4 1/s), so its pairs approach at w ~ 10 m/s, under 1 % of M c
// at M = 1/3: the limited linear term is under a hundredth of the plain one, and the quadratic term,
// |mu| / c ~ 0.3 % of it, is left. A twentieth of the plain heat bounds both with the waves they raise.
TEST(ViscosityLimiter, HeatsEveryParticleLessThanThePlainViscosityAndTheLedgerCloses) {
  const auto run = [](double mach) {
    TargetModel model = test_models::elastic_model(rho0, 68.9e9, 0.33, dx);
    model.effects.artificial_viscosity = true;
    model.numerics.viscosity_switch = ViscositySwitch::none;
    model.numerics.viscosity_limiter_mach = mach;
    Target<2> t(model, test_models::shaken_block<2>(20, dx, 60.0));
    const double e0 = t.kinetic_energy();
    for (int s = 0; s < 200; ++s) t.step();
    const TargetEnergy e = t.energy();
    EXPECT_LT(std::abs(e.booking_error()), 1e-11 * e0) << e.booking_error();
    EXPECT_LT(std::abs(e.kinetic + e.internal - e0), 1e-10 * e0);
    for (double q : t.particles().viscous_heat) EXPECT_GE(q, 0.0);
    return e.viscous_heat / e0;
  };
  const double plain = run(0.0), limited = run(1.0 / 3.0);
  EXPECT_GT(limited, 0.0);
  EXPECT_LT(limited, 0.05 * plain) << plain << " " << limited;
}
