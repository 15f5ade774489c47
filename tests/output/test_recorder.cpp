// Frames and metadata in result.h5: what is written reads back bit-equal, with units and
// attributes, through the plain HDF5 C API.
#include <algorithm>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <fstream>
#include <stdexcept>

#include "cli/output/error.hpp"
#include "cli/output/pack.hpp"
#include "cli/output/recorder.hpp"
#include "tests/support/h5_read.hpp"
#include "tests/output/synthetic.hpp"
#include "tests/support/temp_dir.hpp"

namespace grit::output {
namespace {
using testing::bit_equal;
using testing::H5Reader;
using testing::synthetic_values;
using testing::TempDir;

struct FieldSpec {
  const char* name;
  std::size_t components;
  const char* unit;
};

void write_frames(Recorder& recorder, int dimension, std::size_t n, std::size_t frames,
                  const std::vector<FieldSpec>& fields) {
  for (std::size_t f = 0; f < frames; ++f) {
    recorder.begin_frame(1e-6 * static_cast<double>(f), static_cast<std::int64_t>(100 * f), n);
    for (std::size_t k = 0; k < fields.size(); ++k)
      recorder.write_field(fields[k].name, synthetic_values(f, k, n * fields[k].components), fields[k].components,
                           fields[k].unit);
    recorder.end_frame();
  }
  (void)dimension;
}

void expect_frames(const H5Reader& file, std::size_t n, std::size_t frames, const std::vector<FieldSpec>& fields) {
  for (std::size_t f = 0; f < frames; ++f) {
    const std::string group = frame_group_name(f);
    EXPECT_EQ(file.double_attribute(group, "time"), 1e-6 * static_cast<double>(f));
    EXPECT_EQ(file.int_attribute(group, "step"), static_cast<std::int64_t>(100 * f));
    EXPECT_EQ(file.int_attribute(group, "particle_count"), static_cast<std::int64_t>(n));
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const std::string path = group + "/" + fields[k].name;
      const auto dims = file.dims(path);
      if (fields[k].components == 1) EXPECT_EQ(dims, (std::vector<hsize_t>{n})) << path;
      else EXPECT_EQ(dims, (std::vector<hsize_t>{n, fields[k].components})) << path;
      EXPECT_TRUE(bit_equal(file.doubles(path), synthetic_values(f, k, n * fields[k].components))) << path;
      EXPECT_EQ(file.string_attribute(path, "unit"), fields[k].unit) << path;
    }
  }
}

TEST(RecorderFrames, FieldsReadBackBitEqualWithUnitsAndAttributes2D) {
  TempDir dir;
  const std::vector<FieldSpec> fields = {{"position", 2, "m"},
                                         {"velocity", 2, "m/s"},
                                         {"pressure", 1, "Pa"},
                                         {"deviatoric_stress", 4, "Pa"},
                                         {"plastic_strain", 1, "1"}};
  {
    auto recorder = Recorder::create(dir.path(), 2);
    write_frames(recorder, 2, 257, 4, fields);
    EXPECT_EQ(recorder.frame_count(), 4u);
  }
  H5Reader file(dir / "result.h5");
  EXPECT_EQ(file.links("/frames"), (std::vector<std::string>{"000000", "000001", "000002", "000003"}));
  EXPECT_EQ(file.string_attribute("/", "format"), "grit-result");
  EXPECT_EQ(file.int_attribute("/", "format_version"), 1);
  EXPECT_EQ(file.int_attribute("/", "dimension"), 2);
  expect_frames(file, 257, 4, fields);
}

TEST(RecorderFrames, FieldsReadBackBitEqualWithUnitsAndAttributes3D) {
  TempDir dir;
  const std::vector<FieldSpec> fields = {{"position", 3, "m"}, {"velocity_gradient", 9, "1/s"}, {"density", 1, "kg/m^3"}};
  {
    auto recorder = Recorder::create(dir.path(), 3);
    write_frames(recorder, 3, 100, 2, fields);
  }
  H5Reader file(dir / "result.h5");
  EXPECT_EQ(file.int_attribute("/", "dimension"), 3);
  expect_frames(file, 100, 2, fields);
}

TEST(RecorderFrames, CompressedFieldsReadBackBitEqual) {
  TempDir dir;
  const std::vector<FieldSpec> fields = {{"position", 3, "m"}, {"pressure", 1, "Pa"}};
  {
    RecorderOptions options;
    options.compression_level = 4;
    auto recorder = Recorder::create(dir.path(), 3, options);
    write_frames(recorder, 3, 70000, 1, fields);  // more rows than one chunk
  }
  H5Reader file(dir / "result.h5");
  expect_frames(file, 70000, 1, fields);
}

TEST(RecorderFrames, EachFrameStoresItsOwnParticleCount) {
  TempDir dir;
  {
    auto recorder = Recorder::create(dir.path(), 2);
    for (std::size_t n : {10u, 0u, 7u}) {
      recorder.begin_frame(static_cast<double>(recorder.frame_count()), 0, n);
      recorder.write_field("position", synthetic_values(0, 0, 2 * n), 2, "m");
      recorder.end_frame();
    }
  }
  H5Reader file(dir / "result.h5");
  EXPECT_EQ(file.int_attribute("/frames/000000", "particle_count"), 10);
  EXPECT_EQ(file.int_attribute("/frames/000001", "particle_count"), 0);
  EXPECT_EQ(file.dims("/frames/000001/position"), (std::vector<hsize_t>{0, 2}));
  EXPECT_EQ(file.dims("/frames/000002/position"), (std::vector<hsize_t>{7, 2}));
}

TEST(RecorderFrames, PackRowMajorKeepsNonSymmetricTensorsUntransposed) {
  std::vector<Eigen::Matrix2d> tensors(2);
  tensors[0] << 1, 2, 3, 4;  // row 0 = (1, 2)
  tensors[1] << 5, 6, 7, 8;
  EXPECT_EQ(pack_row_major(tensors), (std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8}));
  std::vector<Eigen::Vector3d> vectors = {Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6)};
  EXPECT_EQ(pack_row_major(vectors), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  static_assert(components_of<Eigen::Matrix3d>() == 9);
}

TEST(RecorderFrames, RejectsWrongSizesNamesAndMissingPosition) {
  TempDir dir;
  auto recorder = Recorder::create(dir.path(), 2);
  const std::vector<double> ten(10, 1.0);
  EXPECT_THROW(recorder.write_field("position", ten, 2, "m"), std::logic_error);  // outside a frame
  EXPECT_THROW(recorder.end_frame(), std::logic_error);
  recorder.begin_frame(0.0, 0, 5);
  EXPECT_THROW(recorder.begin_frame(0.0, 0, 5), std::logic_error);
  EXPECT_THROW(recorder.write_field("pressure", ten, 1, "Pa"), std::invalid_argument);  // 10 != 5
  EXPECT_THROW(recorder.write_field("bad name", ten, 2, "m"), std::invalid_argument);
  EXPECT_THROW(recorder.write_field("a/b", ten, 2, "m"), std::invalid_argument);
  recorder.write_field("velocity", ten, 2, "m/s");
  EXPECT_THROW(recorder.write_field("velocity", ten, 2, "m/s"), std::invalid_argument);
  try {
    recorder.end_frame();
    FAIL() << "a frame without position was accepted";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("position"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("result.h5"), std::string::npos) << e.what();
  }
  // The discarded frame left nothing behind; the next frame takes its index.
  recorder.begin_frame(1.0, 1, 5);
  recorder.write_field("position", ten, 2, "m");
  recorder.end_frame();
  EXPECT_EQ(recorder.frame_count(), 1u);
  recorder.begin_frame(2.0, 2, 5);
  EXPECT_THROW(recorder.write_field("position", ten, 5, "m"), std::invalid_argument);  // 10 != 25
  recorder.close();
  H5Reader file(dir / "result.h5");
  EXPECT_EQ(file.links("/frames"), (std::vector<std::string>{"000000"}));  // the open frame was discarded on close
  EXPECT_EQ(file.double_attribute("/frames/000000", "time"), 1.0);
  std::vector<std::string> frame_files;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "frames"))
    frame_files.push_back(entry.path().filename().string());
  std::sort(frame_files.begin(), frame_files.end());
  // No temporary left behind; polyvertex.h5 is the sidecar's vertex list (cli/output/xdmf.hpp).
  EXPECT_EQ(frame_files, (std::vector<std::string>{"000000.h5", "polyvertex.h5"}));
}

TEST(RecorderFrames, RejectsTimeGoingBackwardsAndBadOptions) {
  TempDir dir;
  EXPECT_THROW(Recorder::create(dir.path(), 4), std::invalid_argument);
  RecorderOptions options;
  options.compression_level = 12;
  EXPECT_THROW(Recorder::create(dir.path(), 2, options), std::invalid_argument);
  auto recorder = Recorder::create(dir.path(), 2);
  recorder.begin_frame(1.0, 0, 1);
  recorder.write_field("position", std::vector<double>{0, 0}, 2, "m");
  recorder.end_frame();
  EXPECT_THROW(recorder.begin_frame(0.5, 1, 1), std::invalid_argument);
}

TEST(RecorderFrames, UnwritableLocationIsAnErrorNamingTheFile) {
  TempDir dir;
  std::filesystem::create_directories(dir / "out" / "result.h5");  // a folder where the file should go
  std::ofstream(dir / "out" / "result.h5" / "keep");
  std::ofstream(dir / "out" / kOwnerMark);  // a grit output folder, so it gets as far as the file
  try {
    Recorder::create(dir / "out", 2);
    FAIL() << "creating over a folder succeeded";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "out" / "result.h5").string()), std::string::npos) << e.what();
  }
}

TEST(RecorderMetadata, RootAttributesAreStringsNumbersAndStringArrays) {
  TempDir dir;
  {
    auto recorder = Recorder::create(dir.path(), 3);
    recorder.set_attribute("grit_version", "0.1.0");
    recorder.set_attribute("scene_hash", std::string("a1b2c3"));
    recorder.set_attribute("rigid_backend", "bullet");
    recorder.set_attribute("seed", 42);
    recorder.set_attribute("end_time", 2.5e-5);
    const std::vector<std::string> effects = {"elasticity", "plasticity", "damage"};
    recorder.set_attribute("effects", effects);
    recorder.set_attribute("gravity", std::vector<double>{0.0, 0.0, -9.81});
    recorder.set_attribute("rigid_backend", "ode");  // replaced
    recorder.set_attribute("no_effects", std::vector<std::string>{});
    EXPECT_THROW(recorder.set_attribute("dimension", 2), std::invalid_argument);  // the recorder's own
    EXPECT_THROW(recorder.set_attribute("store", "x"), std::invalid_argument);
  }
  H5Reader file(dir / "result.h5");
  EXPECT_EQ(file.string_attribute("/", "grit_version"), "0.1.0");
  EXPECT_EQ(file.string_attribute("/", "scene_hash"), "a1b2c3");
  EXPECT_EQ(file.string_attribute("/", "rigid_backend"), "ode");
  EXPECT_EQ(file.int_attribute("/", "seed"), 42);
  EXPECT_EQ(file.double_attribute("/", "end_time"), 2.5e-5);
  EXPECT_EQ(file.string_array_attribute("/", "effects"), (std::vector<std::string>{"elasticity", "plasticity", "damage"}));
  EXPECT_EQ(file.doubles_attribute("/", "gravity"), (std::vector<double>{0.0, 0.0, -9.81}));
  EXPECT_TRUE(file.string_array_attribute("/", "no_effects").empty());
  EXPECT_EQ(file.int_attribute("/", "dimension"), 3);
}

}  // namespace
}  // namespace grit::output
