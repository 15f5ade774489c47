#pragma once
// The kinematic wall: a rigid, inelastic wall held as explicit finite-element codes hold an anvil (a
// node that would cross it lands on it; Coulomb friction in impulse form), for fixed impactors. It
// has no spring: no stiffness to choose, no time-step limit, and the particles it stops do not
// rebound off it, so the end of a bar does not chatter on it (docs/energy.md section 4i).
//
// A particle of mass m with velocity v, acceleration a from everything but this wall, and gap g
// beyond the contact distance along the wall's outward normal n (g < 0: inside it) would end the
// coming step dt at v' = v + dt a. The wall lets its gap shrink to zero but no further, and never
// deeper than it already is: it acts when v'.n < w = -max(g, 0) / dt, and then sets the normal
// velocity to w, dv_n = w - v'.n > 0. Coulomb in impulse form: it takes at most mu dv_n of the
// tangential velocity v'_t, all of it if that is less (stick). The force is f = m dv / dt. Its
// power on the particle at the leap-frog's time-centred velocity v_mid = v + dt (a + f/m) / 2 is the
// wall's loss, split into the normal and the tangential (friction) parts: they are what the
// coupling's energy budget books against the work of the contact force.
#include <Eigen/Core>
#include <algorithm>

namespace grit::coupling {

struct WallImpulse {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N (N/m in 2D), on the particle
  double normal_power = 0.0;    // W the normal part takes, -f_n . v_mid
  double friction_power = 0.0;  // W the tangential part takes, -f_t . v_mid
  bool touching = false;
};

inline WallImpulse kinematic_wall(double mass, const Eigen::Vector3d& v, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& n, double gap, double mu, double dt) {
  WallImpulse out;
  const Eigen::Vector3d v_free = v + dt * a;
  const double w = -std::max(gap, 0.0) / dt;
  const double vn = v_free.dot(n);
  if (!(vn < w)) return out;
  const double dv_n = w - vn;
  Eigen::Vector3d dv_t = Eigen::Vector3d::Zero();
  if (mu > 0.0) {
    const Eigen::Vector3d vt = v_free - vn * n;
    const double speed = vt.norm();
    if (speed > 0.0) dv_t = -std::min(1.0, mu * dv_n / speed) * vt;
  }
  const Eigen::Vector3d f_n = (mass * dv_n / dt) * n, f_t = (mass / dt) * dv_t;
  out.force = f_n + f_t;
  const Eigen::Vector3d v_mid = v + 0.5 * dt * (a + out.force / mass);
  out.normal_power = -f_n.dot(v_mid);
  out.friction_power = -f_t.dot(v_mid);
  out.touching = true;
  return out;
}

}  // namespace grit::coupling
