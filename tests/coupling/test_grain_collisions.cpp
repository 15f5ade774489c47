// Several grains in flight in the coupled world: rigid collisions between them (and with a fixed
// wall) by the rigid engine, each grain still meeting the target through the penalty contact. The
// energy budget stays closed with collision_loss, the stability monitor is not fooled, and a
// checkpoint taken in the middle of a collision continues bit for bit.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include "coupling/stability_monitor.hpp"
#include "coupling/world.hpp"
#include "rigid/body_kinematics.hpp"
#include "sph/constitutive/materials.hpp"
#include "sph/lattice.hpp"

using namespace grit;
using coupling::World;

namespace {

constexpr double dx = 200e-6;   // m: a coarse target, the grains' contact with it is not under test
constexpr double side = 2e-3;   // m, each square grain
constexpr double steel = 7850.0;

sph::TargetModel aluminium() {
  sph::TargetModel model;
  model.material = sph::al6061_t6();
  model.numerics.particle_spacing = dx;
  model.effects.elasticity = true;
  model.effects.plasticity = true;
  model.effects.artificial_viscosity = true;
  return model;
}

sph::Particles<2> plate(const sph::TargetModel& model) {
  return sph::lattice_block<2>(sph::Vec<2>(-6e-3, -3e-3), sph::Vec<2>(6e-3, 0.0), dx, model.material.elastic.density,
                               [](const sph::Vec<2>& x) { return x[1] < -3e-3 + 3 * dx ? sph::Motion::clamped : sph::Motion::free; });
}

rigid::Shape square() {
  const double h = 0.5 * side;
  const std::vector<Eigen::Vector2d> v = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  return rigid::Shape::polygon(v, "square");
}

coupling::ImpactorSetup grain(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity, double theta = 0.0) {
  coupling::ImpactorSetup s{"grain", square(), steel, {}, velocity, {}};
  s.pose.position = position;
  s.pose.orientation = rigid::planar_orientation(theta);
  return s;
}

std::unique_ptr<World<2>> world(const std::string& backend, std::vector<coupling::ImpactorSetup> grains, double e,
                                double mu) {
  coupling::CouplingOptions o;
  o.collisions = {true, e, mu};
  const sph::TargetModel model = aluminium();
  return std::make_unique<World<2>>(model, plate(model), backend, std::move(grains), o);
}

class GrainCollisions : public ::testing::TestWithParam<std::string> {};

// Two grains meet head on in the air, 3 mm above the plate, at +-u: the 1D impact law takes
// (1 - e^2) of the normal relative kinetic energy 1/2 (m/2) (2u)^2 = m u^2, and the budget
// carries it as collision_loss, to rounding (1e-12 of the energy: the rigid velocities are exact
// to rounding, tests/rigid/collision_test.cpp). balance_error stays at rounding too: the target
// is untouched, and 2D rigid motion is exact bookkeeping.
TEST_P(GrainCollisions, AnAirborneCollisionIsTheBudgetsCollisionLoss) {
  const double u = 20.0;
  for (const double e : {0.5, 1.0}) {
    auto w = world(GetParam(),
                   {grain({-0.5 * side - 10e-6, 3e-3, 0.0}, {u, 0.0, 0.0}), grain({0.5 * side + 10e-6, 3e-3, 0.0}, {-u, 0.0, 0.0})},
                   e, 0.0);
    const double m = w->mass(0), e0 = w->energy().initial_total;
    bool collided = false;
    for (int s = 0; s < 400; ++s) {
      w->step();
      collided = collided || w->solver().contact_count() > 0;
      ASSERT_FALSE(w->in_contact()) << "the grains must stay clear of the plate";
    }
    ASSERT_TRUE(collided);
    EXPECT_NEAR(w->linear_velocity(0).x(), -e * u, 1e-12 * u) << GetParam();
    const coupling::EnergyBudget b = w->energy();
    EXPECT_NEAR(b.collision_loss, (1.0 - e * e) * m * u * u, 1e-12 * e0) << GetParam() << " e " << e;
    EXPECT_NEAR(b.balance_error(), 0.0, 1e-12 * e0);
  }
}

// The scene of the grain-cloud case in small: a grain falls onto the plate while a second one,
// thrown sideways just above the surface, strikes it during its contact with the plate, and a
// third falls onto a fixed wall, a ledge over the plate. The budget closes (to the 1e-10 of the
// single-impact tests: the penalty contact's bookkeeping), collision_loss is positive, and the
// stability monitor, which counts collision_loss as spent, passes every step.
TEST_P(GrainCollisions, TheBudgetStaysClosedWhileGrainsCollideOnThePlate) {
  std::vector<coupling::ImpactorSetup> grains = {
      grain({-1.5e-3, 0.5 * side + 0.1 * dx, 0.0}, {0.0, -20.0, 0.0}),
      grain({0.5e-3 + 80e-6, 0.5 * side + 0.3e-3, 0.0}, {-30.0, -10.0, 0.0}, 0.2),
      grain({4.0e-3, 3.0e-3 + 0.5 * side + 40e-6, 0.0}, {0.0, -20.0, 0.0}),
  };
  coupling::ImpactorSetup wall{"wall", rigid::Shape::polygon(std::vector<Eigen::Vector2d>{{-1e-3, -1e-3}, {1e-3, -1e-3}, {1e-3, 1e-3}, {-1e-3, 1e-3}}),
                               0.0, {}, {}, {}, true};
  wall.pose.position = Eigen::Vector3d(4.0e-3, 2.0e-3, 0.0);  // a ledge over the plate: 1 mm clear of it
  grains.push_back(wall);
  auto w = world(GetParam(), grains, 0.4, 0.3);
  coupling::StabilityMonitor<2> monitor(*w, {});
  const double e0 = w->energy().initial_total;
  long rigid_contact_steps = 0, plate_contact_steps = 0, both = 0;
  for (int s = 0; s < 1500; ++s) {
    w->step();
    const bool rigid = w->solver().contact_count() > 0;
    rigid_contact_steps += rigid;
    plate_contact_steps += w->in_contact();
    both += rigid && w->in_contact();
    const auto v = monitor.check(*w);
    ASSERT_FALSE(v) << v->message();
  }
  EXPECT_GT(both, 0) << "the grains must collide while one touches the plate";
  EXPECT_GT(plate_contact_steps, 0);
  const coupling::EnergyBudget b = w->energy();
  EXPECT_GT(b.collision_loss, 1e-3 * e0) << GetParam();
  EXPECT_GT(b.plastic_work, 0.0);
  EXPECT_NEAR(b.balance_error(), 0.0, 1e-10 * e0) << GetParam() << ": collision loss " << b.collision_loss;
  EXPECT_GT(w->linear_velocity(2).y(), 0.0) << "the third grain bounced off the wall";
}

std::vector<double> snapshot(const World<2>& w) {
  std::vector<double> out;
  for (std::size_t k = 0; k < w.impactor_count(); ++k) {
    const rigid::Pose p = w.pose(k);
    const Eigen::Vector3d v = w.linear_velocity(k), omega = w.angular_velocity(k);
    out.insert(out.end(), {p.position.x(), p.position.y(), p.orientation.w(), p.orientation.z(), v.x(), v.y(), omega.z()});
  }
  for (const auto& x : w.target().particles().position) out.insert(out.end(), {x[0], x[1]});
  const coupling::EnergyBudget b = w.energy();
  out.insert(out.end(), {b.collision_loss, b.contact_work, w.time()});
  return out;
}

// A checkpoint taken while two grains are in rigid contact (e = 0: they stay together) and one is
// pressing the plate continues bit for bit in a world built anew from the same setup.
TEST_P(GrainCollisions, ACheckpointInTheMiddleOfACollisionContinuesBitIdentically) {
  auto make = [&] {
    return world(GetParam(),
                 {grain({-0.5 * side, 0.5 * side + 0.1 * dx, 0.0}, {0.0, -15.0, 0.0}),
                  grain({0.5 * side + 30e-6, 0.5 * side + 0.1 * dx + 20e-6, 0.0}, {-25.0, -15.0, 0.0})},
                 0.0, 0.3);
  };
  auto a = make();
  int s = 0;
  while (s < 2000 && !(a->solver().contact_count() > 0 && a->in_contact())) a->step(), ++s;
  ASSERT_GT(a->solver().contact_count(), 0u);
  for (int k = 0; k < 20; ++k) a->step();
  ASSERT_GT(a->solver().contact_count(), 0u) << "still in rigid contact at the checkpoint";
  const std::vector<std::uint8_t> saved = a->save_state();
  for (int k = 0; k < 200; ++k) a->step();
  const std::vector<double> first = snapshot(*a);
  auto b = make();
  b->restore_state(saved);
  for (int k = 0; k < 200; ++k) b->step();
  const std::vector<double> second = snapshot(*b);
  ASSERT_EQ(first.size(), second.size());
  std::size_t differ = 0;
  while (differ < first.size() && std::memcmp(&first[differ], &second[differ], sizeof(double)) == 0) ++differ;
  EXPECT_EQ(differ, first.size()) << GetParam() << ": word " << differ << " of " << first.size() << " differs first";
}

struct BackendName {
  std::string operator()(const ::testing::TestParamInfo<std::string>& param) const { return param.param; }
};

INSTANTIATE_TEST_SUITE_P(Backends, GrainCollisions, ::testing::Values("bullet", "ode"), BackendName());

// The reference backend has no collision detection: a world that asks for collisions says so.
TEST(GrainCollisions, TheReferenceBackendRefusesThem) {
  const std::vector<coupling::ImpactorSetup> one = {grain({0.0, 3e-3, 0.0}, Eigen::Vector3d::Zero())};
  EXPECT_THROW(world("reference", one, 0.5, 0.3), std::invalid_argument);
}

}  // namespace
