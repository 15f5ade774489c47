// The kinematic wall's impulse law (coupling/kinematic_wall.hpp) on one particle, against the
// closed forms it must meet: the end-of-step velocity it sets, Coulomb's bound in impulse form,
// the momentum it gives and the energy it books. (A disc dropped on a wall held by it, in the world:
// FixedImpactor.* in test_bodies_and_walls.cpp.)
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/kinematic_wall.hpp"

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
