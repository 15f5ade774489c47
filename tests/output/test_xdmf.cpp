// The XDMF sidecar: well-formed XML in grit's layout, every HDF path it names exists with the
// declared shape, after every frame.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli/output/recorder.hpp"
#include "cli/output/xdmf.hpp"
#include "tests/support/h5_read.hpp"
#include "tests/output/synthetic.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/output/xdmf_check.hpp"
#include "tests/output/xml.hpp"

namespace grit::output {
namespace {
using testing::synthetic_values;
using testing::TempDir;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void check_after_each_frame(int dimension) {
  TempDir dir;
  auto recorder = Recorder::create(dir.path(), dimension);
  EXPECT_FALSE(std::filesystem::exists(recorder.xdmf_path())) << "a sidecar before the first frame";
  const std::size_t d = static_cast<std::size_t>(dimension);
  for (std::size_t f = 0; f < 3; ++f) {
    const std::size_t n = 50 + f;  // the particle count is per frame
    recorder.begin_frame(0.25 * static_cast<double>(f), 0, n);
    recorder.write_field("position", synthetic_values(f, 0, d * n), d, "m");
    recorder.write_field("velocity", synthetic_values(f, 1, d * n), d, "m/s");
    recorder.write_field("deviatoric_stress", synthetic_values(f, 2, d * d * n), d * d, "Pa");
    recorder.write_field("pressure", synthetic_values(f, 3, n), 1, "Pa");
    recorder.end_frame();
    const auto report = testing::check_xdmf(recorder.xdmf_path(), dimension);
    ASSERT_TRUE(report.problems.empty()) << report.problems.front();
    EXPECT_EQ(report.grids, f + 1);
    EXPECT_EQ(report.data_items, 5 * (f + 1));  // vertex list, geometry and 3 attributes per frame
    EXPECT_EQ(report.times.back(), 0.25 * static_cast<double>(f));
    EXPECT_FALSE(std::filesystem::exists(recorder.xdmf_path().string() + ".tmp"));
  }
  const std::string text = read_text(recorder.xdmf_path());
  EXPECT_NE(text.find(dimension == 2 ? "GeometryType=\"XY\"" : "GeometryType=\"XYZ\""), std::string::npos);
  EXPECT_NE(text.find("frames/000002.h5:/position"), std::string::npos);
}

TEST(Xdmf, ReferencesOnlyExistingDatasetsAfterEachFrame2D) { check_after_each_frame(2); }
TEST(Xdmf, ReferencesOnlyExistingDatasetsAfterEachFrame3D) { check_after_each_frame(3); }

// The impactors' surfaces: a grid per body in the sidecar whose references exist with the declared
// shapes, kept by a resume (the sidecar byte-identical), and bad surfaces refused.
TEST(Xdmf, ImpactorSurfacesAreGridsOfTheirOwnAndSurviveAResume) {
  TempDir dir;
  const std::vector<double> x = {0, 0, 1, 0, 1, 1, 0, 1}, v = {1, 0, 1, 0, 1, 0, 1, 0}, omega = {0, 0, 2};
  const std::vector<std::int64_t> square = {0, 1, 2, 3};
  std::string before;
  {
    auto recorder = Recorder::create(dir.path(), 2);
    for (int f = 0; f < 2; ++f) {
      recorder.begin_frame(f, f, 3);
      recorder.write_field("position", synthetic_values(f, 0, 6), 2, "m");
      recorder.write_surface(0, "steel square", x, square, v, omega);
      if (f == 1) recorder.write_surface(3, "wall", x, square, v, omega);  // a body drawn from frame 1 on
      EXPECT_THROW(recorder.write_surface(1, "bad", x, std::vector<std::int64_t>{0, 1, 2, 4}, v, omega),
                   std::invalid_argument);  // index 4 of 4 vertices
      EXPECT_THROW(recorder.write_surface(0, "twice", x, square, v, omega), std::invalid_argument);
      recorder.end_frame();
    }
    recorder.close();
    before = read_text(dir.path() / "result.xdmf");
  }
  const testing::XmlElement root = testing::parse_xml(before);
  const auto collections = root.child("Domain")->all("Grid");
  ASSERT_EQ(collections.size(), 3u);
  EXPECT_EQ(collections[1]->attribute("Name"), "impactor_0");
  EXPECT_EQ(collections[1]->all("Grid").size(), 2u);
  EXPECT_EQ(collections[2]->attribute("Name"), "impactor_3");
  EXPECT_EQ(collections[2]->all("Grid").size(), 1u);
  EXPECT_NE(before.find("Value=\"steel square\""), std::string::npos);
  {
    testing::H5Reader frame(dir.path() / "frames/000001.h5");
    EXPECT_EQ(frame.dims("/impactors/00/vertices"), (std::vector<hsize_t>{4, 2}));
    EXPECT_EQ(frame.dims("/impactors/03/cells"), (std::vector<hsize_t>{1, 4}));
    EXPECT_EQ(frame.doubles("/impactors/00/angular_velocity")[11], 2.0);
  }
  EXPECT_EQ(testing::check_xdmf(dir.path() / "result.xdmf", 2).problems.size(), 0u) << "the target's grids";
  auto resumed = Recorder::resume(dir.path(), 2, 1.0);
  resumed.close();
  EXPECT_EQ(read_text(dir.path() / "result.xdmf"), before);
}

TEST(Xdmf, AttributeTypesFollowTheComponentCount) {
  EXPECT_STREQ(xdmf_attribute_type(1), "Scalar");
  EXPECT_STREQ(xdmf_attribute_type(2), "Matrix");  // 2D vector: XDMF's Vector means 3 values
  EXPECT_STREQ(xdmf_attribute_type(3), "Vector");
  EXPECT_STREQ(xdmf_attribute_type(4), "Matrix");  // 2x2 tensor
  EXPECT_STREQ(xdmf_attribute_type(9), "Tensor");
}

TEST(Xdmf, CheckerCatchesAMissingDatasetAndBrokenXml) {
  TempDir dir;
  {
    auto recorder = Recorder::create(dir.path(), 2);
    recorder.begin_frame(0.0, 0, 2);
    recorder.write_field("position", std::vector<double>{0, 0, 1, 1}, 2, "m");
    recorder.end_frame();
  }
  std::string text = read_text(dir / "result.xdmf");
  std::string broken = text;
  broken.replace(broken.find("000000.h5:/position"), 19, "000000.h5:/missing");
  std::ofstream(dir / "broken.xdmf") << broken;
  EXPECT_FALSE(testing::check_xdmf(dir / "broken.xdmf", 2).problems.empty());
  std::ofstream(dir / "unclosed.xdmf") << text.substr(0, text.size() - 9);
  EXPECT_FALSE(testing::check_xdmf(dir / "unclosed.xdmf", 2).problems.empty());
  EXPECT_THROW(testing::parse_xml("<a><b></a></b>"), std::runtime_error);
  EXPECT_EQ(testing::parse_xml("<?xml version=\"1.0\"?><a x='1 &amp; 2'>t&lt;</a>").attribute("x"), "1 & 2");
}

}  // namespace
}  // namespace grit::output
