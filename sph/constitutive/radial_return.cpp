#include "sph/constitutive/radial_return.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace grit::sph::detail {

namespace {

struct YieldAndSlope {
  double yield;  // sigma_y(epsp0 + d) [Pa]
  double slope;  // d sigma_y / d d [Pa]
};

// The root d of f(d) = q - 3G d - sigma_y(d) in (0, hi]: f is strictly decreasing with f(0) > 0 >= f(hi)
// (sigma_y non-decreasing in d), so Newton's method from hi, safeguarded by bisection, stays in the
// bracket. yield_of(d) gives sigma_y and its slope at d > 0.
template <class YieldOf>
double solve_consistency(double q, double three_g, double hi, YieldOf&& yield_of) {
  constexpr double residual_tolerance = 4.0 * std::numeric_limits<double>::epsilon();
  double lo = 0.0;
  double d = hi;
  for (int iteration = 0; iteration < radial_return_max_iterations; ++iteration) {
    const YieldAndSlope y = yield_of(d);
    const double f = q - three_g * d - y.yield;
    if (f > 0.0) {
      lo = d;
    } else if (f < 0.0) {
      hi = d;
    }
    if (std::abs(f) <= residual_tolerance * q) break;  // the residual is round-off: d is as good as it gets
    // Newton step. Near x = 0 with n < 1 the slope is huge and the step tiny; the bracket test catches it.
    double next = d + f / (three_g + y.slope);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // safeguard: stay strictly inside the bracket
    const bool converged = std::abs(next - d) <= radial_return_relative_tolerance * next;
    d = next;
    if (converged || hi - lo <= radial_return_relative_tolerance * hi) break;
  }
  return d;
}

}  // namespace

PlasticReturn plastic_correction(Eigen::Matrix3d& deviatoric_stress, double trial_equivalent_stress,
                                 double initial_flow_stress, double plastic_strain, double equivalent_strain_rate,
                                 double temperature, const JohnsonCookFlow& flow, double shear_modulus,
                                 double strength_fraction) noexcept {
  const double q = trial_equivalent_stress;
  const double epsp0 = std::max(plastic_strain, 0.0);  // as JohnsonCookFlow::hardening reads negative round-off
  const double three_g = 3.0 * shear_modulus;
  // Explicit (perfectly plastic) increment: exact when sigma_y does not depend on epsp, an upper bound
  // on the root otherwise (f below is <= 0 there since sigma_y is non-decreasing).
  const double explicit_increment = (q - initial_flow_stress) / three_g;

  // Rate and temperature are held fixed during the return, so their factor is evaluated once.
  const double factor =
      strength_fraction * flow.rate_factor(equivalent_strain_rate) * flow.thermal_factor(temperature);
  if (!flow.strain_hardening || flow.B == 0.0 || factor == 0.0) {
    deviatoric_stress *= initial_flow_stress / q;
    return {explicit_increment, initial_flow_stress, true};
  }

  // sigma_y = (A + B x^n) factor and its slope factor n B x^n / x share one pow (x = epsp + d > 0: d stays
  // strictly inside (0, explicit_increment]).
  const double d = solve_consistency(q, three_g, explicit_increment, [&](double trial) {
    const double x = epsp0 + trial;
    const double power = flow.B * std::pow(x, flow.n);
    return YieldAndSlope{(flow.A + power) * factor, factor * flow.n * power / x};
  });

  const double yield = strength_fraction * flow.flow_stress(epsp0 + d, equivalent_strain_rate, temperature);
  deviatoric_stress *= yield / q;
  return {d, yield, true};
}

PlasticReturn viscoplastic_correction(Eigen::Matrix3d& deviatoric_stress, double trial_equivalent_stress,
                                      double initial_flow_stress, double plastic_strain, double temperature,
                                      const JohnsonCookFlow& flow, double shear_modulus, double strength_fraction,
                                      double time_step) noexcept {
  const double q = trial_equivalent_stress;
  const double epsp0 = std::max(plastic_strain, 0.0);
  const double three_g = 3.0 * shear_modulus;
  const double explicit_increment = (q - initial_flow_stress) / three_g;  // the root at zero rate sensitivity
  const double thermal = strength_fraction * flow.thermal_factor(temperature);
  if (thermal == 0.0) {
    deviatoric_stress *= initial_flow_stress / q;
    return {explicit_increment, initial_flow_stress, true};
  }
  const double inv_dt = 1.0 / time_step;
  const bool hardens = flow.strain_hardening && flow.B != 0.0;

  // sigma_y = thermal H(epsp0 + d) R(d / dt), with H and R non-decreasing (R(0) = 1 for both laws, so
  // f(explicit_increment) <= 0); its slope thermal [H'(x) R + H R'(rate) / dt], R'(rate) / dt = (rate R') / d.
  const double d = solve_consistency(q, three_g, explicit_increment, [&](double trial) {
    const double x = epsp0 + trial;
    const double power = hardens ? flow.B * std::pow(x, flow.n) : 0.0;
    const double hardening = flow.A + power;
    const double rate = trial * inv_dt;
    const double factor = flow.rate_factor(rate);
    return YieldAndSlope{thermal * hardening * factor,
                         thermal * ((hardens ? flow.n * power / x : 0.0) * factor +
                                    hardening * flow.rate_factor_log_slope(rate) / trial)};
  });

  const double yield = thermal * flow.hardening(epsp0 + d) * flow.rate_factor(d * inv_dt);
  deviatoric_stress *= yield / q;
  return {d, yield, true};
}

}  // namespace grit::sph::detail
