#pragma once
// Moving-least-squares density re-initialisation (Colagrossi & Landrini 2003):
//   rho_i = sum_j m_j (beta0 + beta1 . x_ij) W_ij  (j includes i),
//   beta = A_i^-1 e1,  A_i = sum_j V_j W_ij p p^T,  p = [1, x_ij],
// which reproduces a linear density field exactly. Where A is ill-conditioned (too few
// neighbours) the zeroth-order Shepard filter rho_i = sum m_j W / sum V_j W is used instead.
// With damage there are three phases. Intact and failed particles each sum over their own phase
// only; softening particles (past the criterion, not failed: a crack opening) keep the continuity
// density and are left out of the others' sums, since a reset across an opening crack moves EOS
// energy that no work paid for (docs/energy.md 2b).
#include <cstddef>
#include <vector>

#include "sph/effects.hpp"
#include "sph/neighbour_grid.hpp"
#include "sph/particles.hpp"

namespace grit::sph {

// With a reference density per particle (the EOS's zero-pressure density at the particle's energy,
// zero_pressure_densities) the filter smooths the compression ratio rho / rho_ref instead of rho:
// rho_i = rho_ref,i sum_j (m_j / rho_ref,j) (beta0 + beta1 . x_ij) W_ij. A heated shear band expands
// at zero stress (Mie-Grueneisen: rho_0p falls by Gamma rho0 e / K, several per cent), and smoothing
// the density across it would compress the hot particles and stretch the cold ones by GPa, energy no
// work paid (docs/energy.md 2b); the ratio is uniform there, and MLS keeps a uniform field exactly.
// Without one (null) the filter smooths rho itself.
//
// Replaces p.density; `scratch` keeps the new values until all are computed (no allocation once
// sized). Returns the number of particles that fell back to Shepard.
template <int D>
std::size_t reinitialise_density_mls(Particles<D>& p, const NeighbourGrid<D>& grid, const Numerics& num,
                                     std::vector<double>& scratch,
                                     const std::vector<double>* reference_density = nullptr);

}  // namespace grit::sph
