#pragma once
// Convex hulls of impactor shapes: the collision geometry the rigid engines collide.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

#include "rigid/shape.hpp"

namespace grit::rigid {

// A convex polyhedron: each face a planar convex polygon, its loop counter-clockwise seen from
// outside, normal . x = offset on its plane (outward unit normal). Metres.
struct ConvexPolyhedron {
  struct Face {
    std::vector<std::uint32_t> loop;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    double offset = 0.0;
  };
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Face> faces;

  double radius() const;                  // largest |vertex|, m (about the frame's origin)
  std::size_t largest_face() const;       // most vertices in one face loop
  // The same solid with its vertices and normals rotated by q.
  ConvexPolyhedron rotated(const Eigen::Quaterniond& q) const;
};

// Counter-clockwise convex hull (Andrew's monotone chain), collinear points dropped.
std::vector<Eigen::Vector2d> convex_hull_2d(std::span<const Eigen::Vector2d> points);
// The convex hull of a 3D point set (incremental, O(n^2)), coplanar triangles merged into one
// face each. Throws std::invalid_argument for fewer than 4 points or a flat set.
ConvexPolyhedron convex_hull_3d(std::span<const Eigen::Vector3d> points);

// The collision solid of a shape in its body frame: a mesh's convex hull, or a polygon's convex
// hull extruded into a prism z in [-h, h], h = the polygon's bounding radius. (The 1 m slab of the
// mass model is not used: in planar motion the thickness only places contact points in z, where
// the plane carries every load, and a prism about as thick as it is wide keeps the engines'
// distance algorithms well conditioned.)
ConvexPolyhedron collision_solid(const Shape& shape);

// How deep two convex solids overlap: the least distance one must move for them to separate, by the
// separating-axis test over both solids' face normals and, for solids of up to kMaxEdgeAxes edges
// each, the cross products of their edges (exact then; with more edges a close edge-to-edge
// approach may count as a shallow overlap). <= 0 when they are separate (minus the largest gap
// found). Both in one frame: b's vertices are taken at b.vertices + b_offset. Metres.
inline constexpr std::size_t kMaxEdgeAxes = 512;
double overlap_depth(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Eigen::Vector3d& b_offset);

// Whether the shape equals its convex hull (area or volume within 1e-9 relative).
bool is_convex(const Shape& shape);
// Area (polygon) or volume (mesh) of the shape's convex hull, m^2 or m^3.
double convex_hull_measure(const Shape& shape);

}  // namespace grit::rigid
