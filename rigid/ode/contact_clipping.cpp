#include "rigid/ode/contact_clipping.hpp"

#include <algorithm>
#include <limits>

namespace grit::rigid::ode_contact {

namespace {

// The face of s whose world normal R n is most aligned with dir, and that alignment.
std::size_t most_aligned(const ConvexPolyhedron& s, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& dir,
                         double& alignment) {
  std::size_t best = 0;
  alignment = -std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < s.faces.size(); ++f) {
    const double c = (rotation * s.faces[f].normal).dot(dir);
    if (c > alignment) alignment = c, best = f;
  }
  return best;
}

}  // namespace

void Clipper::reserve(std::size_t face_vertices) {
  const std::size_t n = 2 * face_vertices + 8;  // a convex polygon clipped by k planes gains at most k vertices
  if (polygon_.capacity() >= n) return;
  polygon_.reserve(n);
  next_.reserve(n);
  reference_.reserve(n);
  points.reserve(n);
}

void Clipper::clip(const ConvexPolyhedron& a, const Eigen::Isometry3d& pose_a, const ConvexPolyhedron& b,
                   const Eigen::Isometry3d& pose_b, const Eigen::Vector3d& normal, double min_alignment) {
  points.clear();
  const Eigen::Matrix3d ra = pose_a.rotation(), rb = pose_b.rotation();
  double along_b = 0.0, along_a = 0.0;
  const std::size_t face_b = most_aligned(b, rb, normal, along_b);   // b's face towards a
  const std::size_t face_a = most_aligned(a, ra, -normal, along_a);  // a's face towards b
  if (std::max(along_a, along_b) < min_alignment) return;
  const bool on_b = along_b >= along_a;  // ties: b, so the choice is a function of the poses alone
  const ConvexPolyhedron& ref = on_b ? b : a;
  const ConvexPolyhedron& inc = on_b ? a : b;
  const Eigen::Isometry3d& ref_pose = on_b ? pose_b : pose_a;
  const Eigen::Isometry3d& inc_pose = on_b ? pose_a : pose_b;
  const ConvexPolyhedron::Face& ref_face = ref.faces[on_b ? face_b : face_a];
  const Eigen::Vector3d n = ref_pose.rotation() * ref_face.normal;  // outward from the reference solid
  double opposed = 0.0;
  const ConvexPolyhedron::Face& inc_face = inc.faces[most_aligned(inc, inc_pose.rotation(), -n, opposed)];

  reference_.clear();
  for (const auto v : ref_face.loop) reference_.push_back(ref_pose * ref.vertices[v]);
  polygon_.clear();
  for (const auto v : inc_face.loop) polygon_.push_back(inc_pose * inc.vertices[v]);
  // Sutherland-Hodgman against each side plane (edge x n points out of a counter-clockwise face).
  const std::size_t k = reference_.size();
  for (std::size_t i = 0; i < k && !polygon_.empty(); ++i) {
    const Eigen::Vector3d& v0 = reference_[i];
    const Eigen::Vector3d side = (reference_[(i + 1) % k] - v0).cross(n);
    next_.clear();
    for (std::size_t j = 0; j < polygon_.size(); ++j) {
      const Eigen::Vector3d& p = polygon_[j];
      const Eigen::Vector3d& q = polygon_[(j + 1) % polygon_.size()];
      const double dp = side.dot(p - v0), dq = side.dot(q - v0);
      if (dp <= 0.0) next_.push_back(p);
      if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) next_.push_back(p + (dp / (dp - dq)) * (q - p));
    }
    polygon_.swap(next_);
  }
  const double offset = n.dot(reference_[0]);
  for (const Eigen::Vector3d& p : polygon_) {
    const double s = n.dot(p) - offset;  // < 0: inside the reference solid
    if (s < 0.0) points.push_back({p - 0.5 * s * n, -s});
  }
  contact_normal = on_b ? n : Eigen::Vector3d(-n);
}

}  // namespace grit::rigid::ode_contact
