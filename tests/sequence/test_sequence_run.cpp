// Sequences end to end on a small 2D target (tests/sequence/small_sequence.toml, 600 particles,
// about 0.8 s an impact): mass is conserved exactly in particles and to round-off in kg; erosion
// accumulates; the damaged target is really carried into the next impact; two impacts at one spot
// dig deeper than one, the second launched above the first's lip; a sequence interrupted in the
// middle and restarted ends with the uninterrupted table; the outputs read back; the plot script runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <thread>

#include "cli/commands.hpp"
#include "cli/scene/scene.hpp"
#include "cli/sequence/launch.hpp"
#include "tests/support/h5_read.hpp"
#include "tests/support/python.hpp"
#include "tests/support/files.hpp"

namespace grit::cli {
namespace {

namespace fs = std::filesystem;
using output::testing::H5Reader;

const fs::path scene_file = GRIT_SEQUENCE_SCENE;

fs::path fresh(const std::string& name) { return grit::testing::fresh_directory("sequence", name); }

RunResult run(const fs::path& out, std::vector<std::string> overrides = {}, const fs::path& scene = scene_file) {
  RunOptions o;
  o.scene = scene;
  o.out = out;
  o.overrides = std::move(overrides);
  return run_scene_result(o, true);
}

// A column of sequence.h5 (integers and reals alike, as doubles).
std::vector<double> column(const fs::path& out, const std::string& name) {
  return H5Reader(out / "sequence.h5").doubles("/" + name);
}

// The CSV as rows of header -> text.
std::vector<std::map<std::string, std::string>> csv_rows(const fs::path& file) {
  std::istringstream in(grit::testing::read_text(file));
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream s(l);
    std::string field;
    while (std::getline(s, field, ',')) out.push_back(field);
    return out;
  };
  std::getline(in, line);
  const auto header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const auto fields = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

// ---- one three-impact sequence ----

TEST(Sequence, MassIsConservedAndErosionOnlyAccumulates) {
  const fs::path out = fresh("mass");
  const RunResult r = run(out);
  ASSERT_EQ(r.exit_code, 0);
  ASSERT_TRUE(r.summary.sequence.has_value());
  const SequenceTotals& t = *r.summary.sequence;
  EXPECT_EQ(t.impacts_planned, 3u);
  EXPECT_EQ(t.impacts_done, 3u);
  EXPECT_EQ(t.initial_particles, 600u);
  const auto eroded = column(out, "eroded_mass"), cumulative = column(out, "cumulative_eroded_mass");
  const auto eroded_n = column(out, "eroded_particles"), cumulative_n = column(out, "cumulative_eroded_particles");
  const auto mass = column(out, "target_mass"), particles = column(out, "target_particles");
  ASSERT_EQ(cumulative.size(), 3u);
  // The scene detaches material (its speed was chosen so): the checks below are not vacuous.
  EXPECT_GT(cumulative_n.back(), 0.0);
  double previous = 0.0, previous_n = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    // Particles are counted exactly: those left plus those removed are those there were.
    EXPECT_EQ(particles[k] + cumulative_n[k], 600.0) << k;
    EXPECT_EQ(cumulative_n[k], previous_n + eroded_n[k]) << k;
    // The cumulative mass is the running sum of the impacts' (the same additions, in order), so it
    // never decreases; the balance with the target's mass holds to the round-off of summing 600
    // particle masses one by one: |error| <= 600 eps (1 + ...) x the total, below 1e-13 relative.
    EXPECT_EQ(cumulative[k], previous + eroded[k]) << k;
    EXPECT_GE(cumulative[k], previous) << k;
    EXPECT_NEAR(mass[k] + cumulative[k], t.initial_target_mass, 1e-13 * t.initial_target_mass) << k;
    previous = cumulative[k], previous_n = cumulative_n[k];
  }
  // summary.json: the sequence's totals; eroded_mass is the cumulative one.
  EXPECT_EQ(t.eroded_mass, cumulative.back());
  EXPECT_EQ(t.eroded_particles, static_cast<std::size_t>(cumulative_n.back()));
  EXPECT_EQ(t.target_mass, mass.back());
  EXPECT_EQ(r.summary.eroded_mass, cumulative.back());
  EXPECT_EQ(r.summary.particles, static_cast<std::size_t>(particles.back()));
  const Summary back = read_summary(out / "summary.json");
  ASSERT_TRUE(back.sequence.has_value());
  EXPECT_EQ(back.sequence->eroded_mass, t.eroded_mass);
  EXPECT_EQ(back.sequence->impacts_done, 3u);
  const auto steps = column(out, "steps"), end_time = column(out, "end_time");
  EXPECT_EQ(static_cast<double>(r.summary.steps), steps[0] + steps[1] + steps[2]);
  EXPECT_EQ(r.summary.simulated_time, end_time.back());
  // The coolest particle: the summary's is the lowest of the impacts' rows, at that row's particle and
  // time; the time series, sampled every 10 steps, never goes below it (the target checks every step).
  const auto lowest = column(out, "lowest_specific_internal_energy"), coolest_id = column(out, "coolest_particle"),
             coolest_time = column(out, "coolest_time");
  ASSERT_TRUE(r.summary.coolest.has_value());
  const std::size_t k_min = static_cast<std::size_t>(std::min_element(lowest.begin(), lowest.end()) - lowest.begin());
  EXPECT_EQ(r.summary.coolest->specific_internal_energy, lowest[k_min]);
  EXPECT_EQ(static_cast<double>(r.summary.coolest->id), coolest_id[k_min]);
  EXPECT_EQ(r.summary.coolest->time, coolest_time[k_min]);
  EXPECT_LE(coolest_time[k_min], end_time[k_min]);
  EXPECT_GE(coolest_time[k_min], k_min == 0 ? 0.0 : end_time[k_min - 1]);

  // result.h5: one history; the frames lose the removed particles, the time series name the impact.
  const H5Reader h5(out / "result.h5");
  double last = -1.0;
  std::size_t count = std::numeric_limits<std::size_t>::max();
  for (const std::string& name : h5.links("/frames")) {
    const double time = h5.double_attribute("/frames/" + name, "time");
    const auto n = static_cast<std::size_t>(h5.int_attribute("/frames/" + name, "particle_count"));
    EXPECT_GE(time, last);
    EXPECT_LE(n, count);
    last = time, count = n;
  }
  EXPECT_EQ(last, end_time.back());
  EXPECT_EQ(count, 600u - static_cast<std::size_t>(cumulative_n[1]));  // the last impact's, before its removal
  const auto impact = h5.doubles("/time_series/sequence/impact");
  EXPECT_EQ(impact.front(), 1.0);
  EXPECT_EQ(impact.back(), 3.0);
  EXPECT_EQ(h5.int_attribute("/", "sequence_impacts"), 3);
  const auto sampled = h5.doubles("/time_series/target/lowest_specific_internal_energy");
  EXPECT_GE(*std::min_element(sampled.begin(), sampled.end()), r.summary.coolest->specific_internal_energy);
  // sequence.h5: the surface before and after each impact, on the undeformed target's bins.
  const H5Reader table(out / "sequence.h5");
  const auto dims = table.dims("/profiles/surface");
  ASSERT_EQ(dims.size(), 2u);
  EXPECT_EQ(dims[0], 4u);
  EXPECT_EQ(dims[1], table.dims("/profiles/x")[0]);
  EXPECT_EQ(table.string_attribute("/", "format"), "grit-sequence");
  // Row 0 is the flat top layer (its particle centres); a bin past the last column holds none (NaN).
  const auto surface = table.doubles("/profiles/surface");
  std::size_t filled = 0;
  for (std::size_t j = 0; j < dims[1]; ++j)
    if (!std::isnan(surface[j])) {
      EXPECT_EQ(surface[j], table.double_attribute("/", "original_surface_m"));
      ++filled;
    }
  EXPECT_EQ(filled, 40u);  // 4 mm at dx = 100 um
  fs::remove_all(out);
}

// Plastic strain and damage only grow, particle by particle. A target rebuilt fresh for impact 2
// would start it at zero, so every particle strained by impact 1 and untouched so far by impact 2
// would fail the comparison below.
TEST(Sequence, TheDamagedTargetIsCarriedIntoTheNextImpact) {
  const fs::path out = fresh("carried");
  ASSERT_EQ(run(out, {"output.fields=[\"position\", \"plastic_strain\", \"damage\", \"id\"]"}).exit_code, 0);
  const double end_1 = column(out, "end_time")[0];
  const H5Reader h5(out / "result.h5");
  std::string last_of_1, first_of_2;
  for (const std::string& name : h5.links("/frames")) {
    const double time = h5.double_attribute("/frames/" + name, "time");
    if (time <= end_1) last_of_1 = name;
    else if (first_of_2.empty()) first_of_2 = name;
  }
  ASSERT_FALSE(last_of_1.empty());
  ASSERT_FALSE(first_of_2.empty());
  EXPECT_EQ(h5.double_attribute("/frames/" + last_of_1, "time"), end_1);
  auto by_id = [&](const std::string& frame, const std::string& field) {
    const auto id = h5.doubles("/frames/" + frame + "/id"), value = h5.doubles("/frames/" + frame + "/" + field);
    std::map<long, double> m;
    for (std::size_t i = 0; i < id.size(); ++i) m[static_cast<long>(id[i])] = value[i];
    return m;
  };
  const auto strain_1 = by_id(last_of_1, "plastic_strain"), strain_2 = by_id(first_of_2, "plastic_strain");
  const auto damage_1 = by_id(last_of_1, "damage"), damage_2 = by_id(first_of_2, "damage");
  std::size_t strained = 0;
  for (const auto& [id, eps] : strain_2) {
    ASSERT_TRUE(strain_1.count(id));  // no particle appears: impact 2 holds a subset of impact 1's
    EXPECT_GE(eps, strain_1.at(id)) << "particle " << id;
    EXPECT_GE(damage_2.at(id), damage_1.at(id)) << "particle " << id;
    if (strain_1.at(id) > 0.0) ++strained;
  }
  EXPECT_GT(strained, 20u);
  fs::remove_all(out);
}

// Two identical impacts at one spot: a square corner down, at 90 deg. A target reset between them
// would give two identical rows; carried, the second digs on into the first's crater. Its floor
// can rise only by elastic springback, at most (yield / E) x the target's depth ~ (324 MPa / 69 GPa)
// x 1.5 mm ~ 7 um, while the second impact does as much plastic work as the first: the crater
// must come out deeper and larger. And the second impact starts `gap` above the deformed surface:
// its launch height, computed again from the first impact's last frame, is the one it used, and
// the highest point under it at launch is the first impact's lip.
TEST(Sequence, TwoImpactsAtOneSpotDigDeeperAndTheSecondStartsAboveTheLip) {
  const fs::path out = fresh("same-spot");
  const std::vector<std::string> same = {"sequence.impacts=2",          "sequence.x=[0.0, 0.0]",
                                         "sequence.theta_deg=[45.0, 45.0]", "impactor.0.impact_angle_deg=90",
                                         "impactor.0.speed=100",        "end.time=4e-6",
                                         "output.fields=[\"position\"]"};
  // x and theta listed instead of drawn: the test scene without its ranges (paths made absolute).
  std::string text = grit::testing::read_text(scene_file);
  for (const char* key : {"x_range", "theta_deg_range"}) {
    const auto at = text.find(std::string(key) + " =");
    text.erase(at, text.find('\n', at) - at + 1);
  }
  for (auto at = text.find("../../cases"); at != std::string::npos; at = text.find("../../cases"))
    text.replace(at, std::string("../../cases").size(), GRIT_SOURCE_DIR "/cases");
  const fs::path scene = fresh("same-spot-scene").string() + ".toml";
  std::ofstream(scene) << text;
  const RunResult r = run(out, same, scene);
  ASSERT_EQ(r.exit_code, 0);
  const auto depth = column(out, "crater_depth"), area = column(out, "crater_area"), work = column(out, "plastic_work");
  const auto lip = column(out, "crater_lip_height"), surface_y = column(out, "surface_y");
  const auto launch_y = column(out, "launch_y"), eroded = column(out, "eroded_particles");
  EXPECT_GT(depth[1], depth[0]);
  EXPECT_GT(area[1], area[0]);
  EXPECT_GT(work[1], 0.5 * work[0]);
  // The lip (the highest particle, dx/2 below the top of its column) lies under the 1.35 mm wide
  // diagonal of the square: the launch is measured above it.
  const scene::Scene sc = scene::load_scene(scene, same);
  EXPECT_NEAR(surface_y[0], sc.target.top(), 1e-15);
  EXPECT_NEAR(surface_y[1], sc.target.top() + lip[0], 1e-15);
  // Recompute the second launch from the last frame of the first impact (nothing was detached, so
  // the carried target is that frame).
  ASSERT_EQ(eroded[0], 0.0);
  const double end_1 = column(out, "end_time")[0];
  const H5Reader h5(out / "result.h5");
  std::vector<double> x;
  for (const std::string& name : h5.links("/frames"))
    if (h5.double_attribute("/frames/" + name, "time") == end_1) x = h5.doubles("/frames/" + name + "/position");
  ASSERT_FALSE(x.empty());
  sph::Particles<2> p;
  for (std::size_t i = 0; i + 1 < x.size(); i += 2) p.add(sph::Vec<2>(x[i], x[i + 1]), sph::Vec<2>::Zero(), 1.0, 1.0);
  const Launch l = launch_height<2>(*sc.impactors[0].shape, sc.sequence->impacts[1].orientation, 0.0, 0.0, p,
                                    sc.target.resolution, *sc.impactors[0].gap);
  EXPECT_EQ(l.centre_y, launch_y[1]);
  EXPECT_EQ(l.surface_y, surface_y[1]);
  fs::remove(scene);
  fs::remove_all(out);
}

// ---- interrupted and restarted ----

TEST(SequenceRestart, InterruptedInTheMiddleEndsWithTheUninterruptedTable) {
  const fs::path straight = fresh("straight"), halves = fresh("halves");
  ASSERT_EQ(run(straight).exit_code, 0);

  // Ctrl-C 20 ms after impact 1 is in the table (polled every ms): the stop lands inside impact 2,
  // which takes some 0.4 s on 2 cores and far more than 20 ms on any machine this suite runs on.
  // SIGINT is ignored outside the run, so a late one cannot end the test.
  auto previous = std::signal(SIGINT, SIG_IGN);
  std::atomic<bool> running{true};
  std::thread watcher([&] {
    while (running) {
      if (csv_rows(halves / "sequence.csv").size() >= 1) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        std::raise(SIGINT);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  const RunResult stopped = run(halves);
  running = false;
  watcher.join();
  std::signal(SIGINT, previous);
  ASSERT_EQ(stopped.exit_code, 130);
  EXPECT_EQ(stopped.summary.end_reason, "interrupted");
  ASSERT_TRUE(stopped.summary.sequence.has_value());
  EXPECT_GE(stopped.summary.sequence->impacts_done, 1u);
  EXPECT_LT(stopped.summary.sequence->impacts_done, 3u);
  // Everything written so far reads back.
  EXPECT_EQ(read_summary(halves / "summary.json").end_reason, "interrupted");
  EXPECT_EQ(csv_rows(halves / "sequence.csv").size(), stopped.summary.sequence->impacts_done);
  EXPECT_GT(H5Reader(halves / "result.h5").links("/frames").size(), 0u);

  RunOptions again;
  again.scene = scene_file;
  again.out = halves;
  again.restart = halves / "checkpoint.grit";
  const auto resumed_at = std::chrono::steady_clock::now();
  const RunResult resumed = run_scene_result(again, true);
  const double resumed_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - resumed_at).count();
  ASSERT_EQ(resumed.exit_code, 0);
  const auto a = csv_rows(straight / "sequence.csv"), b = csv_rows(halves / "sequence.csv");
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k)
    for (const auto& [name, value] : a[k])
      if (name != "wall_time [s]") {
        EXPECT_EQ(value, b[k].at(name)) << "impact " << k + 1 << ", " << name;
      }
  const Summary whole = read_summary(straight / "summary.json");
  EXPECT_EQ(resumed.summary.steps, whole.steps);
  // The resting steps and the wall time count the whole sequence across the restart: every resting
  // step of the uninterrupted run but the one the restore re-checks in full (if it stopped in flight);
  // the time to the stop, which the checkpoint carries, plus the resumed process's stepping: more
  // than that process took in all.
  EXPECT_GT(whole.resting_steps, 0) << "the first impactor flies a gap over a target at rest";
  EXPECT_GE(resumed.summary.resting_steps, whole.resting_steps - 1);
  EXPECT_LE(resumed.summary.resting_steps, whole.resting_steps);
  EXPECT_GT(resumed.summary.wall_time, resumed_seconds);

  // The sequence is complete: its last checkpoint says so.
  try {
    run_scene_result(again, true);
    ADD_FAILURE() << "a complete sequence was continued";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("the sequence is complete (3 impacts): nothing to continue"), std::string::npos)
        << e.what();
  }
  // A single run's checkpoint is refused.
  RunOptions single;
  single.scene = GRIT_SOURCE_DIR "/tests/cli/small_impact.toml";
  single.out = fresh("single");
  single.overrides = {"end.time=0.5e-6"};
  ASSERT_EQ(run_scene_result(single, true).exit_code, 0);
  again.restart = single.out / "checkpoint.grit";
  EXPECT_THROW(run_scene_result(again, true), std::runtime_error);
  fs::remove_all(straight);
  fs::remove_all(halves);
  fs::remove_all(single.out);
}

TEST(Sequence, PlotScriptDrawsErosionAndProfiles) {
  if (!output::testing::python_has("h5py, matplotlib, numpy")) GTEST_SKIP() << "no h5py/matplotlib";
  const fs::path out = fresh("plot");
  ASSERT_EQ(run(out, {"sequence.impacts=2", "sequence.seed=3"}).exit_code, 0);
  std::string output;
  const int status = output::testing::run_command(std::string(output::testing::system_python) + " " + GRIT_SOURCE_DIR +
                                                      "/scripts/plot_sequence.py " + out.string(),
                                                  output);
  EXPECT_EQ(status, 0) << output;
  for (const char* png : {"sequence_erosion.png", "sequence_profiles.png", "sequence_rebound.png"}) {
    std::ifstream in(out / "plots" / png, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << png << "\n" << output;
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace grit::cli
