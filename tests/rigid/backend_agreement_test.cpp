// The same force and torque history through each rigid engine (Bullet, ODE) gives the reference
// integrator's trajectory, within the first-order term that the test computes. The reference is
// not compared with itself.
#include <gtest/gtest.h>

#include <cmath>

#include "backends.hpp"
#include "rigid/body_kinematics.hpp"
#include "rigid/registry.hpp"
#include "test_bodies.hpp"

namespace grit::rigid {
namespace {

using testing::kSteelDensity;

struct Load {
  Eigen::Vector3d force;
  Eigen::Vector3d torque;
};

// A smooth, impact-like history (N/m and N m/m, or N and N m): a pulse that
// rises and falls over the run, turning as it goes.
Load load_at(double t, double duration, double force_scale, double torque_scale) {
  const double pulse = std::sin(M_PI * t / duration);
  return Load{force_scale * pulse * Eigen::Vector3d(std::cos(3.0 * t / duration), -1.0, 0.0),
              torque_scale * pulse * Eigen::Vector3d(0.0, 0.0, std::cos(5.0 * t / duration))};
}

class BackendAgreement : public ::testing::TestWithParam<std::string> {};

TEST_P(BackendAgreement, PlanarHistoryMatchesTheReferenceUpToTheKnownFirstOrderTerm) {
  const std::vector<Eigen::Vector2d> l_shape = {{0, 0}, {3e-3, 0}, {3e-3, 1e-3}, {1e-3, 1e-3}, {1e-3, 3e-3}, {0, 3e-3}};
  const Shape shape = Shape::polygon(l_shape);
  auto reference = make_solver("reference", {Motion::planar});
  auto solver = make_solver(GetParam(), {Motion::planar});
  for (Solver* s : {reference.get(), solver.get()}) {
    s->add_body(shape, kSteelDensity);
    s->set_linear_velocity(0, {35.0, -35.0, 0.0});
    s->set_angular_velocity(0, {0.0, 0.0, -800.0});
  }
  const MassProperties m = reference->mass_properties(0);
  const double dt = 2e-8, duration = 2e-5;  // an impact's length, 1000 steps
  const int n = static_cast<int>(std::lround(duration / dt));
  // Per step, semi-implicit Euler moves x by a dt^2 more than the exact
  // (a dt^2/2), and turns theta by alpha dt^2 more than alpha dt^2/2. Velocities agree.
  Eigen::Vector3d position_offset = Eigen::Vector3d::Zero();
  double angle_offset = 0.0;
  for (int i = 0; i < n; ++i) {
    const Load load = load_at(i * dt, duration, 2e3, 0.02);
    for (Solver* s : {reference.get(), solver.get()}) {
      s->apply_force(0, load.force);
      s->apply_torque(0, load.torque);
      s->step(dt);
    }
    position_offset += 0.5 * dt * dt * load.force / m.mass;
    angle_offset += 0.5 * dt * dt * load.torque.z() / m.inertia(2, 2);
  }
  ASSERT_TRUE(testing::is_first_order(GetParam())) << "an engine steps by semi-implicit Euler";
  const Pose a = solver->pose(0), b = reference->pose(0);
  // Rounding: N steps of a few ulps of the displacement (~1e-3 m) and angle.
  EXPECT_LT((a.position - b.position - position_offset).norm(), 1e-15);
  EXPECT_NEAR(planar_angle(a.orientation) - planar_angle(b.orientation), angle_offset, 1e-12);
  EXPECT_LT((solver->linear_velocity(0) - reference->linear_velocity(0)).norm(), 1e-12 * 50.0);
  EXPECT_NEAR(solver->angular_velocity(0).z(), reference->angular_velocity(0).z(), 1e-12 * 800.0);
  // And the offset itself is the first-order term, dt/duration ~ 1e-3 of the motion.
  EXPECT_LT(position_offset.norm(), 1e-3 * (b.position - Eigen::Vector3d::Zero()).norm() + 1e-12);
}

// 3D: a turning torque on a spinning asymmetric grain couples through the
// gyroscopic term, so no closed form; instead the difference to the reference
// must be first order: halving dt halves it (to 10 %, the O(dt^2) remainder).
double spatial_difference(const std::string& backend, double dt) {
  const Shape grain = testing::box_shape({1e-3, 2e-3, 3e-3});
  auto reference = make_solver("reference", {Motion::spatial});
  auto solver = make_solver(backend, {Motion::spatial});
  const Eigen::Quaterniond start(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 0, 1).normalized()));
  for (Solver* s : {reference.get(), solver.get()}) {
    s->add_body(grain, kSteelDensity);
    s->set_pose(0, Pose{Eigen::Vector3d::Zero(), start});
    s->set_linear_velocity(0, {20.0, -40.0, 5.0});
    s->set_angular_velocity(0, {2e4, -1e4, 3e4});
  }
  const double duration = 2e-5;
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int i = 0; i < n; ++i) {
    Load load = load_at(i * dt, duration, 5.0, 2e-5);
    load.torque += 1e-5 * Eigen::Vector3d(std::sin(7.0 * i * dt / duration), 1.0, 0.0);
    for (Solver* s : {reference.get(), solver.get()}) {
      s->apply_force(0, load.force);
      s->apply_torque(0, load.torque);
      s->step(dt);
    }
  }
  return (solver->angular_velocity(0) - reference->angular_velocity(0)).norm() +
         3e4 * solver->pose(0).orientation.angularDistance(reference->pose(0).orientation);
}

TEST_P(BackendAgreement, SpatialHistoryDiffersFromTheReferenceAtFirstOrder) {
  const double coarse = spatial_difference(GetParam(), 2e-8);
  const double fine = spatial_difference(GetParam(), 1e-8);
  EXPECT_NEAR(coarse / fine, 2.0, 0.2) << "coarse " << coarse << " fine " << fine;
  // The size of the first-order term: omega dt ~ 1e-3 per step, of the same order in the result.
  EXPECT_LT(coarse, 1e-2 * 3e4);
}

GRIT_FOR_EACH_ENGINE(BackendAgreement);

}  // namespace
}  // namespace grit::rigid
