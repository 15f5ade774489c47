#pragma once
// Johnson-Cook flow stress, with an optional Cowper-Symonds rate law:
//   sigma_y = [A + B epsp^n] * rate factor * thermal factor,
//   JC rate factor   1 + C ln max(epsdot / epsdot0, 1),
//   CS rate factor   1 + (epsdot / D)^(1/q),
//   thermal factor   1 - T*^m,  T* = (T - Tr)/(Tm - Tr) clamped to [0, 1].
// Each term can be switched off (strain_hardening, rate_law = none, thermal_softening).

#include <algorithm>
#include <cmath>
#include <limits>

#include "sph/constitutive/thermal.hpp"

namespace grit::sph {

struct JohnsonCookFlow {
  double A = 0.0;  // initial yield stress [Pa]
  double B = 0.0;  // hardening modulus [Pa]
  double n = 1.0;  // hardening exponent [-]
  double C = 0.0;  // JC strain-rate coefficient [-]
  double reference_strain_rate = 1.0;  // epsdot0 [1/s]
  double m = 1.0;                      // thermal-softening exponent [-]
  double room_temperature = 293.0;     // Tr [K]
  double melt_temperature = 0.0;       // Tm [K] (required when thermal_softening)
  bool strain_hardening = true;        // false: perfectly plastic, sigma_y = A * factors
  enum class RateLaw { none, johnson_cook, cowper_symonds } rate_law = RateLaw::johnson_cook;
  double cowper_symonds_D = 0.0;  // D [1/s] (required when rate_law = cowper_symonds)
  double cowper_symonds_q = 0.0;  // q [-]   (required when rate_law = cowper_symonds)
  bool thermal_softening = false;  // the method switches it on only when the scene asks for it
  // Which equivalent strain rate the rate factor reads. Johnson & Cook (1983) define their
  // epsdot* as the dimensionless *plastic* strain rate, and their C is fitted to it; the total rate
  // (elastic part included) is what many explicit codes use instead (LS-DYNA's MAT_015 with VP = 0).
  // With the plastic rate the return solves for depsp and its rate depsp/dt together (radial_return).
  enum class RateMeasure { total, plastic } rate_measure = RateMeasure::total;

  // A + B epsp^n (or A when strain_hardening is off) [Pa]. Negative round-off in epsp is read as 0.
  [[nodiscard]] double hardening(double plastic_strain) const noexcept {
    if (!strain_hardening) return A;
    return A + B * std::pow(std::max(plastic_strain, 0.0), n);
  }

  // Multiplicative strain-rate factor [-]; epsdot is the equivalent strain rate [1/s] (>= 0) of the
  // rate_measure.
  [[nodiscard]] double rate_factor(double equivalent_strain_rate) const noexcept {
    switch (rate_law) {
      case RateLaw::johnson_cook:
        return 1.0 + C * std::log(std::max(equivalent_strain_rate / reference_strain_rate, 1.0));
      case RateLaw::cowper_symonds:
        return 1.0 + std::pow(std::max(equivalent_strain_rate, 0.0) / cowper_symonds_D, 1.0 / cowper_symonds_q);
      case RateLaw::none:
        break;
    }
    return 1.0;
  }

  // d(rate_factor)/d(epsdot) times epsdot [-]: the factor's logarithmic slope, finite wherever the
  // factor is (0 below the JC reference rate; the Cowper-Symonds slope at epsdot -> 0 is 0 times it).
  [[nodiscard]] double rate_factor_log_slope(double equivalent_strain_rate) const noexcept {
    switch (rate_law) {
      case RateLaw::johnson_cook:
        return equivalent_strain_rate > reference_strain_rate ? C : 0.0;
      case RateLaw::cowper_symonds:
        return std::pow(std::max(equivalent_strain_rate, 0.0) / cowper_symonds_D, 1.0 / cowper_symonds_q) /
               cowper_symonds_q;
      case RateLaw::none:
        break;
    }
    return 0.0;
  }

  // Multiplicative thermal-softening factor 1 - T*^m [-]; 1 when thermal_softening is off.
  [[nodiscard]] double thermal_factor(double temperature) const noexcept {
    if (!thermal_softening) return 1.0;
    return 1.0 - std::pow(homologous_temperature(temperature, room_temperature, melt_temperature), m);
  }

  // sigma_y(epsp, epsdot, T) [Pa].
  [[nodiscard]] double flow_stress(double plastic_strain, double equivalent_strain_rate,
                                   double temperature) const noexcept {
    return hardening(plastic_strain) * rate_factor(equivalent_strain_rate) * thermal_factor(temperature);
  }

  // d sigma_y / d epsp at fixed rate and temperature [Pa]. At epsp = 0 with n < 1 the slope is
  // infinite: returns +infinity (never NaN); radial_return copes with that.
  [[nodiscard]] double hardening_slope(double plastic_strain, double equivalent_strain_rate,
                                       double temperature) const noexcept {
    if (!strain_hardening || B == 0.0) return 0.0;
    const double scale = rate_factor(equivalent_strain_rate) * thermal_factor(temperature);
    if (scale == 0.0) return 0.0;  // molten: no strength, no hardening (avoids inf * 0)
    const double epsp = std::max(plastic_strain, 0.0);
    if (epsp == 0.0) {
      if (n < 1.0) return std::numeric_limits<double>::infinity();
      return n == 1.0 ? B * scale : 0.0;
    }
    return B * n * std::pow(epsp, n - 1.0) * scale;
  }

  // Throws std::invalid_argument naming the bad parameter and the accepted range.
  void validate() const;
};

}  // namespace grit::sph
