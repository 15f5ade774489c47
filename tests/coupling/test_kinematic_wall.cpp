// The kinematic wall's impulse law (coupling/kinematic_wall.hpp) on one particle, against the
// closed forms it must meet: the end-of-step velocity it sets, Coulomb's bound in impulse form,
// the momentum it gives and the energy it books. Then a disc dropped on a fixed wall with the law:
// it never crosses the contact distance, the wall takes exactly the impulse the disc loses, and the
// budget closes with the wall's loss on its own lines.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/kinematic_wall.hpp"
#include "coupling/world.hpp"
#include "rigid/shape_files.hpp"
#include "sph/constitutive/materials.hpp"
#include "sph/target_body.hpp"

using namespace grit;
using coupling::kinematic_wall;
using Eigen::Vector3d;

namespace {

constexpr double m = 2.0e-6, dt = 1.0e-7, tight = 1e-12;  // kg, s; round-off of O(1) quantities
const Vector3d up(0.0, 1.0, 0.0);

// The velocity the particle ends the step with: v + dt (a + f/m).
Vector3d end_velocity(const Vector3d& v, const Vector3d& a, const coupling::WallImpulse& w) {
  return v + dt * (a + w.force / m);
}

}  // namespace

// Approaching from 0.5 um at 10 m/s: without the wall it would end 0.5 um inside, so the wall sets
// the normal velocity that lands it on r_c at the step's end, -g/dt = -5 m/s, and no more.
TEST(KinematicWall, AnApproachingParticleEndsTheStepOnTheContactDistance) {
  const Vector3d v(0.0, -10.0, 0.0), a = Vector3d::Zero();
  const double gap = 0.5e-6;
  const coupling::WallImpulse w = kinematic_wall(m, v, a, up, gap, 0.0, dt);
  ASSERT_TRUE(w.touching);
  const Vector3d v_end = end_velocity(v, a, w);
  EXPECT_NEAR(gap + dt * v_end.y(), 0.0, tight * gap);
  EXPECT_NEAR(v_end.y(), -5.0, tight * 10.0);
  EXPECT_EQ(w.force.x(), 0.0);
  // One that would only reach r_c, or stay short of it, is left alone.
  EXPECT_FALSE(kinematic_wall(m, v, a, up, 1.0e-6, 0.0, dt).touching);
  EXPECT_FALSE(kinematic_wall(m, v, a, up, 2.0e-6, 0.0, dt).touching);
}

// Inside r_c it is never pushed out (that would be work no one pays for) and never let deeper; a
// particle moving away leaves freely, whatever its depth.
TEST(KinematicWall, InsideTheContactDistanceItHoldsAndLetsGo) {
  const Vector3d a(0.0, -3.0e7, 0.0);  // pressed on by the material behind it: 3 m/s per step
  const coupling::WallImpulse held = kinematic_wall(m, Vector3d::Zero(), a, up, -1.0e-8, 0.0, dt);
  ASSERT_TRUE(held.touching);
  EXPECT_NEAR(end_velocity(Vector3d::Zero(), a, held).y(), 0.0, tight);
  EXPECT_NEAR(held.force.y(), 3.0e7 * m, tight * 3.0e7 * m);  // the reaction: m a, no more
  EXPECT_FALSE(kinematic_wall(m, Vector3d(0.0, 1.0, 0.0), Vector3d::Zero(), up, -1.0e-8, 0.0, dt).touching);
}

// Coulomb in impulse form: the tangential velocity falls by mu dv_n when it is larger (slip), to
// zero when it is not (stick), against the tangential velocity; landing from gap 0 the normal
// velocity goes to zero either way.
TEST(KinematicWall, FrictionTakesMuTimesTheNormalImpulseOrStopsTheSlip) {
  const double mu = 0.1;
  const Vector3d a = Vector3d::Zero();
  const Vector3d sliding(30.0, -10.0, 40.0);  // |v_t| = 50 m/s > mu dv_n = 1 m/s
  const Vector3d v_slide = end_velocity(sliding, a, kinematic_wall(m, sliding, a, up, 0.0, mu, dt));
  EXPECT_NEAR(v_slide.y(), 0.0, tight);
  EXPECT_NEAR(v_slide.x(), 30.0 * (1.0 - 1.0 / 50.0), tight * 50.0);
  EXPECT_NEAR(v_slide.z(), 40.0 * (1.0 - 1.0 / 50.0), tight * 50.0);
  const Vector3d sticking(0.6, -10.0, -0.8);  // |v_t| = 1 m/s = mu dv_n: just stops
  const Vector3d v_stick = end_velocity(sticking, a, kinematic_wall(m, sticking, a, up, 0.0, mu, dt));
  EXPECT_NEAR(v_stick.norm(), 0.0, tight * 10.0);
  const Vector3d slow(0.3, -10.0, 0.0);
  EXPECT_NEAR(end_velocity(slow, a, kinematic_wall(m, slow, a, up, 0.0, mu, dt)).norm(), 0.0, tight * 10.0);
  // The bound is the normal velocity the wall takes, not the one the particle had: landing from
  // 0.5 um it takes 5 of its 10 m/s, so friction takes mu 5 m/s.
  const Vector3d v_gap = end_velocity(sliding, a, kinematic_wall(m, sliding, a, up, 0.5e-6, mu, dt));
  EXPECT_NEAR(v_gap.y(), -5.0, tight * 10.0);
  EXPECT_NEAR(v_gap.x(), 30.0 * (1.0 - 0.5 / 50.0), tight * 50.0);
}

// The energy it books is the kinetic energy the particle loses beyond the work of its other forces,
// both at the time-centred velocity: 1/2 m (|v_end|^2 - |v|^2) = dt (m a + f) . v_mid exactly, and the
// momentum it gives is f dt = m (v_end - v - dt a). On an inclined wall, with friction, pressed on.
TEST(KinematicWall, ItBooksTheKineticEnergyItTakesAndGivesTheImpulseItMeans) {
  const Vector3d n = Vector3d(1.0, 2.0, -0.5).normalized();
  const Vector3d v(12.0, -35.0, 7.0), a(-1.0e7, -4.0e7, 2.0e7);
  const coupling::WallImpulse w = kinematic_wall(m, v, a, n, 0.2e-6, 0.2, dt);
  ASSERT_TRUE(w.touching);
  const Vector3d v_end = end_velocity(v, a, w), v_mid = 0.5 * (v + v_end);
  const double kinetic_change = 0.5 * m * (v_end.squaredNorm() - v.squaredNorm());
  const double other_work = dt * m * a.dot(v_mid);
  EXPECT_NEAR(kinetic_change - other_work, -(w.normal_power + w.friction_power) * dt, tight * 0.5 * m * v.squaredNorm());
  EXPECT_GT(w.normal_power, 0.0);
  EXPECT_GT(w.friction_power, 0.0);
  EXPECT_NEAR((w.force * dt - m * (v_end - v - dt * a)).norm(), 0.0, tight * m * v.norm());
  EXPECT_NEAR(0.2e-6 + dt * v_end.dot(n), 0.0, tight * 1e-6);  // lands on r_c along n
}

// An elastic copper disc (radius 1 mm, dx = 100 um) at 20 m/s onto a fixed wall held by the
// kinematic law: no particle ever ends a step closer to the wall than r_c (round-off of the
// positions), the wall takes exactly the impulse the disc loses, the disc rebounds, the time step
// is never the contact's, and the budget closes to round-off with the wall's loss as contact damping.
TEST(KinematicWall, ADiscDroppedOnItNeverCrossesItAndTheBudgetCloses) {
  constexpr double dx = 100e-6;
  sph::TargetModel model;
  model.material = sph::ofhc_copper();
  model.numerics.particle_spacing = dx;
  model.effects.elasticity = true;
  model.effects.artificial_viscosity = true;
  sph::TargetBody disc;
  disc.shape = sph::BodyShape::disc;
  disc.centre = Vector3d(0.0, 1.0e-3 + 0.5 * dx, 0.0);
  disc.radius = 1e-3;
  disc.velocity = Vector3d(0.0, -20.0, 0.0);
  const sph::TargetBody bodies[] = {disc};
  auto particles = sph::lattice_bodies<2>(bodies, dx, 8960.0);
  coupling::ImpactorSetup wall{"wall", rigid::read_shape_file(GRIT_SHAPES_DIR "/wall.xy", 1e-3), 0.0, {}, {}, {},
                               true};
  wall.pose.position = Vector3d(0.0, -2e-3, 0.0);  // top face y = 0
  coupling::CouplingOptions options;
  options.contact.law = coupling::ContactLaw::kinematic;
  coupling::World<2> world(model, std::move(particles), "reference", {wall}, options);
  const double rc = world.contact().contact_distance();
  const Vector3d p0 = world.total_momentum();
  Vector3d wall_impulse = Vector3d::Zero();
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
  const Vector3d p = world.total_momentum();
  EXPECT_GT(p.y(), 0.0) << "the elastic disc must rebound";
  EXPECT_LT(p.y(), -p0.y());
  EXPECT_NEAR((wall_impulse + (p - p0)).norm(), 0.0, 1e-10 * p0.norm());
  const coupling::EnergyBudget e = world.energy();
  EXPECT_GT(e.damping_loss, 0.0);
  EXPECT_EQ(e.contact_spring, 0.0);
  EXPECT_NEAR(e.contact_error(), 0.0, 1e-10 * e.initial_total);
  EXPECT_NEAR(e.balance_error(), 0.0, 1e-10 * e.initial_total);
}
