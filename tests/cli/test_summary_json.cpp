// summary.json is written and read through one member list (cli/summary_json.cpp): a summary with
// every member set to its own value survives write -> read -> write byte for byte, in 2D and in 3D,
// with and without the optional parts (failure, crater, target extent, bodies, sequence, coolest particle). A member
// the reader skipped would come back at its default and change the second file.
#include <gtest/gtest.h>

#include <cmath>

#include "cli/summary.hpp"
#include "tests/support/files.hpp"

using namespace grit;

namespace {

// Distinct values everywhere: a member read into the wrong place, or not at all, shows.
cli::Summary filled(int dimension, bool hit, bool moves, bool sequence) {
  double v = 0.125;
  auto next = [&] { return v += 1.0; };
  cli::Summary s;
  s.scene = "cases/x.toml";
  s.scene_hash = "0123456789abcdef";
  s.title = "a title with \"quotes\"";
  s.rigid_backend = "ode";
  s.end_reason = "error";
  s.failure = "particle 3: density ratio";
  s.dimension = dimension;
  s.active_effects = {"elasticity", "plasticity"};
  s.material = "al6061_t6";
  s.resolution = next();
  s.overrides = {"a=1", "b=2"};
  s.particles = 1234;
  s.steps = 567;
  s.resting_steps = 89;
  s.simulated_time = next();
  s.wall_time = next();
  for (int k = 0; k < 2; ++k) {
    cli::ImpactorSummary m;
    m.name = "impactor " + std::to_string(k);
    m.shape_file = "shapes/square.xy";
    m.initial_velocity = {next(), next(), next()};
    m.rebound_velocity = {next(), next(), next()};
    m.angular_velocity = {next(), next(), next()};
    m.rebound_speed = next(), m.rebound_angle_deg = next(), m.restitution = next(), m.kinetic_energy = next();
    m.speed = next(), m.impact_angle_deg = next(), m.theta_deg = next();
    m.fixed = k == 1;
    m.mass = m.fixed ? std::numeric_limits<double>::infinity() : next();
    s.impactors.push_back(m);
  }
  s.target_hit = hit, s.target_moves = moves;
  if (hit) {
    s.crater.depth = next(), s.crater.length = next(), s.crater.lip_height = next(), s.crater.area = next();
    s.crater.volume = dimension == 3 ? next() : s.crater.area;
    s.eroded_mass = next();
    s.eroded_particles = 42;
  }
  if (moves) {
    s.extent.lower = {next(), next(), next()};
    s.extent.upper = {next(), next(), next()};
    s.extent.axis = 2, s.extent.upper_end = false, s.extent.band = next(), s.extent.end_radius = next();
    s.extent.max_radius = next();
    s.extent.particles = 77;
    s.bodies.push_back({11, next(), {next(), next(), next()}, {next(), next(), next()}});
  }
  s.energy.initial_total = next();
  for (const auto& l : coupling::EnergyBudget::lines) s.energy.*l.value = next();
  for (const auto& l : sph::TargetEnergy::lines) s.energy.target.*l.value = next();
  if (sequence) s.coolest = sph::CoolestParticle{-next(), 4321, next()};  // present in some cases only
  s.stage_seconds = {{"momentum", next()}, {"neighbour_search", next()}};
  if (sequence) s.sequence = cli::SequenceTotals{5, 3, next(), next(), 900, 880, next(), 20, next()};
  return s;
}

}  // namespace

TEST(SummaryJson, EveryMemberSurvivesWriteReadWriteByteForByte) {
  const auto dir = grit::testing::fresh_directory("SummaryJson", "round-trip", true);
  struct Case {
    int dimension;
    bool hit, moves, sequence;
  };
  for (const Case c : {Case{2, true, false, true}, Case{3, true, true, false}, Case{3, false, true, false},
                       Case{2, false, false, false}}) {
    SCOPED_TRACE(std::to_string(c.dimension) + "D hit " + std::to_string(c.hit) + " moves " + std::to_string(c.moves));
    const cli::Summary s = filled(c.dimension, c.hit, c.moves, c.sequence);
    cli::write_summary(dir / "a.json", s);
    const cli::Summary r = cli::read_summary(dir / "a.json");
    cli::write_summary(dir / "b.json", r);
    EXPECT_EQ(grit::testing::read_text(dir / "b.json"), grit::testing::read_text(dir / "a.json"));
    // A few members by value, the derived ones' sources and what the reader completes.
    EXPECT_EQ(r.failure, s.failure);
    EXPECT_EQ(r.target_hit, c.hit);
    EXPECT_EQ(r.target_moves, c.moves);
    EXPECT_EQ(r.bodies.size(), s.bodies.size());
    EXPECT_EQ(r.sequence.has_value(), c.sequence);
    ASSERT_EQ(r.coolest.has_value(), c.sequence);  // absent in files from before it: absent after reading
    if (r.coolest) {
      EXPECT_EQ(r.coolest->specific_internal_energy, s.coolest->specific_internal_energy);
      EXPECT_EQ(r.coolest->id, 4321u);
      EXPECT_EQ(r.coolest->time, s.coolest->time);
    }
    EXPECT_TRUE(std::isinf(r.impactors[1].mass));
    EXPECT_EQ(r.extent.axis, s.extent.axis);
    EXPECT_EQ(r.extent.upper_end, s.extent.upper_end);
    EXPECT_EQ(r.energy.target.plastic_work, s.energy.target.plastic_work);
    EXPECT_EQ(r.resting_steps, s.resting_steps);
    // The rate counts the steps that stepped the target (a resting one does no SPH work).
    EXPECT_DOUBLE_EQ(cli::particle_steps_per_second(r), 1234.0 * (567 - 89) / s.wall_time);
    if (c.hit) EXPECT_EQ(r.crater.volume, s.crater.volume);
    else EXPECT_TRUE(std::isnan(r.crater.depth));
  }
  std::filesystem::remove_all(dir);
}

// A bad choice is named with what is accepted.
TEST(SummaryJson, AnUnknownEndAxisIsNamedWithTheAcceptedOnes) {
  const auto dir = grit::testing::fresh_directory("SummaryJson", "bad-axis", true);
  cli::write_summary(dir / "a.json", filled(3, false, true, false));
  std::string text = grit::testing::read_text(dir / "a.json");
  text.replace(text.find("\"end_axis\": \"z\""), 15, "\"end_axis\": \"w\"");
  try {
    cli::parse_summary(text, "summary.json");
    FAIL() << "accepted end_axis w";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("target_extent.end_axis"), std::string::npos) << what;
    EXPECT_NE(what.find("\"x\", \"y\" or \"z\""), std::string::npos) << what;
  }
  std::filesystem::remove_all(dir);
}
