// The energy ledger (sph/energy_ledger.hpp): every increment of internal energy is booked on one
// line, and each line holds what physics puts there on cases where it is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bytes/byte_stream.hpp"

#include "models.hpp"
#include "sph/constitutive/materials.hpp"
#include "sph/viscosity_switch.hpp"

using namespace grit::sph;

namespace {

constexpr double dx = 1e-4;

template <int D>
Particles<D> shaken(int cells, double speed) {
  return test_models::shaken_block<D>(cells, dx, speed);
}

TargetModel aluminium(const Effects& effects) {
  TargetModel model = test_models::elastic_model(2700.0, 68.9e9, 0.33, dx);
  const Material al = al6061_t6();
  model.material.eos = al.eos;
  model.material.flow = al.flow;
  model.material.damage = al.damage;
  model.material.specific_heat = al.specific_heat;
  model.effects = effects;
  return model;
}

Effects everything() {
  Effects e;
  e.plasticity = e.damage = e.thermal_softening = true;
  e.artificial_viscosity = e.artificial_stress = e.kernel_gradient_correction = e.mls_density = true;
  return e;
}

// Booking: internal = volumetric + deviatoric + viscous + artificial stress, each step's share added
// with the same dt as e itself, so the sums differ by the rounding of their additions only. Returns
// the lowest specific internal energy any particle had over the run divided by the mean, e0 / mass.
template <int D>
double expect_every_increment_booked(int cells, int steps, KgcSurface surface = KgcSurface::full,
                                   MlsResetHeat reset_heat = MlsResetHeat::own) {
  TargetModel model = aluminium(everything());
  model.numerics.kgc_surface = surface;
  model.numerics.mls_reset_heat = reset_heat;
  Target<D> t(model, shaken<D>(cells, 60.0));
  const double e0 = t.kinetic_energy();
  for (int s = 0; s < steps; ++s) t.step();
  const TargetEnergy e = t.energy();
  EXPECT_LT(std::abs(e.booking_error()), 1e-11 * e0) << e.booking_error();
  // Every line took part: the block yields, heats viscously and carries artificial stress.
  EXPECT_GT(e.plastic_work, 1e-3 * e0);
  EXPECT_GT(e.viscous_heat, 1e-3 * e0);
  EXPECT_NE(e.artificial_stress_work, 0.0);
  EXPECT_NE(e.density_reset_heat, 0.0);
  EXPECT_LT(std::abs(e.kinetic + e.internal - e0), 1e-10 * e0);
  // The lowest over the whole run (Target::coolest), not only the last state.
  const double lowest = std::min(t.coolest().specific_internal_energy, 0.0);
  std::printf("lowest e over the run %.3e J/kg (mean at the end %.3e)\n", lowest, e0 / t.mass());
  return lowest / (e0 / t.mass());
}

}  // namespace

TEST(EnergyLedger, EveryIncrementOfInternalEnergyIsBooked2D) { expect_every_increment_booked<2>(24, 300); }
TEST(EnergyLedger, EveryIncrementOfInternalEnergyIsBooked3D) { expect_every_increment_booked<3>(9, 120); }
// The tangential correction's momentum term is the adjoint of its velocity gradient: the total is
// conserved to round-off as with the full B.
TEST(EnergyLedger, EveryIncrementIsBookedWithTangentialKgc2D) {
  expect_every_increment_booked<2>(24, 300, KgcSurface::tangential);
}
TEST(EnergyLedger, EveryIncrementIsBookedWithTangentialKgc3D) {
  expect_every_increment_booked<3>(9, 120, KgcSurface::tangential);
}
// The released reset heat changes e at each reset (sph/material_update.hpp): still every increment
// booked.
TEST(EnergyLedger, EveryIncrementIsBookedWithReleasedResetHeat2D) {
  expect_every_increment_booked<2>(24, 300, KgcSurface::full, MlsResetHeat::released);
}
TEST(EnergyLedger, EveryIncrementIsBookedWithReleasedResetHeat3D) {
  expect_every_increment_booked<3>(9, 120, KgcSurface::full, MlsResetHeat::released);
}

// Which terms cool a particle below zero in the shaken block with every effect on, over the whole
// run (Target::coolest): the artificial stress, whose pair work the energy equation books into e (a
// repulsion that pushes particles apart pays their kinetic energy out of e), with either reset rule;
// without it neither rule cools any particle, in 2D or 3D (docs/energy.md 2b). A change that lets
// another term take e below zero fails the second half.
TEST(EnergyLedger, OnlyTheArtificialStressCoolsTheShakenBlockBelowZero) {
  for (const MlsResetHeat rule : {MlsResetHeat::own, MlsResetHeat::released}) {
    TargetModel model = aluminium(everything());
    model.numerics.mls_reset_heat = rule;
    Target<2> with(model, shaken<2>(24, 60.0));
    for (int s = 0; s < 300; ++s) with.step();
    model.effects.artificial_stress = false;
    Target<2> without(model, shaken<2>(24, 60.0));
    for (int s = 0; s < 300; ++s) without.step();
    Target<3> without3(model, shaken<3>(9, 60.0));
    for (int s = 0; s < 120; ++s) without3.step();
    const double mean = with.energy().internal / with.mass();
    std::printf("rule %d: coolest e with the artificial stress %.3e J/kg, without %.3e (2D) %.3e (3D); mean %.3e\n",
                static_cast<int>(rule), with.coolest().specific_internal_energy,
                without.coolest().specific_internal_energy, without3.coolest().specific_internal_energy, mean);
    EXPECT_LT(with.coolest().specific_internal_energy, -1e-4 * mean);
    EXPECT_GE(without.coolest().specific_internal_energy, -1e-12 * mean);
    EXPECT_GE(without3.coolest().specific_internal_energy, -1e-12 * mean);
  }
}

// The coolest particle (energy_ledger.hpp): the lowest e, then the lowest id among equals.
TEST(CoolestParticle, IsTheLowestEnergyThenTheLowestId) {
  Particles<2> p = shaken<2>(4, 1.0);
  std::fill(p.specific_internal_energy.begin(), p.specific_internal_energy.end(), 1.0);
  p.specific_internal_energy[3] = 7.0;
  p.specific_internal_energy[9] = -2.0;
  p.specific_internal_energy[5] = -2.0;
  ASSERT_LT(p.id[5], p.id[9]);
  const CoolestParticle c = coolest_particle(p, 1.5e-6);
  EXPECT_EQ(c.specific_internal_energy, -2.0);
  EXPECT_EQ(c.id, p.id[5]);
  EXPECT_EQ(c.time, 1.5e-6);
}

// The target keeps the lowest over the start and every step's end, with its particle and time, and
// a checkpoint carries it. The premise: the shaken block with the resets' own heat cools a particle
// below zero during the run (EveryIncrementIsBookedWithReleasedResetHeat2D).
TEST(CoolestParticle, TargetKeepsTheLowestOverTheRunAndCheckpointsIt) {
  const TargetModel model = aluminium(everything());
  Target<2> t(model, shaken<2>(24, 60.0));
  CoolestParticle seen = coolest_particle(t.particles(), t.time());
  for (int s = 0; s < 300; ++s) {
    t.step();
    if (const CoolestParticle now = coolest_particle(t.particles(), t.time()); now.cooler_than(seen)) seen = now;
  }
  std::printf("coolest e %.3e J/kg, particle %u at %.3e s\n", seen.specific_internal_energy, seen.id, seen.time);
  ASSERT_LT(seen.specific_internal_energy, -1e-6);
  ASSERT_GT(seen.time, 0.0);
  auto expect_seen = [&](const CoolestParticle& c) {
    EXPECT_EQ(c.specific_internal_energy, seen.specific_internal_energy);
    EXPECT_EQ(c.id, seen.id);
    EXPECT_EQ(c.time, seen.time);
  };
  expect_seen(t.coolest());
  grit::bytes::ByteWriter out;
  t.save_state(out);
  Target<2> resumed(model, shaken<2>(24, 60.0));
  grit::bytes::ByteReader in(out.bytes());
  resumed.restore_state(in);
  expect_seen(resumed.coolest());
}

// numerics.artificial_stress_work = "apart": the same motion's energy, the repulsion's work on its
// own line and not in e. The ledger still closes (internal = the works booked into e), kinetic +
// internal + the apart line is conserved as kinetic + internal was, the apart line holds what e took
// before to within the change of the motion, and no particle goes below zero over the run, in 2D
// and 3D, with either reset rule: the artificial stress was the only term that took the shaken
// block's e below zero (OnlyTheArtificialStressCoolsTheShakenBlockBelowZero).
TEST(EnergyLedger, ArtificialStressBookedApartKeepsEveryParticleAboveZero) {
  for (const MlsResetHeat rule : {MlsResetHeat::own, MlsResetHeat::released}) {
    TargetModel model = aluminium(everything());
    model.numerics.mls_reset_heat = rule;
    model.numerics.artificial_stress_work = ArtificialStressWork::apart;
    auto check = [&](auto target, int steps) {
      const double e0 = target.kinetic_energy();
      for (int s = 0; s < steps; ++s) target.step();
      const TargetEnergy e = target.energy();
      const double mean = e.internal / target.mass();
      std::printf("rule %d: apart %.4e of %.4e J/m; coolest %.3e J/kg (mean %.3e)\n", static_cast<int>(rule),
                  e.artificial_stress_apart, e0, target.coolest().specific_internal_energy, mean);
      EXPECT_EQ(e.artificial_stress_work, 0.0);
      EXPECT_NE(e.artificial_stress_apart, 0.0);
      EXPECT_LT(std::abs(e.booking_error()), 1e-11 * e0);
      EXPECT_LT(std::abs(e.kinetic + e.internal + e.artificial_stress_apart - e0), 1e-10 * e0);
      EXPECT_GE(target.coolest().specific_internal_energy, -1e-12 * mean);
    };
    check(Target<2>(model, shaken<2>(24, 60.0)), 300);
    check(Target<3>(model, shaken<3>(9, 60.0)), 120);
  }
}

// An elastic block (no plasticity, no viscosity): no plastic work and no dissipation is booked, and
// the deviatoric work is what the deviator stores, s:s / (4 G rho), up to the time discretisation.
TEST(EnergyLedger, ElasticDeviatoricWorkIsStored) {
  auto run = [](double cfl) {
    TargetModel model = test_models::elastic_model(2700.0, 68.9e9, 0.33, dx);
    model.numerics.cfl = cfl;
    Target<2> t(model, shaken<2>(24, 5.0));
    while (t.time() < 3e-6) t.step(3e-6 - t.time());
    return t.energy();
  };
  const TargetEnergy coarse = run(0.2), fine = run(0.1);
  EXPECT_EQ(fine.plastic_work, 0.0);
  EXPECT_EQ(fine.viscous_heat, 0.0);
  EXPECT_GT(fine.deviatoric_work, 0.0);
  std::printf("deviatoric work %.6e J/m, stored %.6e, residual %.3e (cfl 0.2: %.3e)\n", fine.deviatoric_work,
              fine.elastic_deviatoric, fine.constitutive_residual(), coarse.constitutive_residual());
  // First order in dt, as the pressure work below; 1% at cfl 0.1 here.
  EXPECT_LT(std::abs(fine.constitutive_residual()), 1e-2 * fine.deviatoric_work);
  EXPECT_LT(std::abs(fine.constitutive_residual()), std::abs(coarse.constitutive_residual()) / 1.6);
}

// Two halves of a fluid block (no strength, linear EOS) collide at +-30 m/s, to 0.5 us: the ledger,
// the EOS's stored compression energy sum m e_c(rho) at the end, and the initial kinetic energy.
// mls_interval 0: no density resets.
namespace {
Target<2> fluid_collision_run(double cfl, bool viscosity, int mls_interval, MlsResetHeat rule = MlsResetHeat::own) {
  TargetModel model = test_models::elastic_model(2700.0, 68.9e9, 0.33, dx);
  model.effects.elasticity = false;
  model.effects.artificial_viscosity = viscosity;
  model.numerics.viscosity_switch = ViscositySwitch::none;  // the plain viscosity: a known dissipation
  model.effects.mls_density = mls_interval > 0;
  if (mls_interval > 0) model.numerics.mls_interval = mls_interval;
  model.numerics.mls_reset_heat = rule;
  model.numerics.cfl = cfl;
  Particles<2> p = lattice_block<2>(Vec<2>::Zero(), Vec<2>(40 * dx, 16 * dx), dx, 2700.0);
  for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] = Vec<2>(p.position[i].x() < 20 * dx ? 30.0 : -30.0, 0.0);
  Target<2> t(model, std::move(p));
  while (t.time() < 0.5e-6) t.step(0.5e-6 - t.time());
  return t;
}

std::tuple<TargetEnergy, double, double> fluid_collision(double cfl, bool viscosity, int mls_interval) {
  const Target<2> t = fluid_collision_run(cfl, viscosity, mls_interval);
  const double e0 = 0.5 * t.mass() * 30.0 * 30.0;
  const auto& eos = std::get<LinearEos>(t.model().material.eos);
  double stored = 0.0;
  for (std::size_t i = 0; i < t.particles().size(); ++i)
    stored += t.particles().mass[i] * eos.compression_energy(t.particles().density[i]);
  return std::tuple{t.energy(), stored, e0};
}
}  // namespace

// The fluid collision: the pressure work is the EOS's stored compression energy, and the artificial
// viscosity is the only dissipation: the initial kinetic energy is the kinetic energy, the stored
// energy and the viscous heat.
TEST(EnergyLedger, ViscosityIsTheOnlyDissipationOfAFluidCollision) {
  for (bool viscosity : {false, true}) {
    const auto [e, stored, e0] = fluid_collision(0.1, viscosity, 0);
    const auto [coarse, coarse_stored, coarse_e0] = fluid_collision(0.2, viscosity, 0);
    SCOPED_TRACE(viscosity ? "with viscosity" : "without viscosity");
    EXPECT_GT(e.volumetric_work, 0.05 * e0);  // the collision compressed the halves
    EXPECT_LT(std::abs(e.kinetic + e.volumetric_work + e.viscous_heat - e0), 1e-10 * e0);
    // The booked pressure work is the EOS's state function up to the time discretisation, which is
    // first order: the energy equation's Lbar at x^n and the continuity equation's L at x^n share
    // v^{n+1/2}, but the next step's Lbar sees it at x^{n+1}. Halving dt must halve the mismatch.
    const double mismatch = std::abs(e.volumetric_work - stored), coarse_mismatch = std::abs(coarse.volumetric_work - coarse_stored);
    std::printf("pressure work %.6e J/m, stored %.6e (mismatch %.3e; cfl 0.2: %.3e), viscous heat %.4e of %.4e\n",
                e.volumetric_work, stored, mismatch, coarse_mismatch, e.viscous_heat, e0);
    EXPECT_LT(mismatch, 1e-2 * e.volumetric_work);
    EXPECT_LT(mismatch, coarse_mismatch / 1.6);
    if (viscosity) EXPECT_GT(e.viscous_heat, 1e-3 * e0);
    else EXPECT_EQ(e.viscous_heat, 0.0);
  }
}

// The MLS density resets change rho at fixed e: the EOS energy they release is heat on its own line,
// and the pressure work stays the EOS's state function sum m e_c(rho). Without that booking the
// pressure work would differ from the stored energy by the resets' heat (the last check fails).
TEST(EnergyLedger, TheDensityResetsHeatIsBookedOnItsOwnLine) {
  // Resets at the same times at both time steps: every 10 steps at cfl 0.05, every 5 at 0.1.
  const auto [e, stored, e0] = fluid_collision(0.05, false, 10);
  const auto [coarse, coarse_stored, coarse_e0] = fluid_collision(0.1, false, 5);
  const double mismatch = std::abs(e.volumetric_work - stored);
  const double coarse_mismatch = std::abs(coarse.volumetric_work - coarse_stored);
  std::printf("pressure work %.6e J/m, stored %.6e (mismatch %.3e; cfl 0.1: %.3e), density resets' heat %.4e of %.4e\n",
              e.volumetric_work, stored, mismatch, coarse_mismatch, e.density_reset_heat, e0);
  EXPECT_LT(std::abs(e.booking_error()), 1e-11 * e0);
  EXPECT_LT(std::abs(e.kinetic + e.volumetric_work + e.density_reset_heat - e0), 1e-10 * e0);
  // The pressure work is the state function up to the time discretisation, first order as without
  // resets (the test above): halving dt must halve the mismatch, which stays well below what the
  // resets moved.
  EXPECT_LT(mismatch, coarse_mismatch / 1.6);
  EXPECT_GT(std::abs(e.density_reset_heat), 10.0 * mismatch);
}

// numerics.mls_reset_heat = "released": each particle's e follows its own compression energy at a
// reset and the net heat goes to the particles that released it. With the linear EOS the pressure does
// not depend on e, so the motion is the same to the bit and only the heat's distribution differs: the
// same total, no particle cooled (the "own" rule cools some: the test's premise), and the balance
// closes as before.
TEST(EnergyLedger, ReleasedResetHeatCoolsNoParticle) {
  const Target<2> own = fluid_collision_run(0.1, false, 5, MlsResetHeat::own);
  const Target<2> released = fluid_collision_run(0.1, false, 5, MlsResetHeat::released);
  const TargetEnergy a = own.energy(), b = released.energy();
  const double e0 = 0.5 * own.mass() * 30.0 * 30.0;
  const auto& p = own.particles();
  const auto& q = released.particles();
  double coolest_own = 0.0, coolest_released = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.position[i], q.position[i]);
    ASSERT_EQ(p.density[i], q.density[i]);
    ASSERT_EQ(p.volumetric_work[i], q.volumetric_work[i]);
    coolest_own = std::min(coolest_own, p.density_reset_heat[i]);
    coolest_released = std::min(coolest_released, q.density_reset_heat[i]);
  }
  std::printf("resets' heat %.6e (own) %.6e (released) of %.4e J/m; coolest particle %.3e / %.3e J/kg\n",
              a.density_reset_heat, b.density_reset_heat, e0, coolest_own, coolest_released);
  ASSERT_GT(a.density_reset_heat, 1e-4 * e0);  // the resets released heat in net
  ASSERT_LT(coolest_own, -1e-3 * a.density_reset_heat / own.mass());  // and cooled some particles
  EXPECT_GE(coolest_released, 0.0);
  // The same total, up to the rounding of the shares (one reset's sum of ~640 products per reset).
  EXPECT_NEAR(b.density_reset_heat, a.density_reset_heat, 1e-12 * e0);
  EXPECT_LT(std::abs(b.booking_error()), 1e-11 * e0);
  EXPECT_LT(std::abs(b.kinetic + b.volumetric_work + b.density_reset_heat - e0), 1e-10 * e0);
  EXPECT_EQ(a.kinetic, b.kinetic);
}

// Thermodynamic consistency with KGC: each particle's energy comes from its own stress on the strain
// rate its constitutive update uses, so the plastic work it books is paid for by its own deviatoric
// work, and no particle's internal energy goes negative.
TEST(EnergyLedger, PlasticWorkIsPaidForParticleByParticleWithKgc) {
  Effects fx;
  fx.plasticity = fx.artificial_viscosity = fx.kernel_gradient_correction = true;
  Target<2> t(aluminium(fx), shaken<2>(24, 80.0));
  const double e0 = t.kinetic_energy();
  for (int s = 0; s < 400; ++s) t.step();
  const TargetEnergy e = t.energy();
  ASSERT_GT(e.plastic_work, 0.01 * e0);
  EXPECT_LT(e.plastic_work + e.elastic_deviatoric, e.deviatoric_work * (1.0 + 1e-2));
  const double lowest = std::min(t.coolest().specific_internal_energy, 0.0);  // over the run
  std::printf("plastic %.4e, stored %.4e, deviatoric work %.4e J/m; lowest e %.3e J/kg of mean %.3e\n",
              e.plastic_work, e.elastic_deviatoric, e.deviatoric_work, lowest, e0 / t.mass());
  EXPECT_GT(lowest, -1e-3 * e0 / t.mass());
}

// KGC's momentum equation is the adjoint of the corrected velocity gradient, which is exact for a
// rigid rotation: a spinning, stressed block keeps its angular momentum to round-off.
TEST(EnergyLedger, KgcConservesAngularMomentum) {
  TargetModel model = test_models::elastic_model(2700.0, 68.9e9, 0.33, dx);
  model.effects.kernel_gradient_correction = true;
  model.numerics.kgc_min_fill = model.numerics.kgc_min_conditioning = 0.0;  // every particle corrected
  Particles<2> p = shaken<2>(20, 5.0);
  for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] += 2e4 * Vec<2>(-p.position[i].y(), p.position[i].x());
  Target<2> t(model, std::move(p));
  auto angular = [&] {
    double l = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < t.particles().size(); ++i) {
      const Vec<2>& x = t.particles().position[i];
      const Vec<2>& v = t.particles().velocity[i];
      l += t.particles().mass[i] * (x.x() * v.y() - x.y() * v.x());
      scale += t.particles().mass[i] * x.norm() * v.norm();
    }
    return std::pair{l, scale};
  };
  const auto [l0, scale] = angular();
  for (int s = 0; s < 200; ++s) t.step();
  EXPECT_EQ(t.kgc_fallbacks(), 0u);
  EXPECT_LT(std::abs(angular().first - l0), 1e-12 * scale) << angular().first - l0;
}

// Balsara's factor: ~1 in pure compression, ~0 in rotation and in isochoric (plastic) shear.
TEST(ViscositySwitch, BalsaraFactorSeparatesCompressionFromShearAndRotation) {
  const double c = 5000.0, h = 1.3e-4;
  Mat<2> compression = -1e6 * Mat<2>::Identity(), rotation, shear, isochoric;
  rotation << 0.0, -1e5, 1e5, 0.0;
  shear << 0.0, 1e5, 0.0, 0.0;
  isochoric << -1e5, 0.0, 0.0, 1e5;
  EXPECT_GT(balsara_factor<2>(compression, c, h), 0.99);
  EXPECT_LT(balsara_factor<2>(rotation, c, h), 1e-3);
  EXPECT_LT(balsara_factor<2>(shear, c, h), 1e-3);
  EXPECT_LT(balsara_factor<2>(isochoric, c, h), 1e-3);
  EXPECT_EQ(balsara_factor<2>(Mat<2>::Zero(), c, h), 0.0);
}

// Morris-Monaghan: at rest f decays to f_min as the explicit step of df/dt = -(f - f_min) l c / h
// gives it; in compression it rises towards 1.
TEST(ViscositySwitch, MorrisMonaghanDecaysAtRestAndRisesInCompression) {
  PairSettings s;
  s.smoothing_length = 1.3e-4;
  s.viscosity_switch = ViscositySwitch::morris_monaghan;
  Particles<2> p;
  p.add(Vec<2>::Zero(), Vec<2>::Zero(), 1.0, 2700.0);
  p.sound_speed = {5000.0};
  p.viscosity_switch = {1.0};
  p.velocity_gradient = {Mat<2>::Zero()};
  const double dt = 1e-9, k = s.viscosity_decay * 5000.0 / s.smoothing_length;
  for (int n = 0; n < 50; ++n) update_viscosity_switch(p, s, dt);
  EXPECT_NEAR(p.viscosity_switch[0], s.viscosity_minimum + (1.0 - s.viscosity_minimum) * std::pow(1.0 - k * dt, 50),
              1e-12);
  p.velocity_gradient[0] = -1e6 * Mat<2>::Identity();  // div v = -2e6 /s: source 2e6 (1 - f) against decay k
  for (int n = 0; n < 2000; ++n) update_viscosity_switch(p, s, dt);
  const double source = 2e6, steady = (source + k * s.viscosity_minimum) / (source + k);
  EXPECT_NEAR(p.viscosity_switch[0], steady, 1e-6);
}
