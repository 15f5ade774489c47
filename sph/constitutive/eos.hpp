#pragma once
// Equations of state p(rho, e) for the pressure part of sigma = -p I + s (p > 0 in compression).
//
// The member functions are constexpr, allocation-free and branch-light: call them inside particle
// loops. Pick the alternative of `Eos` once with std::visit OUTSIDE the loop, e.g.
//   std::visit([&](const auto& eos) { for (i...) p[i] = eos.pressure(rho[i], e[i]); }, model_eos);

#include <algorithm>
#include <cmath>
#include <variant>

namespace grit::sph {

// p = K (rho/rho0 - 1); no energy dependence. Cheap; fine for weak compression.
struct LinearEos {
  double reference_density = 0.0;  // rho0 [kg/m^3]
  double bulk_modulus = 0.0;       // K [Pa]

  [[nodiscard]] constexpr double pressure(double density, double /*specific_internal_energy*/) const noexcept {
    return bulk_modulus * (density / reference_density - 1.0);
  }
  // c^2 = dp/drho = K / rho0 [m^2/s^2]; always positive, so no floor is needed.
  [[nodiscard]] constexpr double bulk_sound_speed_squared(double /*density*/,
                                                          double /*specific_internal_energy*/) const noexcept {
    return bulk_modulus / reference_density;
  }
  // The stored compression energy e_c(rho) = int_rho0^rho p / rho'^2 drho' [J/kg]
  //   = (K / rho0) (ln(rho / rho0) + rho0 / rho - 1),
  // what the pressure work -int p tr(L) / rho dt must equal (the energy ledger's EOS line).
  [[nodiscard]] double compression_energy(double density) const noexcept {
    return bulk_modulus / reference_density *
           (std::log(density / reference_density) + reference_density / density - 1.0);
  }
  // The density at which p = 0 [kg/m^3]: rho0, whatever the energy.
  [[nodiscard]] constexpr double zero_pressure_density(double /*specific_internal_energy*/) const noexcept {
    return reference_density;
  }
  // e on the isentrope through (rho0, e = 0) at density rho [J/kg]: with no e-dependence, e_c(rho).
  [[nodiscard]] double isentrope_energy(double density) const noexcept { return compression_energy(density); }

  void validate() const;
};

// Mie-Grueneisen EOS with a linear Us-up Hugoniot, in the Liu & Liu (2003) form:
//   eta = rho/rho0 - 1,
//   p_H = a0 eta + b0 eta^2 + c0 eta^3 (eta > 0),  p_H = a0 eta (eta <= 0),
//   a0 = rho0 C0^2, b0 = a0 (1 + 2 (S - 1)), c0 = a0 (2 (S - 1) + 3 (S - 1)^2),
//   p = (1 - Gamma0 eta / 2) p_H + Gamma0 rho e.
struct MieGruneisenEos {
  double reference_density = 0.0;  // rho0 [kg/m^3]
  double bulk_sound_speed = 0.0;   // C0 [m/s], intercept of the Us-up line
  double hugoniot_slope = 0.0;     // S [-], slope of the Us-up line
  double gruneisen_gamma = 0.0;    // Gamma0 [-]

  // The isentropic bulk sound speed squared is floored at this fraction of C0^2 (c >= 0.01 C0). In deep
  // expansion (eta < about -0.4 for metals) the formula goes negative: that state is mechanically
  // unstable (spinodal) and the material has failed long before; the floor only keeps sqrt(c^2), the
  // artificial viscosity and the time-step estimate finite and positive there.
  static constexpr double sound_speed_squared_floor_fraction = 1e-4;

  [[nodiscard]] constexpr double a0() const noexcept { return reference_density * bulk_sound_speed * bulk_sound_speed; }
  [[nodiscard]] constexpr double b0() const noexcept { return a0() * (1.0 + 2.0 * (hugoniot_slope - 1.0)); }
  [[nodiscard]] constexpr double c0() const noexcept {
    const double s1 = hugoniot_slope - 1.0;
    return a0() * (2.0 * s1 + 3.0 * s1 * s1);
  }

  // Hugoniot reference pressure p_H(eta) [Pa].
  [[nodiscard]] constexpr double hugoniot_pressure(double eta) const noexcept {
    return eta > 0.0 ? eta * (a0() + eta * (b0() + eta * c0())) : a0() * eta;
  }
  // dp_H/deta [Pa]; continuous at eta = 0 (both branches give a0).
  [[nodiscard]] constexpr double hugoniot_pressure_slope(double eta) const noexcept {
    return eta > 0.0 ? a0() + eta * (2.0 * b0() + 3.0 * c0() * eta) : a0();
  }

  [[nodiscard]] constexpr double pressure(double density, double specific_internal_energy) const noexcept {
    const double eta = density / reference_density - 1.0;
    return (1.0 - 0.5 * gruneisen_gamma * eta) * hugoniot_pressure(eta) +
           gruneisen_gamma * density * specific_internal_energy;
  }

  // Isentropic c^2 = dp/drho|_e + (p / rho^2) dp/de|_rho, floored (see above) [m^2/s^2].
  //   dp/drho|_e = [ -Gamma0/2 p_H + (1 - Gamma0 eta/2) p_H'(eta) ] / rho0 + Gamma0 e,  dp/de|_rho = Gamma0 rho.
  [[nodiscard]] constexpr double bulk_sound_speed_squared(double density, double specific_internal_energy) const noexcept {
    const double eta = density / reference_density - 1.0;
    const double p_h = hugoniot_pressure(eta);
    const double factor = 1.0 - 0.5 * gruneisen_gamma * eta;
    const double p = factor * p_h + gruneisen_gamma * density * specific_internal_energy;
    const double dp_drho = (factor * hugoniot_pressure_slope(eta) - 0.5 * gruneisen_gamma * p_h) / reference_density +
                           gruneisen_gamma * specific_internal_energy;
    const double c2 = dp_drho + gruneisen_gamma * p / density;
    return std::max(c2, sound_speed_squared_floor_fraction * bulk_sound_speed * bulk_sound_speed);
  }

  // The density at which p = 0 at energy e [kg/m^3]: below rho0 when e > 0 (thermal pressure is
  // balanced by expansion). On the expansion branch p = 0 is the quadratic
  //   -Gamma0 a0/2 eta^2 + (a0 + Gamma0 rho0 e) eta + Gamma0 rho0 e = 0,
  // whose root near eta = -Gamma0 e / C0^2 is taken in the cancellation-free form 2c / (-b - sqrt(b^2 - 4ac)).
  // For e <= 0 it returns rho0 (there p(rho0, e) = Gamma0 rho0 e <= 0: a cold state, already tension-free at rho0).
  [[nodiscard]] double zero_pressure_density(double specific_internal_energy) const noexcept {
    if (!(specific_internal_energy > 0.0)) return reference_density;
    const double a = -0.5 * gruneisen_gamma * a0();
    const double b = a0() + gruneisen_gamma * reference_density * specific_internal_energy;
    const double c = gruneisen_gamma * reference_density * specific_internal_energy;
    const double eta = 2.0 * c / (-b - std::sqrt(b * b - 4.0 * a * c));
    return reference_density * (1.0 + std::max(eta, -1.0));
  }

  // e on the isentrope through (rho0, e = 0) at density rho [J/kg]: the energy a state at rho holds
  // with no heat, the elastic compression (or dilation) energy, >= 0 on either side of rho0 (p has
  // the sign of rho - rho0 there). de/drho = p(rho, e) / rho^2, an ODE through the thermal term
  // Gamma rho e, integrated from rho0 by `steps` steps of RK4: fourth order, within 1e-7 of the
  // converged value at |eta| = 0.3 with the default 32 (MieGruneisenEos.IsentropeEnergy).
  static constexpr int isentrope_steps = 32;
  [[nodiscard]] double isentrope_energy(double density, int steps = isentrope_steps) const noexcept {
    const double step = (density - reference_density) / steps;
    auto slope = [&](double rho, double e) { return pressure(rho, e) / (rho * rho); };
    double rho = reference_density, e = 0.0;
    for (int k = 0; k < steps; ++k) {
      const double k1 = slope(rho, e);
      const double k2 = slope(rho + 0.5 * step, e + 0.5 * step * k1);
      const double k3 = slope(rho + 0.5 * step, e + 0.5 * step * k2);
      const double k4 = slope(rho + step, e + step * k3);
      e += step / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      rho += step;
    }
    return e;
  }

  void validate() const;
};

using Eos = std::variant<LinearEos, MieGruneisenEos>;

// Validates whichever alternative `eos` holds.
void validate(const Eos& eos);

// rho0 of whichever alternative `eos` holds [kg/m^3].
[[nodiscard]] inline double reference_density(const Eos& eos) noexcept {
  return std::visit([](const auto& e) { return e.reference_density; }, eos);
}

}  // namespace grit::sph
