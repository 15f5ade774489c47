// The fracture-energy damage law (sph/constitutive/damage.hpp) on one material point driven
// through the real constitutive stages: pure shear (no pressure, triaxiality 0) at a constant rate.
// What must hold: no softening before the Johnson-Cook criterion; past it the work of the softening
// stress up to failure is G_f / L per unit volume, whatever the particle size L; the instant law
// fails at the criterion with full strength.
#include <gtest/gtest.h>

#include <cmath>

#include "models.hpp"
#include "sph/constitutive/materials.hpp"
#include "sph/material_update.hpp"

using namespace grit::sph;

namespace {

struct ShearHistory {
  double initiation_strain = -1.0;  // epsp when damage_initiation reached 1
  double failure_strain = -1.0;     // epsp when the particle failed
  double plastic_work = 0.0;        // J/m^3
  double fracture_work = 0.0;       // J/m^3
  double largest_damage_step = 0.0;
  bool softened_before_initiation = false;
};

// One particle of `material` sheared at du/dy = shear_rate with steps dt until it fails.
ShearHistory shear_to_failure(const Material& material, double particle_size, double shear_rate, double dt) {
  Particles<2> p;
  const double rho = material.elastic.density;
  p.add(Vec<2>::Zero(), Vec<2>::Zero(), rho * particle_size * particle_size, rho);
  p.deviatoric_stress.assign(1, Mat<2>::Zero());
  p.stress_zz.assign(1, 0.0);
  p.velocity_gradient.assign(1, Mat<2>{{0.0, shear_rate}, {0.0, 0.0}});
  p.plastic_strain.assign(1, 0.0);
  p.plastic_strain_increment.assign(1, 0.0);
  p.plastic_work.assign(1, 0.0);
  p.damage.assign(1, 0.0);
  p.fracture_energy.assign(1, 0.0);
  p.damage_initiation.assign(1, 0.0);
  ShearHistory h;
  for (int step = 0; step < 2000000 && !p.failed(0); ++step) {
    const double before = p.damage[0];
    advance_deviatoric_stress(p, material.elastic, dt);
    return_to_yield_surface(p, material, dt);
    accumulate_damage(p, material, particle_size, dt);
    h.largest_damage_step = std::max(h.largest_damage_step, p.damage[0] - before);
    if (material.damage.softens()) {
      if (p.damage[0] > 0.0 && h.initiation_strain < 0.0) h.softened_before_initiation = true;
      if (p.damage_initiation[0] >= 1.0 && h.initiation_strain < 0.0) h.initiation_strain = p.plastic_strain[0];
    }
  }
  h.failure_strain = p.failed(0) ? p.plastic_strain[0] : -1.0;
  h.plastic_work = p.plastic_work[0] * rho;
  h.fracture_work = p.fracture_energy[0] * rho;
  return h;
}

Material softening_aluminium() {
  Material m = al6061_t6();
  EXPECT_TRUE(m.damage.softens()) << "the shipped Al6061-T6 uses the fracture-energy law";
  return m;
}

constexpr double kShearRate = 1e4;  // 1/s
constexpr double kDt = 1e-8;        // s: an equivalent plastic strain of 5.8e-5 a step

}  // namespace

TEST(SofteningDamage, NoSofteningBeforeTheJohnsonCookCriterion) {
  const Material m = softening_aluminium();
  const ShearHistory h = shear_to_failure(m, 100e-6, kShearRate, kDt);
  EXPECT_FALSE(h.softened_before_initiation);
  // At triaxiality 0 and room temperature (D4 = 0, T* = 0) the criterion is met at eps_f = D1 + D2 = 0.68.
  const double depsp = kShearRate * kDt / std::sqrt(3.0);  // equivalent plastic strain of one step
  EXPECT_NEAR(h.initiation_strain, 0.68, 2.0 * depsp);
}

// The softening work up to failure is G_f / L per unit volume: 2 G_f/L sum (1 - D_k) dD_k, exact for a
// vanishing step; the explicit damage lags by one step, an error of at most the largest dD relative.
TEST(SofteningDamage, WorkUntilFailureIsTheFractureEnergyOverTheParticleSize) {
  const Material m = softening_aluminium();
  for (const double L : {100e-6, 50e-6, 25e-6}) {
    const ShearHistory h = shear_to_failure(m, L, kShearRate, kDt);
    ASSERT_GT(h.failure_strain, 0.0) << "L = " << L;
    const double expected = m.damage.fracture_energy / L;
    EXPECT_NEAR(h.fracture_work, expected, 2.0 * h.largest_damage_step * expected + 1.0) << "L = " << L;
    EXPECT_LT(h.largest_damage_step, 1e-3) << "the step resolves the softening";
  }
}

// Per unit crack area (work per volume times L) the energy is the same at every particle size, and a
// smaller particle needs a proportionally larger softening strain: the crack opening u = L depsp is fixed.
TEST(SofteningDamage, CrackOpeningAndEnergyPerAreaAreIndependentOfTheParticleSize) {
  const Material m = softening_aluminium();
  const ShearHistory coarse = shear_to_failure(m, 100e-6, kShearRate, kDt);
  const ShearHistory fine = shear_to_failure(m, 50e-6, kShearRate, kDt);
  EXPECT_NEAR(coarse.fracture_work * 100e-6, fine.fracture_work * 50e-6, 2e-3 * m.damage.fracture_energy);
  const double coarse_opening = 100e-6 * (coarse.failure_strain - coarse.initiation_strain);
  const double fine_opening = 50e-6 * (fine.failure_strain - fine.initiation_strain);
  // With hardening the opening differs from 2 G_f / sigma_y by how far sigma_y rises over it: a few per cent.
  EXPECT_NEAR(coarse_opening, fine_opening, 0.05 * coarse_opening);
  const double yield_at_initiation = m.flow.flow_stress(coarse.initiation_strain, kShearRate / std::sqrt(3.0), 293.0);
  EXPECT_NEAR(coarse_opening, 2.0 * m.damage.fracture_energy / yield_at_initiation, 0.1 * coarse_opening);
}

TEST(SofteningDamage, InstantLawFailsAtTheCriterionWithFullStrength) {
  Material m = softening_aluminium();
  m.damage.evolution = DamageEvolution::instant;
  const ShearHistory h = shear_to_failure(m, 100e-6, kShearRate, kDt);
  const double depsp = kShearRate * kDt / std::sqrt(3.0);
  EXPECT_NEAR(h.failure_strain, 0.68, 2.0 * depsp);
  // No softening work: what failure releases is the elastic deviator only, sigma_y^2 / (6 G).
  const double sigma_y = m.flow.flow_stress(h.failure_strain, kShearRate / std::sqrt(3.0), 293.0);
  EXPECT_NEAR(h.fracture_work, sigma_y * sigma_y / (6.0 * m.elastic.shear_modulus()), 1e-3 * h.fracture_work);
}

// A softening particle keeps (1 - D) of its tension; compression is untouched; the instant law keeps all.
TEST(SofteningDamage, TensionIsSoftenedWithTheYieldStress) {
  Material m = softening_aluminium();
  Particles<2> p;
  for (int i = 0; i < 3; ++i) p.add(Vec<2>(i * 1e-4, 0), Vec<2>::Zero(), 2.7e-5, 2700.0);
  p.density = {2690.0, 2710.0, 2690.0};
  p.damage = {0.25, 0.25, 0.0};
  p.damage_initiation = {1.2, 1.2, 0.5};
  update_pressure(p, m, true);
  const double tension = p.pressure[2];
  ASSERT_LT(tension, 0.0);
  EXPECT_NEAR(p.pressure[0], 0.75 * tension, 1e-12 * std::abs(tension));
  EXPECT_GT(p.pressure[1], 0.0);
  m.damage.evolution = DamageEvolution::instant;
  update_pressure(p, m, true);
  EXPECT_EQ(p.pressure[0], tension);
}

// The softening band opens before it fails (up to ~15 % of a particle's volume in the cloud case),
// so a particle fails dilated. It must enter the failed state in the step it fails, not at the next
// pressure update: density held at the zero-pressure density rho_0p(e), no tension, no deviator.
TEST(SofteningDamage, AParticleFailsIntoTheHeldStateAtOnce) {
  const Material m = softening_aluminium();
  const double dx = 100e-6, rho0 = m.elastic.density, e = 2e5;  // J/kg: a particle heated by its flow
  Particles<2> p;
  p.add(Vec<2>::Zero(), Vec<2>::Zero(), rho0 * dx * dx, 0.86 * rho0);
  p.specific_internal_energy = {e};
  p.deviatoric_stress.assign(1, Mat<2>{{0.0, 1e8}, {1e8, 0.0}});
  p.stress_zz.assign(1, 0.0);
  p.velocity_gradient.assign(1, Mat<2>{{0.0, 1e4}, {0.0, 0.0}});
  p.plastic_strain.assign(1, 1.0);
  p.plastic_strain_increment.assign(1, 0.01);  // at the undamaged flow stress, far more than 1 - D asks
  p.plastic_work.assign(1, 0.0);
  p.damage.assign(1, 0.999);
  p.fracture_energy.assign(1, 0.0);
  p.damage_initiation.assign(1, 1.5);
  p.pressure.assign(1, -3e7);  // the softening particle's tension, before it failed
  accumulate_damage(p, m, dx, 1e-8);
  ASSERT_TRUE(p.failed(0));
  const double held = std::visit([&](const auto& eos) { return eos.zero_pressure_density(e); }, m.eos);
  EXPECT_GT(held, 0.97 * rho0) << "rho0 (1 - Gamma0 e / C0^2) to first order";
  EXPECT_EQ(p.density[0], held);
  EXPECT_EQ(p.pressure[0], 0.0);
  EXPECT_EQ(p.deviatoric_stress[0].norm(), 0.0);
}
