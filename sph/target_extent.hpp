#pragma once
// The shape and motion of a deformed target, for cases measured by their outline (the Taylor bar's
// final length and foot diameter) or by the motion of their bodies (colliding rings).
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "sph/particles.hpp"

namespace grit::sph {

struct TargetExtent {
  // Bounds of the attached particles' cells (centre -+ dx/2 per axis), m; z = 0 in 2D.
  Eigen::Vector3d lower = Eigen::Vector3d::Zero(), upper = Eigen::Vector3d::Zero();
  Eigen::Vector3d size() const { return upper - lower; }
  // The end face: along `axis`, the upper or the lower end; `band` is how far into the target
  // (from its outermost cell face) the particles that make up the face reach, m.
  int axis = 1;
  bool upper_end = true;
  double band = 0.0;
  // Largest distance from the centroid line (the line along `axis` through the attached particles'
  // centre of mass) of a face particle's cell, m: the half-width in 2D, the radius in 3D.
  double end_radius = 0.0;
  // The same for every attached particle, m: the widest point whatever its height. A foot that
  // lies on the wall has max_radius = end_radius; a rim lifted off it (a lip) shows only here.
  double max_radius = 0.0;
  std::size_t particles = 0;  // attached particles measured
};

// Only the attached particles count (debris does not lengthen the target). An empty set gives
// zeros.
template <int D>
TargetExtent target_extent(const Particles<D>& p, const std::vector<bool>& attached, double dx, int axis,
                           bool upper_end, double band);

struct BodyMotion {
  std::size_t particles = 0;
  double mass = 0.0;                                         // kg (kg/m in 2D)
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();        // m/s, momentum / mass
};

// Per body of a target built by lattice_bodies: body k holds the particles with ids in
// [sizes[0] + ... + sizes[k-1], ... + sizes[k]) (ids are the original indices).
template <int D>
std::vector<BodyMotion> body_motion(const Particles<D>& p, std::span<const std::size_t> sizes);

}  // namespace grit::sph
