// scripts/orientation_study.py (issue 16, docs/validation.md section 5): per-spacing means and 95 %
// intervals over the same orientations, and the paired differences between spacings, on constructed
// tables whose figures are known by hand (the script's --self-test: means 2e-3 and 3e-3 of three
// samples, interval t(2) s / sqrt(3), every paired difference 1e-3 with a zero interval, an errored
// run left out).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/python.hpp"

namespace {
namespace fs = std::filesystem;
using grit::output::testing::run_command;
using grit::output::testing::system_python;
}  // namespace

TEST(OrientationStudy, MeansIntervalsAndPairedDifferences) {
  if (!fs::exists(system_python)) GTEST_SKIP() << "no " << system_python;
  std::string output;
  const std::string script = std::string(GRIT_SOURCE_DIR) + "/scripts/orientation_study.py";
  EXPECT_EQ(run_command(std::string(system_python) + " " + script + " --self-test", output), 0) << output;
  EXPECT_NE(output.find("passed"), std::string::npos) << output;
}
