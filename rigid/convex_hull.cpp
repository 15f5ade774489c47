#include "rigid/convex_hull.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace grit::rigid {

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

double measure_of(const ConvexPolyhedron& p) {
  double volume = 0.0;  // signed tetrahedra from the origin, fanned over each face
  for (const auto& f : p.faces)
    for (std::size_t i = 1; i + 1 < f.loop.size(); ++i)
      volume += p.vertices[f.loop[0]].dot(p.vertices[f.loop[i]].cross(p.vertices[f.loop[i + 1]])) / 6.0;
  return volume;
}

double polygon_area(std::span<const Eigen::Vector2d> v) {
  double twice = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto& a = v[i];
    const auto& b = v[(i + 1) % v.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

}  // namespace

double ConvexPolyhedron::radius() const {
  double r = 0.0;
  for (const auto& v : vertices) r = std::max(r, v.norm());
  return r;
}

std::size_t ConvexPolyhedron::largest_face() const {
  std::size_t n = 0;
  for (const auto& f : faces) n = std::max(n, f.loop.size());
  return n;
}

ConvexPolyhedron ConvexPolyhedron::rotated(const Eigen::Quaterniond& q) const {
  ConvexPolyhedron out = *this;
  for (auto& v : out.vertices) v = q * v;
  for (auto& f : out.faces) {
    f.normal = q * f.normal;
    f.offset = f.normal.dot(out.vertices[f.loop[0]]);
  }
  return out;
}

std::vector<Eigen::Vector2d> convex_hull_2d(std::span<const Eigen::Vector2d> points) {
  std::vector<Eigen::Vector2d> p(points.begin(), points.end());
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  std::size_t k = 0;
  // Collinear points (cross = 0 to rounding of the coordinates) are dropped.
  double scale = 0.0;
  for (const auto& q : p) scale = std::max(scale, q.cwiseAbs().maxCoeff());
  const double eps = 1e-14 * scale * scale;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= eps) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= eps) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

ConvexPolyhedron convex_hull_3d(std::span<const Eigen::Vector3d> points) {
  const std::size_t n = points.size();
  if (n < 4) throw std::invalid_argument("convex hull: fewer than 4 points");
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const auto& q : points) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  const double scale = (hi - lo).norm();
  const double eps = 1e-10 * scale;  // a point this close to a face's plane is on it

  // Initial tetrahedron: extreme in x, farthest from it, from their line, from their plane.
  std::array<std::size_t, 4> s{0, 0, 0, 0};
  for (std::size_t i = 0; i < n; ++i)
    if (points[i].x() < points[s[0]].x()) s[0] = i;
  double best = -1.0;
  for (std::size_t i = 0; i < n; ++i)
    if (const double d = (points[i] - points[s[0]]).norm(); d > best) best = d, s[1] = i;
  best = -1.0;
  const Eigen::Vector3d axis = (points[s[1]] - points[s[0]]).normalized();
  for (std::size_t i = 0; i < n; ++i)
    if (const double d = (points[i] - points[s[0]]).cross(axis).norm(); d > best) best = d, s[2] = i;
  if (!(best > eps)) throw std::invalid_argument("convex hull: the points are collinear");
  const Eigen::Vector3d plane = (points[s[1]] - points[s[0]]).cross(points[s[2]] - points[s[0]]).normalized();
  best = -1.0;
  for (std::size_t i = 0; i < n; ++i)
    if (const double d = std::abs((points[i] - points[s[0]]).dot(plane)); d > best) best = d, s[3] = i;
  if (!(best > eps)) throw std::invalid_argument("convex hull: the points are coplanar");
  const Eigen::Vector3d inside = 0.25 * (points[s[0]] + points[s[1]] + points[s[2]] + points[s[3]]);

  struct Tri {
    std::array<std::uint32_t, 3> v;
    Eigen::Vector3d normal;
    double offset;
    bool alive;
  };
  std::vector<Tri> tris;
  std::unordered_map<std::uint64_t, std::size_t> edge_face;  // directed edge (a, b) -> its triangle
  auto key = [](std::uint32_t a, std::uint32_t b) { return (static_cast<std::uint64_t>(a) << 32) | b; };
  auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    Eigen::Vector3d normal = (points[b] - points[a]).cross(points[c] - points[a]).normalized();
    tris.push_back({{a, b, c}, normal, normal.dot(points[a]), true});
    const std::size_t t = tris.size() - 1;
    edge_face[key(a, b)] = t, edge_face[key(b, c)] = t, edge_face[key(c, a)] = t;
  };
  {
    const auto a = static_cast<std::uint32_t>(s[0]), b = static_cast<std::uint32_t>(s[1]),
               c = static_cast<std::uint32_t>(s[2]), d = static_cast<std::uint32_t>(s[3]);
    const bool flip = (points[b] - points[a]).cross(points[c] - points[a]).dot(inside - points[a]) > 0.0;
    const std::array<std::array<std::uint32_t, 3>, 4> faces = {{{a, b, c}, {a, d, b}, {b, d, c}, {c, d, a}}};
    for (const auto& f : faces) flip ? add(f[0], f[2], f[1]) : add(f[0], f[1], f[2]);
  }

  std::vector<std::size_t> visible;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> horizon;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::find(s.begin(), s.end(), i) != s.end()) continue;
    const Eigen::Vector3d& p = points[i];
    visible.clear();
    for (std::size_t t = 0; t < tris.size(); ++t)
      if (tris[t].alive && tris[t].normal.dot(p) - tris[t].offset > eps) visible.push_back(t);
    if (visible.empty()) continue;  // inside (or on) the hull so far
    horizon.clear();
    for (const std::size_t t : visible) tris[t].alive = false;
    for (const std::size_t t : visible)
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t a = tris[t].v[e], b = tris[t].v[(e + 1) % 3];
        const auto other = edge_face.find(key(b, a));
        if (other == edge_face.end() || !tris[other->second].alive) continue;
        horizon.emplace_back(a, b);
      }
    for (const std::size_t t : visible)
      for (int e = 0; e < 3; ++e) edge_face.erase(key(tris[t].v[e], tris[t].v[(e + 1) % 3]));
    for (const auto& [a, b] : horizon) add(a, b, static_cast<std::uint32_t>(i));
  }

  // Merge the triangles of each plane into one face: the 2D hull of their vertices in the plane.
  ConvexPolyhedron hull;
  std::vector<std::int64_t> index(n, -1);
  std::vector<bool> merged(tris.size(), false);
  for (std::size_t t = 0; t < tris.size(); ++t) {
    if (!tris[t].alive || merged[t]) continue;
    const Eigen::Vector3d normal = tris[t].normal;
    std::vector<std::uint32_t> members;
    for (std::size_t u = t; u < tris.size(); ++u) {
      if (!tris[u].alive || merged[u] || tris[u].normal.dot(normal) < 1.0 - 1e-12) continue;
      if (std::abs(tris[u].offset - tris[t].offset) > eps) continue;
      merged[u] = true;
      members.insert(members.end(), tris[u].v.begin(), tris[u].v.end());
    }
    std::sort(members.begin(), members.end());
    members.erase(std::unique(members.begin(), members.end()), members.end());
    // In-plane axes (u, w) with u x w = normal, so counter-clockwise in (u, w) is counter-clockwise from outside.
    const Eigen::Vector3d u = normal.unitOrthogonal(), w = normal.cross(u);
    std::vector<Eigen::Vector2d> flat;
    for (const auto m : members) flat.emplace_back(points[m].dot(u), points[m].dot(w));
    const std::vector<Eigen::Vector2d> ring = convex_hull_2d(flat);
    ConvexPolyhedron::Face face;
    face.normal = normal;
    for (const auto& q : ring) {
      const auto m = members[static_cast<std::size_t>(std::find(flat.begin(), flat.end(), q) - flat.begin())];
      if (index[m] < 0) {
        index[m] = static_cast<std::int64_t>(hull.vertices.size());
        hull.vertices.push_back(points[m]);
      }
      face.loop.push_back(static_cast<std::uint32_t>(index[m]));
    }
    face.offset = normal.dot(hull.vertices[face.loop[0]]);
    hull.faces.push_back(std::move(face));
  }
  return hull;
}

ConvexPolyhedron collision_solid(const Shape& shape) {
  if (shape.dimension() == 3) return convex_hull_3d(shape.mesh_vertices());
  const std::vector<Eigen::Vector2d> ring = convex_hull_2d(shape.polygon_vertices());
  const double h = shape.bounding_radius();
  const auto k = static_cast<std::uint32_t>(ring.size());
  ConvexPolyhedron prism;
  for (const double z : {-h, h})
    for (const auto& q : ring) prism.vertices.emplace_back(q.x(), q.y(), z);
  ConvexPolyhedron::Face bottom, top;
  bottom.normal = -Eigen::Vector3d::UnitZ();
  top.normal = Eigen::Vector3d::UnitZ();
  for (std::uint32_t i = 0; i < k; ++i) bottom.loop.push_back(k - 1 - i), top.loop.push_back(k + i);
  prism.faces.push_back(bottom);
  prism.faces.push_back(top);
  for (std::uint32_t i = 0; i < k; ++i) {
    const std::uint32_t j = (i + 1) % k;
    const Eigen::Vector2d e = ring[j] - ring[i];
    ConvexPolyhedron::Face side;
    side.loop = {i, j, k + j, k + i};
    side.normal = Eigen::Vector3d(e.y(), -e.x(), 0.0).normalized();  // outward for a counter-clockwise ring
    prism.faces.push_back(side);
  }
  for (auto& f : prism.faces) f.offset = f.normal.dot(prism.vertices[f.loop[0]]);
  return prism;
}

double convex_hull_measure(const Shape& shape) {
  if (shape.dimension() == 2) return polygon_area(convex_hull_2d(shape.polygon_vertices()));
  return measure_of(convex_hull_3d(shape.mesh_vertices()));
}

bool is_convex(const Shape& shape) { return convex_hull_measure(shape) <= shape.measure() * (1.0 + 1e-9); }

namespace {

std::vector<Eigen::Vector3d> edge_directions(const ConvexPolyhedron& c) {
  std::vector<Eigen::Vector3d> edges;
  for (const auto& face : c.faces)
    for (std::size_t k = 0; k < face.loop.size(); ++k) {
      const std::uint32_t i = face.loop[k], j = face.loop[(k + 1) % face.loop.size()];
      if (i < j) edges.push_back((c.vertices[j] - c.vertices[i]).normalized());  // each edge once
    }
  return edges;
}

}  // namespace

double overlap_depth(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Eigen::Vector3d& b_offset) {
  double depth = std::numeric_limits<double>::infinity();
  auto test = [&](const Eigen::Vector3d& axis) {
    double lo_a = std::numeric_limits<double>::infinity(), hi_a = -lo_a, lo_b = lo_a, hi_b = -lo_a;
    for (const auto& v : a.vertices) lo_a = std::min(lo_a, axis.dot(v)), hi_a = std::max(hi_a, axis.dot(v));
    const double shift = axis.dot(b_offset);
    for (const auto& v : b.vertices) lo_b = std::min(lo_b, axis.dot(v) + shift), hi_b = std::max(hi_b, axis.dot(v) + shift);
    depth = std::min(depth, std::min(hi_a, hi_b) - std::max(lo_a, lo_b));
  };
  for (const auto& f : a.faces) test(f.normal);
  for (const auto& f : b.faces) test(f.normal);
  const std::vector<Eigen::Vector3d> ea = edge_directions(a), eb = edge_directions(b);
  if (ea.size() <= kMaxEdgeAxes && eb.size() <= kMaxEdgeAxes)
    for (const auto& u : ea)
      for (const auto& w : eb) {
        const Eigen::Vector3d axis = u.cross(w);
        if (axis.norm() > 1e-9) test(axis.normalized());  // parallel edges add no axis
      }
  return depth;
}

}  // namespace grit::rigid
