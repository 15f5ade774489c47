#pragma once
// Where a sequence re-launches its impactor: the centre of mass over the planned (x, z), at the
// height that leaves the requested gap between the impactor and the current, deformed surface.
//
// The surface is the top of the particles: particle i covers the column |x - x_i| <= dx/2 (and
// |z - z_i| <= dx/2 in 3D) up to y_i + dx/2, as the undeformed box's top face lies dx/2 above its
// top layer. The gap is the smallest vertical distance between the impactor's outline and the top
// of any particle column under it; on the flat, undeformed box this is the height of the lowest
// vertex above the top face, the `gap` of a single run. So a lip left by an earlier impact under
// any part of the impactor raises the launch, and the impactor never starts inside the target.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "rigid/shape.hpp"
#include "sph/particles.hpp"

namespace grit::cli {

struct Launch {
  double centre_y = 0.0;   // m, the centre of mass's height that leaves `gap`
  double surface_y = 0.0;  // m, the highest particle top under the impactor's footprint
  std::size_t columns = 0;  // particles whose column lies under the impactor
};

// shape (body frame) turned by `orientation`, centre of mass at (x, ., z) (z unused in 2D).
// Throws std::runtime_error when no particle lies under the impactor.
template <int D>
Launch launch_height(const rigid::Shape& shape, const Eigen::Quaterniond& orientation, double x, double z,
                     const sph::Particles<D>& particles, double dx, double gap);

// A shape's outline turned by an orientation, relative to its centre of mass.
struct TurnedShape {
  TurnedShape(const rigid::Shape& shape, const Eigen::Quaterniond& orientation);
  // The lowest point of the shape over the column [x0, x1] x [z0, z1] (x only in 2D: z ignored), or
  // +inf when the shape does not reach over it. Exact for the polygon or mesh: y is linear along
  // each edge or triangle, so its least value over the column is at a vertex of the clipped piece.
  double lowest_over_column(double x0, double x1, double z0, double z1) const;

  int dimension;
  std::vector<Eigen::Vector2d> polygon;  // 2D
  std::vector<Eigen::Vector3d> mesh;     // 3D, with the shape's triangles
  std::span<const rigid::Triangle> triangles;
};

}  // namespace grit::cli
