// The collision solids: convex hulls of polygons and meshes, the extruded prism, convexity.
// Tolerances: the hulls are built from the input vertices themselves (no new points), so
// measures agree with the closed forms to rounding of the signed-volume sums (1e-12 relative).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "rigid/convex_hull.hpp"
#include "rigid/shape_files.hpp"
#include "test_bodies.hpp"

namespace grit::rigid {
namespace {

const std::filesystem::path kShapes = GRIT_SHAPES_DIR;

double volume(const ConvexPolyhedron& p) {
  double v = 0.0;
  for (const auto& f : p.faces)
    for (std::size_t i = 1; i + 1 < f.loop.size(); ++i)
      v += p.vertices[f.loop[0]].dot(p.vertices[f.loop[i]].cross(p.vertices[f.loop[i + 1]])) / 6.0;
  return v;
}

// Every face: planar, counter-clockwise seen from outside (its loop's turn agrees with the normal),
// with the whole solid on its inner side; the normals unit.
void expect_well_formed(const ConvexPolyhedron& p) {
  const double scale = p.radius();
  for (const auto& f : p.faces) {
    ASSERT_GE(f.loop.size(), 3u);
    EXPECT_NEAR(f.normal.norm(), 1.0, 1e-14);
    Eigen::Vector3d area = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < f.loop.size(); ++i)
      area += p.vertices[f.loop[i]].cross(p.vertices[f.loop[(i + 1) % f.loop.size()]]);
    EXPECT_GT(area.dot(f.normal), 0.0) << "loop clockwise seen from outside";
    for (const auto i : f.loop) EXPECT_NEAR(f.normal.dot(p.vertices[i]), f.offset, 1e-12 * scale);
    for (const auto& v : p.vertices) EXPECT_LE(f.normal.dot(v) - f.offset, 1e-12 * scale);
  }
}

TEST(ConvexHull, SquareBecomesAPrismAsThickAsItIsWide) {
  const Shape square = Shape::polygon(testing::square_vertices(2e-3));
  EXPECT_TRUE(is_convex(square));
  const ConvexPolyhedron prism = collision_solid(square);
  expect_well_formed(prism);
  EXPECT_EQ(prism.vertices.size(), 8u);
  EXPECT_EQ(prism.faces.size(), 6u);
  const double h = square.bounding_radius();  // sqrt(2) mm
  EXPECT_NEAR(volume(prism), 4e-6 * 2.0 * h, 1e-12 * 8e-6 * h);
  for (const auto& v : prism.vertices) EXPECT_EQ(std::abs(v.z()), h);
}

TEST(ConvexHull, ConcavePolygonCollidesAsItsHull) {
  // An L of area 5 mm^2 in a 3 x 3 mm box: its hull cuts the corner (3,1)-(1,3), area 9 - 2 = 7.
  const std::vector<Eigen::Vector2d> l = {{0, 0}, {3e-3, 0}, {3e-3, 1e-3}, {1e-3, 1e-3}, {1e-3, 3e-3}, {0, 3e-3}};
  const Shape shape = Shape::polygon(l, "L");
  EXPECT_FALSE(is_convex(shape));
  EXPECT_NEAR(convex_hull_measure(shape), 7e-6, 1e-12 * 7e-6);
  const ConvexPolyhedron prism = collision_solid(shape);
  expect_well_formed(prism);
  EXPECT_EQ(prism.faces.size(), 2u + 5u);
}

TEST(ConvexHull, TwoDimensionalHullDropsCollinearAndInnerPoints) {
  const std::vector<Eigen::Vector2d> p = {{0, 0}, {1, 0}, {2, 0}, {2, 2}, {1, 1}, {0, 2}, {0, 1}, {1, 2}};
  const std::vector<Eigen::Vector2d> hull = convex_hull_2d(p);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_EQ(hull[0], Eigen::Vector2d(0, 0));  // counter-clockwise from the lowest-left point
  EXPECT_EQ(hull[1], Eigen::Vector2d(2, 0));
  EXPECT_EQ(hull[2], Eigen::Vector2d(2, 2));
  EXPECT_EQ(hull[3], Eigen::Vector2d(0, 2));
}

TEST(ConvexHull, BoxMeshHullIsTheBoxWithQuadFaces) {
  const Shape box = testing::box_shape({1e-3, 2e-3, 3e-3});
  EXPECT_TRUE(is_convex(box));
  const ConvexPolyhedron hull = collision_solid(box);
  expect_well_formed(hull);
  EXPECT_EQ(hull.vertices.size(), 8u);
  ASSERT_EQ(hull.faces.size(), 6u);  // the two triangles of each side merged into one face
  for (const auto& f : hull.faces) EXPECT_EQ(f.loop.size(), 4u);
  EXPECT_NEAR(volume(hull), 6e-9, 1e-12 * 6e-9);
}

TEST(ConvexHull, PointsInsideACubeLeaveOnlyItsCorners) {
  std::vector<Eigen::Vector3d> points = testing::box_mesh(Eigen::Vector3d::Constant(2.0)).vertices;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.999, 0.999);
  for (int i = 0; i < 300; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  points.emplace_back(1.0, 0.3, -0.2);  // on a face: not a vertex of the hull
  const ConvexPolyhedron hull = convex_hull_3d(points);
  expect_well_formed(hull);
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_EQ(hull.faces.size(), 6u);
  EXPECT_NEAR(volume(hull), 8.0, 1e-12 * 8.0);
}

TEST(ConvexHull, FlatOrTooFewPointsAreRefused) {
  EXPECT_THROW(convex_hull_3d(std::vector<Eigen::Vector3d>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), std::invalid_argument);
  EXPECT_THROW(convex_hull_3d(std::vector<Eigen::Vector3d>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}),
               std::invalid_argument);
}

TEST(ConvexHull, ShippedShapesConvexOrNot) {
  EXPECT_TRUE(is_convex(read_shape_file(kShapes / "square.xy", 1e-3)));
  EXPECT_TRUE(is_convex(read_shape_file(kShapes / "rhombus.xy", 1e-3)));
  EXPECT_FALSE(is_convex(read_shape_file(kShapes / "concave.xy", 1e-3)));
  const Shape grain = read_shape_file(kShapes / "faceted_grain.obj", 1e-3);
  EXPECT_TRUE(is_convex(grain));
  expect_well_formed(collision_solid(grain));
  EXPECT_NEAR(volume(collision_solid(grain)), grain.measure(), 1e-9 * grain.measure());
  const Shape notched = read_shape_file(kShapes / "notched_prism.stl", 1e-3);
  EXPECT_FALSE(is_convex(notched));
  EXPECT_GT(convex_hull_measure(notched), notched.measure());
  expect_well_formed(collision_solid(notched));
}

// Overlap depth by separating axes: two 2 mm squares (prisms) at the same place overlap by their
// side; moved by half a side, by half; moved apart, by minus the gap. Two unit cubes turned 45 deg
// about different axes meet edge to edge: the face normals alone would see an overlap where they
// are apart; the edge axes must separate them.
TEST(ConvexHull, OverlapDepthIsTheLeastSeparatingTranslation) {
  const ConvexPolyhedron square = collision_solid(Shape::polygon(testing::square_vertices(2e-3)));
  EXPECT_NEAR(overlap_depth(square, square, Eigen::Vector3d::Zero()), 2e-3, 1e-15);
  EXPECT_NEAR(overlap_depth(square, square, Eigen::Vector3d(1e-3, 0.0, 0.0)), 1e-3, 1e-15);
  EXPECT_NEAR(overlap_depth(square, square, Eigen::Vector3d(0.5e-3, 1.5e-3, 0.0)), 0.5e-3, 1e-15);
  EXPECT_NEAR(overlap_depth(square, square, Eigen::Vector3d(2.5e-3, 0.0, 0.0)), -0.5e-3, 1e-15);

  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 8; ++k) corners.emplace_back(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5);
  const ConvexPolyhedron cube = convex_hull_3d(corners);
  // a's edge along z at x = +sqrt(2)/2 (turned 45 deg about z) meets b's edge along y at x =
  // -sqrt(2)/2 (turned 45 deg about y) when b is sqrt(2) away in x: 0.1 further they are 0.1 apart
  // along x, 0.1 nearer they overlap by 0.1 along x, and x is no face normal of either.
  const ConvexPolyhedron a = cube.rotated(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ())));
  const ConvexPolyhedron b = cube.rotated(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitY())));
  const double half_diagonal = std::sqrt(0.5);
  EXPECT_NEAR(overlap_depth(a, b, Eigen::Vector3d(2.0 * half_diagonal + 0.1, 0.0, 0.0)), -0.1, 1e-12);
  EXPECT_NEAR(overlap_depth(a, b, Eigen::Vector3d(2.0 * half_diagonal - 0.1, 0.0, 0.0)), 0.1, 1e-12);
}

}  // namespace
}  // namespace grit::rigid
