// grit compare end to end: two tiny real runs of tests/cli/small_impact.toml (theta +20 and -20
// deg, 1 us), a table written here, the grit executable's output, exit codes and compare.csv; the
// plot script's PNGs; the message when python cannot plot.
#include <gtest/gtest.h>

#include <cmath>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <map>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/compare/csv.hpp"
#include "tests/compare/compare_test_helpers.hpp"
#include "tests/support/python.hpp"
#include "tests/support/temp_dir.hpp"

namespace grit::compare {
namespace {
using output::testing::TempDir;
using namespace testing;
namespace fs = std::filesystem;

// The two runs, made once for the suite (about a second together).
class CompareCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("grit_compare_runs_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    for (double theta : {20.0, -20.0}) {
      cli::RunOptions o;
      o.scene = GRIT_TEST_SCENE;
      o.out = root_ / (theta > 0 ? "theta_p20" : "theta_m20");
      o.threads = 1;
      // 1 us: the square is in contact from about 0.3 us on, so it has turned and dented the block.
      o.overrides = {"end.time=1.0e-6", "impactor.0.theta_deg=" + std::to_string(theta)};
      const cli::RunResult r = cli::run_scene_result(o, true);
      ASSERT_EQ(r.exit_code, 0);
      summaries_.push_back(r.summary);
      folders_.push_back(o.out);
    }
  }
  static void TearDownTestSuite() {
    if (!::testing::Test::HasFailure()) fs::remove_all(root_);
  }

  // A table around the runs' own values: each row's outcome (within or not) is known by
  // construction. theta +20: omega_z 10% off with a 20% band (within), restitution 0.1 off with a
  // 0.05 band (not within), the crater depth exact in um (within); theta -20: the rebound angle
  // 2 deg off without uncertainty; a Taylor bar row (not in the summary) and a theta 45 row (no run).
  static std::string table_text() {
    const cli::ImpactorSummary& p = summaries_[0].impactors[0];
    const cli::ImpactorSummary& m = summaries_[1].impactors[0];
    std::ostringstream t;
    t.precision(17);
    t << "# grit compare end-to-end test table (values built from the runs themselves)\n"
         "case,shape,material,speed,impact_angle_deg,theta_deg,quantity,value,uncertainty,unit,source\n";
    t << "plus,square,al6061_t6,40,60,20,omega_z," << 1.1 * p.angular_velocity.z() << ","
      << 0.2 * std::abs(p.angular_velocity.z()) << ",rad/s,test\n";
    t << "plus,square,al6061_t6,40,60,20,restitution," << p.restitution + 0.1 << ",0.05,1,test\n";
    t << "plus,square,al6061_t6,40,60,20,crater_depth," << summaries_[0].crater.depth / 1e-6 << ",1,um,test\n";
    t << "minus,square.xy,al6061_t6,40,60,-20,rebound_angle_deg," << m.rebound_angle_deg - 2.0 << ",,deg,test\n";
    t << "minus,square.xy,al6061_t6,40,60,-20,bar_final_length,16.2,,mm,test\n";
    t << "other,square,al6061_t6,40,60,45,omega_z,0,1,rad/s,test\n";
    return t.str();
  }

  static std::string grit(const std::string& arguments, int& status) {
    std::string output;
    status = output::testing::run_command(std::string(GRIT_EXECUTABLE) + " compare " + arguments, output);
    status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return output;
  }

  static inline fs::path root_;
  static inline std::vector<cli::Summary> summaries_;
  static inline std::vector<fs::path> folders_;
};

TEST_F(CompareCommand, ExecutablePrintsTheTableAndWritesCompareCsv) {
  TempDir dir;
  const fs::path table = write_text(dir / "table.csv", table_text());
  int status = 0;
  const std::string output = grit(table.string() + " " + folders_[0].string() + " " + folders_[1].string() + " --out " +
                                      (dir / "out").string() + " --no-plots",
                                  status);
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("(6 rows) against 2 runs"), std::string::npos) << output;
  EXPECT_NE(output.find("reference"), std::string::npos) << output;
  EXPECT_NE(output.find("within unc."), std::string::npos) << output;
  EXPECT_NE(output.find("not compared (2):"), std::string::npos) << output;
  EXPECT_NE(output.find("bar_final_length is not in the summary"), std::string::npos) << output;
  EXPECT_NE(output.find("line 8 (case other, omega_z): no run matches"), std::string::npos) << output;
  EXPECT_EQ(output.find("plot"), std::string::npos) << "--no-plots: " << output;

  const auto records = parse_csv(read_text(dir / "out" / "compare.csv"), "compare.csv");
  ASSERT_EQ(records.size(), 7u);  // header + 6 table rows, each matched by one run or none
  std::map<std::string, std::size_t> col;
  for (std::size_t k = 0; k < records[0].fields.size(); ++k) col[records[0].fields[k].text] = k;
  auto field = [&](std::size_t row, const char* name) { return records[row].fields.at(col.at(name)).text; };
  auto number = [&](std::size_t row, const char* name) { return std::strtod(field(row, name).c_str(), nullptr); };

  const cli::ImpactorSummary& p = summaries_[0].impactors[0];
  // The simulated values are the summary's, bit for bit (rad/s and 1 need no conversion; the
  // depth is divided by 1e-6 here exactly as grit compare divides it).
  EXPECT_EQ(field(1, "status"), "compared");
  EXPECT_EQ(field(1, "run"), folders_[0].string());
  EXPECT_EQ(number(1, "theta_deg"), 20.0);
  EXPECT_EQ(number(1, "simulated"), p.angular_velocity.z());
  const double reference = number(1, "reference");
  EXPECT_EQ(number(1, "abs_error"), std::abs(p.angular_velocity.z() - reference));
  EXPECT_EQ(number(1, "rel_error"), std::abs(p.angular_velocity.z() - reference) / std::abs(reference));
  EXPECT_EQ(field(1, "within_uncertainty"), "yes");
  EXPECT_EQ(number(2, "simulated"), p.restitution);
  EXPECT_EQ(field(2, "within_uncertainty"), "no");
  EXPECT_EQ(number(3, "simulated"), summaries_[0].crater.depth / 1e-6);
  EXPECT_EQ(field(3, "unit"), "um");
  EXPECT_EQ(number(3, "unit_to_summary"), 1e-6);
  EXPECT_EQ(field(3, "within_uncertainty"), "yes");
  EXPECT_EQ(field(4, "run"), folders_[1].string());
  EXPECT_EQ(number(4, "simulated"), summaries_[1].impactors[0].rebound_angle_deg);
  EXPECT_NEAR(number(4, "difference"), 2.0, 1e-12);  // built 2 deg below the run's angle
  EXPECT_EQ(field(4, "within_uncertainty"), "");     // no uncertainty given
  EXPECT_EQ(field(5, "status"), "not_in_summary");
  EXPECT_EQ(field(5, "simulated"), "");
  EXPECT_EQ(field(6, "status"), "no_run");
  EXPECT_EQ(field(6, "run"), "");
  EXPECT_EQ(number(6, "theta_deg"), 45.0);
}

TEST_F(CompareCommand, BadInputExitsWithOne) {
  TempDir dir;
  int status = 0;
  const fs::path bad = write_text(dir / "bad.csv", "case,theta_deg,quantity,value,unit\nA,20,omega_z,1,rad/min\n");
  std::string output = grit(bad.string() + " " + folders_[0].string() + " --out " + (dir / "o").string(), status);
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find(bad.string() + ":2:16: unit 'rad/min' does not fit omega_z; accepted: rad/s"), std::string::npos)
      << output;
  const fs::path table = write_text(dir / "table.csv", table_text());
  output = grit(table.string() + " " + (dir / "no_such_run").string() + " --out " + (dir / "o").string(), status);
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find("no_such_run: no such file"), std::string::npos) << output;
  // Runs that match no row: reported, compare.csv written, exit 1.
  const fs::path other = write_text(dir / "other.csv", "case,theta_deg,quantity,value,unit\nA,33,omega_z,1,rad/s\n");
  output = grit(other.string() + " " + folders_[0].string() + " --out " + (dir / "o").string(), status);
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find("matches no row of the table"), std::string::npos) << output;
  EXPECT_NE(output.find("error: no run matches any row"), std::string::npos) << output;
  EXPECT_TRUE(fs::exists(dir / "o" / "compare.csv"));
  // CLI11: the table and at least one run are required.
  output = grit(table.string(), status);
  EXPECT_NE(status, 0) << output;
}

bool is_png(const fs::path& path) {
  const std::string head = read_text(path).substr(0, 8);
  return head.size() == 8 && head.substr(1, 3) == "PNG";
}

// A sweep of synthetic summaries: theta -30..30 at two impact angles; the script draws one PNG
// per compared quantity, with two series.
TEST(ComparePlots, ScriptWritesItsPngs) {
  if (!output::testing::python_has("matplotlib")) GTEST_SKIP() << "no matplotlib in /usr/bin/python3";
  TempDir dir;
  std::string table = "case,shape,material,impact_angle_deg,theta_deg,quantity,value,uncertainty,unit\n";
  CompareOptions o;
  o.out = dir / "out";
  for (double alpha : {30.0, 60.0})
    for (double theta : {-30.0, -10.0, 10.0, 30.0}) {
      const double omega = -10.0 * theta, angle = 20.0 + theta, e = 0.5 + 0.001 * theta, depth = 1e-4 * alpha / 60.0;
      const std::string name = "a" + csv_number(alpha) + "_t" + csv_number(theta);
      o.runs.push_back(write_run(dir / name, synthetic_summary(51.0, alpha, theta, omega, angle, e, depth)));
      const std::string params = name + ",square,al6061_t6," + csv_number(alpha) + "," + csv_number(theta);
      table += params + ",omega_z," + csv_number(omega * 1.1) + ",20,rad/s\n";
      table += params + ",rebound_angle_deg," + csv_number(angle + 3) + ",2,deg\n";
      table += params + ",restitution," + csv_number(e) + ",,1\n";
      table += params + ",crater_depth," + csv_number(depth * 1e3 * 0.9) + ",0.01,mm\n";
      table += params + ",bar_final_length,16.2,,mm\n";
    }
  o.table = write_text(dir / "table.csv", table);
  std::ostringstream out, err;
  ASSERT_EQ(run_compare(o, out, err), 0) << out.str() << err.str();
  EXPECT_NE(out.str().find("wrote the plots into"), std::string::npos) << out.str() << err.str();
  for (const char* png : {"omega_z.png", "rebound_angle_deg.png", "restitution.png", "crater_depth.png"})
    EXPECT_TRUE(is_png(dir / "out" / png)) << png;
  EXPECT_FALSE(fs::exists(dir / "out" / "bar_final_length.png"));  // nothing compared: skipped
}

TEST(ComparePlots, SaysSoWhenPythonCannotPlot) {
  TempDir dir;
  CompareOptions o;
  o.out = dir / "out";
  o.runs = {write_run(dir / "run", synthetic_summary(51.0, 46.0, -15.0, -1.0, 30.0, 0.5, 1e-4))};
  o.table = write_text(dir / "table.csv", "case,theta_deg,quantity,value,unit\nA,-15,omega_z,-1,rad/s\n");
  ::setenv("GRIT_PYTHON", "/nonexistent/python3", 1);
  std::ostringstream out, err;
  const int status = run_compare(o, out, err);
  ::unsetenv("GRIT_PYTHON");
  EXPECT_EQ(status, 0) << err.str();
  EXPECT_NE(err.str().find("no plots: /nonexistent/python3 cannot be started"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("draw them later with: /nonexistent/python3 "), std::string::npos) << err.str();
  EXPECT_TRUE(fs::exists(dir / "out" / "compare.csv"));
  // An interpreter without matplotlib (python3 -S -I: no site packages) is named as such.
  if (fs::exists("/usr/bin/python3")) {
    const fs::path wrapper = write_text(dir / "bare_python", "#!/bin/sh\nexec /usr/bin/python3 -S -I \"$@\"\n");
    fs::permissions(wrapper, fs::perms::owner_all);
    ::setenv("GRIT_PYTHON", wrapper.c_str(), 1);
    std::ostringstream out2, err2;
    EXPECT_EQ(run_compare(o, out2, err2), 0);
    ::unsetenv("GRIT_PYTHON");
    if (err2.str().find("has no matplotlib") == std::string::npos)
      GTEST_SKIP() << "matplotlib importable without site packages here: " << err2.str();
    EXPECT_NE(err2.str().find("apt-get install python3-matplotlib"), std::string::npos) << err2.str();
  }
}

}  // namespace
}  // namespace grit::compare
