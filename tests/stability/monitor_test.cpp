// The divergence detector itself: each limit fires on a state that breaks it, names the step, the
// particle and the quantity, and stays quiet on a healthy run.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <optional>

#include "stability_case.hpp"

namespace {

using grit::coupling::StabilityLimits;
using grit::coupling::StabilityMonitor;

std::unique_ptr<grit::coupling::World<2>> stepped_world(int steps) {
  const auto sc = grit::scene::load_scene(grit::stability_testing::scene_path("impact_2d.toml"));
  auto world = grit::scene::build_world<2>(sc);
  for (int k = 0; k < steps; ++k) world->step();
  return world;
}

// A free particle in the middle of the block.
std::size_t interior_particle(const grit::coupling::World<2>& w) {
  const auto& p = w.target().particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.motion[i] == grit::sph::Motion::free && std::abs(p.position[i].x()) < 1e-4 &&
        std::abs(p.position[i].y() + 1e-3) < 1e-4)
      return i;
  return p.size();
}

TEST(StabilityMonitor, QuietOnAHealthyStart) {
  auto w = stepped_world(1);
  StabilityMonitor<2> m(*w, StabilityLimits{});
  EXPECT_FALSE(m.check(*w).has_value());
  EXPECT_EQ(m.extremes().steps_checked, 1);
}

TEST(StabilityMonitor, DensityOutOfRangeNamesTheParticle) {
  for (const double ratio : {2.5, 0.4}) {
    auto w = stepped_world(1);
    StabilityMonitor<2> m(*w, StabilityLimits{});
    const std::size_t i = interior_particle(*w);
    ASSERT_LT(i, w->target().particles().size());
    auto& p = w->target().particles();
    p.density[i] *= ratio;
    const auto v = m.check(*w);
    ASSERT_TRUE(v.has_value());
    EXPECT_EQ(v->quantity, "density ratio");
    EXPECT_EQ(v->particle, static_cast<long>(p.id[i]));
    EXPECT_EQ(v->step, 1);
    EXPECT_NEAR(v->value, ratio, 1e-2);  // the particle started within 1e-3 of rho0
    const std::string text = v->message();
    EXPECT_NE(text.find("step 1"), std::string::npos) << text;
    EXPECT_NE(text.find("particle " + std::to_string(p.id[i])), std::string::npos) << text;
  }
}

TEST(StabilityMonitor, FailedAndClampedParticlesAreNotJudgedByDensity) {
  auto w = stepped_world(1);
  StabilityMonitor<2> m(*w, StabilityLimits{});
  auto& p = w->target().particles();
  const std::size_t i = interior_particle(*w);
  p.density[i] *= 3.0;
  p.damage[i] = 1.0;  // failed: debris may expand or pile up freely
  std::size_t clamped = 0;
  while (p.motion[clamped] != grit::sph::Motion::clamped) ++clamped;
  p.density[clamped] *= 3.0;
  EXPECT_FALSE(m.check(*w).has_value());
}

TEST(StabilityMonitor, LoneParticlesAreNotJudgedByDensity) {
  // A particle moved far above the block has no neighbours: its density means nothing.
  auto w = stepped_world(1);
  auto& p = w->target().particles();
  const std::size_t i = interior_particle(*w);
  p.position[i].y() += 5e-3;
  w->step();  // the neighbour lists follow
  StabilityMonitor<2> m(*w, StabilityLimits{});
  p.density[i] *= 0.3;
  EXPECT_FALSE(m.check(*w).has_value());
}

TEST(StabilityMonitor, EnergyCreatedIsCaught) {
  auto w = stepped_world(10);
  StabilityLimits limits;
  limits.energy_interval = 1;
  StabilityMonitor<2> m(*w, limits);
  ASSERT_FALSE(m.check(*w).has_value());
  // Give every free particle 30 m/s: 1100 particles of 27 mg/m carry 13 J/m from nowhere, a third of
  // the impactor's 36 J/m, far above the 5% limit.
  auto& p = w->target().particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.motion[i] == grit::sph::Motion::free) p.velocity[i].x() += 30.0;
  w->step();  // the budget is taken at the end of a step
  const auto v = m.check(*w);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->quantity, "energy growth");
  EXPECT_GT(v->value, 0.05);
}

// The rigid state is outside the time-step estimate's reach: an impactor of absurd density (the
// scene refuses it now; here it is set past the loader) overflowed the rigid engine into NaN spin,
// which reached the summary with exit code 0. The monitor must stop the run, naming the impactor.
TEST(StabilityMonitor, NonFiniteImpactorStateIsCaught) {
  auto sc = grit::scene::load_scene(grit::stability_testing::scene_path("impact_2d.toml"));
  sc.impactors[0].density = 1e200;
  auto w = grit::scene::build_world<2>(sc);
  StabilityMonitor<2> m(*w, StabilityLimits{});
  std::optional<grit::coupling::StabilityViolation> v;
  while (!v && w->steps() < 4000 && !(w->in_contact() && !w->angular_velocity(0).allFinite())) {
    w->step();
    v = m.check(*w);
  }
  std::printf("step %ld: omega %g, %s\n", w->steps(), w->angular_velocity(0).z(), v ? v->message().c_str() : "no violation");
  ASSERT_TRUE(v.has_value());
  EXPECT_TRUE(v->quantity.starts_with("non-finite")) << v->message();
  EXPECT_NE(v->quantity.find("impactor 0"), std::string::npos) << v->message();
}

TEST(StabilityMonitor, CollapsingTimeStepIsCaught) {
  auto w = stepped_world(1);
  StabilityLimits limits;
  limits.min_time_step_ratio = 0.5;
  StabilityMonitor<2> m(*w, limits);
  ASSERT_FALSE(m.check(*w).has_value());  // the first check sets the reference dt
  // One particle faster than sound: the next step's CFL limit cfl h/(c + |v|) drops to
  // c/(c + 8000 m/s) = 0.44 of the resting one (c = 6.32 km/s).
  auto& p = w->target().particles();
  const std::size_t i = interior_particle(*w);
  p.velocity[i].y() = 8000.0;
  w->step();
  const auto v = m.check(*w);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->quantity, "time step");
  EXPECT_LT(v->value, 0.5);
  // The diagnosis names the limit and the particle that set the step.
  EXPECT_EQ(v->cause, "the CFL limit of particle " + std::to_string(p.id[i]));
  EXPECT_NE(v->message().find("; set by the CFL limit of particle " + std::to_string(p.id[i])), std::string::npos);
}

TEST(StabilityMonitor, LimitsAreValidated) {
  auto w = stepped_world(0);
  for (auto change : std::initializer_list<void (*)(StabilityLimits&)>{
           [](StabilityLimits& l) { l.min_density_ratio = 1.0; }, [](StabilityLimits& l) { l.max_density_ratio = 1.0; },
           [](StabilityLimits& l) { l.max_energy_growth = 0.0; }, [](StabilityLimits& l) { l.min_time_step_ratio = 1.0; },
           [](StabilityLimits& l) { l.max_penetration_ratio = -1.0; }, [](StabilityLimits& l) { l.energy_interval = 0; }}) {
    StabilityLimits l;
    change(l);
    EXPECT_THROW(StabilityMonitor<2>(*w, l), std::invalid_argument);
  }
}

}  // namespace
