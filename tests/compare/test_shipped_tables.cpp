// The tables shipped in cases/reference/ read without errors, say where their values come from,
// and the example table compares against a run of the case it describes.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "cli/compare/command.hpp"
#include "cli/compare/csv.hpp"
#include "cli/compare/reference_table.hpp"
#include "tests/compare/compare_test_helpers.hpp"
#include "tests/support/python.hpp"
#include "tests/support/temp_dir.hpp"

namespace grit::compare {
namespace {
namespace fs = std::filesystem;
using namespace testing;

const fs::path reference_dir = fs::path(GRIT_SOURCE_DIR) / "cases" / "reference";

TEST(CompareShippedTables, ReadAndNameTheirSources) {
  std::size_t tables = 0;
  for (const auto& entry : fs::directory_iterator(reference_dir)) {
    if (entry.path().extension() != ".csv") continue;
    ++tables;
    const ReferenceTable t = read_reference_table(entry.path());
    EXPECT_FALSE(t.rows.empty()) << entry.path();
    for (const ReferenceRow& r : t.rows) EXPECT_FALSE(r.source.empty()) << entry.path() << ":" << r.line;
    EXPECT_EQ(read_text(entry.path()).rfind("# ", 0), 0u) << entry.path() << " starts without its header comment";
  }
  EXPECT_GE(tables, 2u);
  EXPECT_EQ(read_text(reference_dir / "example_format.csv").rfind("# EXAMPLE OF THE FORMAT ONLY", 0), 0u);
}

TEST(CompareShippedTables, ExampleMatchesARunOfItsCase) {
  output::testing::TempDir dir;
  CompareOptions o;
  o.table = reference_dir / "example_format.csv";
  o.runs = {write_run(dir / "m15", synthetic_summary(51.0, 46.0, -15.0, -900.0, 28.0, 0.42, 1.4e-4)),
            write_run(dir / "p15", synthetic_summary(51.0, 46.0, 15.0, 50.0, 40.0, 0.5, 1.0e-4))};
  o.out = dir / "out";
  // With matplotlib, the plots too: omega_z over theta, the quantities of one case side by side.
  o.plots = output::testing::python_has("matplotlib");
  std::ostringstream out, err;
  ASSERT_EQ(run_compare(o, out, err), 0) << out.str() << err.str();
  EXPECT_EQ(out.str().find("not compared"), std::string::npos) << out.str();  // every row has its run
  // -900 rad/s against -1000 +- 100: on the boundary, within (both exact in binary).
  const auto records = parse_csv(read_text(o.out / "compare.csv"), "compare.csv");
  ASSERT_EQ(records.size(), 8u);
  // Columns by their header's names, so that a reordered or renamed column fails here by name.
  const auto column = [&](const std::string& name) {
    const auto& header = records[0].fields;
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k].text == name) return k;
    ADD_FAILURE() << "compare.csv has no column " << name;
    return header.size();
  };
  const auto cell = [&](std::size_t record, const std::string& name) {
    const std::size_t k = column(name);
    return k < records[record].fields.size() ? records[record].fields[k].text : std::string("<missing>");
  };
  EXPECT_EQ(cell(1, "quantity"), "omega_z");
  EXPECT_EQ(cell(1, "abs_error"), "100");
  EXPECT_EQ(cell(1, "within_uncertainty"), "yes");
  EXPECT_EQ(cell(5, "within_uncertainty"), "");  // the rpm row gives no uncertainty
  if (o.plots) {
    for (const char* png : {"omega_z.png", "rebound_angle_deg.png", "eroded_mass.png"}) {
      EXPECT_TRUE(fs::exists(o.out / png)) << png << "\n" << out.str() << err.str();
    }
  }
}

}  // namespace
}  // namespace grit::compare
