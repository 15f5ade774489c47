// Failed particles (damage >= 1) carry no deviatoric stress and no tension, but keep their mass,
// their compressive pressure and their motion; dilated, they are held at the zero-pressure density.
#include <gtest/gtest.h>

#include <cmath>

#include "models.hpp"
#include "sph/material_update.hpp"

using namespace grit::sph;

TEST(Failure, FailedParticlesCarryNoTensionAndNoDeviatoricStress) {
  auto model = test_models::elastic_model(2700.0, 68.9e9, 0.33, 1e-4);
  Particles<2> p;
  for (int i = 0; i < 4; ++i) p.add(Vec<2>(i * 1e-4, 0), Vec<2>::Zero(), 2.7e-5, 2700.0);
  p.damage = {1.0, 1.0, 0.5, 0.5};
  p.density = {2600.0, 2800.0, 2600.0, 2800.0};  // expanded, compressed, expanded, compressed
  p.deviatoric_stress.assign(4, Mat<2>::Zero());
  p.stress_zz.assign(4, 0.0);
  p.velocity_gradient.assign(4, Mat<2>{{0.0, 1e4}, {0.0, 0.0}});  // simple shear
  update_pressure(p, model.material, true);
  const double K = model.material.elastic.bulk_modulus();
  EXPECT_EQ(p.pressure[0], 0.0) << "failed and expanded: no tension";
  EXPECT_EQ(p.density[0], 2700.0) << "failed and expanded: held at the zero-pressure density (rho0 for this EOS)";
  EXPECT_EQ(p.density[1], 2800.0) << "failed but compressed: continuity's density stands";
  EXPECT_EQ(p.density[2], 2600.0) << "intact material dilates";
  // P-wave speed with strength, bulk wave speed once failed (no deviatoric stress, no shear stiffness).
  const double G = model.material.elastic.shear_modulus();
  EXPECT_NEAR(p.sound_speed[0], std::sqrt(K / 2700.0), 1e-14 * p.sound_speed[0]);
  EXPECT_NEAR(p.sound_speed[2], std::sqrt(K / 2700.0 + 4.0 / 3.0 * G / 2600.0), 1e-14 * p.sound_speed[2]);
  EXPECT_NEAR(p.pressure[1], K * (2800.0 / 2700.0 - 1.0), 1e-6 * K) << "failed but compressed keeps pressure";
  EXPECT_NEAR(p.pressure[2], K * (2600.0 / 2700.0 - 1.0), 1e-6 * K) << "intact material carries tension";
  advance_deviatoric_stress(p, model.material.elastic, 1e-8);
  EXPECT_EQ(p.deviatoric_stress[0], Mat<2>::Zero());
  EXPECT_EQ(p.deviatoric_stress[1], Mat<2>::Zero());
  EXPECT_GT(std::abs(p.deviatoric_stress[2](0, 1)), 0.0) << "intact material shears";
  // Shear stress increment 2 G dt edot_xy = G dt du/dy.
  EXPECT_NEAR(p.deviatoric_stress[2](0, 1), model.material.elastic.shear_modulus() * 1e-8 * 1e4, 1e-9 * 1e6);
}
