#pragma once
// Johnson-Cook (1985) cumulative ductile damage:
//   D += depsp / eps_f,
//   eps_f = max( (D1 + D2 exp(D3 sigma*)) (1 + D4 ln max(epsdot/epsdot0, 1)) (1 + D5 T*), eps_f,min ),
//   sigma* = -p / sigma_eq (stress triaxiality), T* homologous temperature clamped to [0, 1].
// Beyond sigma*_max = maximum_triaxiality, the end of the triaxiality range the fit was made on, the
// stress term continues as Rice & Tracey's (1969) void-growth law, continuous at sigma*_max:
//   (D1 + D2 exp(D3 sigma*_max)) exp(-3/2 (sigma* - sigma*_max)),
// instead of the fit's extrapolation, which for D1 < 0 falls to zero at a finite sigma*.
// No damage accumulates at sigma* <= triaxiality_cutoff (Bao & Wierzbicki 2005: no ductile fracture
// below sigma* = -1/3, i.e. under strong compression).
//
// What happens once the criterion is met is the evolution law (docs/constitutive.md section 6b):
//  - instant: the Johnson-Cook sum is the damage; the particle fails at D >= 1 with its full strength.
//    Without a length scale the energy a crack takes shrinks with the particle size (it localises in
//    one row of particles), so fracture does not converge with resolution.
//  - fracture_energy (Hillerborg et al. 1976; the crack band of Bazant & Oh 1983): the Johnson-Cook
//    sum is the initiation criterion; past it the damage D softens the yield stress and the tensile
//    pressure by (1 - D) and grows as
//        dD = sigma_y depsp L / (2 G_f)     (sigma_y the undamaged flow stress, L the particle size),
//    so that the work of the softened stress in a band of one particle up to D = 1 is
//        int (1 - D) sigma_y depsp L = 2 G_f int_0^1 (1 - D) dD = G_f per unit crack area,
//    whatever the flow stress did meanwhile: the energy a crack takes is the material's, not the
//    particle size's. For a constant flow stress it is linear softening over the opening 2 G_f / sigma_y.
// The particle has failed at D >= 1 in either law.
//
// The crack band fixes the energy per unit crack area; where cracks start and how many branch is
// decided by the criterion, which at one particle sees the strain concentration sharpen as the
// particles shrink (a corner's field is singular). With nonlocal_radius R > 0 the criterion's
// increments are averaged over R (Pijaudier-Cabot & Bazant 1987) before they are summed: initiation
// is read over a length of the material, softening stays in the band of one particle.

#include <algorithm>
#include <cmath>
#include <limits>

#include "sph/constitutive/thermal.hpp"

namespace grit::sph {

// sigma* = -p / sigma_eq [-]; 0 where sigma_eq <= 0 (no deviatoric stress: no shear-driven damage, no NaN).
[[nodiscard]] constexpr double stress_triaxiality(double pressure, double equivalent_stress) noexcept {
  return equivalent_stress > 0.0 ? -pressure / equivalent_stress : 0.0;
}

enum class DamageEvolution { instant, fracture_energy };

struct JohnsonCookDamage {
  DamageEvolution evolution = DamageEvolution::instant;
  double fracture_energy = 0.0;  // G_f [J/m^2] (fracture_energy evolution): energy per unit crack area
  // R [m] (fracture_energy evolution): the criterion's increments are averaged over this radius
  // before they are summed (sph/nonlocal_average.hpp), so that where a crack starts is decided over
  // a length of the material, not at one particle; 0: the local criterion.
  double nonlocal_radius = 0.0;
  double D1 = 0.0, D2 = 0.0, D3 = 0.0, D4 = 0.0, D5 = 0.0;  // [-]
  double reference_strain_rate = 1.0;                        // epsdot0 [1/s]
  double room_temperature = 293.0;                           // Tr [K]
  double melt_temperature = 0.0;                             // Tm [K] (required when D5 != 0)
  // Floor on eps_f [-]. The JC fit goes to zero and below at high triaxiality when D1 < 0 (Al6061-T6:
  // at sigma* > ln(1.45/0.77)/0.47 = 1.35); 0.01 keeps eps_f positive there, i.e. an almost brittle
  // response to 1 % plastic strain in strong triaxial tension.
  double minimum_failure_strain = 0.01;
  double triaxiality_cutoff = -1.0 / 3.0;  // [-]; no damage at sigma* <= cutoff (Bao-Wierzbicki)
  // [-]; upper end of the fit's triaxiality range; +infinity: the fit everywhere.
  double maximum_triaxiality = std::numeric_limits<double>::infinity();
  static constexpr double rice_tracey_exponent = 1.5;  // void growth rate ~ exp(3/2 sigma*) [Rice & Tracey 1969]

  // The stress term of eps_f [-]: the fit up to maximum_triaxiality, Rice-Tracey beyond.
  [[nodiscard]] double stress_term(double triaxiality) const noexcept {
    if (triaxiality > maximum_triaxiality)
      return (D1 + D2 * std::exp(D3 * maximum_triaxiality)) *
             std::exp(-rice_tracey_exponent * (triaxiality - maximum_triaxiality));
    return D1 + D2 * std::exp(D3 * triaxiality);
  }

  // eps_f(sigma*, epsdot, T) [-], >= minimum_failure_strain. May be +infinity (e.g. D3 sigma* overflow), never NaN
  // for finite inputs.
  [[nodiscard]] double failure_strain(double triaxiality, double equivalent_strain_rate,
                                      double temperature) const noexcept {
    const double rate_term = 1.0 + D4 * std::log(std::max(equivalent_strain_rate / reference_strain_rate, 1.0));
    const double thermal_term =
        D5 == 0.0 ? 1.0 : 1.0 + D5 * homologous_temperature(temperature, room_temperature, melt_temperature);
    const double eps_f = stress_term(triaxiality) * rate_term * thermal_term;
    return eps_f > minimum_failure_strain ? eps_f : minimum_failure_strain;  // a NaN product also gets the floor
  }

  // dD = depsp / eps_f [-], 0 at or below the triaxiality cutoff.
  [[nodiscard]] double damage_increment(double plastic_strain_increment, double triaxiality,
                                        double equivalent_strain_rate, double temperature) const noexcept {
    if (!(triaxiality > triaxiality_cutoff) || plastic_strain_increment == 0.0) return 0.0;
    return plastic_strain_increment / failure_strain(triaxiality, equivalent_strain_rate, temperature);
  }

  bool softens() const noexcept { return evolution == DamageEvolution::fracture_energy; }

  // Fraction of the yield stress and of the tensile pressure a particle of damage D keeps [-].
  [[nodiscard]] double strength_fraction(double damage) const noexcept {
    return softens() ? std::max(1.0 - damage, 0.0) : 1.0;
  }

  // dD of the fracture_energy law [-]: sigma_y depsp L / (2 G_f), with the undamaged flow stress sigma_y [Pa],
  // the plastic strain increment depsp [-] and the particle size L [m].
  [[nodiscard]] double softening_increment(double undamaged_flow_stress, double plastic_strain_increment,
                                           double particle_size) const noexcept {
    return undamaged_flow_stress * plastic_strain_increment * particle_size / (2.0 * fracture_energy);
  }

  // Throws std::invalid_argument naming the bad parameter and the accepted range.
  void validate() const;
};

// A failed particle (D >= 1) carries no deviatoric stress and no tension [method.md, section 4].
[[nodiscard]] constexpr bool has_failed(double damage) noexcept { return damage >= 1.0; }
[[nodiscard]] constexpr double failed_pressure(double pressure) noexcept { return pressure > 0.0 ? pressure : 0.0; }

}  // namespace grit::sph
