#pragma once
// Objective update of the deviatoric stress (hypo-elastic, Jaumann rate) and the J2 measures.
//
// Jaumann rate: ds/dt = 2G dev(edot) + W s - s W  (= s W^T + W s), with L_ab = dv_a/dx_b,
// edot = (L + L^T)/2, W = (L - L^T)/2. Integrated in the incremental-objective form of
// Hughes & Winget (1980): s <- Q s Q^T + 2G dt dev(edot), Q = (I - W dt/2)^-1 (I + W dt/2).
// Q is the Cayley transform of W dt: exactly orthogonal, a rotation in the sense of W by the angle
// 2 atan(|w| dt/2) (|w| the angular rate), so |s| and all invariants are kept under pure spin.
//
// 2D plane strain: pass the 3x3 embedding (L_zz = 0, s_xz = s_yz = 0, s_zz kept): dev(edot)_zz =
// -tr(edot)/3 makes s_zz evolve, as it must, and W has no z components so s_xz, s_yz stay zero.

#include <cmath>

#include <Eigen/Core>
#include <Eigen/LU>

namespace grit::sph {

// dev(M) = M - tr(M)/3 I.
[[nodiscard]] inline Eigen::Matrix3d deviator(const Eigen::Matrix3d& m) noexcept {
  return m - (m.trace() / 3.0) * Eigen::Matrix3d::Identity();
}

// Hughes-Winget rotation increment Q = (I - W dt/2)^-1 (I + W dt/2) for spin W [1/s] over dt [s].
[[nodiscard]] inline Eigen::Matrix3d objective_rotation(const Eigen::Matrix3d& spin, double dt) noexcept {
  const Eigen::Matrix3d half = (0.5 * dt) * spin;
  // I - W dt/2 with W skew has determinant 1 + |w dt/2|^2 >= 1: always invertible, and Eigen's
  // fixed-size 3x3 inverse is the closed-form cofactor one (no allocation, no pivoting).
  return (Eigen::Matrix3d::Identity() - half).inverse() * (Eigen::Matrix3d::Identity() + half);
}

// s <- Q s Q^T + 2 G dt dev(strain_rate): one step of the Jaumann-rate hypo-elastic law.
// s deviatoric stress [Pa] (in/out), strain_rate = sym(L) [1/s], spin = skew(L) [1/s], G [Pa], dt [s].
inline void update_deviatoric_stress(Eigen::Matrix3d& s, const Eigen::Matrix3d& strain_rate,
                                     const Eigen::Matrix3d& spin, double shear_modulus, double dt) noexcept {
  const Eigen::Matrix3d q = objective_rotation(spin, dt);
  const Eigen::Matrix3d rotated = q * s * q.transpose();
  s = rotated + (2.0 * shear_modulus * dt) * deviator(strain_rate);
}

// Plane strain, the same step on the in-plane block s [Pa] and s_zz [Pa] with the in-plane
// velocity gradient L [1/s] (L_zz = 0): W has only w = W_xy, and the Cayley transform of W dt is
// then the in-plane rotation Q = ((1 - a^2) I + 2a J)/(1 + a^2), a = w dt/2, J = [[0, 1], [-1, 0]]
// ((I - aJ)^-1 = (I + aJ)/(1 + a^2) since J^2 = -I); s_zz is not rotated, and dev(edot)_zz =
// -tr(edot)/3. Equal to update_deviatoric_stress on the 3x3 embedding (tests/sph/constitutive/
// test_jaumann.cpp) at a tenth of its cost.
inline void update_deviatoric_stress_plane_strain(Eigen::Matrix2d& s, double& s_zz, const Eigen::Matrix2d& L,
                                                  double shear_modulus, double dt) noexcept {
  const double a = 0.25 * dt * (L(0, 1) - L(1, 0));
  const double inv = 1.0 / (1.0 + a * a);
  const double c = (1.0 - a * a) * inv, sn = 2.0 * a * inv;
  Eigen::Matrix2d q;
  q << c, sn, -sn, c;
  const double third_trace = (L(0, 0) + L(1, 1)) / 3.0;
  const double k = 2.0 * shear_modulus * dt;
  Eigen::Matrix2d dev_rate;
  dev_rate << L(0, 0) - third_trace, 0.5 * (L(0, 1) + L(1, 0)), 0.5 * (L(0, 1) + L(1, 0)), L(1, 1) - third_trace;
  s = q * s * q.transpose() + k * dev_rate;
  s_zz -= k * third_trace;
}

// von Mises equivalent stress sqrt(3/2 s:s) of a deviatoric stress s [Pa].
[[nodiscard]] inline double von_mises(const Eigen::Matrix3d& s) noexcept { return std::sqrt(1.5 * s.squaredNorm()); }

// Equivalent strain rate sqrt(2/3 dev(edot):dev(edot)) [1/s]; equals |epsdot| in incompressible
// uniaxial extension, 2/3 |epsdot_xx| in uniaxial strain. This is the rate the JC flow and damage
// models take (total, not plastic, strain rate).
[[nodiscard]] inline double equivalent_strain_rate(const Eigen::Matrix3d& strain_rate) noexcept {
  return std::sqrt(2.0 / 3.0 * deviator(strain_rate).squaredNorm());
}

}  // namespace grit::sph
