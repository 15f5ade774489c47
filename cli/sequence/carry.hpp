#pragma once
// What a sequence carries from one impact to the next (docs/decisions.md, docs/campaigns.md):
// positions, density, stress, plastic strain, damage and the internal energy stay; the detached
// material is removed and counted as eroded; the target is put at rest; and, with
// cool_between_impacts, the heat of the impact's plastic work leaves.
#include <cstddef>
#include <span>
#include <vector>

#include "sph/particles.hpp"

namespace grit::cli {

struct CarryOptions {
  bool cool = true;                 // take the impact's plastic work out of e, T back to initial
  double initial_temperature = 0.0;  // K, with thermal softening
};

struct Carried {
  std::size_t removed = 0;    // particles detached from the bulk, now gone
  double removed_mass = 0.0;  // their mass, kg (kg/m in 2D), summed in particle order
};

// p: the target at the end of an impact; attached: sph::find_erosion's flags for p;
// plastic_work_at_launch: p.plastic_work when the impact was launched (same particles, same
// order; empty without plasticity). In place: cooling first (while p and the launch state still
// correspond), then removal of the detached particles, then velocities and accelerations set to 0.
template <int D>
Carried carry_over(sph::Particles<D>& p, const std::vector<bool>& attached,
                   std::span<const double> plastic_work_at_launch, const CarryOptions& options);

}  // namespace grit::cli
