// The oscillating clamped plate of Gray, Monaghan & Swift (2001): a cantilever L = 0.2 m,
// H = 0.02 m, rho = 1000 kg/m^3, E = 2 MPa, nu = 0.3975, started with the velocity of its first
// bending mode. Thin-plate (plane-strain) theory: omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)),
// kL = 1.875, so T = 0.2541 s.
//
// SPH's free surface sits at the outer particle centres, so a plate of n particle layers bends
// like one of thickness H (1 - 1/n): the period converges to theory at first order in dx (8
// layers: +22%, 12: +14%, 16: +10%, each within 1% of (1 - 1/n)^-1.5). The test therefore checks
// convergence: the period falls monotonically with resolution, and its first-order Richardson
// extrapolation from 8 and 12 layers lies within 5% of thin-plate theory.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "models.hpp"

using namespace grit::sph;

namespace {

// First cantilever mode shape, clamped at x = 0, free at x = L (Gray et al. 2001, eq. 43).
double mode_shape(double x, double L) {
  const double kL = 1.875, k = kL / L;
  return (std::cos(kL) + std::cosh(kL)) * (std::cosh(k * x) - std::cos(k * x)) +
         (std::sin(kL) - std::sinh(kL)) * (std::sinh(k * x) - std::sin(k * x));
}

double plate_period(int layers) {
  const double L = 0.2, H = 0.02, rho = 1000.0, E = 2e6, nu = 0.3975;
  const double dx = H / layers;
  auto model = test_models::elastic_model(rho, E, nu, dx);
  model.effects.artificial_stress = true;  // Gray et al.'s cure for the tensile instability of bending
  model.effects.artificial_viscosity = true;
  model.numerics.viscosity_alpha = 0.1;  // light damping: the period, not the decay, is measured
  model.numerics.viscosity_beta = 0.0;
  // Here the viscosity is there to damp the lattice's high-frequency noise, which is not volumetric:
  // the Balsara switch would let it through and the zero crossings below would be read off the noise
  // (measured: 12 layers 0.219 s, 14% under theory). So the plain viscosity, as Gray et al. ran it.
  model.numerics.viscosity_switch = ViscositySwitch::none;
  const double clamp = 4 * dx;
  auto p = lattice_block<2>(Vec<2>(-clamp, -H / 2), Vec<2>(L, H / 2), dx, rho,
                            [&](const Vec<2>& x) { return x[0] < 0.0 ? Motion::clamped : Motion::free; });
  const double v_tip = 0.002 * model.material.elastic.p_wave_speed();  // small: linear bending
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.position[i][0];
    if (x > 0.0) p.velocity[i] = Vec<2>(0.0, v_tip * mode_shape(x, L) / mode_shape(L, L));
  }
  Target<2> t(model, std::move(p));
  // Mean vertical velocity of the outer half: positive at start, it crosses zero (downwards) at
  // T/4 and (upwards) at 3T/4; the period is twice their distance.
  auto outer_velocity = [&] {
    double s = 0, m = 0;
    const auto& q = t.particles();
    for (std::size_t i = 0; i < q.size(); ++i)
      if (q.position[i][0] > L / 2) s += q.mass[i] * q.velocity[i][1], m += q.mass[i];
    return s / m;
  };
  std::vector<double> crossings;
  double v_prev = outer_velocity(), t_prev = 0.0;
  while (crossings.size() < 2 && t.time() < 0.5) {
    t.step();
    const double v = outer_velocity();
    if ((v_prev > 0) != (v > 0)) crossings.push_back(t_prev + v_prev / (v_prev - v) * (t.time() - t_prev));
    v_prev = v;
    t_prev = t.time();
  }
  if (crossings.size() < 2) return 0.0;
  return 2.0 * (crossings[1] - crossings[0]);
}

double theory_period() {
  const double L = 0.2, H = 0.02, rho = 1000.0, E = 2e6, nu = 0.3975, k = 1.875 / L;
  const double omega = std::sqrt(E * H * H * std::pow(k, 4) / (12 * rho * (1 - nu * nu)));
  return 2 * std::numbers::pi / omega;
}

}  // namespace

TEST(ClampedPlate, TheoryPeriodIsGraysValue) { EXPECT_NEAR(theory_period(), 0.2541, 5e-4); }

TEST(ClampedPlate, PeriodConvergesToThinPlateTheoryWithinFivePercent) {
  const double T = theory_period();
  const double T6 = plate_period(6), T8 = plate_period(8), T12 = plate_period(12);
  EXPECT_GT(T6, T8);
  EXPECT_GT(T8, T12);
  EXPECT_GT(T12, T) << "the thinned surface makes SPH softer, never stiffer";
  const double extrapolated = (12 * T12 - 8 * T8) / (12 - 8);  // T(n) = T_inf + C / n
  EXPECT_NEAR(extrapolated, T, 0.05 * T) << "periods " << T6 << ", " << T8 << ", " << T12 << " s";
  // The measured periods follow the thinned-plate law T (1 - 1/n)^-1.5 to a few percent.
  for (auto [n, Tn] : {std::pair{6, T6}, std::pair{8, T8}, std::pair{12, T12}})
    EXPECT_NEAR(Tn, T * std::pow(1.0 - 1.0 / n, -1.5), 0.03 * T) << n << " layers";
}
