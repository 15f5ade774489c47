// The [rigid] collision keys: the default (on exactly when two impactors can meet), validation with
// clear errors, the warnings, the hash (the keys count only when collisions are on), and the world
// the scene builds.
#include <gtest/gtest.h>

#include "cli/scene/world_builder.hpp"
#include "scene_test_helpers.hpp"

namespace grit::scene::testing {
namespace {

std::filesystem::path cloud() { return cases_dir() / "grain_cloud_2d.toml"; }

// A scene with `impactors` (TOML [[impactor]] tables) and `rigid` (the [rigid] table's lines), on a
// small plate; paths absolute.
std::filesystem::path scene_with(const std::string& name, const std::string& impactors, const std::string& rigid) {
  const std::string shapes = (cases_dir() / "shapes").string();
  std::string text = "materials = \"" + (cases_dir() / "materials.toml").string() + "\"\n" +
                     "effects = [\"elasticity\"]\n"
                     "[target]\nmaterial = \"al6061_t6\"\ndimension = 2\nlower = [-6e-3, -2e-3]\nupper = [6e-3, 0.0]\n"
                     "resolution = 200e-6\n" +
                     impactors + "[rigid]\n" + rigid + "\n[end]\ntime = 1e-6\n";
  std::size_t at = 0;
  while ((at = text.find("SHAPES", at)) != std::string::npos) text.replace(at, 6, shapes);
  return write_scene(name, text);
}

const std::string kSquare =
    "[[impactor]]\nshape = \"SHAPES/square.xy\"\nlength_unit = \"mm\"\ndensity = 7850\nposition = [-3e-3, 3e-3]\n"
    "velocity = [10.0, -10.0]\n";
const std::string kSecondSquare =
    "[[impactor]]\nshape = \"SHAPES/square.xy\"\nlength_unit = \"mm\"\ndensity = 7850\nposition = [3e-3, 3e-3]\n"
    "velocity = [-10.0, -10.0]\n";
const std::string kWall = "[[impactor]]\nshape = \"SHAPES/wall.xy\"\nlength_unit = \"mm\"\nfixed = true\nposition = [0.0, 9e-3]\n";
const std::string kConcave =
    "[[impactor]]\nshape = \"SHAPES/concave.xy\"\nlength_unit = \"mm\"\ndensity = 7850\nposition = [3e-3, 4e-3]\n"
    "velocity = [-10.0, -10.0]\n";

TEST(RigidCollisionKeys, DefaultIsOnExactlyWhenTwoImpactorsCanMeet) {
  EXPECT_FALSE(load(good_dir() / "minimal_2d.toml").collisions.enabled);  // one impactor
  EXPECT_TRUE(load(scene_with("two", kSquare + kSecondSquare, "")).collisions.enabled);
  EXPECT_TRUE(load(scene_with("grain_and_wall", kSquare + kWall, "")).collisions.enabled);
  // The Taylor bar: one fixed wall, nothing that moves to meet it.
  EXPECT_FALSE(load(cases_dir() / "taylor_bar_copper_2d.toml").collisions.enabled);
  const Scene s = load(scene_with("two_off", kSquare + kSecondSquare, "collisions = false"));
  EXPECT_FALSE(s.collisions.enabled);
  const Scene c = load(cloud());
  EXPECT_TRUE(c.collisions.enabled);
  EXPECT_EQ(c.collisions.restitution, 0.5);
  EXPECT_EQ(c.collisions.friction, 0.3);
  EXPECT_TRUE(c.rigid_options().collisions.enabled);
  // The effective value is written into the normalised scene, with the defaults.
  EXPECT_CONTAINS(load(good_dir() / "minimal_2d.toml").normalised, "collisions = false");
  EXPECT_CONTAINS(load(scene_with("two_n", kSquare + kSecondSquare, "")).normalised, "collisions = true");
  EXPECT_CONTAINS(load(scene_with("two_n2", kSquare + kSecondSquare, "")).normalised, "restitution = 0.5");
}

TEST(RigidCollisionKeys, BadValuesAreClearErrors) {
  EXPECT_CONTAINS(scene_error(cloud(), {"rigid.restitution=1.5"}),
                  "key 'rigid.restitution' = 1.5 is out of range: accepted 0 <= restitution <= 1");
  EXPECT_CONTAINS(scene_error(cloud(), {"rigid.friction=-0.1"}), "key 'rigid.friction' = -0.1 is out of range: accepted friction >= 0");
  EXPECT_CONTAINS(scene_error(cloud(), {"rigid.collisions=\"yes\""}), "key 'rigid.collisions' = \"yes\" has the wrong type: accepted a bool");
  EXPECT_CONTAINS(scene_error(cloud(), {"rigid.collision=true"}), "unknown key 'rigid.collision'");
}

TEST(RigidCollisionKeys, TheReferenceBackendCannotCollide) {
  const std::string given = scene_error(cloud(), {"rigid.backend=reference"});
  EXPECT_CONTAINS(given, "key 'rigid.collisions' = true needs a rigid backend with collision detection, but "
                         "rigid.backend = \"reference\" has none");
  EXPECT_CONTAINS(given, "accepted rigid.backend = \"bullet\" or \"ode\", or rigid.collisions = false");
  EXPECT_CONTAINS(given, "grain_cloud_2d.toml:");
  const std::string by_default = scene_error(scene_with("two_reference", kSquare + kSecondSquare, "backend = \"reference\""));
  EXPECT_CONTAINS(by_default, "the scene has 2 impactors that can meet, so rigid collisions are on by default");
  EXPECT_CONTAINS(by_default, "(the impactors then pass through each other)");
  EXPECT_NO_THROW(load(cloud(), {"rigid.backend=reference", "rigid.collisions=false"}));
  EXPECT_NO_THROW(load(good_dir() / "minimal_2d.toml", {"rigid.backend=reference"}));
}

bool has_warning(const Scene& s, const std::string& text) {
  for (const std::string& w : s.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(RigidCollisionKeys, KeysWithoutEffectAndConcaveGrainsAreWarned) {
  const Scene off = load(good_dir() / "minimal_2d.toml", {"rigid.restitution=0.9"});
  EXPECT_TRUE(has_warning(off, "key 'rigid.restitution' has no effect: rigid collisions are off"));
  const Scene lone = load(good_dir() / "minimal_2d.toml", {"rigid.collisions=true"});
  EXPECT_TRUE(has_warning(lone, "key 'rigid.collisions' = true has no effect"));
  const Scene concave = load(scene_with("concave", kSquare + kConcave, ""));
  EXPECT_TRUE(has_warning(concave, "impactor.1 ('impactor 1') is concave: rigid collisions use its convex hull"));
  EXPECT_FALSE(has_warning(load(cloud()), "concave"));
}

TEST(RigidCollisionKeys, TheHashCountsTheKeysOnlyWhenCollisionsAreOn) {
  // Off, they change nothing: the hash is that of the scene without them (as before collisions).
  const std::uint64_t plain = load(good_dir() / "minimal_2d.toml").hash;
  EXPECT_EQ(load(good_dir() / "minimal_2d.toml", {"rigid.restitution=0.9", "rigid.friction=0.0"}).hash, plain);
  EXPECT_EQ(load(good_dir() / "minimal_2d.toml", {"rigid.collisions=false"}).hash, plain);
  // On, each is part of the physics.
  const std::uint64_t on = load(cloud()).hash;
  EXPECT_NE(load(cloud(), {"rigid.restitution=0.9"}).hash, on);
  EXPECT_NE(load(cloud(), {"rigid.friction=0.1"}).hash, on);
  EXPECT_NE(load(cloud(), {"rigid.collisions=false"}).hash, on);
  // A default and the same value written out are the same model.
  EXPECT_EQ(load(scene_with("two_h", kSquare + kSecondSquare, "")).hash,
            load(scene_with("two_h2", kSquare + kSecondSquare, "collisions = true\nrestitution = 0.5\nfriction = 0.3")).hash);
}

TEST(RigidCollisionKeys, TheWorldCollidesAsTheSceneSays) {
  const auto w = build_world<2>(load(scene_with("world", kSquare + kSecondSquare + kWall, "restitution = 0.7\nfriction = 0.1")));
  EXPECT_TRUE(w->solver().collisions().enabled);
  EXPECT_EQ(w->solver().collisions().restitution, 0.7);
  EXPECT_EQ(w->solver().collisions().friction, 0.1);
  EXPECT_EQ(w->solver().wall_count(), 1u);  // the fixed impactor
  EXPECT_TRUE(w->options().collisions.enabled);
  const auto off = build_world<2>(load(scene_with("world_off", kSquare + kSecondSquare + kWall, "collisions = false")));
  EXPECT_FALSE(off->solver().collisions().enabled);
  EXPECT_EQ(off->solver().wall_count(), 0u);
}

// Impactors that overlap at t = 0 are refused, naming both and the depth (once two at one place
// flew as one body of double mass, and half-overlapping ones left faster than they came): a square
// on another (depth 4.78 mm, its side), one half over another (2.39 mm); squares a gap apart load.
TEST(RigidCollisionKeys, ImpactorsOverlappingAtTheStartAreRefused) {
  const std::string over = "[[impactor]]\nname = \"B\"\nshape = \"SHAPES/square.xy\"\nlength_unit = \"mm\"\ndensity = 7850\n"
                           "position = [X, 3e-3]\nvelocity = [10.0, -10.0]\n";
  auto second_at = [&](const std::string& x) { std::string t = over; t.replace(t.find('X'), 1, x); return t; };
  const std::string same = scene_error(scene_with("overlap_same", kSquare + second_at("-3e-3"), ""));
  EXPECT_CONTAINS(same, "[[impactor]] 'impactor 0' and [[impactor]] 'B' overlap at t = 0 by 0.00478 m");
  const std::string half = scene_error(scene_with("overlap_half", kSquare + second_at("-0.61e-3"), ""));
  EXPECT_CONTAINS(half, "overlap at t = 0 by 0.00239 m");
  EXPECT_NO_THROW(load(scene_with("apart", kSquare + second_at("2e-3"), "")));
}

}  // namespace
}  // namespace grit::scene::testing
