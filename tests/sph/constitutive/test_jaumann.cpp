#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "sph/constitutive/jaumann.hpp"

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using grit::sph::objective_rotation;
using grit::sph::update_deviatoric_stress;

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Spin of the rigid rotation v = omega x x: W v = omega x v.
Matrix3d spin_of(const Vector3d& omega) {
  Matrix3d w;
  w << 0.0, -omega.z(), omega.y(), omega.z(), 0.0, -omega.x(), -omega.y(), omega.x(), 0.0;
  return w;
}

// A general deviator (all off-diagonals non-zero) [Pa], and a plane-strain one (s_xz = s_yz = 0).
Matrix3d general_deviator() {
  Matrix3d s;
  s << 120e6, 45e6, -30e6, 45e6, -70e6, 60e6, -30e6, 60e6, -50e6;
  return s;
}
Matrix3d plane_strain_deviator() {
  Matrix3d s;
  s << 150e6, 40e6, 0.0, 40e6, -90e6, 0.0, 0.0, 0.0, -60e6;
  return s;
}

// Q must be a proper rotation to round-off: Q^T Q = I and det Q = 1 within a few ulps of 1.
TEST(Jaumann, ObjectiveRotationIsOrthogonal) {
  const Matrix3d q = objective_rotation(spin_of(Vector3d(3e5, -1e5, 7e5)), 1e-6);
  EXPECT_LE((q.transpose() * q - Matrix3d::Identity()).norm(), 16 * kEps);
  EXPECT_NEAR(q.determinant(), 1.0, 16 * kEps);
}

// N steps of pure spin omega about axis n, each a Hughes-Winget rotation by 2 atan(|omega| dt/2): the result
// is R s0 R^T with R the body rotation by N * 2 atan(|omega| dt/2) about n, in the sense of omega. Round-off:
// each step is a 3x3 inverse and three 3x3 products (a few tens of ulps relative to |s|), accumulating at
// most linearly: tolerance N * 64 eps |s0|. A reversed sign (s W - W s) rotates the other way; for a quarter
// turn that is a half-turn off, which changes s_xz, s_yz (and, about a general axis, everything).
void check_pure_spin(const Matrix3d& s0, const Vector3d& axis, double total_angle, int steps) {
  const double omega = 2e5;  // [rad/s]
  const double dt = total_angle / (omega * steps);
  const Matrix3d w = spin_of(omega * axis.normalized());
  Matrix3d s = s0;
  for (int k = 0; k < steps; ++k) update_deviatoric_stress(s, Matrix3d::Zero(), w, 26e9, dt);

  const double angle = steps * 2.0 * std::atan(0.5 * omega * dt);
  const Matrix3d r = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  const Matrix3d expected = r * s0 * r.transpose();
  const double scale = s0.norm();
  const double tol = steps * 64 * kEps;
  EXPECT_LE((s - expected).norm(), tol * scale) << "result\n" << s << "\nexpected\n" << expected;
  // The opposite sense must be far away (guards the test itself against a symmetric s0).
  const Matrix3d wrong = r.transpose() * s0 * r;
  EXPECT_GT((wrong - expected).norm(), 0.1 * scale);
  // Invariants: trace (s0 is traceless), J2 = s:s/2, J3 = det s.
  EXPECT_NEAR(s.trace(), s0.trace(), tol * scale);
  EXPECT_NEAR(0.5 * s.squaredNorm(), 0.5 * s0.squaredNorm(), tol * scale * scale);
  EXPECT_NEAR(s.determinant(), s0.determinant(), tol * scale * scale * scale);
}

TEST(Jaumann, PureSpinQuarterTurnAboutZRotatesStressInTheSenseOfTheSpin) {
  check_pure_spin(general_deviator(), Vector3d::UnitZ(), 0.5 * std::numbers::pi, 400);
}

TEST(Jaumann, PureSpinQuarterTurnAboutGeneralAxis) {
  check_pure_spin(general_deviator(), Vector3d(1.0, -2.0, 0.5), 0.5 * std::numbers::pi, 400);
}

// Plane strain has s_xz = s_yz = 0, which a quarter turn about z cannot tell from its reverse; an eighth
// turn can (R(pi/4) s R^T and R(-pi/4) s R^T differ by a quarter turn, which swaps s_xx and s_yy).
TEST(Jaumann, PureSpinEighthTurnInPlaneStrain) {
  check_pure_spin(plane_strain_deviator(), Vector3d::UnitZ(), 0.25 * std::numbers::pi, 200);
}

// One small step reproduces the Jaumann rate ds/dt = W s - s W: Q s Q^T - s = dt (W s - s W) + O((|W| dt)^2 |s|).
// With |W| dt = 1e-4 the second-order remainder is < (|W| dt)^2 |s| ~ 1e-8 |s|, i.e. 1e-4 of the first-order
// term (|W| dt |s|); tolerance 1e-3 of the first-order term. A sign error gives a 200 % error.
TEST(Jaumann, SmallStepMatchesJaumannRate) {
  const Matrix3d s0 = general_deviator();
  const Matrix3d w = spin_of(Vector3d(0.3, -0.5, 0.8) * 1e5);
  const double dt = 1e-4 / (w.norm() / std::sqrt(2.0));  // |omega| dt = 1e-4
  Matrix3d s = s0;
  update_deviatoric_stress(s, Matrix3d::Zero(), w, 26e9, dt);
  const Matrix3d rate = w * s0 - s0 * w;
  EXPECT_LE(((s - s0) - dt * rate).norm(), 1e-3 * dt * rate.norm());
}

// Without spin the update is s + 2 G dt dev(edot); dev removes the volumetric part, so s stays traceless.
// edot = diag(3, 0, 0) [1/s]: dev = diag(2, -1, -1), increment 2 * 26e9 * 1e-6 * dev = diag(104e3, -52e3, -52e3)
// Pa, exact in binary up to 1 ulp of the products.
TEST(Jaumann, StrainRateAddsTwoGTimesDeviatoricIncrement) {
  Matrix3d s = plane_strain_deviator();
  const Matrix3d s0 = s;
  Matrix3d strain_rate = Matrix3d::Zero();
  strain_rate(0, 0) = 3.0;
  update_deviatoric_stress(s, strain_rate, Matrix3d::Zero(), 26e9, 1e-6);
  Matrix3d expected = s0;
  expected.diagonal() += Vector3d(104e3, -52e3, -52e3);
  EXPECT_LE((s - expected).norm(), 8 * kEps * s0.norm());
  EXPECT_NEAR(s.trace(), 0.0, 8 * kEps * s0.norm());
}

// sigma_eq of uniaxial stress sigma (s = sigma diag(2/3, -1/3, -1/3)) is |sigma|; of pure shear tau, sqrt(3) tau.
TEST(Jaumann, VonMisesOfUniaxialStressAndPureShear) {
  const Matrix3d uniaxial = Vector3d(2.0 / 3.0, -1.0 / 3.0, -1.0 / 3.0).asDiagonal() * 300e6;
  EXPECT_NEAR(grit::sph::von_mises(uniaxial), 300e6, 4 * kEps * 300e6);
  Matrix3d shear = Matrix3d::Zero();
  shear(0, 1) = shear(1, 0) = 100e6;
  EXPECT_NEAR(grit::sph::von_mises(shear), std::sqrt(3.0) * 100e6, 4 * kEps * 1.8e8);
}

// Equivalent strain rate: incompressible uniaxial extension diag(1, -1/2, -1/2) r gives r; uniaxial strain
// diag(r, 0, 0) gives 2r/3; simple shear (edot_xy = gamma/2) gives gamma/sqrt(3).
TEST(Jaumann, EquivalentStrainRateOfStandardPaths) {
  EXPECT_NEAR(grit::sph::equivalent_strain_rate(Vector3d(1.0, -0.5, -0.5).asDiagonal() * 1e3), 1e3, 4 * kEps * 1e3);
  EXPECT_NEAR(grit::sph::equivalent_strain_rate(Vector3d(1e3, 0.0, 0.0).asDiagonal()), 2e3 / 3.0, 4 * kEps * 1e3);
  Matrix3d shear = Matrix3d::Zero();
  shear(0, 1) = shear(1, 0) = 0.5 * 1e3;
  EXPECT_NEAR(grit::sph::equivalent_strain_rate(shear), 1e3 / std::sqrt(3.0), 4 * kEps * 1e3);
}

}  // namespace

// The plane-strain closed form is the 3x3 update on the embedding, for any in-plane gradient:
// the same rotation (the Cayley transform in closed form) and the same deviatoric rate, so the two
// differ by round-off only (a few ulps of the largest term: 1e-13 of it leaves room for ~500).
TEST(Jaumann, PlaneStrainClosedFormEqualsTheEmbedding) {
  const double G = 26e9;
  const double gradients[][4] = {{3e4, -2e5, 7e5, -1e4}, {0.0, 1e6, -1e6, 0.0}, {-5e5, 0.0, 0.0, 2e5}, {1e3, 2e3, -4e3, 5e2}};
  for (const auto& g : gradients)
    for (const double dt : {1e-9, 1e-7, 1e-6}) {
      Eigen::Matrix2d L;
      L << g[0], g[1], g[2], g[3];
      const Matrix3d s3 = plane_strain_deviator();
      Eigen::Matrix2d s2 = s3.topLeftCorner<2, 2>();
      double s_zz = s3(2, 2);
      grit::sph::update_deviatoric_stress_plane_strain(s2, s_zz, L, G, dt);
      Matrix3d L3 = Matrix3d::Zero();
      L3.topLeftCorner<2, 2>() = L;
      Matrix3d expected = s3;
      update_deviatoric_stress(expected, 0.5 * (L3 + L3.transpose()), 0.5 * (L3 - L3.transpose()), G, dt);
      const double scale = std::max(s3.norm(), 2.0 * G * dt * L.norm());
      EXPECT_LT((s2 - expected.topLeftCorner<2, 2>()).norm(), 1e-13 * scale) << "dt " << dt;
      EXPECT_LT(std::abs(s_zz - expected(2, 2)), 1e-13 * scale) << "dt " << dt;
      EXPECT_EQ(expected(0, 2), 0.0);  // the embedding stays plane
    }
}
