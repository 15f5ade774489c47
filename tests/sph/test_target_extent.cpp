// The outline of a deformed target (length, width at its end face) and the motion of its bodies,
// on constructed particle sets with known answers.
#include <gtest/gtest.h>

#include "sph/lattice.hpp"
#include "sph/target_body.hpp"
#include "sph/target_extent.hpp"

using namespace grit::sph;

namespace {
constexpr double dx = 1e-4;
}

// A "mushroomed" 2D bar: 10 dx wide, 30 dx tall, with a foot 16 dx wide in its lowest two layers.
// Its extent is the cells' bounds; the width at the lower end is the foot's, at the upper end the
// bar's; a detached particle far away counts for nothing.
TEST(TargetExtent, FootOfAMushroomedBar) {
  Particles<2> p = lattice_block<2>(Vec<2>(-5 * dx, 2 * dx), Vec<2>(5 * dx, 30 * dx), dx, 8960.0);
  const Particles<2> foot = lattice_block<2>(Vec<2>(-8 * dx, 0.0), Vec<2>(8 * dx, 2 * dx), dx, 8960.0);
  for (std::size_t i = 0; i < foot.size(); ++i) p.add(foot.position[i], Vec<2>::Zero(), foot.mass[i], 8960.0);
  p.add(Vec<2>(1.0, 1.0), Vec<2>::Zero(), p.mass[0], 8960.0);  // debris
  std::vector<bool> attached(p.size(), true);
  attached.back() = false;

  const TargetExtent low = target_extent(p, attached, dx, 1, false, 2 * dx);
  EXPECT_EQ(low.particles, p.size() - 1);
  EXPECT_NEAR(low.lower.x(), -8 * dx, 1e-15);
  EXPECT_NEAR(low.upper.x(), 8 * dx, 1e-15);
  EXPECT_NEAR(low.size().y(), 30 * dx, 1e-15);  // the final length
  EXPECT_EQ(low.size().z(), 0.0);
  // Symmetric about x = 0, so the centroid line is x = 0 (to round-off).
  EXPECT_NEAR(2 * low.end_radius, 16 * dx, 1e-15);
  // One layer deep (band = dx) is still the foot; the upper end is the bar.
  EXPECT_NEAR(2 * target_extent(p, attached, dx, 1, false, dx).end_radius, 16 * dx, 1e-15);
  EXPECT_NEAR(2 * target_extent(p, attached, dx, 1, true, 2 * dx).end_radius, 10 * dx, 1e-15);
  // The foot lies on the wall: its widest point is the end's.
  EXPECT_NEAR(low.max_radius, low.end_radius, 1e-15);
}

// A rim lifted off the wall (a lip): a particle at 12.5 dx from the axis, 3 dx above the end face,
// outside the 2 dx band. The end radius stays the foot's; the widest point is the lip's.
TEST(TargetExtent, ALiftedLipIsTheWidestPointNotTheEnds) {
  Particles<2> p = lattice_block<2>(Vec<2>(-5 * dx, 0.0), Vec<2>(5 * dx, 30 * dx), dx, 8960.0);
  p.add(Vec<2>(12.5 * dx, 3.5 * dx), Vec<2>::Zero(), p.mass[0], 8960.0);
  p.add(Vec<2>(-12.5 * dx, 3.5 * dx), Vec<2>::Zero(), p.mass[0], 8960.0);  // symmetric: centroid x = 0
  const TargetExtent e = target_extent(p, std::vector<bool>(p.size(), true), dx, 1, false, 2 * dx);
  EXPECT_NEAR(2 * e.end_radius, 10 * dx, 1e-15);
  EXPECT_NEAR(e.max_radius, 13 * dx, 1e-15);
}

// 3D: a cylinder of radius 9 dx on the lattice; its end radius is that of its outermost cell, between
// R - dx/2 (the farthest site inside, at least R - dx/sqrt(2) from the centre, plus half a cell) and
// R + dx/2; offset sideways, the centroid line follows it.
TEST(TargetExtent, CylinderEndRadiusAndLength) {
  TargetBody c;
  c.shape = BodyShape::cylinder;
  c.axis = 1;
  c.radius = 9 * dx;
  c.length = 40 * dx;
  c.centre = Eigen::Vector3d(30 * dx, 0.0, -20 * dx);
  const TargetBody bodies[] = {c};
  const Particles<3> p = lattice_bodies<3>(bodies, dx, 8960.0);
  const std::vector<bool> attached(p.size(), true);
  const TargetExtent e = target_extent(p, attached, dx, 1, false, 2 * dx);
  EXPECT_NEAR(e.size().y(), 40 * dx, 1e-15);
  EXPECT_NEAR(e.size().x(), 18 * dx, 1e-15);  // sites at +-8.5 dx: cells to +-9 dx
  EXPECT_GT(e.end_radius, 9 * dx - 0.5 * dx);
  EXPECT_LE(e.end_radius, 9 * dx + 0.5 * dx);
  // The farthest site from the axis: (8.5, 2.5) dx, at 8.86 dx.
  EXPECT_NEAR(e.end_radius, std::hypot(8.5, 2.5) * dx + 0.5 * dx, 1e-12);
  EXPECT_EQ(target_extent(p, std::vector<bool>(p.size(), false), dx, 1, false, 2 * dx).particles, 0u);
}

// Two bodies by id range: masses, centres of mass and mean velocities.
TEST(TargetExtent, BodyMotionByIdRange) {
  Particles<2> p = lattice_block<2>(Vec<2>(0, 0), Vec<2>(4 * dx, 2 * dx), dx, 1000.0);  // 8 particles
  for (auto& v : p.velocity) v = Vec<2>(1.0, 0.0);
  const Particles<2> q = lattice_block<2>(Vec<2>(10 * dx, 0), Vec<2>(12 * dx, 2 * dx), dx, 1000.0);  // 4
  for (std::size_t i = 0; i < q.size(); ++i) p.add(q.position[i], Vec<2>(-2.0, 3.0), q.mass[i], 1000.0);
  const std::size_t sizes[] = {8, 4};
  const std::vector<BodyMotion> b = body_motion(p, sizes);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].particles, 8u);
  EXPECT_EQ(b[1].particles, 4u);
  EXPECT_DOUBLE_EQ(b[0].mass, 8 * 1000.0 * dx * dx);
  EXPECT_NEAR(b[0].centre_of_mass.x(), 2 * dx, 1e-15);
  EXPECT_NEAR(b[1].centre_of_mass.x(), 11 * dx, 1e-15);
  EXPECT_NEAR(b[0].velocity.x(), 1.0, 1e-15);
  EXPECT_NEAR(b[1].velocity.y(), 3.0, 1e-15);
}
