#pragma once
// The verification cases of docs/verification-cases.md run through the scene loader and the coupled
// world, and what each must show: the rubber rings bounce apart whole; the Taylor bar shortens,
// spreads at its foot, stays out of the wall and gains no energy. Used coarse by
// test_verification_cases.cpp (fast) and at the shipped resolution by
// test_verification_cases_long.cpp (label long).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "cli/compare/reference_table.hpp"
#include "cli/scene/scene.hpp"
#include "cli/scene/target_builder.hpp"
#include "cli/scene/world_builder.hpp"
#include "coupling/world.hpp"
#include "sph/erosion.hpp"
#include "sph/target_extent.hpp"

namespace grit::verification {


template <int D>
inline bool finite(const sph::Particles<D>& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.position[i].allFinite() || !p.velocity[i].allFinite() || !std::isfinite(p.pressure[i])) return false;
  return true;
}

// The particles of one body as a target of their own: connected iff find_erosion erodes none.
inline sph::Particles<2> body_particles(const sph::Particles<2>& p, std::size_t first, std::size_t end) {
  sph::Particles<2> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.id[i] >= first && p.id[i] < end) out.add(p.position[i], p.velocity[i], p.mass[i], p.density[i]);
  return out;
}

struct RingsRun {
  double closest = 0.0, final_distance = 0.0, initial_distance = 0.0;  // between the rings' centres, m
  double momentum_error = 0.0;  // |P(t) - P(0)| / (M v0), largest over the run
  double energy_error = 0.0;    // |balance error| / E0, largest over the run
  bool finite = true;
  std::vector<std::size_t> disconnected;  // per ring: particles not linked to its largest cluster
  bool rings_apart = false;               // no link between the rings at the end
  double rebound_speed = 0.0, initial_speed = 0.0;  // of ring 0, m/s
};

inline RingsRun run_rings(std::vector<std::string> overrides) {
  const scene::Scene sc = scene::load_scene(std::string(GRIT_CASES_DIR) + "/rubber_rings_2d.toml", overrides);
  const auto built = scene::build_world<2>(sc);  // as grit run builds it
  coupling::World<2>& world = *built;
  const auto& p = world.target().particles();
  const std::vector<std::size_t>& sizes = sc.target.body_particles;
  auto distance = [&] {
    const auto b = sph::body_motion(p, sizes);
    return (b[1].centre_of_mass - b[0].centre_of_mass).norm();
  };
  RingsRun r;
  r.initial_distance = r.closest = distance();
  r.initial_speed = sc.target.bodies[0].velocity.norm();
  const double scale = world.target().mass() * r.initial_speed;
  const Eigen::Vector3d p0 = world.total_momentum();
  const double e0 = world.energy().initial_total;
  while (world.time() < *sc.end.time) {
    world.step();
    r.closest = std::min(r.closest, distance());
    r.momentum_error = std::max(r.momentum_error, (world.total_momentum() - p0).norm() / scale);
    r.energy_error = std::max(r.energy_error, std::abs(world.energy().balance_error()) / e0);
  }
  r.finite = finite(p);
  r.final_distance = distance();
  r.rebound_speed = sph::body_motion(p, sizes)[0].velocity.norm();
  const double link = 1.5 * sc.target.resolution;
  r.disconnected.push_back(sph::find_erosion(body_particles(p, 0, sizes[0]), link).eroded_particles);
  r.disconnected.push_back(sph::find_erosion(body_particles(p, sizes[0], p.size()), link).eroded_particles);
  // Apart: as one target without body sizes, the largest cluster is one ring, the other is "eroded".
  r.rings_apart = sph::find_erosion(p, link).eroded_particles == sizes[1];
  return r;
}

inline void expect_rings_bounce_apart_whole(const RingsRun& r, double gap_closed) {
  EXPECT_TRUE(r.finite);
  // Approach: the centres come closer than at the start by the gap (2 mm) and more (the rings
  // flatten against each other); then they recede past where they started.
  EXPECT_LT(r.closest, r.initial_distance - gap_closed);
  EXPECT_GT(r.final_distance, r.initial_distance);
  // Pair forces are antisymmetric and there is nothing else: momentum stays zero to round-off
  // (1e-12 of M v0 over a few thousand steps of sums of ~1e3 terms of 1e-16 relative error).
  EXPECT_LT(r.momentum_error, 1e-12);
  // The budget is exact bookkeeping (kinetic + internal): round-off only.
  EXPECT_LT(r.energy_error, 1e-9);
  ASSERT_EQ(r.disconnected.size(), 2u);
  EXPECT_EQ(r.disconnected[0], 0u) << "ring 0 broke up";
  EXPECT_EQ(r.disconnected[1], 0u) << "ring 1 broke up";
  EXPECT_TRUE(r.rings_apart) << "the rings still stick together";
  // They rebound, slower than they came (the artificial viscosity takes energy, and each ring keeps
  // some as vibration), but not merely drift apart.
  EXPECT_LT(r.rebound_speed, r.initial_speed);
  EXPECT_GT(r.rebound_speed, 0.3 * r.initial_speed);
}

struct TaylorRun {
  double length0 = 0.0, diameter0 = 0.0, dx = 0.0;
  std::size_t particles = 0;
  sph::TargetExtent extent;
  double lowest = 1.0;             // lowest particle centre over the run, m (the wall face is y = 0)
  double energy_growth = 0.0;      // largest mechanical + springs - initial, J
  double peak_spring = 0.0;        // largest energy in the penalty springs, J
  double balance_error = 0.0;      // largest |balance error| / initial
  double initial_energy = 0.0;     // J
  bool kinematic_wall = false;     // contact.law = "kinematic"
  double final_speed = 0.0;        // of the bar's centre of mass, m/s
  double time = 0.0;               // s reached
  bool finite = true;
};

// scene: a Taylor scene of cases/ (the copper bar by default).
inline TaylorRun run_taylor(std::vector<std::string> overrides, const std::string& scene = "taylor_bar_copper_3d.toml") {
  const scene::Scene sc = scene::load_scene(std::string(GRIT_CASES_DIR) + "/" + scene, overrides);
  const auto built = scene::build_world<3>(sc);  // as grit run builds it
  coupling::World<3>& world = *built;
  const auto& p = world.target().particles();
  TaylorRun r;
  r.dx = sc.target.resolution;
  r.length0 = sc.target.bodies[0].length;
  r.diameter0 = 2 * sc.target.bodies[0].radius;
  const double e0 = world.energy().initial_total;
  r.initial_energy = e0;
  r.kinematic_wall = sc.contact.law == coupling::ContactLaw::kinematic;
  while (world.time() < *sc.end.time) {
    world.step();
    for (const auto& x : p.position) r.lowest = std::min(r.lowest, x.y());
    const coupling::EnergyBudget e = world.energy();
    r.energy_growth = std::max(r.energy_growth, e.mechanical() + e.contact_spring - e0);
    r.peak_spring = std::max(r.peak_spring, e.contact_spring);
    r.balance_error = std::max(r.balance_error, std::abs(e.balance_error()) / e0);
  }
  r.finite = finite(p);
  r.time = world.time();
  r.particles = p.size();
  const sph::Erosion erosion = sph::find_erosion(p, 1.5 * r.dx, sc.target.body_particles);
  r.extent = sph::target_extent(p, erosion.attached, r.dx, 1, false, 2 * r.dx);
  r.final_speed = sph::body_motion(p, sc.target.body_particles)[0].velocity.norm();
  return r;
}

// A row of a reference table of cases/reference/ (its value in the table's unit).
// case_name: the table's case, or empty for the first row of the quantity (a table of one case).
inline double reference_value(const std::string& table, const std::string& quantity, const std::string& case_name = "") {
  const compare::ReferenceTable t = compare::read_reference_table(std::string(GRIT_CASES_DIR) + "/reference/" + table);
  for (const compare::ReferenceRow& row : t.rows)
    if (row.quantity->name == quantity && (case_name.empty() || row.case_name == case_name)) return row.value;
  ADD_FAILURE() << table << " has no row " << quantity << (case_name.empty() ? "" : " of case " + case_name);
  return std::numeric_limits<double>::quiet_NaN();
}

// impact_speed: m/s, for the bound on how far the far end can have come down.
inline void expect_taylor_bar(const TaylorRun& r, double impact_speed = 190.0) {
  EXPECT_TRUE(r.finite);
  EXPECT_EQ(r.extent.particles, r.particles) << "debris broke off the bar";
  // Shorter, with its far end (at L0 at t = 0) lowered by less than 190 m/s could take it.
  EXPECT_LT(r.extent.size().y(), r.length0 - 2 * r.dx);
  EXPECT_GT(r.extent.upper.y(), r.length0 - impact_speed * r.time);
  // Wider at the foot by more than one lattice spacing on each side.
  EXPECT_GT(2 * r.extent.end_radius, r.diameter0 + 2 * r.dx);
  if (r.kinematic_wall) {
    // The kinematic wall lands every particle on the contact distance 0.5 dx and never lets it deeper
    // (round-off of the positions); it has no spring and only takes energy.
    EXPECT_GE(r.lowest, 0.5 * r.dx * (1.0 - 1e-12));
    EXPECT_EQ(r.peak_spring, 0.0);
    EXPECT_LE(r.energy_growth, 1e-12 * r.initial_energy);
  } else {
    // The penalty keeps the particle centres above the wall: the contact force per particle k delta
    // with k = 0.5 rho c^2 dx must carry the impact pressure rho (C0 + S v) v = 7.2 GPa over dx^2, an
    // overlap delta = 2 p dx / (rho c^2) = 0.08 dx of the contact distance 0.5 dx; with a factor 3 for
    // the SPH pressure peak, the centres stay above 0.5 dx - 0.25 dx.
    EXPECT_GT(r.lowest, 0.25 * r.dx);
    // The energy may only shrink, up to the mismatch between the half-step kinetic energy and the
    // springs' energy at the positions, at most omega dt / 2 <= 0.1 of the energy in the springs
    // (see FixedImpactor in the coupling tests).
    EXPECT_LT(r.energy_growth, 0.1 * r.peak_spring);
  }
  EXPECT_LT(r.balance_error, 1e-9);
}

}  // namespace grit::verification
