// The surface's traction test (docs/energy.md section 4f). A uniform stress sigma in a block with a
// free face is out of balance only at that face: the continuum's resultant is the traction sigma . n
// per unit area, on the material at the face. A particle method should put it on the face's layer of
// particles (the layer whose volume borders the face) and leave the layers below it in balance, up to
// the kernel's reach: the second layer's support is cut by the face too (|sum V grad W| h is 0.06
// there, 0.6 on the face's layer, at h/dx 1.3), so it may carry a share of that order.
//
// Measured on the central column below the free top face of a lattice block, each layer's force
// m a / (sigma . n dx^(D-1)) (3D, h/dx 1.3):
//   plain SPH                   0.904  0.090  0.000
//   KGC, full                   1.405 -0.315 -0.086   the face's layer pushed 40 % too hard, the next pulled back
//   KGC, tangential             0.926  0.092 -0.016
// The full correction's pattern under the wall's pressure is what lifts a Taylor bar's rim off the
// wall into a lip.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "models.hpp"
#include "sph/kernel_correction.hpp"
#include "sph/lattice.hpp"
#include "sph/pair_terms.hpp"

using namespace grit::sph;

namespace {

enum class Gradient { plain, kgc_full, kgc_tangential };

// Shares of the traction carried by the first `layers` layers below the top face (z = the block's
// last coordinate), for a uniform stress: shear sigma_xz = tau (the force along x) or an isotropic
// pressure (the force along z).
template <int D>
std::vector<double> traction_shares(Gradient gradient, bool shear, int layers) {
  const double dx = 1e-3, tau = 1e8;
  TargetModel model = test_models::elastic_model(2700.0, 70e9, 0.33, dx);
  model.effects.kernel_gradient_correction = gradient != Gradient::plain;
  model.numerics.kgc_surface = gradient == Gradient::kgc_tangential ? KgcSurface::tangential : KgcSurface::full;
  const int lateral = 14, depth = 10;
  Vec<D> hi = Vec<D>::Constant(lateral * dx);
  hi[D - 1] = depth * dx;
  Particles<D> p = lattice_block<D>(Vec<D>::Zero(), hi, dx, 2700.0);
  const std::size_t n = p.size();
  p.deviatoric_stress.assign(n, Mat<D>::Zero());
  p.gradient_correction.assign(n, Mat<D>::Identity());
  Mat<D> sigma = Mat<D>::Zero();
  if (shear) {
    sigma(0, D - 1) = sigma(D - 1, 0) = tau;
    p.deviatoric_stress.assign(n, sigma);
  } else {
    sigma = -tau * Mat<D>::Identity();
    for (std::size_t i = 0; i < n; ++i) p.pressure[i] = tau;
  }
  NeighbourGrid<D> grid;
  grid.build(p.position, 2.0 * model.numerics.smoothing_length());
  if (model.effects.kernel_gradient_correction)
    compute_gradient_correction(p, grid, model.numerics, p.gradient_correction);
  compute_momentum_rate(p, grid, pair_settings<D>(model));

  // sigma . n on the top face (n = +e_z); the face's layer is pulled by -sigma . n.
  const Vec<D> traction = sigma.col(D - 1);
  const int component = shear ? 0 : D - 1;
  const double scale = -traction[component] * std::pow(dx, D - 1);
  std::vector<double> share(layers, 0.0);
  std::vector<int> count(layers, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D>& x = p.position[i];
    bool central = true;
    for (int d = 0; d + 1 < D; ++d) central = central && std::abs(x[d] - 0.5 * lateral * dx) < 0.6 * dx;
    const int layer = static_cast<int>(std::floor((hi[D - 1] - x[D - 1]) / dx));
    if (!central || layer >= layers) continue;
    share[layer] += p.mass[i] * p.acceleration[i][component] / scale;
    ++count[layer];
  }
  for (int k = 0; k < layers; ++k) share[k] /= count[k];
  return share;
}

std::string shares_text(const std::vector<double>& s) {
  std::string t;
  for (double v : s) t += std::to_string(v) + " ";
  return t;
}

template <int D>
void check_pattern(Gradient gradient, bool shear) {
  const std::vector<double> s = traction_shares<D>(gradient, shear, 4);
  double total = 0.0;
  for (double v : s) total += v;
  // The whole column carries the traction: the kernel's normalisation on the lattice (0.7 % at
  // h/dx 1.3) bounds what it may miss.
  EXPECT_NEAR(total, 1.0, 0.02) << shares_text(s);
  if (gradient == Gradient::kgc_full) {
    // The pattern the docs explain the lip with: too much on the face, the next layer pulled back.
    EXPECT_GT(s[0], 1.2) << shares_text(s);
    EXPECT_LT(s[1], -0.1) << shares_text(s);
    return;
  }
  EXPECT_GT(s[0], 0.85) << shares_text(s);
  EXPECT_LT(s[0], 1.05) << shares_text(s);
  for (int k = 1; k < 4; ++k) {
    EXPECT_GT(s[k], -0.05) << "layer " << k << ": " << shares_text(s);
    EXPECT_LT(s[k], 0.15) << "layer " << k << ": " << shares_text(s);
  }
}

}  // namespace

TEST(SurfaceTraction, PlainSphPutsTheShearTractionOnTheFace3D) { check_pattern<3>(Gradient::plain, true); }
TEST(SurfaceTraction, PlainSphPutsThePressureOnTheFace3D) { check_pattern<3>(Gradient::plain, false); }
TEST(SurfaceTraction, FullKgcOverloadsTheFaceAndPullsTheNextLayer3D) { check_pattern<3>(Gradient::kgc_full, true); }
TEST(SurfaceTraction, FullKgcOverloadsTheFaceUnderPressure3D) { check_pattern<3>(Gradient::kgc_full, false); }
TEST(SurfaceTraction, TangentialKgcPutsTheShearTractionOnTheFace3D) { check_pattern<3>(Gradient::kgc_tangential, true); }
TEST(SurfaceTraction, TangentialKgcPutsThePressureOnTheFace3D) { check_pattern<3>(Gradient::kgc_tangential, false); }
TEST(SurfaceTraction, TangentialKgcPutsTheShearTractionOnTheFace2D) { check_pattern<2>(Gradient::kgc_tangential, true); }
TEST(SurfaceTraction, TangentialKgcPutsThePressureOnTheFace2D) { check_pattern<2>(Gradient::kgc_tangential, false); }
TEST(SurfaceTraction, FullKgcOverloadsTheFace2D) { check_pattern<2>(Gradient::kgc_full, true); }

// What the tangential correction keeps of KGC: on the face's layer the velocity gradient of a linear
// field is exact along the face (the derivatives the face's own stretching and shear are made of),
// and across it it is the plain gradient's (to the blend's 1 - |z|^2 / (|z|^2 + delta^2), 0.7 % there).
TEST(SurfaceTraction, TangentialKgcIsExactAlongTheFace3D) {
  const double dx = 1e-3;
  const int lateral = 12, depth = 8;
  Mat<3> G;
  G << 120.0, -35.0, 61.0, 17.0, -80.0, 44.0, -23.0, 9.0, 150.0;
  auto face_gradients = [&](bool kgc) {
    TargetModel model = test_models::elastic_model(1000.0, 1e9, 0.3, dx);
    model.effects.kernel_gradient_correction = kgc;
    model.numerics.kgc_surface = KgcSurface::tangential;
    Particles<3> p = lattice_block<3>(Vec<3>::Zero(), Vec<3>(lateral * dx, lateral * dx, depth * dx), dx, 1000.0);
    const std::size_t n = p.size();
    p.gradient_correction.assign(n, Mat<3>::Identity());
    p.velocity_gradient.resize(n);
    p.deviatoric_stress.assign(n, Mat<3>::Zero());
    for (std::size_t i = 0; i < n; ++i) {
      p.velocity[i] = G * p.position[i];
      p.acceleration[i].setZero();
    }
    NeighbourGrid<3> grid;
    grid.build(p.position, 2.0 * model.numerics.smoothing_length());
    if (kgc) compute_gradient_correction(p, grid, model.numerics, p.gradient_correction);
    compute_continuum_rates(p, grid, pair_settings<3>(model), 1e-12, 0.0);
    std::vector<Mat<3>> L;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec<3>& x = p.position[i];
      const bool central =
          std::abs(x.x() - 0.5 * lateral * dx) < 0.6 * dx && std::abs(x.y() - 0.5 * lateral * dx) < 0.6 * dx;
      if (central && x.z() > (depth - 1) * dx) L.push_back(p.velocity_gradient[i]);
    }
    return L;
  };
  const std::vector<Mat<3>> corrected = face_gradients(true), plain = face_gradients(false);
  ASSERT_EQ(corrected.size(), 4u);
  for (std::size_t k = 0; k < corrected.size(); ++k) {
    const Mat<3>& L = corrected[k];
    EXPECT_LT((L.col(0) - G.col(0)).norm(), 1e-10 * G.norm()) << L;
    EXPECT_LT((L.col(1) - G.col(1)).norm(), 1e-10 * G.norm()) << L;
    const Vec<3> plain_normal = plain[k].col(2);
    EXPECT_LT((L.col(2) - plain_normal).norm(), 0.02 * plain_normal.norm()) << L << "\nplain\n" << plain[k];
    EXPECT_GT((plain_normal - G.col(2)).norm(), 0.3 * G.col(2).norm()) << "the plain normal derivative is not exact there";
  }
}
