// [contact] law: the kinematic wall is read for scenes whose impactors are all fixed, and refused,
// naming the key and what is accepted, for a moving impactor, for the penalty's own keys, and for an
// unknown law.
#include <gtest/gtest.h>

#include "scene_test_helpers.hpp"

namespace grit::scene::testing {
namespace {

const std::string kLaw = R"(contact.law="kinematic")";

TEST(ContactLaw, TheTaylorBarsHoldTheirAnvilKinematically) {
  for (const char* name : {"taylor_bar_copper_3d.toml", "taylor_bar_al6061_3d.toml"}) {
    const Scene s = load(cases_dir() / name);
    EXPECT_EQ(s.contact.law, coupling::ContactLaw::kinematic) << name;
    EXPECT_EQ(s.contact.friction_coefficient, 0.1) << name;
  }
  EXPECT_EQ(load(cases_dir() / "square_al6061_2d.toml").contact.law, coupling::ContactLaw::penalty);
}

TEST(ContactLaw, AMovingImpactorNeedsThePenalty) {
  const std::string error = scene_error(cases_dir() / "square_al6061_2d.toml", {kLaw});
  EXPECT_CONTAINS(error, "square_al6061_2d.toml");
  EXPECT_CONTAINS(error, "moves, but key 'contact.law' = \"kinematic\" holds fixed impactors only");
  EXPECT_CONTAINS(error, "accepted fixed = true on every impactor, or contact.law = \"penalty\"");
}

TEST(ContactLaw, ThePenaltysKeysHaveNoEffectOnTheKinematicWall) {
  for (const char* key : {"stiffness_factor=2", "damping_ratio=1", "time_step_factor=0.1"}) {
    const std::string error = scene_error(cases_dir() / "taylor_bar_copper_3d.toml", {std::string("contact.") + key});
    EXPECT_CONTAINS(error, "has no effect with contact.law = \"kinematic\"");
    EXPECT_CONTAINS(error, "or set contact.law = \"penalty\"");
  }
  EXPECT_EQ(scene_error(cases_dir() / "taylor_bar_copper_3d.toml", {R"(contact.law="penalty")", "contact.stiffness_factor=2"}),
            "");
}

TEST(ContactLaw, AnUnknownLawIsRefusedWithTheAcceptedOnes) {
  const std::string error = scene_error(cases_dir() / "taylor_bar_copper_3d.toml", {R"(contact.law="spring")"});
  EXPECT_CONTAINS(error, "contact.law");
  EXPECT_CONTAINS(error, "accepted: penalty, kinematic");
}

}  // namespace
}  // namespace grit::scene::testing
