// grit sweep end to end, on real runs of a small 2D impact (600 particles, about 0.1 s a run):
// the combined table equals the runs' summaries; a sweep stopped after k runs, killed with
// SIGKILL, or interrupted with SIGINT resumes where it stopped and ends with the table an
// uninterrupted sweep gives; another sweep in the same folder is refused; 2 MPI ranks give the
// serial table.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "cli/commands.hpp"
#include "cli/summary.hpp"
#include "cli/sweep/sweep.hpp"
#include "tests/support/h5_read.hpp"
#include "tests/support/python.hpp"
#include "tests/support/files.hpp"

namespace grit::sweep {
namespace {
namespace fs = std::filesystem;
using output::testing::H5Reader;

const std::string scene = GRIT_TEST_SCENE;
// Contact starts at 0.29 us: 1 us leaves 0.7 us of impact, enough for non-trivial results.
const std::string short_end = "end.time=1e-6";

fs::path fresh(const std::string& name) { return grit::testing::fresh_directory("sweep", name); }

// The CSV as rows of column -> text (the tests' tables hold no quoted fields).
std::vector<std::map<std::string, std::string>> csv_rows(const fs::path& file) {
  std::istringstream in(grit::testing::read_text(file));
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream s(l);
    std::string field;
    while (std::getline(s, field, ',')) out.push_back(field);
    return out;
  };
  std::getline(in, line);
  header = split(line);
  while (std::getline(in, line)) {
    const auto fields = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

// Every column but the wall time, which no two runs share.
void expect_same_results(const fs::path& a, const fs::path& b) {
  const auto x = csv_rows(a / "sweep.csv"), y = csv_rows(b / "sweep.csv");
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (const auto& [column, value] : x[i])
      if (column != "wall_time") {
        EXPECT_EQ(value, y[i].at(column)) << "row " << i << ", column " << column;
      }
}

SweepOptions grid(const fs::path& out) {
  SweepOptions o;
  o.scene = scene;
  o.out = out;
  o.vary = {"impactor.0.theta_deg=[0,15]", "impactor.0.impact_angle_deg=45:60:15"};
  o.set = {short_end};
  o.threads = 1;
  return o;
}

// Starts the grit executable with `args`; stdout and stderr go to `log`.
pid_t start_grit(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t child = ::fork();
  if (child != 0) return child;
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(fd, 1);
  ::dup2(fd, 2);
  ::setenv("OMP_NUM_THREADS", "1", 1);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(GRIT_EXECUTABLE));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(GRIT_EXECUTABLE, argv.data());
  ::_exit(127);
}

int wait_for(pid_t child) {
  int status = 0;
  ::waitpid(child, &status, 0);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
}

bool wait_until_exists(const fs::path& file, std::chrono::seconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (!fs::exists(file)) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

std::vector<std::string> sweep_args(const SweepOptions& o) {
  std::vector<std::string> a = {"sweep", o.scene.string(), "--out", o.out.string(), "--threads", "1"};
  for (const auto& v : o.vary) a.insert(a.end(), {"--vary", v});
  for (const auto& s : o.set) a.insert(a.end(), {"--set", s});
  return a;
}

// One uninterrupted 2 x 2 sweep, the reference of the tests below.
class Sweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_ = new fs::path(fresh("reference"));
    ASSERT_EQ(run_sweep(grid(*reference_)), 0);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*reference_);
    delete reference_;
  }
  static const fs::path& reference() { return *reference_; }

 private:
  static fs::path* reference_;
};
fs::path* Sweep::reference_ = nullptr;

TEST_F(Sweep, TableEqualsTheRunsSummaries) {
  const fs::path& d = reference();
  for (const char* f : {"sweep_plan.toml", "sweep.csv", "sweep.h5", "runs/0000/result.h5", "runs/0003/summary.json"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  H5Reader h5(d / "sweep.h5");
  EXPECT_EQ(h5.string_attribute("/", "format"), "grit-sweep");
  EXPECT_EQ(h5.int_attribute("/", "runs_planned"), 4);
  EXPECT_EQ(h5.string_attribute("/impactor.0.impact_angle_deg", "unit"), "deg");
  EXPECT_EQ(h5.string_attribute("/eroded_mass", "unit"), "kg/m");  // 2D: per metre of thickness
  const auto theta = h5.doubles("/impactor.0.theta_deg"), angle = h5.doubles("/impactor.0.impact_angle_deg");
  EXPECT_EQ(theta, (std::vector<double>{0, 0, 15, 15}));
  EXPECT_EQ(angle, (std::vector<double>{45, 60, 45, 60}));
  const auto vx = h5.doubles("/rebound_vx"), omega = h5.doubles("/omega_z"), depth = h5.doubles("/crater_depth");
  const auto per_mass = h5.doubles("/erosion_per_impactor_mass"), steps = h5.doubles("/steps");
  const auto csv = csv_rows(d / "sweep.csv");
  ASSERT_EQ(csv.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const cli::Summary s = cli::read_summary(d / ("runs/000" + std::to_string(i)) / "summary.json");
    const auto& m = s.impactors.at(0);
    EXPECT_EQ(m.theta_deg, theta[i]);  // the run got the plan's values
    EXPECT_EQ(m.impact_angle_deg, angle[i]);
    EXPECT_EQ(vx[i], m.rebound_velocity.x());
    EXPECT_EQ(omega[i], m.angular_velocity.z());
    EXPECT_EQ(depth[i], s.crater.depth);
    EXPECT_EQ(per_mass[i], s.eroded_mass / m.mass);
    EXPECT_EQ(steps[i], static_cast<double>(s.steps));
    EXPECT_EQ(csv[i].at("end_reason"), "end.time");
    EXPECT_EQ(std::stod(csv[i].at("rebound_vx")), m.rebound_velocity.x());
    EXPECT_EQ(std::stod(csv[i].at("restitution")), m.restitution);
  }
  EXPECT_GT(depth[3], 0.0);  // the runs did hit the target
  if (!output::testing::python_has("h5py")) GTEST_SKIP() << "/usr/bin/python3 lacks h5py: the independent check is skipped";
  std::string out;
  const int rc = output::testing::run_command(std::string(output::testing::system_python) + " " + GRIT_SOURCE_DIR +
                                                  "/tests/sweep/check_table.py " + d.string(),
                                              out);
  EXPECT_EQ(rc, 0) << out;
}

TEST_F(Sweep, PlotScriptWritesItsFigures) {
  if (!output::testing::python_has("h5py, matplotlib, numpy")) GTEST_SKIP() << "/usr/bin/python3 lacks h5py or matplotlib";
  const fs::path plots = fresh("plots");
  std::string out;
  const int rc = output::testing::run_command("MPLCONFIGDIR=" + plots.string() + "/mpl " +
                                                  output::testing::system_python + " " + GRIT_SOURCE_DIR +
                                                  "/scripts/plot_sweep.py " + reference().string() + " --out " +
                                                  plots.string(),
                                              out);
  EXPECT_EQ(rc, 0) << out;
  for (const char* f : {"rebound_impactor_0_theta_deg.png", "erosion_impactor_0_theta_deg.png",
                        "rebound_impactor_0_impact_angle_deg.png", "erosion_per_mass_vs_impact_angle.png"}) {
    std::ifstream png(plots / f, std::ios::binary);
    char magic[4] = {};
    png.read(magic, 4);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << f << "\n" << out;
  }
  fs::remove_all(plots);
}

TEST_F(Sweep, StoppedAfterTwoRunsResumesWithTheRest) {
  SweepOptions o = grid(fresh("max-runs"));
  o.max_runs = 2;
  ASSERT_EQ(run_sweep(o), 0);
  EXPECT_EQ(csv_rows(o.out / "sweep.csv").size(), 2u);
  EXPECT_FALSE(fs::exists(o.out / "runs/0002/summary.json"));
  const std::string first = grit::testing::read_text(o.out / "runs/0000/summary.json");
  o.max_runs = 0;
  ASSERT_EQ(run_sweep(o), 0);
  EXPECT_EQ(grit::testing::read_text(o.out / "runs/0000/summary.json"), first);  // an ended run is not run again
  expect_same_results(reference(), o.out);
  fs::remove_all(o.out);
}

TEST_F(Sweep, KilledSweepResumes) {
  const SweepOptions o = grid(fresh("killed"));
  const fs::path log = o.out.string() + ".log";
  fs::create_directories(o.out);
  const pid_t child = start_grit(sweep_args(o), log);
  ASSERT_TRUE(wait_until_exists(o.out / "runs/0000/summary.json", std::chrono::seconds(120))) << grit::testing::read_text(log);
  ::kill(child, SIGKILL);  // somewhere in run 1 (or between runs): no checkpoint, no table
  EXPECT_EQ(wait_for(child), 128 + SIGKILL);
  const std::string first = grit::testing::read_text(o.out / "runs/0000/summary.json");
  const pid_t again = start_grit(sweep_args(o), log);
  ASSERT_EQ(wait_for(again), 0) << grit::testing::read_text(log);
  EXPECT_NE(grit::testing::read_text(log).find("already ended"), std::string::npos) << grit::testing::read_text(log);
  EXPECT_EQ(grit::testing::read_text(o.out / "runs/0000/summary.json"), first);
  expect_same_results(reference(), o.out);
  fs::remove_all(o.out);
  fs::remove(log);
}

TEST(SweepInterrupted, RunContinuesFromItsCheckpoint) {
  // One run to 3 us (650 steps, a few tenths of a second): SIGINT lands inside it.
  SweepOptions o = grid(fresh("interrupted"));
  o.set = {};
  o.vary = {"impactor.0.theta_deg=[0]"};
  const fs::path log = o.out.string() + ".log";
  fs::create_directories(o.out);
  const pid_t child = start_grit(sweep_args(o), log);
  ASSERT_TRUE(wait_until_exists(o.out / "runs/0000/result.xdmf", std::chrono::seconds(120))) << grit::testing::read_text(log);
  ::kill(child, SIGINT);
  EXPECT_EQ(wait_for(child), 130) << grit::testing::read_text(log);
  const std::string stopped = grit::testing::read_text(o.out / "runs/0000/summary.json");
  const bool mid_run = stopped.find("\"interrupted\"") != std::string::npos;
  const pid_t again = start_grit(sweep_args(o), log);
  ASSERT_EQ(wait_for(again), 0) << grit::testing::read_text(log);
  if (mid_run) {
    EXPECT_NE(grit::testing::read_text(log).find("(continued from its checkpoint)"), std::string::npos) << grit::testing::read_text(log);
  }
  // The continued run ends bit-identical to one run straight through.
  cli::RunOptions straight;
  straight.scene = scene;
  straight.out = fresh("interrupted-straight");
  straight.overrides = {"impactor.0.theta_deg=0"};
  const cli::Summary s = cli::run_scene_result(straight, true).summary;
  const cli::Summary r = cli::read_summary(o.out / "runs/0000/summary.json");
  EXPECT_EQ(r.steps, s.steps);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(r.impactors.at(0).rebound_velocity[c], s.impactors.at(0).rebound_velocity[c]);
    EXPECT_EQ(r.impactors.at(0).angular_velocity[c], s.impactors.at(0).angular_velocity[c]);
  }
  EXPECT_EQ(r.crater.depth, s.crater.depth);
  EXPECT_EQ(r.energy.plastic_work, s.energy.plastic_work);
  fs::remove_all(o.out);
  fs::remove_all(straight.out);
  fs::remove(log);
}

TEST_F(Sweep, AnotherSweepInTheSameFolderIsRefused) {
  SweepOptions o = grid(reference());
  o.vary[0] = "impactor.0.theta_deg=[0,30]";
  const fs::path log = fresh("refused").string() + ".log";
  const pid_t child = start_grit(sweep_args(o), log);
  EXPECT_EQ(wait_for(child), 1);
  const std::string message = grit::testing::read_text(log);
  EXPECT_NE(message.find((reference() / "sweep_plan.toml").string() + ": this folder holds another sweep"), std::string::npos)
      << message;
  EXPECT_NE(message.find("--vary: the plan has ['impactor.0.theta_deg=[0,15]'"), std::string::npos) << message;
  // A scene that does not load for some run refuses the sweep before anything is written.
  SweepOptions bad = grid(fresh("bad-scene"));
  bad.vary = {"impactor.0.impact_angle_deg=[45,190]"};
  const pid_t second = start_grit(sweep_args(bad), log);
  EXPECT_EQ(wait_for(second), 1);
  EXPECT_NE(grit::testing::read_text(log).find("run 0001 (impactor.0.impact_angle_deg=190): override 'impactor.0.impact_angle_deg=190'"),
            std::string::npos)
      << grit::testing::read_text(log);
  EXPECT_FALSE(fs::exists(bad.out / "sweep_plan.toml"));
  fs::remove_all(bad.out);
  fs::remove(log);
}

#ifdef GRIT_MPIEXEC
TEST_F(Sweep, TwoMpiRanksGiveTheSerialTable) {
  const SweepOptions o = grid(fresh("mpi"));
  std::string command = "OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " +
                        std::string(GRIT_MPIEXEC) + " --oversubscribe -np 2 " + GRIT_EXECUTABLE;
  for (const std::string& a : sweep_args(o)) command += " '" + a + "'";
  std::string out;
  ASSERT_EQ(output::testing::run_command(command, out), 0) << out;
  EXPECT_NE(out.find("to run now on 2 MPI ranks"), std::string::npos) << out;
  EXPECT_NE(out.find("on rank 1: end.time"), std::string::npos) << out;  // rank 1 did take runs
  expect_same_results(reference(), o.out);
  fs::remove_all(o.out);
}
#endif

}  // namespace
}  // namespace grit::sweep
