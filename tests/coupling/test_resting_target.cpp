// A target at rest while its impactor is still in flight (coupling/world.hpp): the world skips its
// SPH work until the first contact pair, and the run comes out with the same bits as one that steps
// the target in full; the effects that change a state at rest, gravity and a moving target never rest.
#include <gtest/gtest.h>

#include <numbers>

#include "coupling/world.hpp"
#include "rigid/body_kinematics.hpp"
#include "sph/constitutive/materials.hpp"
#include "sph/lattice.hpp"

using namespace grit;

namespace {

struct Flight {
  bool rest = true;
  double friction = 0.0;
  sph::Effects effects = [] {
    sph::Effects e;  // the grain scenes' set (cases/grain_al6061_3d.toml)
    e.plasticity = e.damage = e.kernel_gradient_correction = e.artificial_stress = true;
    return e;
  }();
  sph::ViscositySwitch viscosity = sph::ViscositySwitch::balsara;
  double target_speed = 0.0;  // m/s along x, every particle
};

// A 1 mm steel square 0.15 mm above an Al6061-T6 block at (30, -30) m/s: about 500 steps of flight.
coupling::World<2> make_world(const Flight& setup) {
  const double dx = 100e-6;
  sph::TargetModel model;
  model.material = sph::al6061_t6();
  model.numerics.particle_spacing = dx;
  model.numerics.artificial_stress_epsilon = 0.1;
  model.numerics.viscosity_switch = setup.viscosity;
  model.effects = setup.effects;
  auto particles = sph::lattice_block<2>(sph::Vec<2>(-2e-3, -1.6e-3), sph::Vec<2>(2e-3, 0.0), dx, 2700.0,
                                         [&](const sph::Vec<2>& x) {
                                           return x[1] < -1.6e-3 + 3 * dx ? sph::Motion::clamped : sph::Motion::free;
                                         });
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles.motion[i] == sph::Motion::free) particles.velocity[i].x() = setup.target_speed;
  const std::vector<Eigen::Vector2d> square = {{-5e-4, -5e-4}, {5e-4, -5e-4}, {5e-4, 5e-4}, {-5e-4, 5e-4}};
  coupling::ImpactorSetup s{"square", rigid::Shape::polygon(square), 7850.0, {}, {}, {}};
  const double theta = 20 * std::numbers::pi / 180;
  s.pose.position = Eigen::Vector3d(0, 5e-4 * (std::cos(theta) + std::sin(theta)) + 1.5e-4, 0);
  s.pose.orientation = rigid::planar_orientation(theta);
  s.velocity = Eigen::Vector3d(30.0, -30.0, 0);
  coupling::CouplingOptions opt;
  opt.contact.friction_coefficient = setup.friction;
  opt.rest_until_contact = setup.rest;
  return coupling::World<2>(model, std::move(particles), "bullet", {s}, opt);
}

// Steps until the first contact pair; returns the steps taken before it.
long step_to_first_contact(coupling::World<2>& world, long max_steps) {
  while (!world.in_contact() && world.steps() < max_steps) world.step();
  return world.steps() - 1;
}

// What differs between two worlds: every particle field, every energy line, the impactor's motion
// and the clocks, compared as values (a zero's sign aside: the budget's sums may meet -0 and +0).
std::string differences(const coupling::World<2>& a, const coupling::World<2>& b) {
  std::string out;
  std::vector<const void*> fields;
  a.target().particles().for_each_field([&](const sph::FieldInfo&, const auto& x) { fields.push_back(&x); });
  std::size_t n = 0;
  b.target().particles().for_each_field([&](const sph::FieldInfo& info, const auto& y) {
    const auto& x = *static_cast<const std::decay_t<decltype(y)>*>(fields[n++]);
    bool same = x.size() == y.size();
    for (std::size_t i = 0; same && i < x.size(); ++i) same = x[i] == y[i];
    if (!same) out += std::string(info.name) + "; ";
  });
  std::vector<double> lines;
  coupling::EnergyBudget ea = a.energy(), eb = b.energy();
  coupling::EnergyBudget::for_each_field(ea, [&](const char*, double v) { lines.push_back(v); });
  n = 0;
  coupling::EnergyBudget::for_each_field(eb, [&](const char* name, double v) {
    if (lines[n++] != v) out += std::string("energy ") + name + "; ";
  });
  if (a.pose(0).position != b.pose(0).position || a.pose(0).orientation.coeffs() != b.pose(0).orientation.coeffs())
    out += "impactor pose; ";
  if (a.linear_velocity(0) != b.linear_velocity(0) || a.angular_velocity(0) != b.angular_velocity(0))
    out += "impactor velocity; ";
  if (a.time() != b.time() || a.steps() != b.steps() || a.last_time_step() != b.last_time_step()) out += "clock; ";
  if (a.in_contact() != b.in_contact() || a.contact().pairs().size() != b.contact().pairs().size()) out += "contact; ";
  return out;
}

}  // namespace

class RestingTarget : public ::testing::TestWithParam<double> {};

// Every particle field, the impactor, the energy budget and the clocks agree to the bit at the first
// contact and 600 steps into the impact.
TEST_P(RestingTarget, RestsUntilTheFirstContactWithTheSameBits) {
  Flight on, off;
  on.friction = off.friction = GetParam();
  off.rest = false;
  coupling::World<2> resting = make_world(on), stepped = make_world(off);
  const long flight = step_to_first_contact(resting, 5000);
  ASSERT_TRUE(resting.in_contact());
  ASSERT_GT(flight, 300) << "the impactor must fly long enough for the test to mean something";
  // Every step of the flight but the first (which checks that the target rests) did no SPH work.
  EXPECT_EQ(resting.resting_steps(), flight - 1);
  EXPECT_EQ(step_to_first_contact(stepped, 5000), flight);
  EXPECT_EQ(stepped.resting_steps(), 0);
  EXPECT_EQ(differences(resting, stepped), "") << "at the first contact";
  for (int s = 0; s < 600; ++s) resting.step(), stepped.step();
  EXPECT_GT(resting.energy().plastic_work, 0.0) << "the impact must have happened";
  EXPECT_EQ(resting.resting_steps(), flight - 1) << "once touched, the target is stepped in full";
  EXPECT_EQ(differences(resting, stepped), "") << "600 steps into the impact";
}

INSTANTIATE_TEST_SUITE_P(Friction, RestingTarget, ::testing::Values(0.0, 0.2));

// A checkpoint taken in flight restores into a world that rests again and continues with the same bits.
TEST(RestingTargetRestart, ContinuesBitIdenticallyFromACheckpointInFlight) {
  coupling::World<2> straight = make_world({});
  for (int s = 0; s < 100; ++s) straight.step();
  ASSERT_FALSE(straight.in_contact());
  ASSERT_EQ(straight.resting_steps(), 99);
  const std::vector<std::uint8_t> state = straight.save_state();
  coupling::World<2> resumed = make_world({});
  resumed.restore_state(state);
  const long flight = step_to_first_contact(straight, 5000);
  for (int s = 0; s < 300; ++s) straight.step();
  while (resumed.steps() < straight.steps()) resumed.step();
  // The count goes on from the checkpoint's 99; the first step after the restore checks again (in full).
  EXPECT_EQ(resumed.resting_steps(), flight - 2);
  EXPECT_EQ(straight.resting_steps(), flight - 1);
  EXPECT_EQ(differences(resumed, straight), "");
}

// Where a step changes the target without a load, it is stepped from the start: the MLS resets, the
// Morris-Monaghan switch's decay, gravity, a target in motion.
TEST(RestingTargetRuledOut, EffectsThatChangeAStateAtRestAndAMovingTarget) {
  auto resting_steps = [](const Flight& setup) {
    coupling::World<2> world = make_world(setup);
    for (int s = 0; s < 60; ++s) world.step();
    EXPECT_FALSE(world.in_contact());
    return world.resting_steps();
  };
  EXPECT_EQ(resting_steps({}), 59) << "the baseline rests";
  Flight mls;
  mls.effects.mls_density = true;
  EXPECT_EQ(resting_steps(mls), 0);
  Flight morris;
  morris.viscosity = sph::ViscositySwitch::morris_monaghan;
  EXPECT_EQ(resting_steps(morris), 0);
  Flight gravity;
  gravity.effects.gravity = Eigen::Vector3d(0, -9.81, 0);
  EXPECT_EQ(resting_steps(gravity), 0);
  Flight moving;
  moving.target_speed = 1.0;
  EXPECT_EQ(resting_steps(moving), 0);
}
