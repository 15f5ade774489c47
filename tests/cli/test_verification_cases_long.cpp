// The verification cases at their shipped resolution (minutes: label long). The numbers they print
// are those of docs/verification-cases.md.
#include "verification_runs.hpp"

using namespace grit::verification;

// The shipped case: dx = 1 mm as in Gray et al. 2001, to 400 us.
TEST(VerificationCasesLong, RubberRingsBounceApartWhole) {
  const RingsRun r = run_rings({});
  expect_rings_bounce_apart_whole(r, 2e-3);
}

// The shipped cases: dx = D0 / 18, to 80 us: the bars have stopped (what is left is their elastic
// rebound, a few m/s). Against the measured bars of cases/reference/, within what the method
// achieves at this spacing (docs/energy.md section 4: frictionless, Balsara-switched viscosity, the
// materials as written). The bounds are those measured, rounded out to the next percent, so
// that a change for the worse fails; they are not the goal of 3% and 5%, which the
// extrapolated copper length misses (the foot depends on the wall's friction).
void expect_measured_taylor(const std::string& scene, const std::string& table, double speed,
                            double length_tolerance, double foot_tolerance) {
  const TaylorRun r = run_taylor({}, scene);
  expect_taylor_bar(r, speed);
  EXPECT_LT(r.final_speed, 0.1 * speed);
  const double length = r.extent.size().y() * 1e3, foot = 2 * r.extent.end_radius * 1e3;
  const double length_ref = reference_value(table, "bar_final_length"), foot_ref = reference_value(table, "bar_foot_diameter");
  std::printf("%s at dx = D0/18: final length %.3f mm (measured %.3f), foot diameter %.3f mm (measured %.3f)\n",
              scene.c_str(), length, length_ref, foot, foot_ref);
  EXPECT_NEAR(length / length_ref, 1.0, length_tolerance);
  EXPECT_NEAR(foot / foot_ref, 1.0, foot_tolerance);
}

TEST(VerificationCasesLong, TaylorBarCopperAgainstTheMeasuredBar) {
  expect_measured_taylor("taylor_bar_copper_3d.toml", "taylor_ofhc_copper.csv", 190.0, 0.05, 0.18);
}

TEST(VerificationCasesLong, TaylorBarAluminiumAgainstTheMeasuredBar) {
  expect_measured_taylor("taylor_bar_al6061_3d.toml", "taylor_al6061_t6.csv", 373.0, 0.07, 0.14);
}

// Without the artificial stress the tensile instability breaks the rings up (Gray et al. 2001):
// the run is the shipped case with the effect removed.
TEST(VerificationCasesLong, RubberRingsWithoutArtificialStressBreakUp) {
  const RingsRun r = run_rings({"effects=[\"elasticity\", \"artificial_viscosity\", \"xsph\"]"});
  EXPECT_TRUE(r.finite);
  EXPECT_LT(r.momentum_error, 1e-12);
  ASSERT_EQ(r.disconnected.size(), 2u);
  EXPECT_GT(r.disconnected[0] + r.disconnected[1], 0u) << "the rings stayed whole without artificial stress";
}
