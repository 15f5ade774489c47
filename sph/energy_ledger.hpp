#pragma once
// The target's energy ledger: where the energy went, term by term (docs/energy.md).
//
// The energy equation (sph/pair_terms.hpp) books every increment of e into one of four works, and a
// density reset (the MLS re-initialisation) moves EOS energy into heat of its own line, so
//   internal = volumetric_work + deviatoric_work + viscous_heat + artificial_stress_work + density_reset_heat
// holds to round-off (booking_error). With numerics.artificial_stress_work = "apart" the artificial
// stress's work is not booked into e but on its own line, artificial_stress_apart (the XSPH work's
// way), and artificial_stress_work stays 0. The deviatoric work is then split by state: what is stored
// elastically now, what plastic flow dissipated, and what failure released; the remainder
// (constitutive_residual) is the time-integration error of the constitutive update, which a
// consistent scheme keeps at O(dt^2) and which is negative where plastic work or stored energy
// has been booked that no work paid for.
//
// Units: J (J/m in 2D). Works are accumulated since the start; kinetic, internal and
// elastic_deviatoric are current values.
#include <cstddef>
#include <cstdint>
#include <limits>

#include "sph/particles.hpp"

namespace grit::sph {

// Elastic deviatoric energy a particle stores per unit mass, s:s / (4 G rho) (J/kg), s_zz included in
// plane strain; a failed particle stores none (its stress is released into fracture_energy).
template <int D>
double stored_deviatoric_energy(const Particles<D>& p, std::size_t i, double shear_modulus) {
  if (p.deviatoric_stress.empty() || p.failed(i)) return 0.0;
  double ss = p.deviatoric_stress[i].squaredNorm();
  if constexpr (D == 2) ss += p.stress_zz[i] * p.stress_zz[i];
  return ss / (4.0 * shear_modulus * p.density[i]);
}

struct TargetEnergy {
  double kinetic = 0.0;                 // sum m v^2 / 2 (half-step velocities)
  double internal = 0.0;                // sum m e
  double volumetric_work = 0.0;         // pressure work: the EOS's stored (and thermal-pressure) energy
  double deviatoric_work = 0.0;         // deviatoric stress work
  double elastic_deviatoric = 0.0;      // sum m s:s / (4 G rho) of intact particles: stored now
  double plastic_work = 0.0;            // sum m int sigma_y depsp / rho
  double fracture_energy = 0.0;         // work of fracture: softening work past initiation, and the deviator released at failure
  double viscous_heat = 0.0;            // artificial viscosity: numerical dissipation
  double artificial_stress_work = 0.0;  // artificial stress, booked into e: numerical
  double artificial_stress_apart = 0.0; // artificial stress, booked apart (not in e): numerical
  double xsph_work = 0.0;               // forces' work on the XSPH motion correction: not in e, numerical
  double density_reset_heat = 0.0;      // EOS energy the MLS density resets turned into heat: numerical

  double booking_error() const {
    return internal - (volumetric_work + deviatoric_work + viscous_heat + artificial_stress_work + density_reset_heat);
  }
  double constitutive_residual() const { return deviatoric_work - elastic_deviatoric - plastic_work - fracture_energy; }

  // The stored lines by name, for writers and readers that walk them (summary.json, result.h5).
  struct Line {
    const char* name;
    double TargetEnergy::*value;
    bool required;  // a summary.json must hold it (artificial_stress_apart came later)
  };
  static constexpr Line lines[] = {
      {"kinetic", &TargetEnergy::kinetic, true},
      {"internal", &TargetEnergy::internal, true},
      {"volumetric_work", &TargetEnergy::volumetric_work, true},
      {"deviatoric_work", &TargetEnergy::deviatoric_work, true},
      {"elastic_deviatoric", &TargetEnergy::elastic_deviatoric, true},
      {"plastic_work", &TargetEnergy::plastic_work, true},
      {"fracture_energy", &TargetEnergy::fracture_energy, true},
      {"viscous_heat", &TargetEnergy::viscous_heat, true},
      {"artificial_stress_work", &TargetEnergy::artificial_stress_work, true},
      {"xsph_work", &TargetEnergy::xsph_work, true},
      {"density_reset_heat", &TargetEnergy::density_reset_heat, true},
      {"artificial_stress_apart", &TargetEnergy::artificial_stress_apart, false},
  };

  TargetEnergy& operator+=(const TargetEnergy& o) {
    for (const Line& l : lines) this->*l.value += o.*l.value;
    return *this;
  }
};

// The particle with the lowest specific internal energy: e below zero beyond round-off is a state no
// physical process reaches (nothing cools a metal below its cold curve), the check of docs/energy.md
// 2b. Lower energy first, then the lower id, so the same state gives the same answer.
struct CoolestParticle {
  double specific_internal_energy = std::numeric_limits<double>::infinity();  // J/kg
  std::uint32_t id = 0;  // Particles::id
  double time = 0.0;     // s, on the target's clock

  bool cooler_than(const CoolestParticle& o) const {
    return specific_internal_energy < o.specific_internal_energy ||
           (specific_internal_energy == o.specific_internal_energy && id < o.id);
  }
};

// The coolest particle of p now. A serial scan: one read per particle, no parallel region, called
// once a step (sph::Target) and at each series sample.
template <int D>
CoolestParticle coolest_particle(const Particles<D>& p, double time) {
  CoolestParticle c;
  c.time = time;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const CoolestParticle here{p.specific_internal_energy[i], p.id[i], time};
    if (here.cooler_than(c)) c = here;
  }
  return c;
}

}  // namespace grit::sph
