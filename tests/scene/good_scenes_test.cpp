// Good scenes parse to the values they say, the shipped cases included.
#include <gtest/gtest.h>

#include <cmath>

#include "bytes/fnv1a.hpp"
#include "rigid/body_kinematics.hpp"
#include "scene_test_helpers.hpp"

namespace grit::scene::testing {
namespace {

constexpr double pi = 3.14159265358979323846;

// Lowest world y of the impactor's vertices at its initial pose.
double lowest_vertex(const ImpactorSpec& imp) {
  double lowest = INFINITY;
  for (const Eigen::Vector2d& v : imp.shape->polygon_vertices())
    lowest = std::min(lowest, (imp.position + imp.orientation * Eigen::Vector3d(v[0], v[1], 0.0))[1]);
  for (const Eigen::Vector3d& v : imp.shape->mesh_vertices())
    lowest = std::min(lowest, (imp.position + imp.orientation * v)[1]);
  return lowest;
}

TEST(GoodScenes, Minimal2dTakesItsValuesAndTheDefaults) {
  const Scene s = load(good_dir() / "minimal_2d.toml");
  EXPECT_EQ(s.title, "minimal 2D scene");
  EXPECT_EQ(s.dimension, 2);
  EXPECT_EQ(s.target.material_name, "al6061_t6");
  EXPECT_EQ(s.target.model.material.name, "Al6061-T6");
  EXPECT_EQ(s.target.model.material.elastic.density, 2700.0);
  EXPECT_EQ(s.target.model.material.flow.A, 324e6);
  EXPECT_TRUE(std::holds_alternative<sph::MieGruneisenEos>(s.target.model.material.eos));
  EXPECT_EQ(s.target.lower, Eigen::Vector3d(0.0, 0.0, 0.0));
  EXPECT_EQ(s.target.upper, Eigen::Vector3d(2e-3, 1e-3, 0.0));
  EXPECT_EQ(s.target.resolution, 100e-6);
  EXPECT_EQ(s.target.model.numerics.particle_spacing, 100e-6);
  EXPECT_EQ(s.target.particle_count, Eigen::Vector3i(20, 10, 1));
  EXPECT_EQ(s.target.particle_total(), 200u);
  ASSERT_EQ(s.target.clamped.size(), 1u);
  EXPECT_EQ(s.target.clamped[0], Face::bottom);
  EXPECT_EQ(s.target.clamp_layers, 3);  // ceil(2 x 1.3)
  EXPECT_EQ(s.target.initial_temperature, 293.0);
  EXPECT_EQ((std::vector<std::string>{"elasticity", "plasticity", "artificial_viscosity"}), s.effects);
  EXPECT_EQ(s.rigid_backend, "bullet");
  EXPECT_EQ(s.substeps, 1);
  EXPECT_EQ(s.preset, "none");
  EXPECT_FALSE(s.friction);
  EXPECT_EQ(s.gravity, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.rigid_options().motion, rigid::Motion::planar);
  ASSERT_EQ(s.end.time, 1e-5);
  EXPECT_EQ(s.end.max_time, 1e-5);
  EXPECT_FALSE(s.end.after_contact);
  EXPECT_EQ((std::vector<std::string>{"position", "velocity", "density", "pressure"}), s.output.fields);
  EXPECT_FALSE(s.output.interval);
  EXPECT_FALSE(s.output.every_steps);
  EXPECT_FALSE(s.output.checkpoint_every_steps);

  ASSERT_EQ(s.impactors.size(), 1u);
  const ImpactorSpec& imp = s.impactors[0];
  EXPECT_EQ(imp.name, "impactor 0");
  EXPECT_EQ(imp.density, 7850.0);
  EXPECT_EQ(imp.length_unit, 1e-3);
  EXPECT_NEAR(imp.shape->measure(), 4.78e-3 * 4.78e-3, 1e-15);
  // gap: lowest vertex 0.1 mm over the top face, centre of mass over the centre of the face.
  EXPECT_NEAR(lowest_vertex(imp), 1e-3 + 1e-4, 1e-15);
  EXPECT_NEAR(imp.position[0], 1e-3, 1e-18);
  EXPECT_NEAR(imp.position[1], 1e-3 + 1e-4 + 2.39e-3, 1e-15);
  EXPECT_NEAR(imp.velocity[0], 0.0, 1e-12);  // alpha = 90: straight down
  EXPECT_NEAR(imp.velocity[1], -50.0, 1e-12);
  EXPECT_EQ(imp.angular_velocity, Eigen::Vector3d::Zero());
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
}

TEST(GoodScenes, Minimal3dUsesPositionAxisAngleAndVelocity) {
  const Scene s = load(good_dir() / "minimal_3d.toml");
  EXPECT_EQ(s.dimension, 3);
  EXPECT_EQ(s.target.model.material.name, "OFHC copper");
  EXPECT_EQ(s.target.particle_count, Eigen::Vector3i(10, 6, 8));
  EXPECT_EQ(s.rigid_options().motion, rigid::Motion::spatial);
  const ImpactorSpec& imp = s.impactors[0];
  EXPECT_EQ(imp.position, Eigen::Vector3d(1e-3, 2e-3, 0.8e-3));
  EXPECT_EQ(imp.velocity, Eigen::Vector3d(10.0, -40.0, 0.0));
  EXPECT_EQ(imp.angular_velocity, Eigen::Vector3d(0.0, 0.0, -100.0));
  // 90 deg about z takes x to y.
  EXPECT_TRUE((imp.orientation * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-14));
  EXPECT_EQ(s.end.after_contact, 1e-6);
  EXPECT_EQ(s.end.max_time, 20e-6);
  EXPECT_EQ(s.end.contact_free_steps, 20);
}

TEST(GoodScenes, InlineMaterialNeedsNoMaterialsFile) {
  const Scene s = load(good_dir() / "inline_material.toml");
  const sph::Material& m = s.target.model.material;
  EXPECT_EQ(s.target.material_name, "inline");
  EXPECT_EQ(m.name, "soft test solid");
  ASSERT_TRUE(std::holds_alternative<sph::LinearEos>(m.eos));
  // K defaults to E / (3 (1 - 2 nu)).
  EXPECT_DOUBLE_EQ(std::get<sph::LinearEos>(m.eos).bulk_modulus, 2.0e6 / (3.0 * (1.0 - 2.0 * 0.3975)));
  EXPECT_TRUE(s.materials_file.empty());
}

TEST(GoodScenes, ShippedSquareCaseIsTheReadmeCase) {
  const Scene s = load(cases_dir() / "square_al6061_2d.toml");
  EXPECT_EQ(s.dimension, 2);
  EXPECT_EQ(s.target.particle_total(), 6000u);  // 120 x 50 at 100 um
  EXPECT_EQ(s.target.particle_count, Eigen::Vector3i(120, 50, 1));
  EXPECT_EQ(s.target.top(), 0.0);
  EXPECT_EQ((std::vector<std::string>{"elasticity", "plasticity", "damage", "artificial_viscosity",
                                      "kernel_gradient_correction", "mls_density", "artificial_stress"}),
            s.effects);
  const sph::Effects& fx = s.target.model.effects;
  EXPECT_TRUE(fx.elasticity && fx.plasticity && fx.damage && fx.artificial_viscosity &&
              fx.kernel_gradient_correction && fx.mls_density && fx.artificial_stress);
  EXPECT_FALSE(fx.thermal_softening || fx.xsph || fx.gravity);
  EXPECT_EQ(s.target.model.numerics.artificial_stress_epsilon, 0.1);  // the metal scenes' strength (decisions.md)
  EXPECT_EQ((std::vector<Face>{Face::bottom, Face::left, Face::right}), s.target.clamped);
  const ImpactorSpec& imp = s.impactors[0];
  EXPECT_EQ(imp.name, "steel square");
  EXPECT_EQ(imp.density, 7850.0);
  EXPECT_NEAR(imp.shape->mass_properties(7850.0).mass, 7850.0 * 4.78e-3 * 4.78e-3, 1e-12);
  EXPECT_NEAR(rigid::planar_angle(imp.orientation), -15.0 * pi / 180.0, 1e-14);
  const double a = 46.0 * pi / 180.0;
  EXPECT_NEAR(imp.velocity[0], 51.0 * std::cos(a), 1e-12);
  EXPECT_NEAR(imp.velocity[1], -51.0 * std::sin(a), 1e-12);
  EXPECT_NEAR(lowest_vertex(imp), 0.1e-3, 1e-15);
  EXPECT_NEAR(imp.position[0], 0.0, 1e-18);
  EXPECT_EQ(s.end.after_contact, 2e-6);
  EXPECT_EQ(s.end.max_time, 60e-6);
  EXPECT_EQ(s.output.interval, 1e-6);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
}

TEST(GoodScenes, ShippedGrainCaseIs3dAndOblique) {
  const Scene s = load(cases_dir() / "grain_al6061_3d.toml");
  EXPECT_EQ(s.dimension, 3);
  EXPECT_EQ(s.target.particle_count, Eigen::Vector3i(30, 15, 20));
  EXPECT_EQ(s.target.clamped.size(), 5u);
  const ImpactorSpec& imp = s.impactors[0];
  const double a = 30.0 * pi / 180.0;
  EXPECT_NEAR(imp.velocity[0], 60.0 * std::cos(a), 1e-12);
  EXPECT_NEAR(imp.velocity[1], -60.0 * std::sin(a), 1e-12);
  EXPECT_EQ(imp.velocity[2], 0.0);
  EXPECT_NEAR(lowest_vertex(imp), 0.2e-3, 1e-15);
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(20.0 * pi / 180.0, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(10.0 * pi / 180.0, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(imp.orientation.angularDistance(expected), 0.0, 1e-14);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
}

TEST(GoodScenes, NormalisedSceneListsEveryEffectiveValue) {
  const Scene s = load(good_dir() / "minimal_2d.toml");
  EXPECT_CONTAINS(s.normalised, "cfl = 0.25");
  EXPECT_CONTAINS(s.normalised, "kernel = \"cubic_spline\"");
  EXPECT_CONTAINS(s.normalised, "clamp_layers = 3");
  EXPECT_CONTAINS(s.normalised, "name = \"Al6061-T6\"");
  EXPECT_CONTAINS(s.normalised, "backend = \"bullet\"");
}

TEST(GoodScenes, ImpactorThatArrivesAfterTheEndIsAWarning) {
  const Scene s = load(good_dir() / "minimal_2d.toml", {"end.time=1e-7"});
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_CONTAINS(s.warnings[0], "minimal_2d.toml:14: impactor.0 reaches the target surface only after 2e-06 s");
  const Scene t = load(good_dir() / "minimal_2d.toml", {"impactor.0.impact_angle_deg=90", "impactor.0.speed=0"});
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_CONTAINS(t.warnings[0], "impactor.0 does not move towards the target");
}

TEST(SceneHash, SameSceneSameHashAndPhysicsChangesIt) {
  const Scene a = load(good_dir() / "minimal_2d.toml");
  const Scene b = load(good_dir() / "minimal_2d.toml");
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.hash_hex().size(), 16u);
  // Not part of the physical model: title, output, end.
  EXPECT_EQ(a.hash, load(good_dir() / "minimal_2d.toml", {"title=\"renamed\""}).hash);
  EXPECT_EQ(a.hash, load(good_dir() / "minimal_2d.toml", {"output.every_steps=10"}).hash);
  EXPECT_EQ(a.hash, load(good_dir() / "minimal_2d.toml", {"end.time=2e-6"}).hash);
  // Writing a default explicitly changes nothing.
  EXPECT_EQ(a.hash, load(good_dir() / "minimal_2d.toml", {"numerics.cfl=0.25"}).hash);
  // The same model written differently: effect aliases and their order, a unit's spelling.
  EXPECT_EQ(load(good_dir() / "minimal_2d.toml", {R"(effects=["artificial_viscosity", "elasticity", "plasticity", "kgc"])"}).hash,
            load(good_dir() / "minimal_2d.toml",
                 {R"(effects=["elasticity", "plasticity", "artificial_viscosity", "kernel_gradient_correction"])"})
                .hash);
  EXPECT_EQ(a.hash, load(good_dir() / "minimal_2d.toml", {"impactor.0.length_unit=1e-3"}).hash);
  // Physics: a number, a material value, an effect.
  EXPECT_NE(a.hash, load(good_dir() / "minimal_2d.toml", {"numerics.cfl=0.2"}).hash);
  EXPECT_NE(a.hash, load(good_dir() / "minimal_2d.toml", {"target.material.flow.A=300e6"}).hash);
  EXPECT_NE(a.hash, load(good_dir() / "minimal_2d.toml",
                         {"effects=[\"elasticity\", \"plasticity\", \"artificial_viscosity\", \"kgc\"]"})
                        .hash);
}

TEST(SceneHash, Fnv1aMatchesTheReferenceValues) {
  EXPECT_EQ(bytes::fnv1a64_chars(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(bytes::fnv1a64_chars("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(bytes::fnv1a64_chars("foobar"), 0x85944171f73967e8ULL);
}

}  // namespace
}  // namespace grit::scene::testing
