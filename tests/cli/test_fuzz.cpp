// The scene fuzzer's deterministic CI set (issue 17): scripts/fuzz_scenes.py mutates the shipped
// scenes (types, ranges, missing and extra keys, units, hostile shape files) and runs the real
// executable on each: no crash, no hang, no exit 0 with a non-finite number, no error that says
// nothing. The long campaign (2,000 cases and more) is in docs/stability.md.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/support/python.hpp"

TEST(SceneFuzzer, ShortDeterministicSetHasNoCrashHangOrSilentNonsense) {
  if (!std::filesystem::exists(grit::output::testing::system_python)) GTEST_SKIP() << "no " << grit::output::testing::system_python;
  const std::filesystem::path work =
      std::filesystem::temp_directory_path() / ("grit-test-fuzz-" + std::to_string(::getpid()));
  std::string output;
  const int status = grit::output::testing::run_command(
      std::string(grit::output::testing::system_python) + " " + GRIT_SOURCE_DIR + "/scripts/fuzz_scenes.py --grit " +
          GRIT_EXECUTABLE + " --cases 100 --seed 2026 --timeout 60 --work " + work.string(),
      output);
  std::printf("%s", output.c_str());
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("100 cases"), std::string::npos) << output;
  std::filesystem::remove_all(work);
}
