// Oblique elastic impact with Coulomb friction, 2D and coarse (docs/oblique-impact.md): a rigid
// disc on a glass half-plane, cases/oblique_disc_glass_2d.toml at 1.5 times its spacing (2.9
// particles across the contact half-width; at 2 the spin overshoots by 5% and e exceeds 1, see
// docs/oblique-impact.md). In gross sliding the tangential impulse is mu times the normal one and the disc leaves with
// omega = 2 mu (1 + e) V_n / R (e: the run's own normal restitution); the goal of 5% is the issue's.
// Near-normal incidence sticks first: less tangential impulse than sliding gives (the theory's
// ratio J_t / (mu J_n) at Psi1 = 1.3 is 0.31), and the spin is forward in every regime.
#include <gtest/gtest.h>

#include <cstdio>

#include "oblique_runs.hpp"

using namespace grit;
using namespace grit::verification;

namespace {

ObliqueRun run_disc(double impact_angle_deg) {
  return run_oblique<2>(std::string(GRIT_CASES_DIR) + "/oblique_disc_glass_2d.toml",
                        {"target.resolution=37.5e-6", "impactor.0.impact_angle_deg=" + std::to_string(impact_angle_deg)});
}

void print(const char* what, const ObliqueRun& r) {
  std::printf("%s: Psi1 %.2f (sliding from %.2f), e %.4f, J_t/(mu J_n) %.4f, omega %.1f rad/s against sliding %.1f\n",
              what, r.psi1(), r.sliding_threshold(), r.restitution(), r.impulse_ratio(), r.omega_z, -r.sliding_spin());
}

}  // namespace

TEST(ObliqueImpact, DiscInGrossSlidingSpinsAsCoulombSays) {
  const ObliqueRun r = run_disc(40.0);  // Psi1 = 11.3, far beyond the threshold 4.3
  print("sliding", r);
  ASSERT_TRUE(r.rebounded);
  ASSERT_GT(r.psi1(), 1.5 * r.sliding_threshold());
  // An elastic target returns at most the normal energy it was given.
  EXPECT_GT(r.restitution(), 0.9);
  EXPECT_LT(r.restitution(), 1.0 + 1e-9);
  // Coulomb caps every particle's friction at mu times its normal force: the sums obey it too.
  EXPECT_LT(r.impulse_ratio(), 1.0 + 1e-3);
  EXPECT_GT(r.impulse_ratio(), 0.95);
  EXPECT_LT(r.omega_z, 0.0) << "friction at the bottom spins the disc forward";
  EXPECT_NEAR(-r.omega_z / r.sliding_spin(), 1.0, 0.05);
}

TEST(ObliqueImpact, DiscNearNormalIncidenceSticksAndStillSpinsForward) {
  const ObliqueRun r = run_disc(82.0);  // Psi1 = 1.34: the contact sticks from the start
  print("sticking", r);
  ASSERT_TRUE(r.rebounded);
  ASSERT_LT(r.psi1(), 0.5 * r.sliding_threshold());
  EXPECT_LT(r.omega_z, 0.0);
  EXPECT_LT(r.impulse_ratio(), 0.8) << "a sticking contact takes less than the sliding impulse";
  EXPECT_GT(r.impulse_ratio(), 0.0);
}
