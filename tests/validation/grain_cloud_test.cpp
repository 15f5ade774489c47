// The grain-cloud case (cases/grain_cloud_2d.toml), coarse, in the fast set: three grains in flight,
// two of which collide in the air through the rigid engine. Checked: it runs to its end without
// diverging, the collision took energy (collision_loss, under the 1 - e^2 = 75% of the pair's
// kinetic energy that a head-on impact would take), the budget closes, the two colliders come
// apart (each leaves with its x-velocity reversed: they flew at each other at +-40 m/s), the blow
// spins the struck square, and every grain reaches the plate.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "cli/commands.hpp"

namespace {

namespace fs = std::filesystem;

TEST(GrainCloud, TwoGrainsCollideInTheAirAndComeApart) {
  grit::cli::RunOptions o;
  o.scene = fs::path(GRIT_CASES_DIR) / "grain_cloud_2d.toml";
  o.out = fs::temp_directory_path() / ("grit-grain-cloud-" + std::to_string(::getpid()));
  // dx 250 um (the case: 100 um), to 45 us: the last grain has left the plate by 41 us.
  o.overrides = {"target.resolution=250e-6", "end.time=45e-6", "output.fields=[\"position\"]",
                 "output.interval=40e-6"};
  const grit::cli::RunResult r = grit::cli::run_scene_result(o, true);
  fs::remove_all(o.out);
  ASSERT_EQ(r.exit_code, 0) << r.summary.failure;
  const grit::cli::Summary& s = r.summary;
  EXPECT_EQ(s.end_reason, "end.time");
  ASSERT_EQ(s.impactors.size(), 3u);
  const auto& a = s.impactors[0];
  const auto& b = s.impactors[1];
  const double pair_kinetic = 0.5 * a.mass * a.initial_velocity.squaredNorm() + 0.5 * b.mass * b.initial_velocity.squaredNorm();
  std::printf("  collision loss %.4g J/m of the pair's %.4g; A (%.4g, %.4g) m/s, %.4g rad/s; B (%.4g, %.4g) m/s; "
              "balance error %.3g J/m\n",
              s.energy.collision_loss, pair_kinetic, a.rebound_velocity.x(), a.rebound_velocity.y(),
              a.angular_velocity.z(), b.rebound_velocity.x(), b.rebound_velocity.y(), s.energy.balance_error());
  EXPECT_GT(s.energy.collision_loss, 0.0);
  // The normal relative motion of the pair carries less than all of its kinetic energy.
  EXPECT_LT(s.energy.collision_loss, 0.75 * pair_kinetic);
  EXPECT_NEAR(s.energy.balance_error(), 0.0, 1e-9 * s.energy.initial_total);
  EXPECT_LT(a.rebound_velocity.x(), 0.0) << "A flew at +40 m/s towards B";
  EXPECT_GT(b.rebound_velocity.x(), 0.0) << "B flew at -40 m/s towards A";
  EXPECT_GT(std::abs(a.angular_velocity.z()), 1000.0) << "B's tip struck A off its centre";
  EXPECT_GT(s.energy.plastic_work, 0.0);
  for (const auto& grain : s.impactors) EXPECT_GT(grain.rebound_velocity.y(), 0.0) << grain.name << " rebounds from the plate";
}

}  // namespace
