// The shipped sequence case (cases/sequence_square_al6061_2d.toml, 8 impacts on 1500 particles,
// about two minutes on one core; label long): it runs to the end, and its bookkeeping balances
// exactly as on the small test target. Its figures are in docs/campaigns.md.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "cli/commands.hpp"
#include "tests/support/h5_read.hpp"

namespace grit::cli {
namespace {

namespace fs = std::filesystem;

TEST(SequenceCase, EightSquaresOnOnePlateRunAndBalance) {
  RunOptions o;
  o.scene = GRIT_SOURCE_DIR "/cases/sequence_square_al6061_2d.toml";
  o.out = fs::temp_directory_path() / ("grit-test-sequence-case-" + std::to_string(::getpid()));
  fs::remove_all(o.out);
  const RunResult r = run_scene_result(o, true);
  ASSERT_EQ(r.exit_code, 0);
  ASSERT_TRUE(r.summary.sequence.has_value());
  EXPECT_EQ(r.summary.sequence->impacts_done, 8u);
  const output::testing::H5Reader h5(o.out / "sequence.h5");
  const auto left = h5.doubles("/target_particles"), removed = h5.doubles("/cumulative_eroded_particles");
  const auto mass = h5.doubles("/target_mass"), eroded = h5.doubles("/cumulative_eroded_mass");
  const double initial = r.summary.sequence->initial_target_mass;
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_EQ(left[k] + removed[k], 1500.0) << k;
    // 1500 masses summed one by one: round-off below 1500 eps ~ 3e-13 of the total.
    EXPECT_NEAR(mass[k] + eroded[k], initial, 1e-12 * initial) << k;
    if (k > 0) {
      EXPECT_GE(eroded[k], eroded[k - 1]) << k;
    }
  }
  fs::remove_all(o.out);
}

}  // namespace
}  // namespace grit::cli
