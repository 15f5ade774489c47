#pragma once
// Kernel gradient correction (Bonet & Lok 1999; Randles & Libersky 1996):
//   B_i = M_i^-1,  M_i = sum_j (m_j / rho_i) grad_i W_ij (x) (x_j - x_i),
// so that sum_j (m_j / rho_i) (f_j - f_i) B_i grad_i W_ij is exact for linear f. The weights are
// m_j / rho_i (not V_j = m_j / rho_j) because that is the velocity gradient whose adjoint is the
// momentum equation's sigma / rho^2 form (sph/pair_terms.hpp): the same B then enters both.
// M is symmetric positive definite on a well-filled support; where it is not (free corners,
// isolated or failed particles) B falls back to the identity, i.e. the plain SPH gradient.
// numerics.kgc_surface = tangential corrects at a free surface only the directions along it: the
// full B puts 1.4 times a uniform stress's traction on the face's layer and pulls the next layer back
// (tests/sph/test_surface_traction.cpp, docs/energy.md section 4f); the tangential B~ = B - (B - I) P
// (sph/kernel_correction.cpp) puts it on the face as plain SPH does. Its gradient is exact along the
// face and plain across it, so a rigid rotation's is not a pure spin there (nor is plain SPH's):
// angular momentum is not conserved to round-off, as it is with the full B.
#include <cstddef>

#include "sph/effects.hpp"
#include "sph/neighbour_grid.hpp"
#include "sph/pair_cache.hpp"
#include "sph/particles.hpp"

namespace grit::sph {

// Fills B (size N) and returns the number of particles that fell back to B = I. With a cache it
// also leaves there the gradient factor W'(r)/r of every listed pair, for the passes that follow.
template <int D>
std::size_t compute_gradient_correction(const Particles<D>& p, const NeighbourGrid<D>& grid,
                                        const Numerics& num, Array<Mat<D>>& B, PairCache<D>* cache = nullptr);

}  // namespace grit::sph
