// The end that grit run and a sequence share (cli/run_end.hpp): the exit code and message of how a
// run ended, and the undeformed lattice the crater is measured against, by particle id.
#include <gtest/gtest.h>

#include <sstream>

#include "cli/run_end.hpp"
#include "sph/lattice.hpp"

using namespace grit;

namespace {

cli::EndPlace place(std::string checkpoint_state) {
  return {"the run", 1.5e-5, "", 420, "out/result.h5", "; the table in out/t.csv", "out/checkpoint.grit",
          std::move(checkpoint_state)};
}

}  // namespace

TEST(RunEnd, AFailureExitsWithTwoAndSaysWhereEverythingIs) {
  cli::LoopEnd end;
  end.end_reason = cli::EndReason::error;
  end.failure = "particle 17: density ratio 2.1 at step 420";
  std::ostringstream err;
  EXPECT_EQ(cli::report_end(err, end, place("step 400")), cli::kExitFailed);
  const std::string text = err.str();
  for (const char* part : {"the run stopped at t = 1.5e-05 s, step 420: particle 17: density ratio", "out/result.h5",
                           "; the table in out/t.csv", "last good checkpoint: out/checkpoint.grit (step 400)"})
    EXPECT_NE(text.find(part), std::string::npos) << part << "\n in: " << text;
  std::ostringstream none;
  cli::report_end(none, end, place(""));
  EXPECT_NE(none.str().find("none written yet"), std::string::npos) << none.str();
}

TEST(RunEnd, AnInterruptionExitsWith130AndSaysHowToContinue) {
  cli::LoopEnd end;
  end.end_reason = cli::EndReason::interrupted;
  std::ostringstream err;
  EXPECT_EQ(cli::report_end(err, end, place("step 400")), cli::kExitInterrupted);
  EXPECT_NE(err.str().find("the run was interrupted at step 420; continue with --restart out/checkpoint.grit"),
            std::string::npos)
      << err.str();
}

TEST(RunEnd, ANaturalEndExitsWithZeroAndSaysNothing) {
  for (const cli::EndReason reason : {cli::EndReason::time, cli::EndReason::after_contact, cli::EndReason::max_time}) {
    cli::LoopEnd end;
    end.end_reason = reason;
    std::ostringstream err;
    EXPECT_EQ(cli::report_end(err, end, place("")), 0);
    EXPECT_TRUE(err.str().empty());
  }
}

// The crater's reference follows the particles by id: after particles are removed and the rest
// reordered, each still gets its own undeformed position; an id the lattice never had is an error.
TEST(RunEnd, TheOriginalLatticeFollowsParticlesById) {
  const sph::Particles<2> undeformed =
      sph::lattice_block<2>(sph::Vec<2>::Zero(), sph::Vec<2>(4e-4, 3e-4), 1e-4, 2700.0);
  const cli::OriginalLattice<2> original(undeformed);
  sph::Particles<2> now = undeformed;
  std::vector<bool> keep(now.size(), true);
  keep[1] = keep[5] = false;
  now.keep_only(keep);
  std::reverse(now.id.begin(), now.id.end());  // the positions now belong to other ids
  const sph::Array<sph::Vec<2>> x0 = original.of(now);
  ASSERT_EQ(x0.size(), now.size());
  for (std::size_t i = 0; i < now.size(); ++i) EXPECT_EQ(x0[i], undeformed.position[now.id[i]]) << i;
  now.id[0] = static_cast<std::uint32_t>(undeformed.size());
  EXPECT_THROW(original.of(now), std::logic_error);
}
