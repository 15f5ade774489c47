// summary.json as grit writes it (cli::write_summary) reads back into what grit compare needs,
// exactly; summaries that are not grit's give errors naming the file and the key.
#include <gtest/gtest.h>

#include <cmath>

#include "cli/compare/error.hpp"
#include "cli/compare/run_summary.hpp"
#include "tests/compare/compare_test_helpers.hpp"
#include "tests/support/temp_dir.hpp"

namespace grit::compare {
namespace {
using output::testing::TempDir;
using namespace testing;

TEST(CompareSummary, ReadsWhatWriteSummaryWrites) {
  TempDir dir;
  cli::Summary s = synthetic_summary(51.0, 46.0, -15.0, -123.456789, 97.5, 0.4321, 1.234e-4);
  s.impactors[0].theta_deg = std::nan("");  // a scene with a pose: null
  s.crater.lip_height = 1.0 / 3.0;
  const auto folder = write_run(dir / "run", s);
  const RunRecord r = read_run_summary(folder);
  EXPECT_EQ(r.label, folder.string());
  EXPECT_EQ(r.file, folder / "summary.json");
  EXPECT_EQ(r.material, "al6061_t6");
  EXPECT_EQ(r.scene, "cases/square_al6061_2d.toml");
  EXPECT_EQ(r.end_reason, "end.time");
  EXPECT_EQ(r.dimension, 2);
  EXPECT_EQ(r.resolution, 100e-6);
  ASSERT_EQ(r.impactors.size(), 1u);
  const ImpactorRecord& m = r.impactors[0];
  EXPECT_EQ(m.name, "steel square");
  EXPECT_EQ(m.shape, "shapes/square.xy");
  EXPECT_EQ(m.speed, 51.0);
  EXPECT_EQ(m.impact_angle_deg, 46.0);
  EXPECT_TRUE(std::isnan(m.theta_deg));
  // Bit-identical: the writer's shortest round-trip form and a correctly rounded reader.
  EXPECT_EQ(m.omega_z, -123.456789);
  EXPECT_EQ(m.rebound_angle_deg, 97.5);
  EXPECT_EQ(m.restitution, 0.4321);
  EXPECT_EQ(m.rebound_speed, s.impactors[0].rebound_speed);
  EXPECT_EQ(r.crater_depth, 1.234e-4);
  EXPECT_EQ(r.crater_length, 2e-3);
  EXPECT_EQ(r.lip_height, 1.0 / 3.0);
  EXPECT_EQ(r.eroded_mass, 1.5e-6);
  // The file itself may be given too.
  EXPECT_EQ(read_run_summary(folder / "summary.json").impactors[0].omega_z, -123.456789);
}

std::string error_of(const std::filesystem::path& path) {
  try {
    read_run_summary(path);
  } catch (const CompareError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(CompareSummary, ErrorsNameTheFileAndTheKey) {
  TempDir dir;
  const auto good = write_run(dir / "good", synthetic_summary(51.0, 46.0, -15.0, -1.0, 30.0, 0.5, 1e-4));
  const std::string text = read_text(good / "summary.json");
  auto variant = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    std::filesystem::create_directories(dir / name);
    write_text(dir / name / "summary.json", t);
    return (dir / name / "summary.json").string();
  };
  std::string file = variant("no_material", "\"material\":", "\"target_material\":");
  EXPECT_EQ(error_of(dir / "no_material"), file + ": key \"material\" is missing (is this a grit summary.json, written by a grit run?)");
  file = variant("text_speed", "\"speed\": 51.0", "\"speed\": \"fast\"");
  EXPECT_EQ(error_of(dir / "text_speed"), file + ": key \"impactors[0].speed\": expected a number or null, found a string");
  file = variant("short_omega", "\"angular_velocity\": [\n        0.0,", "\"angular_velocity\": [");
  EXPECT_EQ(error_of(dir / "short_omega"), file + ": key \"impactors[0].angular_velocity\": expected 3 numbers (x, y, z), found an array");
  file = variant("crater_array", "\"crater\": {", "\"crater\": [], \"x\": {");
  EXPECT_EQ(error_of(dir / "crater_array"), file + ": key \"crater\": expected an object, found an array");
  file = variant("dimension", "\"dimension\": 2", "\"dimension\": 4");
  EXPECT_EQ(error_of(dir / "dimension"), file + ": key \"dimension\": expected 2 or 3, found a number");
  file = variant("broken", "\"title\": \"synthetic\",", "\"title\": \"synthetic\"");
  EXPECT_EQ(error_of(dir / "broken").rfind(file + ":6:3 (byte offset ", 0), 0u) << error_of(dir / "broken");
  EXPECT_NE(error_of(dir / "broken").find("expected ',' or '}' after an object member"), std::string::npos);
  EXPECT_EQ(error_of(dir / "nothing"), (dir / "nothing").string() + ": no such file (give a run folder holding summary.json, or the file)");
  std::filesystem::create_directories(dir / "empty");
  EXPECT_EQ(error_of(dir / "empty"), (dir / "empty" / "summary.json").string() +
                                         ": no such file (give a run folder holding summary.json, or the file)");
}

}  // namespace
}  // namespace grit::compare
