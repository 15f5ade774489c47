#pragma once
// Moving-least-squares density re-initialisation (Colagrossi & Landrini 2003):
//   rho_i = sum_j m_j (beta0 + beta1 . x_ij) W_ij  (j includes i),
//   beta = A_i^-1 e1,  A_i = sum_j V_j W_ij p p^T,  p = [1, x_ij],
// which reproduces a linear density field exactly. Where A is ill-conditioned (too few
// neighbours) the zeroth-order Shepard filter rho_i = sum m_j W / sum V_j W is used instead.
// With damage, failed and intact particles are separate phases: each sums over its own phase only.
#include <cstddef>
#include <vector>

#include "sph/effects.hpp"
#include "sph/neighbour_grid.hpp"
#include "sph/particles.hpp"

namespace grit::sph {

// Replaces p.density; `scratch` keeps the new values until all are computed (no allocation once
// sized). Returns the number of particles that fell back to Shepard.
template <int D>
std::size_t reinitialise_density_mls(Particles<D>& p, const NeighbourGrid<D>& grid,
                                     const Numerics& num, std::vector<double>& scratch);

}  // namespace grit::sph
