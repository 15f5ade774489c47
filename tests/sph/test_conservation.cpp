// Conservation over a free block: mass exactly, linear momentum to round-off (antisymmetric pair
// gradient, also with kernel gradient correction), and total energy (kinetic + internal) to
// round-off: the energy rate uses the same pair terms as the momentum equation with the
// time-centred velocity, so the leap-frog step conserves it exactly in exact arithmetic.
#include <gtest/gtest.h>

#include <cmath>

#include "models.hpp"
#include "sph/constitutive/materials.hpp"

using namespace grit::sph;

namespace {

template <int D>
Target<D> shaken_block(const Effects& effects, bool mie_gruneisen, int cells, double speed) {
  const double dx = 1e-4;
  auto model = test_models::elastic_model(2700.0, 68.9e9, 0.33, dx);
  model.effects = effects;
  if (mie_gruneisen) {
    const Material al = al6061_t6();
    model.material.eos = al.eos;
    model.material.flow = al.flow;
    model.material.damage = al.damage;
    model.material.specific_heat = al.specific_heat;
  }
  Particles<D> p = test_models::shaken_block<D>(cells, dx, speed);
  return Target<D>(model, std::move(p));
}

template <int D>
void check_conservation(const Effects& effects, bool mie_gruneisen, int cells, int steps, double speed) {
  Target<D> t = shaken_block<D>(effects, mie_gruneisen, cells, speed);
  const double m0 = t.mass();
  const Vec<D> p0 = t.momentum();
  const double e0 = t.kinetic_energy() + t.internal_energy();
  double momentum_scale = 0.0;  // sum m |v|: the size of the terms that must cancel
  for (std::size_t i = 0; i < t.particles().size(); ++i)
    momentum_scale += t.particles().mass[i] * t.particles().velocity[i].norm();
  for (int s = 0; s < steps; ++s) t.step();
  EXPECT_EQ(t.mass(), m0);
  // Round-off: each step adds O(eps) relative errors of the pair sums; 1e-12 after a few hundred
  // steps is ~100x above that and ~1e8x below what a non-antisymmetric gradient gives.
  EXPECT_LT((t.momentum() - p0).norm(), 1e-12 * momentum_scale) << (t.momentum() - p0).transpose();
  const double e1 = t.kinetic_energy() + t.internal_energy();
  EXPECT_LT(std::abs(e1 - e0), 1e-10 * e0) << "E0 = " << e0 << " J, E1 = " << e1 << " J";
  // Something really happened: kinetic energy was exchanged with internal energy.
  EXPECT_GT(std::abs(t.internal_energy()), 1e-3 * e0);
}

Effects elastic_only() {
  Effects e;
  e.artificial_viscosity = false;
  return e;
}

Effects everything() {
  Effects e;
  e.plasticity = true;
  e.damage = true;
  e.thermal_softening = true;
  e.artificial_viscosity = true;
  e.artificial_stress = true;
  e.kernel_gradient_correction = true;
  return e;
}

}  // namespace

TEST(Conservation, ElasticBlock2D) { check_conservation<2>(elastic_only(), false, 24, 300, 5.0); }

TEST(Conservation, ElasticBlockWithKgcAndViscosity2D) {
  Effects e = elastic_only();
  e.kernel_gradient_correction = true;
  e.artificial_viscosity = true;
  check_conservation<2>(e, false, 24, 300, 5.0);
}

// Johnson-Cook plasticity, damage, heating, Mie-Grueneisen, artificial stress and viscosity, KGC:
// the block is shaken hard enough to yield, and energy still balances (plastic work is internal).
TEST(Conservation, PlasticBlockAllEffects2D) { check_conservation<2>(everything(), true, 24, 300, 60.0); }

TEST(Conservation, ElasticBlockWithKgc3D) {
  Effects e = elastic_only();
  e.kernel_gradient_correction = true;
  e.artificial_viscosity = true;
  check_conservation<3>(e, false, 9, 120, 5.0);
}

TEST(Conservation, PlasticBlockAllEffects3D) { check_conservation<3>(everything(), true, 9, 120, 60.0); }

// The clamp absorbs exactly the momentum the free particles lose to it.
TEST(Conservation, ClampImpulseBalancesMomentum2D) {
  const double dx = 1e-4;
  auto model = test_models::elastic_model(2700.0, 68.9e9, 0.33, dx);
  model.effects.artificial_viscosity = true;
  auto p = lattice_block<2>(Vec<2>::Zero(), Vec<2>(30 * dx, 20 * dx), dx, 2700.0,
                            [&](const Vec<2>& x) { return x[1] < 3 * dx ? Motion::clamped : Motion::free; });
  for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] = Vec<2>(1.0, -4.0);
  Target<2> t(model, std::move(p));
  const Vec<2> p0 = t.momentum();
  for (int s = 0; s < 200; ++s) t.step();
  EXPECT_GT(t.clamp_impulse().norm(), 0.1 * p0.norm()) << "the block must push on the clamp";
  EXPECT_LT((t.momentum() - p0 - t.clamp_impulse()).norm(), 1e-12 * p0.norm());
}
