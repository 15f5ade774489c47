// --set key=value overrides: applied before validation; bad ones are errors that name the override.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_test_helpers.hpp"

namespace grit::scene::testing {
namespace {

const std::filesystem::path kMinimal = good_dir() / "minimal_2d.toml";

TEST(SceneOverrides, NumberReplacesTheFileValueOrTheDefault) {
  EXPECT_EQ(load(kMinimal, {"numerics.cfl=0.2"}).target.model.numerics.cfl, 0.2);
  EXPECT_EQ(load(kMinimal, {"target.resolution=50e-6"}).target.particle_total(), 800u);
  EXPECT_EQ(load(kMinimal, {" numerics.substeps = 4 "}).substeps, 4);
}

TEST(SceneOverrides, ImpactorEntriesAreAddressedByIndex) {
  const Scene s = load(kMinimal, {"impactor.0.speed=60", "impactor.0.impact_angle_deg=30"});
  const double a = 30.0 * 3.14159265358979323846 / 180.0;
  EXPECT_NEAR(s.impactors[0].velocity[0], 60.0 * std::cos(a), 1e-12);
  EXPECT_NEAR(s.impactors[0].velocity[1], -60.0 * std::sin(a), 1e-12);
  EXPECT_EQ(s.overrides.size(), 2u);
}

TEST(SceneOverrides, ArraysAndBareWords) {
  const Scene s = load(kMinimal, {"effects=[\"elasticity\", \"artificial_viscosity\", \"xsph\"]", "rigid.backend=ode"});
  EXPECT_EQ((std::vector<std::string>{"elasticity", "artificial_viscosity", "xsph"}), s.effects);
  EXPECT_TRUE(s.target.model.effects.xsph);
  EXPECT_FALSE(s.target.model.effects.plasticity);
  EXPECT_EQ(s.rigid_backend, "ode");
}

TEST(SceneOverrides, LaterOverrideWins) {
  EXPECT_EQ(load(kMinimal, {"numerics.cfl=0.2", "numerics.cfl=0.3"}).target.model.numerics.cfl, 0.3);
}

TEST(SceneOverrides, MaterialValueOfANamedMaterialStartsAnInlineTable) {
  const Scene s = load(kMinimal, {"target.material.flow.A=300e6"});
  EXPECT_EQ(s.target.model.material.flow.A, 300e6);
  EXPECT_EQ(s.target.model.material.flow.B, 114e6);  // the rest from the named material
  EXPECT_EQ(s.target.model.material.name, "Al6061-T6 (modified)");
  EXPECT_EQ(s.target.material_name, "al6061_t6");
}

TEST(SceneOverrides, NewTablesCanBeCreated) {
  const Scene s = load(kMinimal, {"contact.damping_ratio=0.1"});
  EXPECT_EQ(s.contact.damping_ratio, 0.1);
}

TEST(SceneOverrides, OutOfRangeValueNamesTheOverride) {
  EXPECT_CONTAINS(scene_error(kMinimal, {"numerics.cfl=1.7"}),
                  "override 'numerics.cfl=1.7': key 'numerics.cfl' = 1.7 is out of range: accepted 0 < cfl <= 1");
}

TEST(SceneOverrides, UnknownKeyNamesTheOverrideAndSuggests) {
  EXPECT_CONTAINS(scene_error(kMinimal, {"numerics.cfll=0.2"}),
                  "override 'numerics.cfll=0.2': unknown key 'numerics.cfll': did you mean 'numerics.cfl'?");
}

TEST(SceneOverrides, WrongTypeNamesTheOverride) {
  EXPECT_CONTAINS(scene_error(kMinimal, {"numerics.cfl=fast"}),
                  "override 'numerics.cfl=fast': key 'numerics.cfl' = \"fast\" has the wrong type: accepted a float");
}

TEST(SceneOverrides, WithoutEqualsSignIsAnError) {
  EXPECT_CONTAINS(scene_error(kMinimal, {"numerics.cfl"}), "override 'numerics.cfl': accepted key=value");
  EXPECT_CONTAINS(scene_error(kMinimal, {"=3"}), "override '=3': accepted key=value");
}

TEST(SceneOverrides, ValueThatIsNotTomlIsAnError) {
  EXPECT_CONTAINS(scene_error(kMinimal, {"effects=[elasticity]"}),
                  "override 'effects=[elasticity]': not key=value with a TOML value");
}

TEST(SceneOverrides, IndexOutOfRangeIsAnError) {
  EXPECT_CONTAINS(scene_error(kMinimal, {"impactor.3.speed=60"}),
                  "override 'impactor.3.speed=60': 'impactor' has 1 entries: accepted an index 0..0");
  // An index too long for any integer type is out of range too (it once escaped as "stoul").
  EXPECT_CONTAINS(scene_error(kMinimal, {"impactor.99999999999999999999.speed=3"}),
                  "'impactor' has 1 entries: accepted an index 0..0 after 'impactor.', not '99999999999999999999'");
}

// Values no solid or grain impact can have are refused before step 0, naming the key (they once ran
// to NaN, or to a time step of zero).
TEST(SceneOverrides, PhysicallyImpossibleValuesAreRefusedUpFront) {
  EXPECT_CONTAINS(scene_error(kMinimal, {"impactor.0.density=1e200"}), "impactor.0.density");
  EXPECT_CONTAINS(scene_error(kMinimal, {"impactor.0.density=1e200"}), "accepted 0 < density <= 1e5");
  for (const char* speed : {"1e300", "1e9"}) {
    EXPECT_CONTAINS(scene_error(kMinimal, {std::string("impactor.0.speed=") + speed}), "impactor.0.speed");
    EXPECT_CONTAINS(scene_error(kMinimal, {std::string("impactor.0.speed=") + speed}), "accepted 0 <= speed <= 10000");
  }
}

// Found by the scene fuzzer: an impactor 1e18 m away once overflowed the loader's site search into a
// loop without end, and an extent of 1e300 m overflowed the per-axis particle count past the limit.
TEST(SceneOverrides, FarImpactorsAndHugeTargetsAreHandledAtOnce) {
  EXPECT_NO_THROW(load(kMinimal, {"impactor.0.gap=1e18"}));
  EXPECT_CONTAINS(scene_error(kMinimal, {"target.upper=[1e300, 1e-3]"}), "particles: accepted at most 1e9");
}

TEST(SceneOverrides, KeysBelowAValueAreAnError) {
  EXPECT_CONTAINS(scene_error(kMinimal, {"target.dimension.x=3"}),
                  "override 'target.dimension.x=3': 'target.dimension' = 2 is not a table");
}

}  // namespace
}  // namespace grit::scene::testing
