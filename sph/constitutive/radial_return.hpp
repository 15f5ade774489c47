#pragma once
// J2 plasticity: consistent (backward-Euler) radial return onto the Johnson-Cook yield surface.
//
// Given the elastic trial deviator s (from update_deviatoric_stress), if q = sqrt(3/2 s:s) exceeds
// sigma_y(epsp), find depsp > 0 with
//     q - 3 G depsp = sigma_y(epsp + depsp)      (rate and temperature held at their step values)
// by Newton's method safeguarded with bisection on [0, (q - sigma_y(epsp))/(3G)] (this sub-bracket of
// [0, q/(3G)] is valid because sigma_y is non-decreasing in epsp), then scale s by sigma_y(new)/q.
// The explicit variant depsp = (q - sigma_y(epsp))/(3G) ignores the hardening over the step; here it is
// only the starting guess and the bracket. Perfectly plastic (strain_hardening off or B = 0) is that
// closed form, exact in one step.
// A softened particle (damage with the fracture_energy law) returns onto strength_fraction * sigma_y.
//
// With flow.rate_measure = plastic the rate in sigma_y is the plastic strain rate depsp/dt of this very
// step (Johnson & Cook's definition of their rate), so the yield test reads the static surface
// (rate factor 1 at zero plastic rate) and the return solves
//     q - 3 G depsp = sigma_y(epsp + depsp, depsp / dt)
// on the same bracket: f stays strictly decreasing because sigma_y is non-decreasing in its rate too.

#include <Eigen/Core>

#include "sph/constitutive/flow_stress.hpp"
#include "sph/constitutive/jaumann.hpp"

namespace grit::sph {

struct PlasticReturn {
  double plastic_strain_increment = 0.0;  // depsp >= 0 [-]
  double flow_stress = 0.0;               // sigma_y(epsp + depsp) [Pa]; = von_mises(s) after a yielded return
  bool yielded = false;                   // false: s was left untouched (elastic step)
};

// Convergence of the scalar solve: stop when the Newton/bisection update is below this fraction of
// depsp, or when the residual is at round-off (4 ulps of q), whichever comes first.
inline constexpr double radial_return_relative_tolerance = 1e-12;
inline constexpr int radial_return_max_iterations = 100;  // bisection alone needs < 100 to reach 1e-12

namespace detail {
// The plastic branch (q_trial > sigma_y0 > = 0); out of line because most particles are elastic.
PlasticReturn plastic_correction(Eigen::Matrix3d& deviatoric_stress, double trial_equivalent_stress,
                                 double initial_flow_stress, double plastic_strain, double equivalent_strain_rate,
                                 double temperature, const JohnsonCookFlow& flow, double shear_modulus,
                                 double strength_fraction) noexcept;
// The same with the rate depsp/dt solved for (flow.rate_measure = plastic); time_step > 0 (radial_return
// reads the static surface without one).
PlasticReturn viscoplastic_correction(Eigen::Matrix3d& deviatoric_stress, double trial_equivalent_stress,
                                      double initial_flow_stress, double plastic_strain, double temperature,
                                      const JohnsonCookFlow& flow, double shear_modulus, double strength_fraction,
                                      double time_step) noexcept;
}  // namespace detail

// deviatoric_stress: trial deviator [Pa] in, returned deviator out; plastic_strain: epsp at the start of
// the step [-]; equivalent_strain_rate [1/s] (the total rate; read only with flow.rate_measure = total)
// and temperature [K] are held fixed during the return; shear_modulus G [Pa] > 0; time_step dt [s]
// (read only with flow.rate_measure = plastic; without it, dt <= 0, that measure reads rate 0).
// The caller adds plastic_strain_increment to its epsp and, if it tracks temperature, heats with
// temperature_increment(flow_stress, plastic_strain_increment, ...).
// strength_fraction in (0, 1] scales the yield surface (1: undamaged); flow_stress is the scaled one.
[[nodiscard]] inline PlasticReturn radial_return(Eigen::Matrix3d& deviatoric_stress, double plastic_strain,
                                                 double equivalent_strain_rate, double temperature,
                                                 const JohnsonCookFlow& flow, double shear_modulus,
                                                 double strength_fraction = 1.0, double time_step = 0.0) noexcept {
  const double q = von_mises(deviatoric_stress);
  const bool plastic_rate = flow.rate_measure == JohnsonCookFlow::RateMeasure::plastic;
  // The plastic measure tests yield at zero plastic rate: the static surface (and, without a step,
  // returns onto it).
  const double held_rate = plastic_rate ? 0.0 : equivalent_strain_rate;
  const double yield = strength_fraction * flow.flow_stress(plastic_strain, held_rate, temperature);
  if (!(q > yield)) return {0.0, yield, false};
  if (plastic_rate && time_step > 0.0)
    return detail::viscoplastic_correction(deviatoric_stress, q, yield, plastic_strain, temperature, flow,
                                           shear_modulus, strength_fraction, time_step);
  return detail::plastic_correction(deviatoric_stress, q, yield, plastic_strain, held_rate, temperature, flow,
                                    shear_modulus, strength_fraction);
}

}  // namespace grit::sph
