#include "cli/sequence/launch.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace grit::cli {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The lowest y of the segment a-b (x, y) over x0 <= x <= x1.
double lowest_of_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double x0, double x1) {
  const double lo = std::min(a.x(), b.x()), hi = std::max(a.x(), b.x());
  if (hi < x0 || lo > x1) return inf;
  if (lo == hi) return std::min(a.y(), b.y());  // vertical: its lower end lies over the column
  auto y_at = [&](double x) {
    if (x == a.x()) return a.y();  // an end exactly: no round-off
    if (x == b.x()) return b.y();
    return a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
  };
  // y is linear along the segment: its least value over the clipped part is at an end of it.
  return std::min(y_at(std::max(lo, x0)), y_at(std::min(hi, x1)));
}

// The lowest y of the triangle over the rectangle [x0, x1] x [z0, z1]: clip its projection on the
// x-z plane to the rectangle (Sutherland-Hodgman, y carried linearly), then the least y of what is
// left (y is linear on the triangle, so its least value is at a vertex of the clipped polygon).
double lowest_of_triangle(const std::array<Eigen::Vector3d, 3>& t, double x0, double x1, double z0, double z1) {
  std::array<Eigen::Vector3d, 9> a, b;  // 3 vertices + at most one more per clipping line
  std::size_t n = 3;
  for (std::size_t k = 0; k < 3; ++k) a[k] = t[k];
  // Each half-plane: coordinate `axis` (0: x, 2: z) kept >= bound (sign +1) or <= bound (sign -1).
  const struct {
    int axis;
    double bound, sign;
  } planes[4] = {{0, x0, 1.0}, {0, x1, -1.0}, {2, z0, 1.0}, {2, z1, -1.0}};
  for (const auto& plane : planes) {
    std::size_t m = 0;
    auto inside = [&](const Eigen::Vector3d& p) { return plane.sign * (p[plane.axis] - plane.bound) >= 0.0; };
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector3d& p = a[k];
      const Eigen::Vector3d& q = a[(k + 1) % n];
      const bool pin = inside(p), qin = inside(q);
      if (pin) b[m++] = p;
      if (pin != qin) {
        const double s = (plane.bound - p[plane.axis]) / (q[plane.axis] - p[plane.axis]);
        Eigen::Vector3d cut = p + s * (q - p);
        cut[plane.axis] = plane.bound;
        b[m++] = cut;
      }
    }
    n = m;
    if (n == 0) return inf;
    std::swap(a, b);
  }
  double lowest = inf;
  for (std::size_t k = 0; k < n; ++k) lowest = std::min(lowest, a[k].y());
  return lowest;
}

}  // namespace

TurnedShape::TurnedShape(const rigid::Shape& shape, const Eigen::Quaterniond& orientation)
    : dimension(shape.dimension()), triangles(shape.mesh_triangles()) {
  for (const Eigen::Vector2d& p : shape.polygon_vertices())
    polygon.push_back((orientation * Eigen::Vector3d(p.x(), p.y(), 0.0)).head<2>());
  for (const Eigen::Vector3d& p : shape.mesh_vertices()) mesh.push_back(orientation * p);
}

double TurnedShape::lowest_over_column(double x0, double x1, double z0, double z1) const {
  double lowest = inf;
  if (dimension == 2) {
    for (std::size_t k = 0; k < polygon.size(); ++k)
      lowest = std::min(lowest, lowest_of_segment(polygon[k], polygon[(k + 1) % polygon.size()], x0, x1));
    return lowest;
  }
  for (const rigid::Triangle& t : triangles)
    lowest = std::min(lowest, lowest_of_triangle({mesh[t[0]], mesh[t[1]], mesh[t[2]]}, x0, x1, z0, z1));
  return lowest;
}

template <int D>
Launch launch_height(const rigid::Shape& shape, const Eigen::Quaterniond& orientation, double x, double z,
                     const sph::Particles<D>& p, double dx, double gap) {
  // The footprint: the turned shape's extent in x (and z), around the centre of mass.
  const TurnedShape turned(shape, orientation);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(inf), hi = -lo;
  auto extend = [&](const Eigen::Vector3d& v) { lo = lo.cwiseMin(v), hi = hi.cwiseMax(v); };
  for (const Eigen::Vector2d& v : turned.polygon) extend(Eigen::Vector3d(v.x(), v.y(), 0.0));
  for (const Eigen::Vector3d& v : turned.mesh) extend(v);
  const double h = 0.5 * dx;
  Launch launch;
  double highest = -inf;  // max over the columns under the shape of (particle top - the shape's lowest point there)
  launch.surface_y = -inf;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double xi = p.position[i][0] - x;
    if (xi + h < lo.x() || xi - h > hi.x()) continue;
    double zi = 0.0;
    if constexpr (D == 3) {
      zi = p.position[i][2] - z;
      if (zi + h < lo.z() || zi - h > hi.z()) continue;
    }
    const double lowest = turned.lowest_over_column(xi - h, xi + h, zi - h, zi + h);
    if (lowest == inf) continue;
    const double top = p.position[i][1] + h;
    highest = std::max(highest, top - lowest);
    launch.surface_y = std::max(launch.surface_y, top);
    ++launch.columns;
  }
  if (launch.columns == 0)
    throw std::runtime_error("sequence: no target particle lies under the impactor at x = " + std::to_string(x) +
                             (D == 3 ? ", z = " + std::to_string(z) : std::string()) + " m");
  launch.centre_y = highest + gap;
  return launch;
}

template Launch launch_height<2>(const rigid::Shape&, const Eigen::Quaterniond&, double, double,
                                 const sph::Particles<2>&, double, double);
template Launch launch_height<3>(const rigid::Shape&, const Eigen::Quaterniond&, double, double,
                                 const sph::Particles<3>&, double, double);

}  // namespace grit::cli
