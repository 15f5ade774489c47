// The parts of a sequence that need no run: the [sequence] plan (drawn values reproducible, within
// their range, in the documented order; listed values as listed), its validation messages, the
// scene hash, the launch height above a deformed surface, and the carry-over between impacts.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "cli/scene/scene.hpp"
#include "cli/scene/target_builder.hpp"
#include "cli/scene/uniform_draw.hpp"
#include "cli/sequence/carry.hpp"
#include "cli/sequence/launch.hpp"
#include "sph/constitutive/materials.hpp"
#include "sph/lattice.hpp"
#include "tests/support/files.hpp"

namespace grit::cli {
namespace {

namespace fs = std::filesystem;
const fs::path scene_file = GRIT_SEQUENCE_SCENE;

// The test scene with its [sequence] table replaced by `sequence` (and paths made absolute).
fs::path scene_with(const std::string& name, const std::string& sequence, const std::string& before = "") {
  std::string text = grit::testing::read_text(scene_file);
  text = text.substr(0, text.find("[sequence]"));
  for (std::size_t at = text.find("../../cases"); at != std::string::npos; at = text.find("../../cases"))
    text.replace(at, std::string("../../cases").size(), std::string(GRIT_SOURCE_DIR) + "/cases");
  const fs::path path = fs::path(::testing::TempDir()) / ("grit_sequence_" + name + ".toml");
  std::ofstream(path) << before << text << sequence;
  return path;
}

std::string error_of(const fs::path& file, std::vector<std::string> overrides = {}) {
  try {
    (void)scene::load_scene(file, overrides);
  } catch (const scene::SceneError& error) {
    return error.what();
  }
  return "";
}

#define EXPECT_CONTAINS(message, text) \
  EXPECT_NE(std::string(message).find(text), std::string::npos) << "message: " << (message) << "\nexpected: " << (text)

// ---- the plan ----

TEST(SequencePlan, DrawsAreReproducibleWithinTheirRangesAndInTheDocumentedOrder) {
  const scene::Scene a = scene::load_scene(scene_file), b = scene::load_scene(scene_file);
  ASSERT_TRUE(a.sequence.has_value());
  const auto& impacts = a.sequence->impacts;
  ASSERT_EQ(impacts.size(), 3u);
  // The documented order: per impact x, then theta, from one std::mt19937_64 seeded with `seed`.
  std::mt19937_64 generator(7);
  for (std::size_t k = 0; k < impacts.size(); ++k) {
    const double x = scene::uniform_draw(generator(), -0.5e-3, 0.5e-3);
    const double theta = scene::uniform_draw(generator(), -45.0, 45.0);
    EXPECT_EQ(impacts[k].x, x) << k;
    EXPECT_EQ(impacts[k].theta_deg, theta) << k;
    EXPECT_GE(impacts[k].x, -0.5e-3);
    EXPECT_LT(impacts[k].x, 0.5e-3);
    EXPECT_GE(impacts[k].theta_deg, -45.0);
    EXPECT_LT(impacts[k].theta_deg, 45.0);
    EXPECT_EQ(impacts[k].x, b.sequence->impacts[k].x);
    EXPECT_EQ(impacts[k].theta_deg, b.sequence->impacts[k].theta_deg);
    // The orientation is theta about z; speed and angle are the impactor's.
    EXPECT_NEAR(impacts[k].orientation.angularDistance(
                    Eigen::Quaterniond(Eigen::AngleAxisd(theta * M_PI / 180.0, Eigen::Vector3d::UnitZ()))),
                0.0, 1e-15);
    EXPECT_EQ(impacts[k].speed, 150.0);
    EXPECT_EQ(impacts[k].velocity, a.impactors[0].velocity);
  }
  // Another seed, another plan, another hash.
  const scene::Scene c = scene::load_scene(scene_file, std::vector<std::string>{"sequence.seed=8"});
  EXPECT_NE(c.sequence->impacts[0].x, impacts[0].x);
  EXPECT_NE(c.hash, a.hash);
}

TEST(SequencePlan, ListedValuesAreUsedAsListed) {
  const fs::path file = scene_with("listed", R"([sequence]
impacts = 3
x = [-1e-3, 0.0, 1e-3]
theta_deg = [0.0, 10.0, -10.0]
speed = [100.0, 120.0, 140.0]
impact_angle_deg = [30.0, 60.0, 90.0]
)");
  const scene::Scene s = scene::load_scene(file);
  ASSERT_TRUE(s.sequence.has_value());
  const double xs[] = {-1e-3, 0.0, 1e-3}, thetas[] = {0.0, 10.0, -10.0}, speeds[] = {100.0, 120.0, 140.0},
               angles[] = {30.0, 60.0, 90.0};
  for (std::size_t k = 0; k < 3; ++k) {
    const scene::PlannedImpact& p = s.sequence->impacts[k];
    EXPECT_EQ(p.x, xs[k]);
    EXPECT_EQ(p.theta_deg, thetas[k]);
    EXPECT_EQ(p.speed, speeds[k]);
    EXPECT_EQ(p.impact_angle_deg, angles[k]);
    const double a = angles[k] * M_PI / 180.0;
    EXPECT_EQ(p.velocity, Eigen::Vector3d(speeds[k] * std::cos(a), -speeds[k] * std::sin(a), 0.0));
  }
  EXPECT_TRUE(s.sequence->cool_between_impacts);
  // The [sequence] keys are part of the model: another list, another hash; [output] is not.
  const scene::Scene other = scene::load_scene(file, std::vector<std::string>{"sequence.x=[-1e-3, 0.0, 0.5e-3]"});
  EXPECT_NE(other.hash, s.hash);
  const scene::Scene output = scene::load_scene(file, std::vector<std::string>{"output.interval=1e-6"});
  EXPECT_EQ(output.hash, s.hash);
}

TEST(SequencePlan, RandomOrientationsIn3DAreUnitQuaternionsDrawnAfterXAndZ) {
  const std::string cases = std::string(GRIT_SOURCE_DIR) + "/cases";
  const fs::path file = fs::path(::testing::TempDir()) / "grit_sequence_3d.toml";
  std::ofstream(file) << "materials = \"" << cases << "/materials.toml\"\n"
                      << R"(effects = ["elasticity"]
[target]
material = "al6061_t6"
dimension = 3
lower = [-1e-3, -1e-3, -1e-3]
upper = [1e-3, 0.0, 1e-3]
resolution = 200e-6
clamped = ["bottom"]
[[impactor]]
shape = ")" << cases << R"(/shapes/shard.stl"
length_unit = 0.2e-3
density = 7850
gap = 10e-6
speed = 50.0
impact_angle_deg = 45.0
[end]
time = 1e-6
[sequence]
impacts = 4
x_range = [-0.5e-3, 0.5e-3]
z_range = [-0.2e-3, 0.2e-3]
random_orientation = true
seed = 3
)";
  const scene::Scene s = scene::load_scene(file);
  std::mt19937_64 generator(3);
  for (const scene::PlannedImpact& p : s.sequence->impacts) {
    EXPECT_EQ(p.x, scene::uniform_draw(generator(), -0.5e-3, 0.5e-3));
    EXPECT_EQ(p.z, scene::uniform_draw(generator(), -0.2e-3, 0.2e-3));
    // Shoemake: |q| = sqrt((1 - u1) + u1) = 1 before the normalisation, up to round-off.
    const double u1 = scene::uniform_draw(generator(), 0.0, 1.0);
    const double u2 = scene::uniform_draw(generator(), 0.0, 1.0), u3 = scene::uniform_draw(generator(), 0.0, 1.0);
    EXPECT_NEAR(p.orientation.w(), std::sqrt(u1) * std::cos(2 * M_PI * u3), 1e-15);
    EXPECT_NEAR(p.orientation.x(), std::sqrt(1 - u1) * std::sin(2 * M_PI * u2), 1e-15);
    EXPECT_NEAR(p.orientation.norm(), 1.0, 1e-15);
    EXPECT_TRUE(std::isnan(p.theta_deg));
  }
  // 2D keys are refused in 3D.
  EXPECT_CONTAINS(error_of(file, {"sequence.theta_deg=[0.0, 0.0, 0.0, 0.0]"}),
                  "key 'sequence.theta_deg' is accepted only in 2D scenes");
}

// ---- validation: each message names the key and what is accepted ----

TEST(SequencePlan, BadKeysAreErrorsThatNameTheKeyAndWhatIsAccepted) {
  struct Bad {
    std::vector<std::string> overrides;
    std::string fragment;
  };
  const std::vector<Bad> bad = {
      {{"sequence.impact=3"}, "unknown key 'sequence.impact': did you mean 'sequence.impacts'?"},
      {{"sequence.impacts=0"}, "key 'sequence.impacts' = 0 is out of range: accepted 1 <= impacts <= 1e5"},
      {{"sequence.x=[0.0, 1e-4]"}, "keys 'sequence.x' and 'sequence.x_range' exclude each other: accepted one"},
      {{"sequence.x_range=[1e-4, -1e-4]"},
       "key 'sequence.x_range' = [1e-4, -1e-4] is not a range: accepted [low, high] with low < high"},
      {{"sequence.x_range=[-1e-3, 3e-3]"},
       "key 'sequence.x_range' = [-0.001, 0.003] reaches outside the target: accepted x positions within (-0.002, "
       "0.002) m"},
      {{"sequence.theta_deg=[0.0, 1.0]"}, "key 'sequence.theta_deg' has 2 values, but sequence.impacts = 3: accepted "
                                          "one value per impact"},
      {{"sequence.random_orientation=true"}, "key 'sequence.random_orientation' is accepted only in 3D scenes"},
      {{"sequence.seed=-1"}, "key 'sequence.seed' = -1 is out of range: accepted seed >= 0"},
      {{"sequence.impact_angle_deg=[30.0, 200.0, 30.0]"},
       "key 'sequence.impact_angle_deg[1]' = 200 is out of range: accepted 0 < impact_angle_deg < 180"},
  };
  for (const Bad& b : bad) EXPECT_CONTAINS(error_of(scene_file, b.overrides), b.fragment);

  // Cross-key rules that need a file of their own.
  EXPECT_CONTAINS(error_of(scene_with("no_x", "[sequence]\nimpacts = 2\n")),
                  "[sequence] needs key 'sequence.x' (one x per impact, m) or key 'sequence.x_range' ([low, high], m)");
  EXPECT_CONTAINS(error_of(scene_with("no_impacts", "[sequence]\nx = [0.0]\n")),
                  "missing key 'sequence.impacts' (integer)");
  const fs::path velocity_form = scene_with("velocity_form", "[sequence]\nimpacts = 1\nx = [0.0]\nspeed = [10.0]\n");
  std::string text = grit::testing::read_text(velocity_form);
  text.replace(text.find("speed = 150.0"), std::string("speed = 150.0").size(), "velocity = [130.0, -75.0]");
  text.replace(text.find("impact_angle_deg = 30.0"), std::string("impact_angle_deg = 30.0").size(), "");
  std::ofstream(velocity_form) << text;
  const std::string velocity_message = error_of(velocity_form);
  EXPECT_CONTAINS(velocity_message, velocity_form.string() + ":");
  EXPECT_CONTAINS(velocity_message, "key 'sequence.speed' needs the impactor's speed form: keys 'impactor.0.speed' and "
                                    "'impactor.0.impact_angle_deg' instead of 'impactor.0.velocity'");
  const fs::path position_form = scene_with("position_form", "[sequence]\nimpacts = 1\nx = [0.0]\n");
  text = grit::testing::read_text(position_form);
  text.replace(text.find("gap = 10e-6"), std::string("gap = 10e-6").size(), "position = [0.0, 1e-3]");
  std::ofstream(position_form) << text;
  EXPECT_CONTAINS(error_of(position_form), "key 'impactor.0.gap' (m) is needed instead of 'impactor.0.position'");
  const fs::path two = scene_with("two_impactors", "[sequence]\nimpacts = 1\nx = [0.0]\n");
  text = grit::testing::read_text(two);
  const auto from = text.find("[[impactor]]"), to = text.find("[rigid]");
  std::string second = text.substr(from, to - from);
  second.replace(second.find("gap = 10e-6"), std::string("gap = 10e-6").size(), "gap = 2e-3");
  text.insert(to, second);
  std::ofstream(two) << text;
  EXPECT_CONTAINS(error_of(two), "[sequence] re-launches one moving impactor at every impact, but the scene has 2 "
                                 "[[impactor]] table(s): accepted exactly one [[impactor]] with fixed = false");
}

// ---- the launch: gap above the deformed surface ----

struct LaunchCase {
  scene::Scene scene;
  sph::Particles<2> particles;
  double dx, top, a;  // spacing, the top face, the square's side
};

LaunchCase flat_target(double theta_deg) {
  LaunchCase c{scene::load_scene(scene_file, std::vector<std::string>{"impactor.0.theta_deg=" + std::to_string(theta_deg)}),
               {}, 0.0, 0.0, 0.956e-3};
  c.particles = scene::build_target_particles<2>(c.scene);
  c.dx = c.scene.target.resolution;
  c.top = c.scene.target.top();
  return c;
}

// The index of the top particle nearest to x.
std::size_t top_particle_near(const sph::Particles<2>& p, double x) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double d = std::abs(p.position[i][0] - x), b = std::abs(p.position[best][0] - x);
    if (d < b - 1e-12 || (d < b + 1e-12 && p.position[i][1] > p.position[best][1])) best = i;
  }
  return best;
}

TEST(SequenceLaunch, OnTheFlatTargetTheGapIsTheSingleRunsGap) {
  // The loader places a single run's impactor with its lowest vertex `gap` above the top face; the
  // launch rule must give the same height on the undeformed lattice. They differ only by the
  // round-off of the top layer's y = lower + (k + 1/2) dx (a few ulp of 1.5e-3 m, ~1e-18 m).
  for (const double theta : {0.0, 20.0, 45.0, -33.0}) {
    const LaunchCase c = flat_target(theta);
    const scene::ImpactorSpec& imp = c.scene.impactors[0];
    const Launch l = launch_height<2>(*imp.shape, imp.orientation, imp.position[0], 0.0, c.particles, c.dx, *imp.gap);
    EXPECT_NEAR(l.centre_y, imp.position[1], 1e-15) << theta;
    EXPECT_NEAR(l.surface_y, c.top, 1e-15) << theta;
    EXPECT_GT(l.columns, 0u);
  }
}

TEST(SequenceLaunch, ALipUnderTheImpactorRaisesItAndOneBesideItDoesNot) {
  const double gap = 10e-6;
  // theta = 0: the square's bottom face is flat at y = -a/2 over |x| <= a/2. A particle raised by
  // 3 dx under it binds: centre = its top + a/2 + gap, exactly.
  {
    LaunchCase c = flat_target(0.0);
    const auto& shape = *c.scene.impactors[0].shape;
    const std::size_t i = top_particle_near(c.particles, 0.3e-3);
    c.particles.position[i][1] += 3 * c.dx;
    const double lip_top = c.particles.position[i][1] + 0.5 * c.dx;
    const Launch l = launch_height<2>(shape, Eigen::Quaterniond::Identity(), 0.0, 0.0, c.particles, c.dx, gap);
    EXPECT_NEAR(l.centre_y, lip_top + 0.5 * c.a + gap, 1e-15);
    EXPECT_NEAR(l.surface_y, lip_top, 1e-15);
    // Beside the footprint (its column clear of |x| <= a/2) it changes nothing.
    LaunchCase d = flat_target(0.0);
    const std::size_t j = top_particle_near(d.particles, 0.5 * d.a + 0.5 * d.dx + 0.2 * d.dx);
    ASSERT_GT(d.particles.position[j][0] - 0.5 * d.dx, 0.5 * d.a);
    d.particles.position[j][1] += 3 * d.dx;
    const Launch m = launch_height<2>(shape, Eigen::Quaterniond::Identity(), 0.0, 0.0, d.particles, d.dx, gap);
    EXPECT_NEAR(m.centre_y, d.top + 0.5 * d.a + gap, 1e-15);
  }
  // theta = 45: a corner down, the outline y = -c + |x| (c = a/sqrt 2, the half diagonal). A lip
  // particle at x_b > dx/2 meets it first at its column's inner edge x_b - dx/2, so the centre sits
  // at top_b + c - (x_b - dx/2) + gap when that exceeds the flat-surface height top + c + gap.
  {
    LaunchCase c = flat_target(45.0);
    const auto& imp = c.scene.impactors[0];
    const double half_diagonal = c.a / std::sqrt(2.0);
    const std::size_t i = top_particle_near(c.particles, 0.25e-3);
    c.particles.position[i][1] += 3 * c.dx;
    const double xb = c.particles.position[i][0], lip_top = c.particles.position[i][1] + 0.5 * c.dx;
    const double expected = lip_top + half_diagonal - (xb - 0.5 * c.dx) + gap;
    ASSERT_GT(expected, c.top + half_diagonal + gap);
    const Launch l = launch_height<2>(*imp.shape, imp.orientation, 0.0, 0.0, c.particles, c.dx, gap);
    // Round-off: the turned vertices (a rotation by 45 deg) and the edge's interpolation, ~1e-18 m.
    EXPECT_NEAR(l.centre_y, expected, 1e-15);
  }
}

rigid::Shape cube(double a) {
  const double h = 0.5 * a;
  std::vector<Eigen::Vector3d> v;
  for (int k = 0; k < 8; ++k) v.emplace_back(k & 1 ? h : -h, k & 2 ? h : -h, k & 4 ? h : -h);
  const std::vector<rigid::Triangle> t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return rigid::Shape::mesh(v, t, "cube");
}

TEST(SequenceLaunch, In3DTheMeshIsClippedOverEachParticleColumn) {
  const double dx = 100e-6, a = 0.6e-3, gap = 10e-6;
  sph::Particles<3> p = sph::lattice_block<3>(sph::Vec<3>(-1e-3, -0.5e-3, -1e-3), sph::Vec<3>(1e-3, 0.0, 1e-3), dx, 2700.0);
  const rigid::Shape box = cube(a);
  // Flat bottom on the flat lattice: the bottom face a/2 below the centre, `gap` above y = 0.
  const Launch flat = launch_height<3>(box, Eigen::Quaterniond::Identity(), 0.0, 0.0, p, dx, gap);
  EXPECT_NEAR(flat.centre_y, 0.5 * a + gap, 1e-15);
  // Turned 45 deg about z: an edge along z down, outline y = -a/sqrt 2 + |x|. A raised particle at
  // (x_b, z_b) under it binds at its column's inner x edge, whatever z_b within the edge's length.
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()));
  std::size_t i = p.size();  // the top particle of the column at x = 0.15 mm, z = 0.05 mm
  for (std::size_t k = 0; k < p.size(); ++k)
    if (std::abs(p.position[k][0] - 0.15e-3) < 1e-9 && std::abs(p.position[k][2] - 0.05e-3) < 1e-9 &&
        (i == p.size() || p.position[k][1] > p.position[i][1]))
      i = k;
  ASSERT_LT(i, p.size());
  p.position[i][1] += 2 * dx;
  const double top = p.position[i][1] + 0.5 * dx;
  const Launch lip = launch_height<3>(box, turned, 0.0, 0.0, p, dx, gap);
  EXPECT_NEAR(lip.centre_y, top + a / std::sqrt(2.0) - (0.15e-3 - 0.5 * dx) + gap, 1e-15);
  // Moved out past the cube's z extent (|z| > a/2 + dx/2), the same particle no longer counts.
  p.position[i][2] = 0.5 * a + 0.6 * dx;
  const Launch beside = launch_height<3>(box, turned, 0.0, 0.0, p, dx, gap);
  EXPECT_NEAR(beside.centre_y, a / std::sqrt(2.0) + gap, 1e-15);
}

// ---- the carry-over ----

TEST(SequenceCarry, RemovesTheDetachedCoolsAndPutsTheTargetAtRest) {
  sph::Particles<2> p = sph::lattice_block<2>(sph::Vec<2>(0, 0), sph::Vec<2>(4e-4, 2e-4), 1e-4, 2700.0);
  const std::size_t n = p.size();  // 8
  const double m = p.mass[0];
  p.plastic_strain.assign(n, 0.0);
  p.plastic_work.assign(n, 0.0);
  p.temperature.assign(n, 293.0);
  p.damage.assign(n, 0.0);
  p.deviatoric_stress.assign(n, sph::Mat<2>::Zero());
  p.stress_zz.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double f = static_cast<double>(i);
    p.velocity[i] = sph::Vec<2>(1.0 + f, -2.0);
    p.acceleration[i] = sph::Vec<2>(3.0, f);
    p.density[i] = 2700.0 + f;
    p.plastic_strain[i] = 0.1 * f;
    p.plastic_work[i] = 140.0 * f;
    p.specific_internal_energy[i] = 1000.0 + 40.0 * f;
    p.temperature[i] = 300.0 + f;
    p.damage[i] = i == 5 ? 1.0 : 0.05 * f;
    p.deviatoric_stress[i] = sph::Mat<2>::Constant(1e6 * f);
    p.stress_zz[i] = -2e5 * f;
  }
  std::vector<bool> attached(n, true);
  attached[2] = attached[5] = false;
  const sph::Material al = sph::al6061_t6();
  sph::Particles<2> uncooled = p;
  EXPECT_THROW(carry_over<2>(uncooled, attached, {true, 293.0}), std::invalid_argument) << "cooling needs the material";
  const Carried c = carry_over<2>(p, attached, {true, 293.0, &al});
  EXPECT_EQ(c.removed, 2u);
  EXPECT_EQ(c.removed_mass, 2 * m);
  ASSERT_EQ(p.size(), 6u);
  const std::uint32_t kept[] = {0, 1, 3, 4, 6, 7};
  for (std::size_t k = 0; k < 6; ++k) {
    const std::uint32_t i = kept[k];
    EXPECT_EQ(p.id[k], i);  // ids of the original lattice, in order
    // Carried: the deformation, the stress, the damage, the record of the work.
    EXPECT_EQ(p.density[k], 2700.0 + i);
    EXPECT_EQ(p.plastic_strain[k], 0.1 * i);
    EXPECT_EQ(p.damage[k], 0.05 * i);
    EXPECT_EQ(p.plastic_work[k], 140.0 * i);
    EXPECT_EQ(p.deviatoric_stress[k], sph::Mat<2>::Constant(1e6 * i));
    // Cooled and at rest: the heat gone, the elastic energy of the carried density and stress kept
    // (the isentrope's at rho, 0 at rho0, and s:s / (4 G rho) with s_zz).
    const double rho = 2700.0 + i, ss = 4.0 * (1e6 * i) * (1e6 * i) + (2e5 * i) * (2e5 * i);
    const double stored = std::get<sph::MieGruneisenEos>(al.eos).isentrope_energy(rho) +
                          ss / (4.0 * al.elastic.shear_modulus() * rho);
    EXPECT_NEAR(p.specific_internal_energy[k], stored, 1e-12 * stored);
    if (i > 0) {
      EXPECT_GT(p.specific_internal_energy[k], 0.0);
    }
    EXPECT_EQ(p.temperature[k], 293.0);
    EXPECT_EQ(p.velocity[k], sph::Vec<2>::Zero());
    EXPECT_EQ(p.acceleration[k], sph::Vec<2>::Zero());
  }
  // Adiabatic: nothing but the removal and the rest.
  sph::Particles<2> q = sph::lattice_block<2>(sph::Vec<2>(0, 0), sph::Vec<2>(2e-4, 1e-4), 1e-4, 2700.0);
  q.specific_internal_energy = {50.0, 70.0};
  q.temperature = {400.0, 500.0};
  carry_over<2>(q, {true, true}, {false, 293.0});
  EXPECT_EQ(q.specific_internal_energy[1], 70.0);
  EXPECT_EQ(q.temperature[1], 500.0);
  EXPECT_THROW(carry_over<2>(q, {true}, {false, 293.0}), std::invalid_argument);
}

}  // namespace
}  // namespace grit::cli
