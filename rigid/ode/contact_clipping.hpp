#pragma once
// The whole contact between two convex solids, from one contact normal: reference-face clipping.
//
// ODE 0.16 as packaged (built with libccd) finds a convex-convex contact by MPR and returns one
// point per pair and step. A face lying on a face then pushes at one corner only, and two squares
// meeting face to face come apart spinning (measured: 1129 rad/s after a head-on hit at 20 m/s).
// Given ODE's normal, this finds the rest of the contact the way box-box colliders do (and Bullet's
// polyhedral clipping): the reference face is the face of either solid most nearly normal to it,
// the incident face the other solid's face most opposed to the reference face; the incident face
// clipped by the reference face's side planes, and the points below its plane, are the contact.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "rigid/convex_hull.hpp"

namespace grit::rigid::ode_contact {

struct Point {
  Eigen::Vector3d position;  // m, midway between the two surfaces
  double depth;              // m, > 0
};

// Preallocated work space: reserve() once per solid pair size, then clip() allocates nothing.
struct Clipper {
  void reserve(std::size_t face_vertices);

  // a, b: the solids in their own frames, placed by pose_a, pose_b. normal: unit, pointing from b
  // into a (ODE's convention: moving a along it separates them). Fills `points` and sets
  // `contact_normal` (from b into a: the reference face's normal) when some face of a or b lies
  // within acos(min_alignment) of the normal and the clipped face penetrates; otherwise leaves
  // `points` empty (an edge-edge contact: keep the collider's own point).
  void clip(const ConvexPolyhedron& a, const Eigen::Isometry3d& pose_a, const ConvexPolyhedron& b,
            const Eigen::Isometry3d& pose_b, const Eigen::Vector3d& normal, double min_alignment);

  std::vector<Point> points;
  Eigen::Vector3d contact_normal = Eigen::Vector3d::Zero();

 private:
  std::vector<Eigen::Vector3d> polygon_, next_, reference_;
};

}  // namespace grit::rigid::ode_contact
