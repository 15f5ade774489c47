// The pieces under the combined table: summary.json reads back exactly what was written, the JSON
// reader's errors carry line and column, and a column table written as CSV and HDF5 holds its
// values (bit-identical), types and units, read back with the plain HDF5 C API.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "cli/output/error.hpp"
#include "cli/output/json_reader.hpp"
#include "cli/output/table_file.hpp"
#include "cli/summary.hpp"
#include "cli/sweep/table.hpp"
#include "tests/support/h5_read.hpp"
#include "tests/support/files.hpp"

namespace grit {
namespace {
namespace fs = std::filesystem;
using output::testing::H5Reader;

fs::path fresh(const std::string& name) { return grit::testing::fresh_directory("table", name, true); }

TEST(SummaryFile, ReadsBackWhatWasWrittenBitIdentical) {
  cli::Summary s;
  s.scene = "cases/a \"quoted\" name.toml";
  s.scene_hash = "00dff67fca47ad39";
  s.title = "t\n2";
  s.rigid_backend = "ode";
  s.end_reason = "error";
  s.failure = "the time step collapsed";
  s.dimension = 3;
  s.active_effects = {"elasticity", "plasticity"};
  s.material = "al6061_t6";
  s.resolution = 1.0 / 3.0 * 1e-4;
  s.overrides = {"impactor.0.theta_deg=0.1"};
  s.particles = 123456;
  s.steps = 98765;
  s.simulated_time = 3.0000000000000004e-6;
  s.wall_time = 12.5;
  cli::ImpactorSummary m;
  m.name = "grain";
  m.shape_file = "shapes/g.obj";
  m.mass = 7.174397600000003e-3;
  m.speed = std::numeric_limits<double>::quiet_NaN();  // given as a velocity vector
  m.impact_angle_deg = std::numeric_limits<double>::quiet_NaN();
  m.theta_deg = -0.0;
  m.initial_velocity = {20.000000000000004, -34.64101615137754, 0.0};
  m.rebound_velocity = {1e-300, -2.5e300, 5e-324};
  m.angular_velocity = {0.1, 0.2, -6132.3055134222295};
  m.rebound_speed = 39.01352183954197;
  m.rebound_angle_deg = -57.38816339197669;
  m.restitution = 0.9753380459885493;
  s.impactors = {m, m};
  s.crater.depth = 2.5884156316222483e-06;
  s.crater.length = 0.0;
  s.crater.lip_height = 4.435982410513109e-08;
  s.eroded_mass = 1.5e-9;
  s.eroded_particles = 17;
  s.energy.initial_total = 5.74;
  s.energy.plastic_work = 1.265;
  s.energy.gravity_work = -1e-9;
  s.stage_seconds = {{"neighbours", 0.25}, {"forces", 1.5}};
  const fs::path dir = fresh("summary");
  cli::write_summary(dir / "summary.json", s);
  const cli::Summary r = cli::read_summary(dir / "summary.json");
  EXPECT_EQ(r.scene, s.scene);
  EXPECT_EQ(r.title, s.title);
  EXPECT_EQ(r.failure, s.failure);
  EXPECT_EQ(r.end_reason, s.end_reason);
  EXPECT_EQ(r.dimension, 3);
  EXPECT_EQ(r.active_effects, s.active_effects);
  EXPECT_EQ(r.overrides, s.overrides);
  EXPECT_EQ(r.resolution, s.resolution);
  EXPECT_EQ(r.particles, s.particles);
  EXPECT_EQ(r.steps, s.steps);
  EXPECT_EQ(r.simulated_time, s.simulated_time);
  ASSERT_EQ(r.impactors.size(), 2u);
  const cli::ImpactorSummary& n = r.impactors[1];
  EXPECT_EQ(n.name, m.name);
  EXPECT_TRUE(std::isnan(n.speed) && std::isnan(n.impact_angle_deg));  // NaN is written as null
  EXPECT_TRUE(n.theta_deg == 0.0 && std::signbit(n.theta_deg));
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(n.rebound_velocity[c], m.rebound_velocity[c]);
    EXPECT_EQ(n.angular_velocity[c], m.angular_velocity[c]);
    EXPECT_EQ(n.initial_velocity[c], m.initial_velocity[c]);
  }
  EXPECT_EQ(n.mass, m.mass);
  EXPECT_EQ(n.restitution, m.restitution);
  EXPECT_EQ(r.crater.depth, s.crater.depth);
  EXPECT_EQ(r.crater.lip_height, s.crater.lip_height);
  EXPECT_EQ(r.eroded_mass, s.eroded_mass);
  EXPECT_EQ(r.eroded_particles, 17u);
  EXPECT_EQ(r.energy.plastic_work, s.energy.plastic_work);
  EXPECT_EQ(r.energy.gravity_work, s.energy.gravity_work);
  EXPECT_EQ(r.stage_seconds, s.stage_seconds);
  fs::remove_all(dir);
}

TEST(SummaryFile, ProblemsNameTheFileAndWhere) {
  // The JSON grammar's own errors are tested with the reader (tests/output, JsonReader.*).
  const fs::path dir = fresh("broken");
  std::ofstream(dir / "summary.json") << "{\"scene\": \"a\"}";
  try {
    cli::read_summary(dir / "summary.json");
    FAIL();
  } catch (const output::OutputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "summary.json").string() +
                                         ": key \"scene_hash\" is missing (is this a grit summary.json, written by a grit run?)");
  }
  fs::remove_all(dir);
}

// Summaries cut short or with bytes changed (a disk that filled up, a hand edit) are errors with a
// message, never a crash or another kind of exception. Seeded: the same cases every run.
TEST(SummaryFile, DamagedFilesAreErrorsNotCrashes) {
  cli::Summary s;
  s.scene = "a.toml";
  s.end_reason = "end.time";
  s.impactors.resize(1);
  const fs::path dir = fresh("damaged");
  cli::write_summary(dir / "summary.json", s);
  std::ifstream in(dir / "summary.json");
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::mt19937_64 random(9);
  const std::string bytes = "{}[]\",:0123456789.eE+-tfnul \\\n\x01\xff";
  int parsed = 0, refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = good;
    if (trial % 3 == 0) {
      text.resize(random() % text.size());
    } else {
      for (int k = 0; k < 1 + static_cast<int>(random() % 4); ++k)
        text[random() % text.size()] = bytes[random() % bytes.size()];
    }
    try {
      cli::parse_summary(text, "damaged.json");
      ++parsed;
    } catch (const output::OutputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("damaged.json", 0), 0u) << e.what();
      ++refused;
    }
  }
  EXPECT_GT(refused, 1000);  // most damage is noticed (a changed digit is not: it is still a summary)
  EXPECT_GT(parsed, 0);
  fs::remove_all(dir);
}

TEST(TableFile, CsvAndHdf5HoldTheColumnsWithTheirUnits) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<output::TableColumn> columns = {
      {"run", "1", "run id", std::vector<std::int64_t>{0, 7, -3}},
      {"impactor.0.theta_deg", "deg", "varied", std::vector<double>{-30.0, 0.1, 1.0 / 3.0}},
      {"rebound_vx", "m/s", "x", std::vector<double>{nan, 5e-324, -1.7976931348623157e308}},
      {"label", "", "text", std::vector<std::string>{"plain", "a, b", "say \"hi\""}},
  };
  const fs::path dir = fresh("columns");
  output::write_table_csv(dir / "t.csv", columns);
  output::write_table_hdf5(dir / "t.h5", columns, std::vector<output::TableAttribute>{{"format", std::string("grit-sweep")}, {"seed", std::int64_t{42}}});
  std::ifstream in(dir / "t.csv");
  const std::string csv((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(csv,
            "run,impactor.0.theta_deg,rebound_vx,label\n"
            "0,-30,nan,plain\n"
            "7,0.1,5e-324,\"a, b\"\n"
            "-3,0.3333333333333333,-1.7976931348623157e+308,\"say \"\"hi\"\"\"\n");
  EXPECT_FALSE(fs::exists(dir / "t.csv.tmp"));
  H5Reader h5(dir / "t.h5");
  EXPECT_EQ(h5.string_array_attribute("/", "columns"),
            (std::vector<std::string>{"run", "impactor.0.theta_deg", "rebound_vx", "label"}));
  EXPECT_EQ(h5.string_attribute("/", "format"), "grit-sweep");
  EXPECT_EQ(h5.int_attribute("/", "seed"), 42);
  EXPECT_EQ(h5.string_attribute("/impactor.0.theta_deg", "unit"), "deg");
  EXPECT_EQ(h5.string_attribute("/rebound_vx", "description"), "x");
  EXPECT_EQ(h5.doubles("/run"), (std::vector<double>{0, 7, -3}));
  const auto vx = h5.doubles("/rebound_vx");
  ASSERT_EQ(vx.size(), 3u);
  EXPECT_TRUE(std::isnan(vx[0]));
  EXPECT_EQ(vx[1], 5e-324);
  EXPECT_EQ(h5.doubles("/impactor.0.theta_deg")[2], 1.0 / 3.0);
  EXPECT_EQ(h5.strings("label"), (std::vector<std::string>{"plain", "a, b", "say \"hi\""}));
  {
    const hid_t f = H5Fopen((dir / "t.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, "run", H5P_DEFAULT);
    const hid_t t = H5Dget_type(d);
    EXPECT_EQ(H5Tget_class(t), H5T_INTEGER);  // integers stay integers
    H5Tclose(t);
    H5Dclose(d);
    H5Fclose(f);
  }
  std::vector<output::TableColumn> ragged = columns;
  ragged[1].values = std::vector<double>{1.0};
  EXPECT_THROW(output::write_table_csv(dir / "r.csv", ragged), std::invalid_argument);
  ragged = columns;
  ragged[1].name = "run";
  EXPECT_THROW(output::write_table_hdf5(dir / "r.h5", ragged, {}), std::invalid_argument);
  fs::remove_all(dir);
}

TEST(SweepTable, UnitsOfVariedKeysComeFromTheSceneSchema) {
  EXPECT_EQ(sweep::key_unit("impactor.0.speed"), "m/s");
  EXPECT_EQ(sweep::key_unit("impactor.12.impact_angle_deg"), "deg");
  EXPECT_EQ(sweep::key_unit("target.resolution"), "m");
  EXPECT_EQ(sweep::key_unit("target.material.flow.A"), "Pa");
  EXPECT_EQ(sweep::key_unit("numerics.cfl"), "1");
  EXPECT_EQ(sweep::key_unit("rigid.backend"), "");
  EXPECT_EQ(sweep::key_unit("no.such.key"), "");
}

}  // namespace
}  // namespace grit
