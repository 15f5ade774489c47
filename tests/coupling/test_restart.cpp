// Checkpoint and restart: a world saved mid-impact and restored into a freshly built world
// continues bit-identically to the uninterrupted run, with every backend, with friction and with
// all target effects on; a state from another setup is refused with a clear error.
#include <gtest/gtest.h>

#include <numbers>

#include "coupling/world.hpp"
#include "rigid/body_kinematics.hpp"
#include "sph/constitutive/materials.hpp"
#include "sph/lattice.hpp"

using namespace grit;

namespace {

coupling::World<2> make_world(const std::string& backend, double friction, bool damage = true) {
  const double dx = 100e-6;
  sph::TargetModel model;
  model.material = sph::al6061_t6();
  model.numerics.particle_spacing = dx;
  model.effects.plasticity = true;
  model.effects.damage = damage;
  model.effects.thermal_softening = true;
  model.effects.kernel_gradient_correction = true;
  model.effects.mls_density = true;
  model.numerics.mls_interval = 7;
  auto particles = sph::lattice_block<2>(sph::Vec<2>(-3e-3, -2e-3), sph::Vec<2>(3e-3, 0.0), dx, 2700.0,
                                         [&](const sph::Vec<2>& x) {
                                           return x[1] < -2e-3 + 3 * dx ? sph::Motion::clamped : sph::Motion::free;
                                         });
  const std::vector<Eigen::Vector2d> square = {{-1e-3, -1e-3}, {1e-3, -1e-3}, {1e-3, 1e-3}, {-1e-3, 1e-3}};
  coupling::ImpactorSetup s{"square", rigid::Shape::polygon(square), 7850.0, {}, {}, {}};
  const double theta = 25 * std::numbers::pi / 180;
  s.pose.position = Eigen::Vector3d(0, 1e-3 * (std::cos(theta) + std::sin(theta)) + 5e-6, 0);
  s.pose.orientation = rigid::planar_orientation(theta);
  s.velocity = Eigen::Vector3d(60.0, -60.0, 0);
  coupling::CouplingOptions opt;
  opt.contact.friction_coefficient = friction;
  return coupling::World<2>(model, std::move(particles), backend, {s}, opt);
}

void expect_same(const coupling::World<2>& a, const coupling::World<2>& b) {
  const auto& p = a.target().particles();
  const auto& q = b.target().particles();
  ASSERT_EQ(p.size(), q.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.position[i], q.position[i]) << "particle " << i;
    ASSERT_EQ(p.velocity[i], q.velocity[i]) << "particle " << i;
    ASSERT_EQ(p.deviatoric_stress[i], q.deviatoric_stress[i]) << "particle " << i;
    ASSERT_EQ(p.damage[i], q.damage[i]) << "particle " << i;
  }
  EXPECT_EQ(a.solver().pose(0).position, b.solver().pose(0).position);
  EXPECT_EQ(a.solver().angular_velocity(0), b.solver().angular_velocity(0));
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.energy().contact_work, b.energy().contact_work);
}

}  // namespace

class Restart : public ::testing::TestWithParam<const char*> {};

TEST_P(Restart, ContinuesBitIdenticallyMidImpact) {
  coupling::World<2> straight = make_world(GetParam(), 0.2);
  for (int s = 0; s < 120; ++s) straight.step();
  ASSERT_TRUE(straight.in_contact()) << "the checkpoint must fall inside the contact";
  const std::vector<std::uint8_t> state = straight.save_state();
  const double stage_seconds = straight.target().timers().total_seconds();
  for (int s = 0; s < 80; ++s) straight.step();

  coupling::World<2> resumed = make_world(GetParam(), 0.2);
  resumed.restore_state(state);
  EXPECT_TRUE(resumed.in_contact());
  // The stage timers go on from the checkpoint's (summary.json's time_per_stage_s of a resumed run).
  EXPECT_EQ(resumed.target().timers().total_seconds(), stage_seconds);
  for (int s = 0; s < 80; ++s) resumed.step();
  expect_same(straight, resumed);
  for (const sph::StageInfo& stage : sph::kStageTable)
    EXPECT_EQ(resumed.target().timers().calls(stage.stage), straight.target().timers().calls(stage.stage)) << stage.name;
  EXPECT_GT(resumed.target().timers().calls(sph::Stage::mls_density), 20) << "every 7 steps, across the restart";
}

INSTANTIATE_TEST_SUITE_P(Backends, Restart, ::testing::Values("reference", "bullet", "ode"));

TEST(RestartErrors, StateFromAnotherSetupIsRefused) {
  coupling::World<2> a = make_world("reference", 0.2);
  a.step();
  const auto state = a.save_state();
  coupling::World<2> no_friction = make_world("reference", 0.0);
  EXPECT_THROW(no_friction.restore_state(state), std::runtime_error);
  coupling::World<2> no_damage = make_world("reference", 0.2, false);
  EXPECT_THROW(no_damage.restore_state(state), std::runtime_error);
  auto truncated = state;
  truncated.resize(state.size() / 2);
  coupling::World<2> c = make_world("reference", 0.2);
  EXPECT_THROW(c.restore_state(truncated), std::runtime_error);
}
