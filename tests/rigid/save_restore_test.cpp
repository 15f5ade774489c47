// save() then restore() continues bit-identically, in the same solver or a twin.
#include <gtest/gtest.h>

#include <cstring>

#include "backends.hpp"
#include "rigid/registry.hpp"
#include "test_bodies.hpp"

namespace grit::rigid {
namespace {

using testing::bit_identical;
using testing::kSteelDensity;
using testing::snapshot;

std::unique_ptr<Solver> build(const std::string& backend, Motion motion) {
  auto solver = make_solver(backend, {motion, motion == Motion::planar ? Eigen::Vector3d(0, -9.81, 0) : Eigen::Vector3d(0, 0, -9.81)});
  if (motion == Motion::planar) {
    const std::vector<Eigen::Vector2d> l_shape = {{0, 0}, {3e-3, 0}, {3e-3, 1e-3}, {1e-3, 1e-3}, {1e-3, 3e-3}, {0, 3e-3}};
    solver->add_body(Shape::polygon(testing::square_vertices(testing::kPaperSquareSide)), kSteelDensity);
    solver->add_body(Shape::polygon(l_shape), kSteelDensity);
    solver->set_angular_velocity(0, {0, 0, 3000.0});
    solver->set_angular_velocity(1, {0, 0, -1200.0});
  } else {
    const auto box = testing::box_mesh({1e-3, 2e-3, 3e-3});
    std::vector<Eigen::Vector3d> turned;  // a grain whose principal axes are not its body axes
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 1).normalized()));
    for (const auto& p : box.vertices) turned.push_back(q * p);
    solver->add_body(Shape::mesh(box.vertices, box.triangles), kSteelDensity);
    solver->add_body(Shape::mesh(turned, box.triangles), kSteelDensity);
    solver->set_angular_velocity(0, {2e4, 5e4, -1e4});
    solver->set_angular_velocity(1, {-3e4, 1e4, 2e4});
  }
  solver->set_linear_velocity(0, {40.0, -30.0, 0.0});
  solver->set_linear_velocity(1, {-10.0, 5.0, 0.0});
  return solver;
}

void drive(Solver& solver, int first_step, int steps) {
  for (int i = first_step; i < first_step + steps; ++i) {
    const double s = std::sin(0.01 * i);
    solver.apply_force(0, {2.0 * s, -1.0, 0.5});
    solver.apply_torque(0, {1e-6 * s, 2e-6, 1e-4 * s});
    solver.apply_force(1, {-1.0, 3.0 * s, 0.0});
    solver.apply_torque(1, {0.0, -1e-6 * s, 5e-5});
    solver.step(1e-8);
  }
}

class SaveRestore : public ::testing::TestWithParam<std::string> {};

TEST_P(SaveRestore, ContinuesBitIdenticallyInPlanarAndSpatialMotion) {
  for (Motion motion : {Motion::planar, Motion::spatial}) {
    auto solver = build(GetParam(), motion);
    drive(*solver, 0, 50);
    solver->apply_force(0, {1.0, 1.0, 0.0});  // pending loads are part of the state
    const SolverState saved = solver->save();
    const SolverState copy = saved;  // copyable
    drive(*solver, 50, 200);
    const std::vector<double> first_run = snapshot(*solver);

    solver->restore(copy);
    drive(*solver, 50, 200);
    EXPECT_TRUE(bit_identical(snapshot(*solver), first_run)) << GetParam() << " in the same solver";

    auto twin = build(GetParam(), motion);
    twin->restore(saved);
    drive(*twin, 50, 200);
    EXPECT_TRUE(bit_identical(snapshot(*twin), first_run)) << GetParam() << " in a twin solver";

    auto from_file = build(GetParam(), motion);  // as after reading a checkpoint
    from_file->restore(SolverState::from_bytes(saved.to_bytes()));
    drive(*from_file, 50, 200);
    EXPECT_TRUE(bit_identical(snapshot(*from_file), first_run)) << GetParam() << " through to_bytes/from_bytes";
  }
}

TEST(SolverStateBytes, RefusesDamagedImages) {
  auto solver = build("reference", Motion::spatial);
  std::vector<std::uint8_t> bytes = solver->save().to_bytes();
  EXPECT_THROW(SolverState::from_bytes(std::span(bytes).first(bytes.size() - 1)), std::invalid_argument);
  bytes.push_back(0);
  EXPECT_THROW(SolverState::from_bytes(bytes), std::invalid_argument);
  bytes.pop_back();
  bytes[0] = 'x';
  EXPECT_THROW(SolverState::from_bytes(bytes), std::invalid_argument);
}

TEST_P(SaveRestore, RefusesAStateFromAnotherSetup) {
  auto planar = build(GetParam(), Motion::planar);
  auto spatial = build(GetParam(), Motion::spatial);
  EXPECT_THROW(spatial->restore(planar->save()), std::invalid_argument);
  auto other = make_solver(GetParam() == "reference" ? "ode" : "reference", {Motion::planar});
  EXPECT_THROW(other->restore(planar->save()), std::invalid_argument);
  auto fewer = make_solver(GetParam(), {Motion::planar, {0, -9.81, 0}});
  fewer->add_body(Shape::polygon(testing::square_vertices(testing::kPaperSquareSide)), kSteelDensity);
  EXPECT_THROW(fewer->restore(planar->save()), std::invalid_argument);
  fewer->add_body(Shape::polygon(testing::square_vertices(1e-3)), kSteelDensity);  // other mass
  EXPECT_THROW(fewer->restore(planar->save()), std::invalid_argument);
}

GRIT_FOR_EACH_BACKEND(SaveRestore);

}  // namespace
}  // namespace grit::rigid
