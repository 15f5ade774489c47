// Checks on the shipped impact cases that hold whatever the experimental data say
// (docs/validation.md): the crater against the energy bound, the mirror symmetry of a normal impact,
// the rotation sense against the orientation, the speed scaling of the rotation, and convergence
// with resolution. Coarse (dx doubled) in CI; the full variant runs the cases as written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "sph/constitutive/materials.hpp"

namespace {

namespace fs = std::filesystem;
using grit::cli::Summary;

constexpr bool full = GRIT_VALIDATION_FULL != 0;

// The target's initial yield stress A, Pa (Al6061-T6 as cases/materials.toml and its preset say).
const double kYield = grit::sph::al6061_t6().flow.A;

fs::path square_case() { return fs::path(GRIT_CASES_DIR) / "square_al6061_2d.toml"; }
fs::path rhombus_case() { return fs::path(GRIT_CASES_DIR) / "rhombus_copper_2d.toml"; }
fs::path grain_3d_case() { return fs::path(GRIT_CASES_DIR) / "grain_al6061_3d.toml"; }

// Runs a case with overrides; few frames, positions only. Coarse (the CI variant): at twice the
// case's spacing. Damage as written: since the MLS filter keeps failed and intact particles apart
// (the cascade, docs/validation.md section 1) every check runs with it.
Summary run(const fs::path& scene, std::vector<std::string> overrides, bool coarse = !full) {
  static int serial = 0;
  grit::cli::RunOptions o;
  o.scene = scene;
  o.out = fs::temp_directory_path() / ("grit-validation-" + std::to_string(::getpid()) + "-" + std::to_string(serial++));
  o.overrides = {"output.fields=[\"position\"]", "output.interval=50e-6"};
  if (coarse) o.overrides.push_back("target.resolution=200e-6");  // both cases are written at dx = 100 um
  o.overrides.insert(o.overrides.end(), overrides.begin(), overrides.end());
  const grit::cli::RunResult r = grit::cli::run_scene_result(o, true);
  fs::remove_all(o.out);
  EXPECT_EQ(r.exit_code, 0) << r.summary.failure;
  EXPECT_TRUE(r.summary.end_reason == "end.after_contact" || r.summary.end_reason == "end.max_time" ||
              r.summary.end_reason == "end.time")
      << r.summary.end_reason;
  std::string keys;
  for (const auto& k : overrides) keys += k + " ";
  std::printf("  %s%s: omega_z %.6g rad/s, rebound (%.6g, %.6g) m/s, crater depth %.4g um, area %.4g mm^2, "
              "plastic work %.4g J/m (%ld steps)\n",
              coarse ? "[coarse] " : "", keys.c_str(), r.summary.impactors[0].angular_velocity.z(),
              r.summary.impactors[0].rebound_velocity.x(), r.summary.impactors[0].rebound_velocity.y(),
              r.summary.crater.depth * 1e6, r.summary.crater.area * 1e6, r.summary.energy.plastic_work, r.summary.steps);
  return r.summary;
}

double omega(const Summary& s) { return s.impactors[0].angular_velocity.z(); }

TEST(SquareA1, CraterUnderTheEnergyBoundAndForwardRotation) {
  const Summary s = run(square_case(), {}, false);  // the case as written, in both variants
  const auto& imp = s.impactors[0];
  const double kinetic = 0.5 * imp.mass * imp.speed * imp.speed;  // J/m: 233 for the case
  EXPECT_NEAR(kinetic, 0.5 * 7850.0 * 4.78e-3 * 4.78e-3 * 51.0 * 51.0, 1e-9);
  EXPECT_GT(s.energy.plastic_work, 0.0);
  // Energy bound (method.md section 9). Displacing a crater of cross-section S plastically takes at
  // least the initial yield stress A per unit of area displaced (strain of order one at a flow
  // stress >= A; cutting, with its thin shear band, comes closest), so S <= E / A = 0.72 mm^2. The
  // estimate at a flow pressure of ~1 GPa (indentation, 3 A) is 0.24 mm^2: docs/validation.md
  // compares the run with both. The depth stays under the method's 0.5 mm.
  EXPECT_LT(s.crater.area, kinetic / kYield);
  EXPECT_GT(s.crater.depth, 0.0);
  EXPECT_LT(s.crater.depth, 0.5e-3);
  // Case A1 rotates forward (clockwise, omega_z < 0), as Dong et al. report: the contact impulse,
  // between the surface normal and -V, acts at the lowest corner (0.5, -0.87) a/sqrt(2) from the
  // centre, and its moment r x F is negative for any direction within 31 deg of -V.
  EXPECT_LT(omega(s), 0.0);
  EXPECT_GT(imp.rebound_velocity.y(), 0.0) << "it rebounds";
}

// The damage cascade (docs/validation.md section 1): at theta = -20 deg the front of failures once
// eroded 27 g/m (10 mm^2) after the impact, with 305 J/m of plastic work from 233 J/m. With damage,
// the energy bounds of CraterUnderTheEnergyBound must hold here too: crater S <= E/A, eroded mass
// <= rho E/A (a detached chip is displaced material), plastic work <= E (it cannot exceed the impact
// energy: the run's energy budget closes, and kinetic and internal energy are what the impact brought).
TEST(SquareCascade, DamagedImpactStaysUnderTheEnergyBound) {
  const Summary s = run(square_case(), {"impactor.0.theta_deg=-20.0"});
  const auto& imp = s.impactors[0];
  const double kinetic = 0.5 * imp.mass * imp.speed * imp.speed;  // J/m
  EXPECT_LT(s.crater.area, kinetic / kYield);
  EXPECT_LT(s.eroded_mass, 2700.0 * kinetic / kYield);
  EXPECT_LT(s.energy.plastic_work, kinetic);
}

TEST(SquareNormalImpact, MirrorOrientationsSpinOppositeWays) {
  // At 90 deg the case is mirror-symmetric about x = 0 (the lattice too), so theta -> -theta must
  // give omega -> -omega and v_x -> -v_x exactly, up to round-off grown through the run. For theta =
  // +20 deg the lowest corner (at 245 deg) lies behind the centre of mass: the upward contact force
  // there turns the square clockwise (omega_z < 0).
  const Summary plus = run(square_case(), {"impactor.0.impact_angle_deg=90.0", "impactor.0.theta_deg=20.0"});
  const Summary minus = run(square_case(), {"impactor.0.impact_angle_deg=90.0", "impactor.0.theta_deg=-20.0"});
  EXPECT_LT(omega(plus), 0.0);
  EXPECT_NEAR(omega(plus), -omega(minus), 1e-6 * std::abs(omega(plus)));
  const auto& vp = plus.impactors[0].rebound_velocity;
  const auto& vm = minus.impactors[0].rebound_velocity;
  EXPECT_NEAR(vp.x(), -vm.x(), 1e-6 * vp.norm());
  EXPECT_NEAR(vp.y(), vm.y(), 1e-6 * vp.norm());
}

TEST(SquareOblique, RotationSenseFollowsTheOrientation) {
  // The lowest corner sits at phi = 225 + theta deg (theta > 0) or 315 + theta (theta < 0) from the
  // centre, at r. The contact impulse points between the surface normal (0, 1) and -V = (-cos a,
  // sin a); its moment about the centre is r_x (normal) or |r| sin(phi + a) (along -V). Where both
  // have one sign the sense is certain:
  //   a = 46 deg, theta = +30: phi = 255, r_x < 0 and sin(301) < 0: forward (clockwise, omega_z < 0);
  //   a = 80 deg, theta = -30: phi = 285, r_x > 0 and sin(365) > 0: backward (omega_z > 0), and the
  //   square is thrown back: rebound angle above 90 deg (Dong et al. 2017).
  const Summary forward = run(square_case(), {"impactor.0.theta_deg=30.0"});
  const Summary backward = run(square_case(), {"impactor.0.theta_deg=-30.0", "impactor.0.impact_angle_deg=80.0"});
  EXPECT_LT(omega(forward), 0.0);
  EXPECT_GT(omega(backward), 0.0);
  EXPECT_GT(backward.impactors[0].rebound_angle_deg, 90.0);
}

#if GRIT_VALIDATION_FULL
TEST(SquareA1, RotationScalesWithSpeedAwayFromTheSenseBoundary) {
  // Rigid-plastic dimensional analysis: omega a / V = f(theta, alpha, rho V^2 / sigma_y), and the
  // last group changes f only weakly (Dong et al. 2017: rotation is set mainly by theta and alpha),
  // except where the sense itself is undecided. For theta < 0 at alpha = 46 deg the lowest corner's
  // moment arm gives a normal impulse a backward moment and an impulse along -V a forward one
  // (RotationSenseFollowsTheOrientation), so the sense follows the impulse's direction, which the
  // speed sets: A1's own pose, theta = -15, turns forward at 30 and 51 m/s and backward at 80 (the
  // scan of docs/validation.md section 1: backward for theta = -15..-3 at 80 m/s, -12 and -3 at 51,
  // never at 30). At theta = -27 the lowest corner sits at phi = 288 deg: the arm of an impulse along
  // -V is 1.8 times A1's (|sin(phi + alpha)| 0.44 against 0.24), the normal impulse's 0.6 times (r_x
  // 0.31 against 0.50), and every speed scanned turns forward; there, over V = 30..80 m/s, the sense
  // stays and omega a / V stays within a factor of 1.5 (measured 1.13). With damage, read at 100 us
  // (see FractureConvergesWithResolution).
  std::vector<double> scaled;
  for (const double v : {30.0, 51.0, 80.0}) {
    const Summary s = run(square_case(), {"impactor.0.speed=" + std::to_string(v), "impactor.0.theta_deg=-27.0",
                                          "end={time=100e-6}"}, false);
    EXPECT_LT(omega(s), 0.0) << v;
    scaled.push_back(omega(s) * 4.78e-3 / v);
  }
  const auto [lo, hi] = std::minmax_element(scaled.begin(), scaled.end());
  EXPECT_LT(*lo / *hi, 1.5);  // both negative: the ratio of the largest to the smallest magnitude
}

// Relative difference of two runs' values, on the larger magnitude.
double relative_change(double a, double b) { return std::abs(a - b) / std::max(std::abs(a), std::abs(b)); }

TEST(SquareA1, FractureConvergesWithResolution) {
  // dx = 62.5, 50, 40 um (each divides the 12 x 5 mm target), damage with the fracture-energy law as
  // the material writes it, all read at t = 100 us: a fragment riding on the square keeps touching it
  // to 90-100 us, so runs ended by after_contact would compare different instants. With the
  // artificial stress of the metal scenes (epsilon 0.1, decisions.md) the goals hold between
  // the two finest (docs/validation.md section 5, measured: depth 3.2 %, eroded mass 6.3 %, omega
  // 2.6 %, rebound speed 2.6 %), and omega's change shrinks from the pair before (4.3 %). The eroded
  // mass is a few particles off the lip at each spacing (3 and 5): the bound says that no chip tears
  // off at one spacing and holds at the other; a single pose's chip is a threshold event, whose
  // convergence is measured on orientation means (scripts/orientation_study.py).
  std::vector<Summary> runs;
  for (const char* dx : {"62.5e-6", "50e-6", "40e-6"})
    runs.push_back(run(square_case(), {std::string("target.resolution=") + dx, "end={time=100e-6}"}, false));
  const Summary& a = runs[1];
  const Summary& b = runs[2];
  EXPECT_LT(relative_change(a.crater.depth, b.crater.depth), 0.10);
  EXPECT_LT(relative_change(a.eroded_mass, b.eroded_mass), 0.20);
  EXPECT_LT(relative_change(a.impactors[0].rebound_speed, b.impactors[0].rebound_speed), 0.03);
  EXPECT_LT(relative_change(omega(a), omega(b)), 0.03);
  EXPECT_LT(relative_change(omega(a), omega(b)), relative_change(omega(runs[0]), omega(a))) << "omega converges";
  EXPECT_GT(b.eroded_mass, 0.0) << "the finest run erodes";
}

TEST(RhombusCopper, CutConvergesWithResolution) {
  // dx = 62.5, 50, 40 um (each divides the 14 x 5 mm target), read at 100 us. Copper's Johnson-Cook
  // criterion is never met here (eps_f = 5.4 in shear): no work of fracture at any spacing, the study
  // tests the ploughing cut. With the metal scenes' artificial stress and the MLS filter of
  // docs/energy.md 2b the goals hold between the two finest (docs/validation.md section 2,
  // measured: depth 3.5 %, rebound speed 0.8 %, omega 2.5 %), and omega's change shrinks from the
  // pair before (3.3 %). Eroded mass is not compared: nothing erodes at any spacing.
  std::vector<Summary> runs;
  for (const char* dx : {"62.5e-6", "50e-6", "40e-6"})
    runs.push_back(run(rhombus_case(), {std::string("target.resolution=") + dx, "end={time=100e-6}"}, false));
  for (const Summary& s : runs) EXPECT_EQ(s.energy.target.fracture_energy, 0.0) << "copper does not fracture here";
  const Summary& a = runs[1];
  const Summary& b = runs[2];
  EXPECT_LT(relative_change(a.crater.depth, b.crater.depth), 0.10);
  EXPECT_LT(relative_change(a.impactors[0].rebound_speed, b.impactors[0].rebound_speed), 0.03);
  EXPECT_LT(relative_change(omega(a), omega(b)), 0.03);
  EXPECT_LT(relative_change(omega(a), omega(b)), relative_change(omega(runs[0]), omega(a))) << "omega converges";
}
#endif

// The 3D grain as written (it is coarse already, dx = 200 um, in both variants): the 3D form of the
// energy bound, crater volume <= E / A (displacing a volume plastically takes at least A per unit
// volume), and a rebound.
TEST(Grain3D, CraterVolumeUnderTheEnergyBound) {
  const Summary s = run(grain_3d_case(), {}, false);
  const auto& imp = s.impactors[0];
  const double kinetic = 0.5 * imp.mass * imp.speed * imp.speed;  // J: 0.057 for the case
  EXPECT_NEAR(kinetic, s.energy.initial_total, 1e-12 * kinetic);  // no initial spin, target at rest
  EXPECT_GT(s.energy.plastic_work, 0.0);
  EXPECT_GT(s.crater.volume, 0.0);
  EXPECT_LT(s.crater.volume, kinetic / kYield);
  EXPECT_GT(imp.rebound_velocity.y(), 0.0) << "it rebounds";
}

TEST(RhombusCopper, CutsAndRebounds) {
  const Summary s = run(rhombus_case(), {});
  EXPECT_GT(s.energy.plastic_work, 0.0);
  EXPECT_GT(s.crater.depth, 0.0);
  // The same energy bound as for A1 with copper's A = 90 MPa: S <= 233 J/m / A = 2.6 mm^2.
  EXPECT_LT(s.crater.area, 233.3 / 90e6);
}

}  // namespace
