// Time series: one row per sample in every series, aligned with /time_series/time, committed at
// end_sample, read back through result.h5.
#include <gtest/gtest.h>

#include <cmath>

#include "cli/output/error.hpp"
#include "cli/output/recorder.hpp"
#include "tests/support/h5_read.hpp"
#include "tests/support/python.hpp"
#include "tests/support/temp_dir.hpp"

namespace grit::output {
namespace {
using testing::H5Reader;
using testing::TempDir;

void sample(Recorder& recorder, std::size_t i) {
  const double t = 1e-7 * static_cast<double>(i);
  recorder.begin_sample(t);
  const double x[3] = {std::cos(t), std::sin(t), -t};
  recorder.append_series("impactor_0/position", x, "m");
  const double omega[3] = {0.0, 0.0, 1e3 * t};
  recorder.append_series("impactor_0/angular_velocity", omega, "rad/s");
  recorder.append_series("energy/kinetic_target", 0.5 * t, "J");
  recorder.end_sample();
}

TEST(RecorderSeries, AppendAcrossManySamplesGrowsRowsAndReadsBack) {
  TempDir dir;
  constexpr std::size_t rows = 1000;  // several chunks of 256 rows
  {
    auto recorder = Recorder::create(dir.path(), 3);
    for (std::size_t i = 0; i < rows; ++i) sample(recorder, i);
    EXPECT_EQ(recorder.sample_count(), rows);
  }
  H5Reader file(dir / "result.h5");
  EXPECT_EQ(file.dims("/time_series/time"), (std::vector<hsize_t>{rows}));
  EXPECT_EQ(file.dims("/time_series/impactor_0/position"), (std::vector<hsize_t>{rows, 3}));
  EXPECT_EQ(file.string_attribute("/time_series/time", "unit"), "s");
  EXPECT_EQ(file.string_attribute("/time_series/impactor_0/position", "unit"), "m");
  EXPECT_EQ(file.string_attribute("/time_series/impactor_0/angular_velocity", "unit"), "rad/s");
  EXPECT_EQ(file.string_attribute("/time_series/energy/kinetic_target", "unit"), "J");
  const auto time = file.doubles("/time_series/time");
  const auto position = file.doubles("/time_series/impactor_0/position");
  const auto kinetic = file.doubles("/time_series/energy/kinetic_target");
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = 1e-7 * static_cast<double>(i);
    ASSERT_EQ(time[i], t) << i;
    ASSERT_EQ(position[3 * i + 0], std::cos(t)) << i;
    ASSERT_EQ(position[3 * i + 1], std::sin(t)) << i;
    ASSERT_EQ(position[3 * i + 2], -t) << i;
    ASSERT_EQ(kinetic[i], 0.5 * t) << i;
  }
}

TEST(RecorderSeries, MissingRowsAreNaNSoEverySeriesAlignsWithTime) {
  TempDir dir;
  {
    auto recorder = Recorder::create(dir.path(), 2);
    for (int i = 0; i < 4; ++i) {
      recorder.begin_sample(i);
      if (i != 1) recorder.append_series("energy/kinetic", 10.0 * i, "J");  // skipped once
      if (i >= 2) {                                                          // appears late
        const double v[2] = {1.0 * i, -1.0 * i};
        recorder.append_series("impactor_1/velocity", v, "m/s");
      }
      recorder.end_sample();
    }
  }
  H5Reader file(dir / "result.h5");
  EXPECT_EQ(file.doubles("/time_series/time"), (std::vector<double>{0, 1, 2, 3}));
  const auto kinetic = file.doubles("/time_series/energy/kinetic");
  ASSERT_EQ(kinetic.size(), 4u);
  EXPECT_EQ(kinetic[0], 0.0);
  EXPECT_TRUE(std::isnan(kinetic[1]));
  EXPECT_EQ(kinetic[3], 30.0);
  const auto velocity = file.doubles("/time_series/impactor_1/velocity");
  ASSERT_EQ(velocity.size(), 8u);
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(std::isnan(velocity[static_cast<std::size_t>(k)])) << k;
  EXPECT_EQ(velocity[4], 2.0);
  EXPECT_EQ(velocity[7], -3.0);
}

TEST(RecorderSeries, RejectsChangedComponentsUnitOrBadNames) {
  TempDir dir;
  auto recorder = Recorder::create(dir.path(), 2);
  const double xy[2] = {1.0, 2.0};
  EXPECT_THROW(recorder.append_series("energy", 1.0, "J"), std::logic_error);  // outside a sample
  recorder.begin_sample(0.0);
  recorder.append_series("impactor_0/position", xy, "m");
  EXPECT_THROW(recorder.append_series("impactor_0/position", xy, "m"), std::invalid_argument);  // twice
  EXPECT_THROW(recorder.append_series("impactor_0", 1.0, "m"), std::invalid_argument);  // a group already
  recorder.end_sample();
  recorder.begin_sample(1.0);
  const double xyz[3] = {1.0, 2.0, 3.0};
  try {
    recorder.append_series("impactor_0/position", xyz, "m");
    FAIL() << "a row of another width was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("impactor_0/position"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("result.h5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(recorder.append_series("impactor_0/position", xy, "mm"), std::invalid_argument);
  EXPECT_THROW(recorder.append_series("impactor_0/position/x", 1.0, "m"), std::invalid_argument);
  EXPECT_THROW(recorder.append_series("time", 1.0, "s"), std::invalid_argument);
  EXPECT_THROW(recorder.append_series("", 1.0, "s"), std::invalid_argument);
  EXPECT_THROW(recorder.append_series("a//b", 1.0, "s"), std::invalid_argument);
  EXPECT_THROW(recorder.append_series("../up", 1.0, "s"), std::invalid_argument);
  EXPECT_THROW(recorder.append_series("trailing/", 1.0, "s"), std::invalid_argument);
  EXPECT_THROW(recorder.append_series("energy", std::span<const double>(), "J"), std::invalid_argument);
  recorder.append_series("energy/kinetic-target.v2", 1.0, "J");  // - and . inside a segment are fine
  EXPECT_THROW(recorder.begin_sample(2.0), std::logic_error);   // still open
  recorder.end_sample();
  EXPECT_THROW(recorder.begin_sample(0.5), std::invalid_argument);  // time going backwards
}

TEST(RecorderSeries, InterleavedFramesAndSamplesCommitIndependently) {
  TempDir dir;
  {
    auto recorder = Recorder::create(dir.path(), 2);
    for (int f = 0; f < 5; ++f) {
      recorder.begin_sample(f);
      recorder.begin_frame(f, f, 2);
      recorder.write_field("position", std::vector<double>{0, 1, 2, 3}, 2, "m");
      recorder.end_frame();  // commits the frame, not the open sample
      const double v[2] = {1.0 * f, -1.0 * f};
      recorder.append_series("impactor_0/velocity", v, "m/s");
      recorder.end_sample();
    }
    recorder.begin_sample(9.0);  // left open: discarded by close
    recorder.append_series("impactor_0/velocity", std::vector<double>{9, 9}, "m/s");
  }
  H5Reader file(dir / "result.h5");
  EXPECT_EQ(file.links("/frames").size(), 5u);
  EXPECT_EQ(file.doubles("/time_series/time"), (std::vector<double>{0, 1, 2, 3, 4}));
  EXPECT_EQ(file.doubles("/time_series/impactor_0/velocity"), (std::vector<double>{0, -0., 1, -1, 2, -2, 3, -3, 4, -4}));
}

TEST(RecorderStore, BothCopiesHoldTheSameAfterCloseAndResultNamesOne) {
  TempDir dir;
  {
    auto recorder = Recorder::create(dir.path(), 2);
    for (std::size_t i = 0; i < 7; ++i) sample(recorder, i);  // an odd count: the copies alternate
  }
  H5Reader result(dir / "result.h5");
  const std::string named = result.string_attribute("/", "store");
  EXPECT_TRUE(named == "store/a.h5" || named == "store/b.h5") << named;
  H5Reader a(dir / "store/a.h5"), b(dir / "store/b.h5");
  for (const char* series : {"/time_series/time", "/time_series/impactor_0/position", "/time_series/energy/kinetic_target"}) {
    EXPECT_EQ(a.doubles(series), b.doubles(series)) << series;
    EXPECT_EQ(a.doubles(series), result.doubles(series)) << series;
  }
}

TEST(RecorderStore, ASecondWriterOnTheSameFolderIsRefused) {
  TempDir dir;
  auto first = Recorder::create(dir.path(), 2);
  try {
    Recorder::create(dir.path(), 2);
    FAIL() << "two recorders wrote one folder";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("another grit run"), std::string::npos) << e.what();
  }
  first.close();
  EXPECT_NO_THROW(Recorder::resume(dir.path(), 2, 0.0));  // the lock went with close()
}

TEST(RecorderStore, H5pyReadsTheResultWhileTheRunIsWriting) {
  if (!testing::python_has("h5py")) GTEST_SKIP() << "/usr/bin/python3 lacks h5py";
  TempDir dir;
  auto recorder = Recorder::create(dir.path(), 2);
  for (std::size_t i = 0; i < 3; ++i) sample(recorder, i);
  std::string output;
  const int status = testing::run_command(
      std::string(testing::system_python) + " -c \"import h5py; f = h5py.File('" + (dir / "result.h5").string() +
          "', 'r'); print(len(f['time_series/time']), f['time_series/energy/kinetic_target'].attrs['unit'])\"",
      output);
  EXPECT_EQ(status, 0) << output;
  EXPECT_EQ(output, "3 J\n");
}

}  // namespace
}  // namespace grit::output
