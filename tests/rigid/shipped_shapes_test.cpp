// The shapes shipped in cases/shapes/ load, are closed and have the documented sizes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "rigid/shape_files.hpp"
#include "test_bodies.hpp"

namespace grit::rigid {
namespace {

const std::filesystem::path kShapes = GRIT_SHAPES_DIR;
constexpr double kMillimetre = 1e-3;

TEST(ShippedShapes, SquareIsThePapers478Millimetres) {
  const Shape square = read_shape_file(kShapes / "square.xy", kMillimetre);
  const double a = testing::kPaperSquareSide;
  EXPECT_NEAR(square.measure(), a * a, 1e-12 * a * a);
  const MassProperties m = square.mass_properties(testing::kSteelDensity);
  EXPECT_NEAR(m.inertia(2, 2), m.mass * a * a / 6.0, 1e-12 * m.inertia(2, 2));
}

TEST(ShippedShapes, RhombusHasA60DegreeTipAndTheSquaresMass) {
  const Shape rhombus = read_shape_file(kShapes / "rhombus.xy", kMillimetre);
  const Shape square = read_shape_file(kShapes / "square.xy", kMillimetre);
  // Same area, so the same mass per metre for the same steel.
  EXPECT_NEAR(rhombus.measure(), square.measure(), 1e-12 * square.measure());
  const auto v = rhombus.polygon_vertices();
  ASSERT_EQ(v.size(), 4u);
  // The tip on +x: the angle between its two edges.
  std::size_t tip = 0;
  for (std::size_t i = 1; i < v.size(); ++i) if (v[i].x() > v[tip].x()) tip = i;
  const Eigen::Vector2d e1 = v[(tip + 1) % 4] - v[tip], e2 = v[(tip + 3) % 4] - v[tip];
  EXPECT_NEAR(std::acos(e1.normalized().dot(e2.normalized())) * 180.0 / M_PI, 60.0, 1e-9);
  const double d1 = 2.0 * v[tip].x(), d2 = d1 * std::tan(M_PI / 6.0);  // diagonals
  const MassProperties m = rhombus.mass_properties(testing::kSteelDensity);
  EXPECT_NEAR(m.inertia(2, 2), m.mass * (d1 * d1 + d2 * d2) / 24.0, 1e-12 * m.inertia(2, 2));
}

TEST(ShippedShapes, ConcavePolygonLoads) {
  const Shape shape = read_shape_file(kShapes / "concave.xy", kMillimetre);
  EXPECT_GT(shape.measure(), 5e-6);  // a few mm across
  EXPECT_LT(shape.measure(), 5e-5);
}

TEST(ShippedShapes, ThreeDimensionalGrainsAreClosedMillimetreBodies) {
  for (const char* name : {"shard.stl", "faceted_grain.obj", "notched_prism.stl"}) {
    const Shape grain = read_shape_file(kShapes / name, kMillimetre);
    EXPECT_EQ(grain.dimension(), 3) << name;
    EXPECT_FALSE(grain.winding_reversed()) << name;
    EXPECT_GT(grain.measure(), 1e-10) << name;  // > 0.1 mm^3
    EXPECT_LT(grain.measure(), 1e-7) << name;   // < 100 mm^3
    EXPECT_GT(grain.bounding_radius(), 0.5e-3) << name;
    EXPECT_LT(grain.bounding_radius(), 5e-3) << name;
  }
  EXPECT_GE(read_shape_file(kShapes / "faceted_grain.obj", kMillimetre).mesh_triangles().size(), 36u);
}

// The rigid walls of the Taylor bar cases: 30 x 4 mm (x 30 mm in 3D), centred, top face at y = 2 mm.
TEST(ShippedShapes, WallsAreCentredBoxes) {
  const Shape wall2 = read_shape_file(kShapes / "wall.xy", kMillimetre);
  EXPECT_NEAR(wall2.measure(), 30e-3 * 4e-3, 1e-15);
  const Shape wall3 = read_shape_file(kShapes / "wall.stl", kMillimetre);
  EXPECT_FALSE(wall3.winding_reversed());
  EXPECT_NEAR(wall3.measure(), 30e-3 * 4e-3 * 30e-3, 1e-15);
  double top = -1.0;
  for (const Eigen::Vector3d& v : wall3.mesh_vertices()) top = std::max(top, v.y());
  EXPECT_NEAR(top, 2e-3, 1e-15);
  for (const Eigen::Vector2d& v : wall2.polygon_vertices()) EXPECT_NEAR(std::abs(v.y()), 2e-3, 1e-15);
}

// The round bodies of the oblique-impact cases (docs/oblique-impact.md), R = 2.5 mm: their facets
// enclose exactly the sphere's volume (the disc's area), so the mass is exact to the printed digits;
// the moment of inertia must match the round body's to the 0.5% that the theory comparison needs.
TEST(ShippedShapes, SphereAndDiscHaveTheMassPropertiesOfTheRoundBodies) {
  const double r = 2.5e-3, rho = 4000.0;
  const Shape sphere = read_shape_file(kShapes / "sphere.obj", kMillimetre);
  EXPECT_FALSE(sphere.winding_reversed());
  EXPECT_NEAR(sphere.measure(), 4.0 / 3.0 * M_PI * r * r * r, 1e-9 * sphere.measure());
  const MassProperties ms = sphere.mass_properties(rho);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(ms.inertia(k, k), 0.4 * ms.mass * r * r, 5e-3 * ms.inertia(k, k));
  const Shape disc = read_shape_file(kShapes / "disc.xy", kMillimetre);
  EXPECT_NEAR(disc.measure(), M_PI * r * r, 1e-9 * disc.measure());
  const MassProperties md = disc.mass_properties(rho);
  EXPECT_NEAR(md.inertia(2, 2), 0.5 * md.mass * r * r, 5e-3 * md.inertia(2, 2));
}

}  // namespace
}  // namespace grit::rigid
