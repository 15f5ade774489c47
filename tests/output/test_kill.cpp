// Kill safety for real: a child process writes frames and series in a loop and is killed with
// SIGKILL at an arbitrary instant; every frame it had completed must read back bit-equal, and
// the XDMF sidecar must reference only datasets that exist.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "cli/output/recorder.hpp"
#include "tests/support/h5_read.hpp"
#include "tests/output/synthetic.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/output/xdmf_check.hpp"

namespace grit::output {
namespace {
using testing::bit_equal;
using testing::H5Reader;
using testing::synthetic_values;
using testing::TempDir;

constexpr std::size_t particles = 4000;

// Runs in the child: never returns. Reports each completed output time on `report`.
[[noreturn]] void write_until_killed(const std::filesystem::path& dir, int report) {
  try {
    auto recorder = Recorder::create(dir, 2);
    recorder.set_attribute("scene_hash", "kill-test");
    for (std::size_t f = 0;; ++f) {
      recorder.begin_frame(1e-6 * static_cast<double>(f), static_cast<std::int64_t>(f), particles);
      recorder.write_field("position", synthetic_values(f, 0, 2 * particles), 2, "m");
      recorder.write_field("velocity", synthetic_values(f, 1, 2 * particles), 2, "m/s");
      recorder.write_field("deviatoric_stress", synthetic_values(f, 2, 4 * particles), 4, "Pa");
      recorder.write_field("pressure", synthetic_values(f, 3, particles), 1, "Pa");
      recorder.end_frame();
      recorder.begin_sample(1e-6 * static_cast<double>(f));
      const double pose[3] = {static_cast<double>(f), 0.5, -1.0};
      recorder.append_series("impactor_0/position", pose, "m");
      recorder.append_series("energy/kinetic_target", 0.5 * static_cast<double>(f), "J");
      recorder.end_sample();
      const unsigned char done = 1;
      if (::write(report, &done, 1) != 1) ::_exit(3);
    }
  } catch (...) {
    ::_exit(2);
  }
}

// Returns the number of output times the child reported complete before it was killed.
std::size_t run_and_kill(const std::filesystem::path& dir, std::size_t wait_for, std::chrono::microseconds delay) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t child = ::fork();
  if (child < 0) throw std::runtime_error("fork failed");
  if (child == 0) {
    ::close(pipe_fds[0]);
    write_until_killed(dir, pipe_fds[1]);
  }
  ::close(pipe_fds[1]);
  std::size_t completed = 0;
  unsigned char byte;
  while (completed < wait_for && ::read(pipe_fds[0], &byte, 1) == 1) ++completed;
  std::this_thread::sleep_for(delay);  // lands the kill somewhere inside a later frame or flush
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  while (::read(pipe_fds[0], &byte, 1) == 1) ++completed;  // reports sent before the kill landed
  ::close(pipe_fds[0]);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the writer ended on its own, status " << status;
  return completed;
}

TEST(RecorderKill, SigkillLeavesEveryCompletedFrameReadable) {
  for (int trial = 0; trial < 6; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    TempDir dir;
    const std::size_t completed = run_and_kill(dir.path(), 3 + trial, std::chrono::microseconds(300 * trial));
    ASSERT_GE(completed, 3u + trial);

    H5Reader file(dir / "result.h5");  // opens without h5clear: no "file still open" flag
    EXPECT_EQ(file.string_attribute("/", "scene_hash"), "kill-test");
    for (std::size_t f = 0; f < completed; ++f) {
      const std::string group = frame_group_name(f);
      ASSERT_TRUE(file.exists(group)) << group;
      EXPECT_EQ(file.double_attribute(group, "time"), 1e-6 * static_cast<double>(f));
      EXPECT_TRUE(bit_equal(file.doubles(group + "/position"), synthetic_values(f, 0, 2 * particles))) << group;
      EXPECT_TRUE(bit_equal(file.doubles(group + "/velocity"), synthetic_values(f, 1, 2 * particles))) << group;
      EXPECT_TRUE(bit_equal(file.doubles(group + "/deviatoric_stress"), synthetic_values(f, 2, 4 * particles))) << group;
      EXPECT_TRUE(bit_equal(file.doubles(group + "/pressure"), synthetic_values(f, 3, particles))) << group;
    }
    const auto time = file.doubles("/time_series/time");
    const auto pose = file.doubles("/time_series/impactor_0/position");
    ASSERT_GE(time.size(), completed);
    ASSERT_EQ(pose.size(), 3 * time.size());  // a sample is committed whole or not at all
    for (std::size_t f = 0; f < completed; ++f) {
      EXPECT_EQ(time[f], 1e-6 * static_cast<double>(f));
      EXPECT_EQ(pose[3 * f], static_cast<double>(f));
    }

    const auto report = testing::check_xdmf(dir / "result.xdmf", 2);
    EXPECT_TRUE(report.problems.empty()) << report.problems.front();
    EXPECT_GE(report.grids, completed);
    EXPECT_LE(report.grids, completed + 1);  // at most the frame finished while the kill was on its way
  }
}

TEST(RecorderKill, ResumeAfterSigkillContinuesTheFile) {
  TempDir dir;
  const std::size_t completed = run_and_kill(dir.path(), 4, std::chrono::microseconds(500));
  const double checkpoint_time = 1e-6 * 2;  // restart from the checkpoint of frame 2
  ASSERT_GE(completed, 4u);
  {
    auto recorder = Recorder::resume(dir.path(), 2, checkpoint_time);
    EXPECT_EQ(recorder.frame_count(), 3u);
    recorder.begin_frame(2.5e-6, 99, 1);
    recorder.write_field("position", std::vector<double>{1.0, 2.0}, 2, "m");
    recorder.end_frame();
    recorder.begin_sample(2.5e-6);
    recorder.end_sample();
  }
  H5Reader file(dir / "result.h5");
  EXPECT_EQ(file.links("/frames").size(), 4u);
  EXPECT_EQ(file.int_attribute("/frames/000003", "step"), 99);
  EXPECT_EQ(file.doubles("/time_series/time"), (std::vector<double>{0, 1e-6, 2e-6, 2.5e-6}));
  EXPECT_EQ(file.dims("/time_series/impactor_0/position")[0], 4u);  // NaN in the new sample
  const auto report = testing::check_xdmf(dir / "result.xdmf", 2);
  EXPECT_TRUE(report.problems.empty()) << report.problems.front();
  EXPECT_EQ(report.grids, 4u);
}

}  // namespace
}  // namespace grit::output
