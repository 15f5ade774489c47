#pragma once
// Small target models shared by the SPH tests.
#include <cmath>

#include "sph/effects.hpp"
#include "sph/lattice.hpp"
#include "sph/target.hpp"

namespace grit::sph::test_models {

// A linear-elastic solid with a linear EOS (p = K (rho/rho0 - 1)); nothing else on.
inline TargetModel elastic_model(double rho0, double youngs, double poisson, double dx) {
  TargetModel m;
  m.material.name = "test-elastic";
  m.material.elastic = {rho0, youngs, poisson};
  m.material.eos = LinearEos{rho0, m.material.elastic.bulk_modulus()};
  m.numerics.particle_spacing = dx;
  m.effects = Effects{};
  m.effects.artificial_viscosity = false;
  return m;
}

// A cubic block of cells^D lattice sites (spacing dx, rho 2700) with a smooth, non-symmetric
// velocity field of shear, compression and rotation, of amplitude `speed` (m/s).
template <int D>
Particles<D> shaken_block(int cells, double dx, double speed) {
  Particles<D> p = lattice_block<D>(Vec<D>::Zero(), Vec<D>::Constant(cells * dx), dx, 2700.0);
  const double L = cells * dx;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<D> x = p.position[i] / L;
    p.velocity[i][0] = speed * std::sin(3.1 * x[1] + 0.4) * std::cos(2.3 * x[0]);
    p.velocity[i][1] = speed * std::cos(2.7 * x[0] - 0.2) + 0.3 * speed * x[1];
    if constexpr (D == 3) p.velocity[i][2] = -speed * std::sin(1.9 * x[2] + x[0]);
  }
  return p;
}

}  // namespace grit::sph::test_models
