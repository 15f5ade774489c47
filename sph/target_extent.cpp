#include "sph/target_extent.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace grit::sph {

template <int D>
TargetExtent target_extent(const Particles<D>& p, const std::vector<bool>& attached, double dx, int axis,
                           bool upper_end, double band) {
  TargetExtent e;
  e.axis = axis;
  e.upper_end = upper_end;
  e.band = band;
  const double inf = std::numeric_limits<double>::infinity();
  Vec<D> lo = Vec<D>::Constant(inf), hi = Vec<D>::Constant(-inf), weighted = Vec<D>::Zero();
  double mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!attached[i]) continue;
    lo = lo.cwiseMin(p.position[i]);
    hi = hi.cwiseMax(p.position[i]);
    weighted += p.mass[i] * p.position[i];
    mass += p.mass[i];
    ++e.particles;
  }
  if (e.particles == 0) return e;
  const Vec<D> half = Vec<D>::Constant(0.5 * dx);
  e.lower.head<D>() = lo - half;
  e.upper.head<D>() = hi + half;
  const Vec<D> centroid = weighted / mass;
  // Face particles: cells within `band` of the end face, i.e. centres within band - dx/2 of the
  // outermost centre.
  const double end = upper_end ? hi[axis] : lo[axis];
  const double reach = std::max(0.0, band - 0.5 * dx);
  double radius = 0.0, widest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!attached[i]) continue;
    Vec<D> off = p.position[i] - centroid;
    off[axis] = 0.0;
    const double r = off.norm();
    widest = std::max(widest, r);
    if (std::abs(p.position[i][axis] - end) <= reach) radius = std::max(radius, r);
  }
  e.end_radius = radius + 0.5 * dx;  // to the outer side of the cell
  e.max_radius = widest + 0.5 * dx;
  return e;
}

template <int D>
std::vector<BodyMotion> body_motion(const Particles<D>& p, std::span<const std::size_t> sizes) {
  std::vector<BodyMotion> bodies(sizes.size());
  std::vector<std::size_t> end(sizes.size());
  std::size_t total = 0;
  for (std::size_t k = 0; k < sizes.size(); ++k) end[k] = total += sizes[k];
  std::vector<Eigen::Vector3d> moment(sizes.size(), Eigen::Vector3d::Zero()),
      momentum(sizes.size(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(end.begin(), end.end(), p.id[i]) - end.begin());
    if (k >= bodies.size()) continue;
    BodyMotion& b = bodies[k];
    ++b.particles;
    b.mass += p.mass[i];
    moment[k].head<D>() += p.mass[i] * p.position[i];
    momentum[k].head<D>() += p.mass[i] * p.velocity[i];
  }
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    if (!(bodies[k].mass > 0.0)) continue;
    bodies[k].centre_of_mass = moment[k] / bodies[k].mass;
    bodies[k].velocity = momentum[k] / bodies[k].mass;
  }
  return bodies;
}

template TargetExtent target_extent<2>(const Particles<2>&, const std::vector<bool>&, double, int, bool, double);
template TargetExtent target_extent<3>(const Particles<3>&, const std::vector<bool>&, double, int, bool, double);
template std::vector<BodyMotion> body_motion<2>(const Particles<2>&, std::span<const std::size_t>);
template std::vector<BodyMotion> body_motion<3>(const Particles<3>&, std::span<const std::size_t>);

}  // namespace grit::sph
