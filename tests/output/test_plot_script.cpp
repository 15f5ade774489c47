// scripts/plot_result.py on synthetic runs written by the Recorder: all PNGs for a full run, and
// the frame plots alone (with messages) for a run without time series.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "cli/output/recorder.hpp"
#include "tests/support/python.hpp"
#include "tests/support/temp_dir.hpp"

namespace grit::output {
namespace {
using testing::TempDir;

const std::string script = std::string(GRIT_SOURCE_DIR) + "/scripts/plot_result.py";

bool is_png(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG";
}

// A 2D block 1 mm x 0.5 mm whose last frame has a dent in the middle and one flying particle.
void write_block_frames(Recorder& recorder, int dimension, bool plastic) {
  const double dx = 2.5e-5;
  std::vector<double> position, velocity, plastic_strain;
  for (int frame = 0; frame < 3; ++frame) {
    position.clear();
    velocity.clear();
    plastic_strain.clear();
    const double dent = 5e-5 * frame;
    for (int i = 0; i < 40; ++i)
      for (int k = 0; k < (dimension == 3 ? 4 : 1); ++k)
        for (int j = 0; j < 20; ++j) {
          const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
          const double push = dent * std::exp(-std::pow((x - 5e-4) / 1.5e-4, 2)) * y / 5e-4;
          position.push_back(x);
          position.push_back(y - push);  // y is up in 2D and 3D
          if (dimension == 3) position.push_back((k + 0.5) * dx);
          for (int c = 0; c < dimension; ++c) velocity.push_back(c == dimension - 1 ? -push * 1e5 : 0.0);
          plastic_strain.push_back(push / 5e-5);
        }
    if (frame == 2) {  // an ejecta particle far above the surface
      position.insert(position.end(), {5e-4, 3e-3});
      if (dimension == 3) position.push_back(5e-5);
      velocity.insert(velocity.end(), static_cast<std::size_t>(dimension), 10.0);
      plastic_strain.push_back(0.0);
    }
    const std::size_t n = plastic_strain.size();
    recorder.begin_frame(1e-6 * frame, frame, n);
    recorder.write_field("position", position, static_cast<std::size_t>(dimension), "m");
    recorder.write_field("velocity", velocity, static_cast<std::size_t>(dimension), "m/s");
    if (plastic) recorder.write_field("plastic_strain", plastic_strain, 1, "1");
    if (dimension == 2 && plastic) {  // a 0.2 mm square falling onto the dent
      const double y = 7e-4 - 1e-4 * frame;
      const std::vector<double> square = {4e-4, y, 6e-4, y, 6e-4, y + 2e-4, 4e-4, y + 2e-4}, v(8, -100.0);
      const std::vector<std::int64_t> outline = {0, 1, 2, 3};
      const double omega[3] = {0.0, 0.0, 1e4};
      recorder.write_surface(0, "square", square, outline, v, omega);
    }
    recorder.end_frame();
  }
}

int run_script(const std::filesystem::path& run, const std::filesystem::path& out, std::string& output) {
  return testing::run_command("MPLCONFIGDIR=" + (run / "mpl").string() + " " + testing::system_python + " " + script +
                                  " " + run.string() + " --out " + out.string(),
                              output);
}

TEST(PlotScript, WritesEveryPngForASyntheticRun) {
  if (!testing::python_has("h5py, matplotlib, numpy")) GTEST_SKIP() << "/usr/bin/python3 lacks h5py or matplotlib";
  TempDir dir;
  {
    auto recorder = Recorder::create(dir.path(), 2);
    write_block_frames(recorder, 2, true);
    for (int i = 0; i <= 50; ++i) {
      const double t = 4e-8 * i;
      recorder.begin_sample(t);
      const double x[3] = {5e-4 + 10.0 * t, 7e-4 - 100.0 * t + 1e6 * t * t, 0.0};  // 3 values in 2D, as grit run writes
      recorder.append_series("impactor_0/position", x, "m");
      const double omega[3] = {0.0, 0.0, 1e4 * t / 2e-6};
      recorder.append_series("impactor_0/angular_velocity", omega, "rad/s");
      recorder.append_series("energy/impactor_translational", 1e-3 * (1 - t / 2e-6), "J");
      recorder.append_series("energy/plastic_work", 0.8e-3 * t / 2e-6, "J");
      recorder.append_series("energy/viscous_heat", 0.2e-3 * t / 2e-6, "J");
      const double force[3] = {-1e3 * t / 2e-6, 5e3 * (1 - t / 2e-6), 0.0}, torque[3] = {0.0, 0.0, 2.0};
      recorder.append_series("impactor_0/force", force, "N/m");
      recorder.append_series("impactor_0/torque", torque, "N m/m");
      recorder.end_sample();
    }
  }
  std::string output;
  ASSERT_EQ(run_script(dir.path(), dir / "plots", output), 0) << output;
  for (const char* png : {"trajectory.png", "angular_velocity.png", "energy.png", "energy_stacked.png", "contact.png",
                          "snapshot.png", "crater.png", "motion.png"})
    EXPECT_TRUE(is_png(dir / "plots" / png)) << png << "\n" << output;
  EXPECT_NE(output.find("maximum crater depth"), std::string::npos) << output;
}

TEST(PlotScript, SkipsMissingSeriesWithAMessage3D) {
  if (!testing::python_has("h5py, matplotlib, numpy")) GTEST_SKIP() << "/usr/bin/python3 lacks h5py or matplotlib";
  TempDir dir;
  {
    auto recorder = Recorder::create(dir.path(), 3);
    write_block_frames(recorder, 3, false);  // frames only, no plastic strain: coloured by speed
  }
  std::string output;
  ASSERT_EQ(run_script(dir.path(), dir / "plots", output), 0) << output;
  EXPECT_TRUE(is_png(dir / "plots" / "snapshot.png")) << output;
  EXPECT_TRUE(is_png(dir / "plots" / "crater.png")) << output;
  EXPECT_FALSE(std::filesystem::exists(dir / "plots" / "trajectory.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "plots" / "energy.png"));
  EXPECT_NE(output.find("trajectory skipped"), std::string::npos) << output;
  EXPECT_NE(output.find("energy budget skipped"), std::string::npos) << output;
  EXPECT_NE(output.find("stacked energy skipped"), std::string::npos) << output;
  EXPECT_NE(output.find("contact loads skipped"), std::string::npos) << output;
  EXPECT_NE(output.find("motion over the profile skipped"), std::string::npos) << output;
}

}  // namespace
}  // namespace grit::output
