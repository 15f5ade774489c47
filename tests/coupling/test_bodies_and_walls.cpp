// Target bodies in motion and fixed impactors in the coupled world: a free body translates at its
// initial velocity with its momentum and energy in the budget from t = 0; a body thrown at a fixed
// wall rebounds, the wall never moves, and it takes exactly the impulse the body loses, on the
// penalty wall and on the kinematic one.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/world.hpp"
#include "rigid/shape_files.hpp"
#include "sph/constitutive/materials.hpp"
#include "sph/target_body.hpp"

using namespace grit;

namespace {

constexpr double dx = 100e-6;

sph::TargetModel copper_model(bool plastic = true) {
  sph::TargetModel model;
  model.material = sph::ofhc_copper();
  model.numerics.particle_spacing = dx;
  model.effects.elasticity = true;
  model.effects.plasticity = plastic;
  model.effects.artificial_viscosity = true;
  return model;
}

sph::TargetBody disc(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& velocity) {
  sph::TargetBody b;
  b.shape = sph::BodyShape::disc;
  b.centre = centre;
  b.radius = radius;
  b.velocity = velocity;
  return b;
}

// cases/shapes/wall.xy as a fixed impactor, its top face at y = 0.
coupling::ImpactorSetup fixed_wall() {
  coupling::ImpactorSetup wall{"wall", rigid::read_shape_file(GRIT_SHAPES_DIR "/wall.xy", 1e-3), 0.0, {}, {}, {},
                               true};
  wall.pose.position = Eigen::Vector3d(0.0, -2e-3, 0.0);
  return wall;
}

template <int D>
Eigen::Vector3d centre_of_mass(const sph::Particles<D>& p, std::size_t first, std::size_t end) {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double m = 0.0;
  for (std::size_t i = first; i < end; ++i) x.head<D>() += p.mass[i] * p.position[i], m += p.mass[i];
  return x / m;
}

}  // namespace

// A disc moving at (50, -20) m/s next to a box at rest, no impactor: at rest stress and density
// every force is zero, so the disc's centre of mass is x0 + v t and the momenta and the energy stay
// what they were; the budget's initial total is the bodies' kinetic energy 1/2 M v^2. Tolerances:
// round-off of a few hundred position updates (1e-12 of the lengths, of the momentum, the energy).
TEST(TargetBodies, FreeBodyTranslatesAtItsVelocity) {
  const Eigen::Vector3d v(50.0, -20.0, 0.0);
  sph::TargetBody box;
  box.lower = Eigen::Vector3d(3e-3, -1e-3, 0.0);
  box.upper = Eigen::Vector3d(5e-3, 1e-3, 0.0);
  const sph::TargetBody bodies[] = {disc(Eigen::Vector3d::Zero(), 1e-3, v), box};
  std::vector<std::size_t> sizes;
  auto particles = sph::lattice_bodies<2>(bodies, dx, 8960.0, &sizes);
  coupling::World<2> world(copper_model(), std::move(particles), "reference", {}, {});
  const auto& p = world.target().particles();
  const Eigen::Vector3d x0 = centre_of_mass(p, 0, sizes[0]);
  const double disc_mass = 8960.0 * dx * dx * static_cast<double>(sizes[0]);
  EXPECT_NEAR(world.energy().initial_total, 0.5 * disc_mass * v.squaredNorm(), 1e-12 * world.energy().initial_total);
  const Eigen::Vector3d p0 = world.total_momentum();
  EXPECT_NEAR((p0 - disc_mass * v).norm(), 0.0, 1e-12 * disc_mass * v.norm());
  for (int s = 0; s < 400; ++s) world.step();
  const double t = world.time();
  EXPECT_GT(v.norm() * t, 0.5 * dx);  // it has moved, and the neighbour lists were rebuilt
  EXPECT_GT(world.target().neighbour_builds(), 2);
  EXPECT_NEAR((centre_of_mass(p, 0, sizes[0]) - x0 - v * t).norm(), 0.0, 1e-12 * 1e-3);
  EXPECT_NEAR((centre_of_mass(p, sizes[0], p.size()) - Eigen::Vector3d(4e-3, 0.0, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((world.total_momentum() - p0).norm(), 0.0, 1e-12 * p0.norm());
  const coupling::EnergyBudget e = world.energy();
  EXPECT_NEAR(e.target_kinetic, e.initial_total, 1e-12 * e.initial_total);
  EXPECT_NEAR(e.balance_error(), 0.0, 1e-12 * e.initial_total);
}

// The same in 3D: a cylinder moving along its own axis.
TEST(TargetBodies, FreeCylinderTranslatesAlongItsAxis) {
  sph::TargetBody bar;
  bar.shape = sph::BodyShape::cylinder;
  bar.axis = 2;
  bar.radius = 4 * dx;
  bar.length = 10 * dx;
  bar.velocity = Eigen::Vector3d(0.0, 0.0, 190.0);
  const sph::TargetBody bodies[] = {bar};
  auto particles = sph::lattice_bodies<3>(bodies, dx, 8960.0);
  const std::size_t n = particles.size();
  coupling::World<3> world(copper_model(), std::move(particles), "reference", {}, {});
  const Eigen::Vector3d x0 = centre_of_mass(world.target().particles(), 0, n);
  for (int s = 0; s < 100; ++s) world.step();
  const Eigen::Vector3d x = centre_of_mass(world.target().particles(), 0, n);
  EXPECT_NEAR((x - x0 - bar.velocity * world.time()).norm(), 0.0, 1e-12 * 1e-3);
  EXPECT_NEAR(world.energy().balance_error(), 0.0, 1e-12 * world.energy().initial_total);
}

// An elastic copper disc (radius 1 mm) at 20 m/s onto a fixed wall: it rebounds, the wall stays where
// it was with zero velocity, and the impulse the wall takes, sum dt F, is exactly the
// target's loss of momentum (one substep: the load of each step acts for that step's dt), up to
// round-off. The budget balances to round-off (a fixed wall does no work: the spring energy is the
// particles' loss), and the total energy, with the penalty springs, does not grow.
TEST(FixedImpactor, DiscReboundsOffAWallThatTakesTheImpulse) {
  const Eigen::Vector3d v(0.0, -20.0, 0.0);
  const sph::TargetBody bodies[] = {disc(Eigen::Vector3d(0.0, 1.0e-3 + 0.5 * dx, 0.0), 1e-3, v)};
  auto particles = sph::lattice_bodies<2>(bodies, dx, 8960.0);
  const coupling::ImpactorSetup wall = fixed_wall();
  coupling::World<2> world(copper_model(false), std::move(particles), "bullet", {wall}, {});
  EXPECT_THROW((void)world.body(0), std::logic_error);
  EXPECT_TRUE(std::isinf(world.mass(0)));
  const Eigen::Vector3d p0 = world.total_momentum();
  const double e0 = world.energy().initial_total;
  Eigen::Vector3d wall_impulse = Eigen::Vector3d::Zero();
  double highest_total = e0, peak_spring = 0.0;
  bool touched = false;
  for (int s = 0; s < 4000; ++s) {
    world.step();
    wall_impulse += world.last_time_step() * world.contact().loads()[0].force;
    const coupling::EnergyBudget e = world.energy();
    highest_total = std::max(highest_total, e.mechanical() + e.contact_spring);
    peak_spring = std::max(peak_spring, e.contact_spring);
    touched = touched || world.in_contact();
    if (touched && !world.in_contact() && world.total_momentum().y() > 0.0) break;
  }
  ASSERT_TRUE(touched);
  const Eigen::Vector3d p = world.total_momentum();
  // Elastic: only the artificial viscosity and the ringing left in the disc take energy.
  EXPECT_GT(p.y(), 0.5 * -p0.y()) << "the disc must rebound";
  EXPECT_LT(p.y(), -p0.y());
  EXPECT_NEAR((wall_impulse + (p - p0)).norm(), 0.0, 1e-10 * p0.norm());
  EXPECT_EQ(world.pose(0).position, wall.pose.position);
  EXPECT_EQ(world.linear_velocity(0), Eigen::Vector3d::Zero());
  const coupling::EnergyBudget e = world.energy();
  EXPECT_EQ(e.impactor_translational + e.impactor_rotational, 0.0);
  EXPECT_NEAR(e.balance_error(), 0.0, 1e-10 * e0);
  // The kinetic energy is that of the half-step velocities and the spring energy that of the
  // positions: their sum is off the leap-frog's conserved energy by up to (omega dt / 2) of the
  // energy in the springs, omega dt <= 0.2 at dt = 0.2 sqrt(m/k): it may not grow by more.
  EXPECT_LT(highest_total - e0, 0.1 * peak_spring);
}

// An elastic copper disc (radius 1 mm, dx = 100 um) at 20 m/s onto a fixed wall held by the
// kinematic law: no particle ever ends a step closer to the wall than r_c (round-off of the
// positions), the wall takes exactly the impulse the disc loses, the disc rebounds, the time step
// is never the contact's, and the budget closes to round-off with the wall's loss as contact damping.
TEST(FixedImpactor, OnTheKinematicWallADiscNeverCrossesItAndTheBudgetCloses) {
  const sph::TargetBody bodies[] = {disc(Eigen::Vector3d(0.0, 1.0e-3 + 0.5 * dx, 0.0), 1e-3, Eigen::Vector3d(0.0, -20.0, 0.0))};
  auto particles = sph::lattice_bodies<2>(bodies, dx, 8960.0);
  const coupling::ImpactorSetup wall = fixed_wall();
  coupling::CouplingOptions options;
  options.contact.law = coupling::ContactLaw::kinematic;
  coupling::World<2> world(copper_model(false), std::move(particles), "reference", {wall}, options);
  const double rc = world.contact().contact_distance();
  const Eigen::Vector3d p0 = world.total_momentum();
  Eigen::Vector3d wall_impulse = Eigen::Vector3d::Zero();
  double lowest = 1.0;
  bool touched = false, contact_limited = false;
  for (int s = 0; s < 4000; ++s) {
    world.step();
    wall_impulse += world.last_time_step() * world.contact().loads()[0].force;
    for (const auto& x : world.target().particles().position) lowest = std::min(lowest, x.y());
    contact_limited = contact_limited || world.time_step_limit() == "the penalty contact's stiffness limit";
    touched = touched || world.in_contact();
    if (touched && !world.in_contact() && world.total_momentum().y() > 0.0) break;
  }
  ASSERT_TRUE(touched);
  EXPECT_GE(lowest, rc - 1e-12 * rc);
  EXPECT_FALSE(contact_limited);
  const Eigen::Vector3d p = world.total_momentum();
  EXPECT_GT(p.y(), 0.0) << "the elastic disc must rebound";
  EXPECT_LT(p.y(), -p0.y());
  EXPECT_NEAR((wall_impulse + (p - p0)).norm(), 0.0, 1e-10 * p0.norm());
  const coupling::EnergyBudget e = world.energy();
  EXPECT_GT(e.damping_loss, 0.0);
  EXPECT_EQ(e.contact_spring, 0.0);
  EXPECT_NEAR(e.contact_error(), 0.0, 1e-10 * e.initial_total);
  EXPECT_NEAR(e.balance_error(), 0.0, 1e-10 * e.initial_total);
  // A moving impactor is not the kinematic wall's: its inertia is part of its contact.
  coupling::ImpactorSetup moving = fixed_wall();
  moving.fixed = false;
  moving.density = 7800.0;
  EXPECT_THROW(coupling::World<2>(copper_model(false), sph::lattice_bodies<2>(bodies, dx, 8960.0), "reference",
                                  {moving}, options),
               std::invalid_argument);
}
