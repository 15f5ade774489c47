// Oblique elastic impact with Coulomb friction in 3D (label long, docs/oblique-impact.md): the
// rigid 5 mm bead on glass of cases/oblique_sphere_glass_3d.toml at its shipped resolution, in the
// three regimes of Maw, Barber & Fawcett (1976): sticking from the start (Psi1 = 1.3), the
// transition (Psi1 = 3.5) and gross sliding (Psi1 = 11.3). In gross sliding the sphere leaves with
// omega = 5 mu (1 + e) V_n / (2 R) (e: the run's own), within the 5%; the spin is forward in
// every regime, and the tangential impulse grows towards mu J_n as the incidence gets shallower.
#include <gtest/gtest.h>

#include <cstdio>

#include "oblique_runs.hpp"

using namespace grit;
using namespace grit::verification;

namespace {

ObliqueRun run_sphere(double impact_angle_deg) {
  const ObliqueRun r = run_oblique<3>(std::string(GRIT_CASES_DIR) + "/oblique_sphere_glass_3d.toml",
                                      {"impactor.0.impact_angle_deg=" + std::to_string(impact_angle_deg)});
  std::printf("impact angle %.0f deg: Psi1 %.2f (sliding from %.2f), e %.4f, J_t/(mu J_n) %.4f, omega %.1f rad/s "
              "against sliding %.1f\n",
              impact_angle_deg, r.psi1(), r.sliding_threshold(), r.restitution(), r.impulse_ratio(), r.omega_z,
              -r.sliding_spin());
  return r;
}

}  // namespace

TEST(ObliqueImpactLong, SphereSpinsForwardInEveryRegimeAndAsCoulombSaysInGrossSliding) {
  const ObliqueRun stick = run_sphere(82.0), transition = run_sphere(70.0), sliding = run_sphere(40.0);
  for (const ObliqueRun* r : {&stick, &transition, &sliding}) {
    ASSERT_TRUE(r->rebounded);
    EXPECT_LT(r->omega_z, 0.0) << "forward spin at Psi1 = " << r->psi1();
    EXPECT_GT(r->restitution(), 0.9);
    EXPECT_LT(r->restitution(), 1.0 + 1e-9);
    EXPECT_LT(r->impulse_ratio(), 1.0 + 1e-3);  // Coulomb, particle by particle
  }
  ASSERT_LT(stick.psi1(), 0.5 * stick.sliding_threshold());
  ASSERT_GT(sliding.psi1(), 1.5 * sliding.sliding_threshold());
  EXPECT_NEAR(-sliding.omega_z / sliding.sliding_spin(), 1.0, 0.05);
  EXPECT_GT(sliding.impulse_ratio(), 0.97);
  EXPECT_LT(stick.impulse_ratio(), transition.impulse_ratio());
  EXPECT_LT(transition.impulse_ratio(), sliding.impulse_ratio());
}
