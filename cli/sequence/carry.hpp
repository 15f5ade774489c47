#pragma once
// What a sequence carries from one impact to the next (docs/decisions.md, docs/campaigns.md):
// positions, density, stress, plastic strain and damage stay; the detached material is removed and
// counted as eroded; the target is put at rest; and, with cool_between_impacts, the heat leaves.
#include <cstddef>
#include <vector>

#include "sph/constitutive/materials.hpp"
#include "sph/particles.hpp"

namespace grit::cli {

struct CarryOptions {
  bool cool = true;                  // e down to the elastic energy the carried state holds, T to the initial
  double initial_temperature = 0.0;  // K, with thermal softening
  const sph::Material* material = nullptr;  // the target's (its EOS and shear modulus): needed to cool
};

struct Carried {
  std::size_t removed = 0;    // particles detached from the bulk, now gone
  double removed_mass = 0.0;  // their mass, kg (kg/m in 2D), summed in particle order
};

// p: the target at the end of an impact; attached: sph::find_erosion's flags for p. In place:
// cooling, removal of the detached particles, velocities and accelerations set to 0.
template <int D>
Carried carry_over(sph::Particles<D>& p, const std::vector<bool>& attached, const CarryOptions& options);

}  // namespace grit::cli
