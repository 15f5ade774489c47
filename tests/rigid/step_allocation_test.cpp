// step() allocates nothing once the backends have warmed up: counted through
// the global operator new, Bullet's btAlignedAlloc hook and ODE's dAlloc hook.
#include <gtest/gtest.h>

#include <LinearMath/btAlignedAllocator.h>
#include <ode/ode.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "backends.hpp"
#include "rigid/registry.hpp"
#include "test_bodies.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// The replacements pair malloc with free, which GCC cannot see through.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace grit::rigid {
namespace {

void* counted_bullet_alloc(std::size_t size) {
  ++g_allocations;
  return std::malloc(size);
}
void plain_bullet_free(void* p) { std::free(p); }
void* counted_ode_alloc(dsizeint size) {
  ++g_allocations;
  return std::malloc(size);
}

class StepAllocation : public ::testing::TestWithParam<std::string> {};

TEST_P(StepAllocation, NoAllocationAfterTheFirstSteps) {
  // Both hooks hand out plain malloc memory, so blocks allocated before they
  // were installed are freed correctly after, and the other way round.
  btAlignedAllocSetCustom(counted_bullet_alloc, plain_bullet_free);
  dSetAllocHandler(counted_ode_alloc);
  for (Motion motion : {Motion::planar, Motion::spatial}) {
    auto solver = make_solver(GetParam(), {motion});
    if (motion == Motion::planar) {
      solver->add_body(Shape::polygon(testing::square_vertices(1e-3)), testing::kSteelDensity);
      solver->add_body(Shape::polygon(testing::square_vertices(2e-3)), testing::kSteelDensity);
    } else {
      solver->add_body(testing::box_shape({1e-3, 2e-3, 3e-3}), testing::kSteelDensity);
      solver->add_body(testing::box_shape({2e-3, 2e-3, 3e-3}), testing::kSteelDensity);
    }
    auto drive = [&](int steps) {
      for (int i = 0; i < steps; ++i) {
        solver->apply_force(0, {1.0, 2.0, 0.0});
        solver->apply_torque(1, {0.0, 0.0, 1e-6});
        solver->step(1e-8);
      }
    };
    drive(3);  // the backends size their work arrays on the first step
    const long before = g_allocations.load();
    drive(100);
    EXPECT_EQ(g_allocations.load() - before, 0) << GetParam();
  }
  btAlignedAllocSetCustom(nullptr, nullptr);
  dSetAllocHandler(nullptr);
}

GRIT_FOR_EACH_BACKEND(StepAllocation);

// With collisions on: free flight allocates nothing, and neither does a contact that persists
// (two squares pressed together by a steady force, e = 0) once its first steps have sized the
// engines' contact pools.
class CollisionStepAllocation : public ::testing::TestWithParam<std::string> {};

TEST_P(CollisionStepAllocation, NoAllocationInFreeFlightOrAPersistingContact) {
  btAlignedAllocSetCustom(counted_bullet_alloc, plain_bullet_free);
  dSetAllocHandler(counted_ode_alloc);
  for (const bool touching : {false, true}) {
    SolverOptions options(Motion::planar);
    options.collisions = {true, 0.0, 0.3};
    auto solver = make_solver(GetParam(), options);
    const Shape square = Shape::polygon(testing::square_vertices(1e-3));
    solver->add_body(square, testing::kSteelDensity);
    solver->add_body(square, testing::kSteelDensity);
    solver->set_pose(1, {Eigen::Vector3d(touching ? 1.0e-3 : 5e-3, 0.0, 0.0), Eigen::Quaterniond::Identity()});
    auto drive = [&](int steps) {
      for (int i = 0; i < steps; ++i) {
        solver->apply_force(0, {1.0, 0.2, 0.0});
        solver->apply_force(1, {-1.0, 0.0, 0.0});
        solver->step(1e-8);
      }
    };
    drive(10);
    const long before = g_allocations.load();
    drive(100);
    if (touching) {
      EXPECT_GT(solver->contact_count(), 0u) << GetParam();
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << GetParam() << (touching ? ": in contact" : ": free flight");
  }
  btAlignedAllocSetCustom(nullptr, nullptr);
  dSetAllocHandler(nullptr);
}

INSTANTIATE_TEST_SUITE_P(Backends, CollisionStepAllocation, ::testing::Values("bullet", "ode"),
                         ::grit::rigid::testing::BackendName());

}  // namespace
}  // namespace grit::rigid
