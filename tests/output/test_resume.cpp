// Restart: Recorder::resume keeps the frames and samples up to the checkpoint's time and
// continues numbering after them.
#include <gtest/gtest.h>

#include "cli/output/error.hpp"
#include "cli/output/recorder.hpp"
#include "tests/support/h5_read.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/output/xdmf_check.hpp"

namespace grit::output {
namespace {
using testing::H5Reader;
using testing::TempDir;

void output_time(Recorder& recorder, double t, std::size_t n) {
  recorder.begin_frame(t, static_cast<std::int64_t>(10 * t), n);
  recorder.write_field("position", std::vector<double>(2 * n, t), 2, "m");
  recorder.write_field("pressure", std::vector<double>(n, -t), 1, "Pa");
  recorder.end_frame();
  recorder.begin_sample(t);
  const double x[2] = {t, 2 * t};
  recorder.append_series("impactor_0/position", x, "m");
  recorder.end_sample();
}

TEST(RecorderResume, DropsLaterFramesAndSamplesAndContinuesNumbering) {
  TempDir dir;
  {
    auto recorder = Recorder::create(dir.path(), 2);
    recorder.set_attribute("scene_hash", "abc");
    recorder.set_attribute("effects", std::vector<std::string>{"elasticity", "plasticity"});
    recorder.set_attribute("seed", 7);
    for (int i = 0; i < 5; ++i) output_time(recorder, i, 3);
  }
  {
    auto recorder = Recorder::resume(dir.path(), 2, 2.0);  // the checkpoint was taken at t = 2 s
    EXPECT_EQ(recorder.frame_count(), 3u);
    EXPECT_EQ(recorder.sample_count(), 3u);
    EXPECT_FALSE(std::filesystem::exists(dir / "frames/000003.h5"));  // later frames are gone
    const auto report = testing::check_xdmf(recorder.xdmf_path(), 2);
    EXPECT_TRUE(report.problems.empty()) << report.problems.front();
    EXPECT_EQ(report.grids, 3u);
    output_time(recorder, 2.5, 4);
  }
  H5Reader file(dir / "result.h5");
  EXPECT_EQ(file.links("/frames"), (std::vector<std::string>{"000000", "000001", "000002", "000003"}));
  EXPECT_EQ(file.double_attribute("/frames/000003", "time"), 2.5);
  EXPECT_EQ(file.int_attribute("/frames/000003", "particle_count"), 4);
  EXPECT_EQ(file.doubles("/frames/000002/pressure"), (std::vector<double>{-2, -2, -2}));
  EXPECT_EQ(file.doubles("/time_series/time"), (std::vector<double>{0, 1, 2, 2.5}));
  EXPECT_EQ(file.doubles("/time_series/impactor_0/position"), (std::vector<double>{0, 0, 1, 2, 2, 4, 2.5, 5}));
  EXPECT_EQ(file.string_attribute("/", "scene_hash"), "abc");  // metadata carried over
  EXPECT_EQ(file.string_array_attribute("/", "effects"), (std::vector<std::string>{"elasticity", "plasticity"}));
  EXPECT_EQ(file.int_attribute("/", "seed"), 7);
  const auto report = testing::check_xdmf(dir / "result.xdmf", 2);
  EXPECT_TRUE(report.problems.empty()) << report.problems.front();
  EXPECT_EQ(report.times, (std::vector<double>{0, 1, 2, 2.5}));
}

TEST(RecorderResume, RefusesAMissingFileOrAnotherDimension) {
  TempDir dir;
  EXPECT_THROW(Recorder::resume(dir.path(), 2, 0.0), OutputError);
  { auto recorder = Recorder::create(dir.path(), 3); }
  try {
    Recorder::resume(dir.path(), 2, 0.0);
    FAIL() << "a 3D result resumed as 2D";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("3D"), std::string::npos) << e.what();
  }
}

TEST(RecorderResume, CreateReplacesAnOldRunCompletely) {
  TempDir dir;
  {
    auto recorder = Recorder::create(dir.path(), 2);
    for (int i = 0; i < 3; ++i) output_time(recorder, i, 2);
  }
  {
    auto recorder = Recorder::create(dir.path(), 2);
    output_time(recorder, 0.0, 1);
  }
  H5Reader file(dir / "result.h5");
  EXPECT_EQ(file.links("/frames"), (std::vector<std::string>{"000000"}));
  EXPECT_FALSE(std::filesystem::exists(dir / "frames/000001.h5"));
  EXPECT_EQ(file.doubles("/time_series/time"), (std::vector<double>{0}));
}

}  // namespace
}  // namespace grit::output
