// Bad scenes (tests/scene/bad/): each is an error that names the file and line, the key, and what is
// accepted.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "scene_test_helpers.hpp"

namespace grit::scene::testing {
namespace {

struct BadScene {
  std::string file;                    // in tests/scene/bad/
  int line;                            // the line the message must name
  std::vector<std::string> fragments;  // each must appear in the message
};

const std::vector<BadScene> kBadScenes = {
    {"unknown_key.toml", 22, {"unknown key 'numerics.cfll'", "did you mean 'numerics.cfl'?", "accepted in [numerics]:"}},
    {"cfl_out_of_range.toml", 22, {"key 'numerics.cfl' = 1.7 is out of range: accepted 0 < cfl <= 1"}},
    {"wrong_type.toml", 10, {"key 'target.resolution' = \"100um\" has the wrong type: accepted a float (m)"}},
    {"missing_resolution.toml", 5, {"missing key 'target.resolution' (float, m)"}},
    {"missing_shape_file.toml", 14, {"key 'impactor.0.shape' = \"shapes/no_such_square.xy\": file not found"}},
    {"broken_mesh.toml", 14, {"key 'impactor.0.shape' = \"broken_face.obj\" is not a valid impactor", "broken_face.obj:9:",
                              "but the mesh has 4 vertices"}},
    {"unknown_material.toml", 6, {"key 'target.material' = \"al6061\" is not a material of", "materials.toml",
                                  "did you mean \"al6061_t6\"?", "accepted: al6061_t6, ofhc_copper"}},
    {"unknown_backend.toml", 22, {"key 'rigid.backend' = \"physx\" is not accepted", "accepted: bullet, ode, reference"}},
    {"unknown_kernel.toml", 22, {"key 'numerics.kernel' = \"wendland\" is not accepted", "did you mean \"wendland_c2\"?",
                                 "accepted: cubic_spline, wendland_c2"}},
    {"unknown_effect.toml", 3, {"key 'effects' lists \"plastcity\", which is not accepted", "did you mean \"plasticity\"?",
                                "accepted: elasticity, plasticity"}},
    {"effect_dependency.toml", 3, {"effect 'damage' needs effect 'plasticity'", "add \"plasticity\" to effects"}},
    {"field_without_effect.toml", 22, {"key 'output.fields' lists \"plastic_strain\", which needs effect 'plasticity'",
                                       "add \"plasticity\" to effects"}},
    {"friction_without_effect.toml", 22, {"key 'contact.friction_coefficient' = 0.2 needs effect 'friction'"}},
    {"syntax_error.toml", 4, {"TOML syntax error"}},
    {"position_and_gap.toml", 17, {"keys 'impactor.0.position' and 'impactor.0.gap' exclude each other"}},
    {"dimension_mismatch.toml", 14, {"is a 3D shape, but target.dimension = 2", "accepted .xy polygons"}},
    {"extent_not_whole.toml", 9, {"the target's extent along x", "accepted a whole number (>= 1) of resolution"}},
    {"theta_in_3d.toml", 18, {"key 'impactor.0.theta_deg' is accepted only in 2D scenes"}},
    {"overlap.toml", 13, {"[[impactor]] 0 overlaps the target at t = 0", "e.g. with key 'impactor.0.gap'"}},
    {"ring_inner_radius.toml", 14, {"key 'target.body.0.inner_radius' = 0.05 is not below target.body.0.radius = "
                                    "0.04: accepted 0 < inner_radius < radius"}},
    {"bodies_overlap.toml", 15, {"[[target.body]] 1 overlaps [[target.body]] 0", "accepted bodies that share no particle"}},
    {"body_key_of_other_shape.toml", 14, {"key 'target.body.0.radius' is not used by shape = \"box\"",
                                          "accepted for a box lower, upper (and velocity)"}},
    {"body_missing_key.toml", 10, {"[[target.body]] 0 (shape = \"ring\") needs key 'target.body.0.inner_radius' (float, m)"}},
    {"cylinder_in_2d.toml", 11, {"key 'target.body.0.shape' = \"cylinder\" is a 3D shape, but target.dimension = 2",
                                 "accepted box, disc, ring"}},
    {"box_and_bodies.toml", 9, {"key 'target.lower' belongs to the box form, but [target] has [[target.body]] tables",
                                "accepted one form"}},
    {"body_too_small.toml", 10, {"[[target.body]] 0 holds no lattice site at target.resolution = 0.001 m",
                                 "accepted a body at least one resolution across"}},
    {"fixed_with_velocity.toml", 21, {"key 'impactor.0.speed' does not apply to a fixed impactor",
                                      "remove it, or set fixed = false"}},
    {"impactor_without_density.toml", 12, {"missing key 'impactor.0.density' (float, kg/m^3)",
                                           "only a fixed one, fixed = true, has none"}},
};

class BadSceneFiles : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneFiles, ErrorNamesFileLineKeyAndWhatIsAccepted) {
  const BadScene& bad = GetParam();
  const std::filesystem::path file = bad_dir() / bad.file;
  const std::string message = scene_error(file);
  ASSERT_FALSE(message.empty()) << bad.file << " loaded without error";
  EXPECT_CONTAINS(message, file.string() + ":" + std::to_string(bad.line) + ":");
  for (const std::string& fragment : bad.fragments) EXPECT_CONTAINS(message, fragment);
}

INSTANTIATE_TEST_SUITE_P(Shipped, BadSceneFiles, ::testing::ValuesIn(kBadScenes),
                         [](const ::testing::TestParamInfo<BadScene>& param) {
                           return param.param.file.substr(0, param.param.file.find('.'));
                         });

TEST(BadScenes, MissingSceneFileIsAnError) {
  const std::string message = scene_error(bad_dir() / "there_is_no_such_scene.toml");
  EXPECT_CONTAINS(message, "there_is_no_such_scene.toml: scene file not found");
}

TEST(BadScenes, EveryProblemOfOnePassIsReportedInFileOrder) {
  const std::filesystem::path file = write_scene("two_problems", R"(effects = ["elasticity"]
[target]
material = "al6061_t6"
dimension = 2
lower = [0.0, 0.0]
upper = [1e-3, 1e-3]
resolution = -1e-4
[[impactor]]
shape = "x.xy"
length_unit = "furlong"
density = 7850
gap = 1e-4
speed = 1
impact_angle_deg = 90
[end]
time = 1e-6
)");
  try {
    (void)load_scene(file);
    FAIL() << "loaded";
  } catch (const SceneError& error) {
    ASSERT_EQ(error.problems().size(), 2u) << error.what();
    EXPECT_CONTAINS(error.problems()[0], ":7: key 'target.resolution' = -1e-4 is out of range: accepted resolution > 0");
    EXPECT_CONTAINS(error.problems()[1], ":10: key 'impactor.0.length_unit' = \"furlong\" is not accepted");
    EXPECT_CONTAINS(error.problems()[1], "accepted: m, mm, um");
  }
}

// A target alone (no [[impactor]]) is a scene, e.g. colliding bodies; it ends at end.time, since
// contact with an impactor can never end.
TEST(BadScenes, NoImpactorNeedsEndTime) {
  const std::string text = "materials = \"" + (cases_dir() / "materials.toml").string() + R"("
effects = ["elasticity"]
[target]
material = "al6061_t6"
dimension = 2
lower = [0.0, 0.0]
upper = [1e-3, 1e-3]
resolution = 1e-4
[end]
)";
  const std::filesystem::path timed = write_scene("no_impactor", text + "time = 1e-6\n");
  EXPECT_EQ(scene_error(timed), "");
  EXPECT_TRUE(load(timed).impactors.empty());
  const std::filesystem::path after = write_scene("no_impactor_after", text + "after_contact = 1e-6\nmax_time = 1e-5\n");
  EXPECT_CONTAINS(scene_error(after), "grit_scene_no_impactor_after.toml:10: key 'end.after_contact' needs an impactor");
  EXPECT_CONTAINS(scene_error(after), "accepts end.time");
}

TEST(BadScenes, WrongArrayLengthNamesTheDimension) {
  EXPECT_CONTAINS(scene_error(good_dir() / "minimal_2d.toml", {"target.upper=[2e-3, 1e-3, 1e-3]"}),
                  "has 3 components: accepted 2 components (one per axis of this 2D scene)");
}

TEST(BadScenes, KeyInTheWrongSectionSaysWhereItBelongs) {
  EXPECT_CONTAINS(scene_error(good_dir() / "minimal_2d.toml", {"rigid.cfl=0.2"}),
                  "unknown key 'rigid.cfl': 'cfl' belongs in [numerics]");
}

TEST(BadScenes, ClampTooThinForTheKernelIsAnError) {
  EXPECT_CONTAINS(scene_error(good_dir() / "minimal_2d.toml", {"target.clamp_layers=2"}),
                  "key 'target.clamp_layers' = 2 is out of range: accepted clamp_layers >= ceil(2 h/dx) = 3");
}

TEST(BadScenes, EndTimeAndAfterContactExcludeEachOther) {
  EXPECT_CONTAINS(scene_error(good_dir() / "minimal_2d.toml", {"end.time=1e-6", "end.after_contact=1e-6"}),
                  "keys 'end.time' and 'end.after_contact' exclude each other");
}

TEST(BadScenes, AfterContactNeedsMaxTime) {
  EXPECT_CONTAINS(scene_error(good_dir() / "minimal_3d.toml", {"end={ after_contact = 1e-6 }"}),
                  "key 'end.after_contact' needs key 'end.max_time'");
  EXPECT_CONTAINS(scene_error(good_dir() / "minimal_2d.toml", {"end.max_time=1e-5"}),
                  "key 'end.max_time' is used only with end.after_contact");
}

TEST(BadScenes, MissingEndTableIsAnError) {
  const std::filesystem::path file = write_scene("no_end", R"(effects = ["elasticity"]
[target]
material = { density = 1000.0, youngs_modulus = 1e6, poisson_ratio = 0.3, eos = "linear" }
dimension = 2
lower = [0.0, 0.0]
upper = [1e-3, 1e-3]
resolution = 1e-4
[[impactor]]
shape = ")" + (source_dir() / "cases/shapes/square.xy").string() + R"("
length_unit = "mm"
density = 7850
gap = 1e-4
speed = 1
impact_angle_deg = 90
)");
  EXPECT_CONTAINS(scene_error(file), "missing key 'end' (table): When the run stops");
}

TEST(BadScenes, SingleImpactorTableSaysToWriteDoubleBrackets) {
  const std::filesystem::path file = write_scene("single_bracket", R"(effects = ["elasticity"]
[target]
material = { density = 1000.0, youngs_modulus = 1e6, poisson_ratio = 0.3, eos = "linear" }
dimension = 2
lower = [0.0, 0.0]
upper = [1e-3, 1e-3]
resolution = 1e-4
[impactor]
shape = "square.xy"
[end]
time = 1e-6
)");
  EXPECT_CONTAINS(scene_error(file), ":8: key 'impactor' = a table has the wrong type: accepted an array of tables "
                                     "(write [[impactor]], not [impactor])");
}

TEST(BadScenes, UnknownPresetNamesTheAcceptedOnes) {
  EXPECT_CONTAINS(scene_error(good_dir() / "minimal_2d.toml", {"numerics.preset=quick"}),
                  "key 'numerics.preset' = \"quick\" is not accepted; accepted: none, fast, balanced, accurate");
}

TEST(BadScenes, MeshEnclosingTheTargetOverlapsIt) {
  // The shard scaled to centimetres (45 x 13 x 7.5 mm) around the whole 2 x 1.2 x 1.6 mm target: no
  // vertex lies in the box, every particle lies in the mesh.
  EXPECT_CONTAINS(scene_error(good_dir() / "minimal_3d.toml",
                              {"impactor.0.length_unit=1e-2", "impactor.0.position=[1e-3, -0.6e-3, 0.8e-3]"}),
                  "overlaps the target at t = 0 (the target particle at");
  // Beside the target instead of inside it: accepted.
  EXPECT_EQ(scene_error(good_dir() / "minimal_3d.toml",
                        {"impactor.0.length_unit=1e-2", "impactor.0.position=[1e-3, -0.6e-3, 0.8e-3]",
                         "impactor.0.position=[1e-3, 40e-3, 0.8e-3]"}),
            "");
}

}  // namespace
// A folder or a FIFO given as a shape is named as what it is, not "file not found" (and the FIFO is
// never opened: that would wait for a writer).
TEST(BadScenes, AFolderOrAFifoAsAShapeIsNamedAsSuch) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("grit-bad-shape-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "folder.xy");
  ASSERT_EQ(::mkfifo((dir / "pipe.xy").c_str(), 0600), 0);
  const std::filesystem::path minimal = good_dir() / "minimal_2d.toml";
  EXPECT_CONTAINS(scene_error(minimal, {"impactor.0.shape=\"" + (dir / "folder.xy").string() + "\""}),
                  "folder.xy\": is a folder, not a file");
  EXPECT_CONTAINS(scene_error(minimal, {"impactor.0.shape=\"" + (dir / "pipe.xy").string() + "\""}),
                  "pipe.xy\": is not a regular file (a FIFO, socket or device)");
  EXPECT_CONTAINS(scene_error(dir / "pipe.xy"), "is not a regular file (a FIFO, socket or device): accepted a scene file");
  std::filesystem::remove_all(dir);
}

}  // namespace grit::scene::testing
