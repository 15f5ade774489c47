#pragma once
// The effects a scene can list: the enumeration alone, for the declarations that name their owner
// (sph/particles.hpp's fields, sph/timers.hpp's stages). The table that describes each is in
// sph/effects.hpp.

namespace grit::sph {

// The effects a scene can list, in pipeline order (after the target's: the scene-level ones).
enum class Effect {
  elasticity,
  plasticity,
  thermal_softening,
  damage,
  artificial_viscosity,
  artificial_stress,
  kernel_gradient_correction,
  mls_density,
  xsph,
  gravity,   // the target's and the impactors' (the flag is Effects::gravity, a vector)
  friction,  // the contact's (coupling), not the target's: no Effects flag
};

}  // namespace grit::sph
