#pragma once
// Shapes with closed-form mass properties, shared by the rigid tests.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstring>
#include <string>
#include <vector>

#include "rigid/shape.hpp"
#include "rigid/solver.hpp"

namespace grit::rigid::testing {

inline constexpr double kSteelDensity = 7850.0;  // kg/m^3

// Every double of every body's pose and velocities, to compare bit for bit.
inline std::vector<double> snapshot(const Solver& solver) {
  std::vector<double> out;
  for (BodyId b = 0; b < solver.body_count(); ++b) {
    const Pose p = solver.pose(b);
    out.insert(out.end(), p.position.data(), p.position.data() + 3);
    out.insert(out.end(), p.orientation.coeffs().data(), p.orientation.coeffs().data() + 4);
    const Eigen::Vector3d v = solver.linear_velocity(b), w = solver.angular_velocity(b);
    out.insert(out.end(), v.data(), v.data() + 3);
    out.insert(out.end(), w.data(), w.data() + 3);
  }
  out.push_back(solver.time());
  return out;
}

inline bool bit_identical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Axis-aligned box centred at `centre`, 12 outward-wound triangles.
struct BoxMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Triangle> triangles;
};

inline BoxMesh box_mesh(const Eigen::Vector3d& size, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  BoxMesh box;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        box.vertices.push_back(centre + 0.5 * Eigen::Vector3d((2 * i - 1) * size.x(), (2 * j - 1) * size.y(),
                                                              (2 * k - 1) * size.z()));
  // Corner index = i + 2 j + 4 k. Each face: 4 corners in cyclic order, then
  // each triangle is oriented so that its normal points away from the centre.
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    for (const auto& tri : {std::array<int, 3>{f[0], f[1], f[2]}, std::array<int, 3>{f[0], f[2], f[3]}}) {
      const Eigen::Vector3d& a = box.vertices[tri[0]];
      const Eigen::Vector3d& b = box.vertices[tri[1]];
      const Eigen::Vector3d& c = box.vertices[tri[2]];
      const bool outward = (b - a).cross(c - a).dot(a - centre) > 0.0;
      box.triangles.push_back(outward ? Triangle{std::uint32_t(tri[0]), std::uint32_t(tri[1]), std::uint32_t(tri[2])}
                                      : Triangle{std::uint32_t(tri[0]), std::uint32_t(tri[2]), std::uint32_t(tri[1])});
    }
  }
  return box;
}

inline Shape box_shape(const Eigen::Vector3d& size, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  const BoxMesh box = box_mesh(size, centre);
  return Shape::mesh(box.vertices, box.triangles, "box");
}

inline std::vector<Eigen::Vector2d> square_vertices(double side, const Eigen::Vector2d& centre = Eigen::Vector2d::Zero()) {
  const double h = 0.5 * side;
  return {centre + Eigen::Vector2d(-h, -h), centre + Eigen::Vector2d(h, -h), centre + Eigen::Vector2d(h, h),
          centre + Eigen::Vector2d(-h, h)};
}

// The paper's square impactor: 4.78 mm steel.
inline constexpr double kPaperSquareSide = 4.78e-3;  // m

}  // namespace grit::rigid::testing
