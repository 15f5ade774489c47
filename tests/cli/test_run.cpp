// End to end: `grit run` on a small 2D impact writes result.h5, result.xdmf, summary.json and a
// checkpoint; a run stopped half-way and restarted from its checkpoint ends exactly where the
// uninterrupted run ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/scene/scene.hpp"
#include "tests/support/python.hpp"
#include "tests/support/files.hpp"
#include <unistd.h>

namespace fs = std::filesystem;
using grit::cli::RunOptions;

namespace {

// The text of one JSON member's value (numbers are written with 17 digits: equal text = equal bits).
std::string member(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\"");
  if (at == std::string::npos) return "";
  auto start = json.find(':', at) + 1;
  while (json[start] == ' ') ++start;
  const auto end = json.find_first_of(",}", json[start] == '[' ? json.find(']', start) : start);
  return json.substr(start, end - start);
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("grit-test-run-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST(GritRun, SmallImpactWritesEveryOutput) {
  RunOptions o;
  o.scene = GRIT_TEST_SCENE;
  o.out = fresh_dir("outputs");
  ASSERT_EQ(grit::cli::run_scene(o), 0);
  for (const char* f : {"result.h5", "result.xdmf", "summary.json", "checkpoint.grit"})
    EXPECT_TRUE(fs::exists(o.out / f)) << f;
  const std::string summary = grit::testing::read_text(o.out / "summary.json");
  EXPECT_EQ(member(summary, "end_reason"), "\"end.time\"");
  EXPECT_EQ(member(summary, "particles"), "600");
  EXPECT_NE(member(summary, "rebound_velocity"), "");
  EXPECT_NE(member(summary, "plastic_work"), "0");
  EXPECT_NE(summary.find("\"quantities\": [\n    \"crater\",\n    \"erosion\"\n  ]"), std::string::npos)
      << "a target at rest, hit";
  EXPECT_EQ(summary.find("\"target_extent\""), std::string::npos);
  // The XDMF sidecar references the frames written, 0, 0.5, ..., 3 us, for the target and the impactor.
  const std::string xdmf = grit::testing::read_text(o.out / "result.xdmf");
  std::size_t grids = 0, surfaces = 0;
  for (auto at = xdmf.find("<Time "); at != std::string::npos; at = xdmf.find("<Time ", at + 1)) ++grids;
  for (auto at = xdmf.find("/impactors/00/vertices"); at != std::string::npos;
       at = xdmf.find("/impactors/00/vertices", at + 1))
    ++surfaces;
  EXPECT_EQ(grids, 14u);
  EXPECT_EQ(surfaces, 7u);
  EXPECT_NE(xdmf.find("<Grid Name=\"impactor_0\""), std::string::npos);
  fs::remove_all(o.out);
}

// The summary carries the scene's inputs, so tables of runs (grit sweep, grit compare) need no scene.
TEST(GritRun, SummaryCarriesTheSceneInputs) {
  RunOptions o;
  o.scene = GRIT_TEST_SCENE;
  o.out = fresh_dir("inputs");
  o.overrides = {"end.time=0.2e-6"};
  const grit::cli::RunResult r = grit::cli::run_scene_result(o, true);
  ASSERT_EQ(r.exit_code, 0);
  ASSERT_EQ(r.summary.impactors.size(), 1u);
  const auto& m = r.summary.impactors[0];
  EXPECT_EQ(m.speed, 40.0);
  EXPECT_EQ(m.impact_angle_deg, 60.0);
  EXPECT_EQ(m.theta_deg, 20.0);
  // square.xy (side 4.78 file units) at length_unit 0.2 mm: a = 0.956 mm; mass per metre = density a^2,
  // exact polygon area up to round-off.
  EXPECT_NEAR(m.mass, 7850.0 * 0.956e-3 * 0.956e-3, 1e-15);
  EXPECT_EQ(r.summary.resolution, 100e-6);
  EXPECT_EQ(r.summary.material, "al6061_t6");
  const std::string summary = grit::testing::read_text(o.out / "summary.json");
  EXPECT_EQ(member(summary, "speed"), "40.0");
  EXPECT_NE(summary.find("\"end.time=0.2e-6\""), std::string::npos);
  fs::remove_all(o.out);
}

// The small impact under a density limit no impact can keep (rho/rho0 <= 1.001: the contact
// compresses the surface by ~1%), so that it leaves the stability limits; `checkpoints` says when
// it writes them.
namespace {
RunOptions diverging(const std::string& name, const std::string& checkpoints) {
  RunOptions o;
  o.scene = GRIT_TEST_SCENE;
  o.out = fresh_dir(name);
  o.overrides = {"stability.max_density_ratio=1.001", checkpoints};
  return o;
}
}  // namespace

// A run that leaves the stability limits stops with a diagnosis and keeps its output.
TEST(GritRun, DivergenceStopsWithADiagnosisAndKeepsTheOutput) {
  const RunOptions o = diverging("diverging", "output.checkpoint_every_steps=50");
  const grit::cli::RunResult r = grit::cli::run_scene_result(o, true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.summary.end_reason, "error");
  EXPECT_NE(r.summary.failure.find("density ratio"), std::string::npos) << r.summary.failure;
  EXPECT_NE(r.summary.failure.find("particle "), std::string::npos) << r.summary.failure;
  EXPECT_NE(r.summary.failure.find("step "), std::string::npos) << r.summary.failure;
  const std::string summary = grit::testing::read_text(o.out / "summary.json");
  EXPECT_EQ(member(summary, "end_reason"), "\"error\"");
  for (const char* f : {"result.h5", "result.xdmf", "checkpoint.grit"}) EXPECT_TRUE(fs::exists(o.out / f)) << f;
  // The frame of the state reached is in the sidecar after the regular ones.
  const std::string xdmf = grit::testing::read_text(o.out / "result.xdmf");
  EXPECT_NE(xdmf.find("<Time "), std::string::npos);
  fs::remove_all(o.out);
}

// Checkpoints are written by default, by wall time (issue 17: once opt-in, so a SIGKILL left nothing
// to resume from). With a tiny interval the run leaves one behind before the divergence, which the
// stability stop names; the default is 60 s.
TEST(GritRun, CheckpointsAreWrittenByWallTimeWithoutBeingAskedFor) {
  const RunOptions o = diverging("wall-checkpoints", "output.checkpoint_every_seconds=1e-9");
  EXPECT_EQ(grit::cli::run_scene_result(o, true).exit_code, 2);
  EXPECT_TRUE(fs::exists(o.out / "checkpoint.grit"));
  EXPECT_EQ(grit::scene::load_scene(GRIT_TEST_SCENE).output.checkpoint_every_seconds, 60.0);
  fs::remove_all(o.out);
}

// Found by the scene fuzzer: a frame interval of 1e-300 s vanished when added to the frame clock,
// and the loop that advances it never ended. Now a frame every step, and the run ends.
TEST(GritRun, AFrameIntervalFarBelowTheTimeStepWritesEveryStepAndEnds) {
  RunOptions o;
  o.scene = GRIT_TEST_SCENE;
  o.out = fresh_dir("tiny-interval");
  o.overrides = {"output.interval=1e-300", "end.time=2e-8"};
  const grit::cli::RunResult r = grit::cli::run_scene_result(o, true);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.summary.end_reason, "end.time");
  fs::remove_all(o.out);
}

TEST(GritRun, RestartFromCheckpointEndsWhereTheUninterruptedRunEnds) {
  RunOptions straight;
  straight.scene = GRIT_TEST_SCENE;
  straight.out = fresh_dir("straight");
  ASSERT_EQ(grit::cli::run_scene(straight), 0);

  RunOptions first_half = straight;
  first_half.out = fresh_dir("halves");
  first_half.overrides = {"end.time=1.3e-6"};
  ASSERT_EQ(grit::cli::run_scene(first_half), 0);
  RunOptions second_half = straight;
  second_half.out = first_half.out;
  second_half.restart = first_half.out / "checkpoint.grit";
  const auto resumed_at = std::chrono::steady_clock::now();
  ASSERT_EQ(grit::cli::run_scene(second_half), 0);
  const double resumed_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - resumed_at).count();

  const std::string a = grit::testing::read_text(straight.out / "summary.json"), b = grit::testing::read_text(second_half.out / "summary.json");
  for (const char* key : {"steps", "resting_steps", "simulated_time_s", "rebound_velocity", "angular_velocity",
                          "plastic_work", "contact_work", "target_internal"})
    EXPECT_EQ(member(a, key), member(b, key)) << key;
  EXPECT_GT(std::stol(member(a, "resting_steps")), 0) << "the impactor flies a gap over a target at rest";
  // The wall time counts the whole run too: the first half's, which the checkpoint carries, plus the
  // second's, so more than the resumed process took in all (its stepping, set-up and output).
  EXPECT_GT(std::stod(member(b, "wall_time_s")), resumed_seconds);
  // The same frames under the same names, and the same series rows: the frame and the sample the
  // first half wrote at its stop (1.3 us, off the 0.5 us schedule) are gone (issue 17).
  EXPECT_EQ(grit::testing::read_text(straight.out / "result.xdmf"), grit::testing::read_text(second_half.out / "result.xdmf"));
  std::vector<std::string> frames_a, frames_b;
  for (const auto& e : fs::directory_iterator(straight.out / "frames")) frames_a.push_back(e.path().filename());
  for (const auto& e : fs::directory_iterator(second_half.out / "frames")) frames_b.push_back(e.path().filename());
  std::sort(frames_a.begin(), frames_a.end());
  std::sort(frames_b.begin(), frames_b.end());
  EXPECT_EQ(frames_a, frames_b);
  if (grit::output::testing::python_has("h5py, numpy")) {
    const std::string check =
        std::string(grit::output::testing::system_python) +
        " -c \"import h5py, numpy as np, sys; a = h5py.File(sys.argv[1])['time_series']; b = h5py.File(sys.argv[2])"
        "['time_series']; n = []; a.visit(n.append); bad = [k for k in n if isinstance(a[k], h5py.Dataset) and not "
        "np.array_equal(a[k][:], b[k][:], equal_nan=True)]; print(bad); sys.exit(1 if bad else 0)\" " +
        (straight.out / "result.h5").string() + " " + (second_half.out / "result.h5").string();
    std::string output;
    EXPECT_EQ(grit::output::testing::run_command(check, output), 0) << "series that differ: " << output;
  }
  // A checkpoint from another physical model is refused.
  RunOptions other = second_half;
  other.overrides = {"impactor.0.speed=41.0"};
  EXPECT_THROW(grit::cli::run_scene(other), std::exception);
  fs::remove_all(straight.out);
  fs::remove_all(first_half.out);
}

// A target of bodies on a fixed wall end to end: summary.json says the wall is fixed (no mass, no
// restitution), carries the target's outline and the motion of each body.
TEST(GritRun, BodiesOnAFixedWallWriteTheirOutlineAndMotion) {
  RunOptions o;
  o.scene = GRIT_CASES_DIR "/taylor_bar_copper_2d.toml";
  o.out = fresh_dir("taylor2d");
  o.overrides = {"target.resolution=1.27e-3", "end.time=5e-6"};  // D0/6: 6 x 20 particles
  const grit::cli::RunResult r = grit::cli::run_scene_result(o, true);
  ASSERT_EQ(r.exit_code, 0);
  ASSERT_EQ(r.summary.impactors.size(), 1u);
  EXPECT_TRUE(r.summary.impactors[0].fixed);
  EXPECT_TRUE(std::isinf(r.summary.impactors[0].mass));
  EXPECT_EQ(r.summary.extent.particles, 120u);
  EXPECT_EQ(r.summary.extent.axis, 1);
  EXPECT_FALSE(r.summary.extent.upper_end);  // it moves down, onto the wall
  // Shorter; its far end, at 25.4 mm at t = 0, has moved down by at most 190 m/s x t.
  EXPECT_LT(r.summary.extent.size().y(), 25.4e-3);
  EXPECT_GT(r.summary.extent.upper.y(), 25.4e-3 - 190.0 * r.summary.simulated_time);
  ASSERT_EQ(r.summary.bodies.size(), 1u);
  EXPECT_LT(r.summary.bodies[0].velocity.y(), 0.0);
  const std::string summary = grit::testing::read_text(o.out / "summary.json");
  EXPECT_EQ(member(summary, "fixed"), "true");
  EXPECT_EQ(member(summary, "mass_kg"), "null");
  EXPECT_EQ(member(summary, "end"), "\"lower\"");
  EXPECT_NE(member(summary, "end_width_m"), "");
  EXPECT_NE(summary.find("\"target_bodies\""), std::string::npos);
  // Only what applies: no crater on a rod that hits a wall (the moving rod's "crater" meant nothing).
  EXPECT_EQ(summary.find("\"crater\""), std::string::npos);
  EXPECT_EQ(summary.find("\"eroded_mass\""), std::string::npos);
  EXPECT_NE(summary.find("\"quantities\": [\n    \"target_extent\"\n  ]"), std::string::npos) << summary;
  std::ostringstream printed;
  grit::cli::print_summary(printed, r.summary);
  EXPECT_EQ(printed.str().find("crater"), std::string::npos) << printed.str();
  EXPECT_NE(printed.str().find("target: "), std::string::npos);
  // The one summary reader gives back what the run reported (grit bench accuracy measures bars so).
  const grit::cli::Summary back = grit::cli::read_summary(o.out / "summary.json");
  EXPECT_TRUE(back.impactors[0].fixed);
  EXPECT_TRUE(std::isinf(back.impactors[0].mass));
  EXPECT_EQ(back.extent.particles, r.summary.extent.particles);
  EXPECT_EQ(back.extent.axis, 1);
  EXPECT_FALSE(back.extent.upper_end);
  EXPECT_EQ(back.extent.lower, r.summary.extent.lower);  // numbers round-trip exactly (test_json)
  EXPECT_EQ(back.extent.upper, r.summary.extent.upper);
  EXPECT_EQ(back.extent.band, r.summary.extent.band);
  EXPECT_EQ(back.extent.end_radius, r.summary.extent.end_radius);
  fs::remove_all(o.out);
}

// end.moving_away: the small impact's square (theta = 20 deg) leaves its first contact still
// falling, its rotation having lifted the corner; plain after_contact ends the run there, with
// v_y < 0. With moving_away the end needs v_y > 0 of the impactor, so the run goes on to the second
// contact and ends only once the square moves up.
TEST(GritRun, MovingAwayWaitsUntilTheImpactorLeavesTheTarget) {
  RunOptions o;
  o.scene = GRIT_TEST_SCENE;
  o.out = fresh_dir("moving-away");
  o.overrides = {"end={after_contact=0.2e-6, max_time=20e-6}"};
  const grit::cli::RunResult first = grit::cli::run_scene_result(o, true);
  ASSERT_EQ(first.exit_code, 0);
  EXPECT_EQ(first.summary.end_reason, "end.after_contact");
  EXPECT_LT(first.summary.impactors.at(0).rebound_velocity.y(), 0.0);
  o.overrides = {"end={after_contact=0.2e-6, max_time=20e-6, moving_away=true}"};
  const grit::cli::RunResult away = grit::cli::run_scene_result(o, true);
  ASSERT_EQ(away.exit_code, 0);
  EXPECT_EQ(away.summary.end_reason, "end.after_contact");
  EXPECT_GT(away.summary.impactors.at(0).rebound_velocity.y(), 0.0);
  EXPECT_GT(away.summary.simulated_time, first.summary.simulated_time);
  // Only with after_contact.
  o.overrides = {"end.moving_away=true"};
  try {
    grit::cli::run_scene_result(o, true);
    ADD_FAILURE() << "end.moving_away with end.time was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("key 'end.moving_away' is used only with end.after_contact"), std::string::npos)
        << e.what();
  }
  fs::remove_all(o.out);
}

// In 3D the console gives every component of the rebound and of the spin (issue: a tumbling needle
// that left at (42.4, 19.3, 14.1) m/s with (3119, 296, -18086) rad/s printed as (42.39, 19.34) and
// omega_z only).
TEST(GritRun, SummaryPrintsEveryComponentIn3D) {
  grit::cli::Summary s;
  s.dimension = 3;
  grit::cli::ImpactorSummary m;
  m.name = "needle";
  m.rebound_velocity = Eigen::Vector3d(42.4, 19.3, 14.1);
  m.angular_velocity = Eigen::Vector3d(3119.0, 296.0, -18086.0);
  m.rebound_speed = m.rebound_velocity.norm();
  s.impactors.push_back(m);
  std::ostringstream out;
  grit::cli::print_summary(out, s);
  EXPECT_NE(out.str().find("rebound (42.4, 19.3, 14.1) m/s"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("omega (3119, 296, -1.809e+04) rad/s"), std::string::npos) << out.str();
  EXPECT_EQ(out.str().find("omega_z"), std::string::npos);
}
