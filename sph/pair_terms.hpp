#pragma once
// The two pair passes of a step.
//
// Momentum:  dv_i/dt = sum_j m_j A_ij g_ij,
//   A_ij = sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I + f_ij^n (R_i + R_j),  sigma = -p I + s,
//   g_ij = grad_i W_ij, or (B_i + B_j)/2 grad_i W_ij with kernel gradient correction
//   (antisymmetric in ij, so linear momentum is conserved to round-off).
// Rates, after the forces are known and with dt:
//   L_i = -sum_j V_j (v_i - v_j)^{n+1/2} (x) B_i grad_i W_ij   (exact for linear velocity with KGC)
//   drho_i/dt = -rho_i tr L_i                                  (the continuity equation)
//   de_i/dt = -1/2 sum_j m_j vbar_ij . (A_ij g_ij),  vbar = (v^{n-1/2} + v^{n+1/2})/2
// The energy rate uses the same A_ij g_ij as the momentum and the time-centred velocity, so that
// kinetic plus internal energy is conserved to round-off by the leap-frog step (Owen 2014,
// "compatible" differencing).
#include "sph/effects.hpp"
#include "sph/neighbour_grid.hpp"
#include "sph/pair_cache.hpp"
#include "sph/particles.hpp"

namespace grit::sph {

struct PairSettings {
  KernelType kernel = KernelType::cubic_spline;
  double smoothing_length = 0.0;
  bool viscosity = false;
  double alpha = 1.0, beta = 1.0;
  double stress_exponent = 4.0;        // n of the artificial stress factor f^n
  double reference_kernel_value = 1.0; // W(dx, h) for f_ij = W(r)/W(dx)
};

template <int D>
PairSettings pair_settings(const TargetModel& model);

// Writes the SPH acceleration of every particle into p.acceleration.
// Strength is on when p.deviatoric_stress is allocated, KGC when p.gradient_correction is,
// artificial stress when p.artificial_stress is. With a cache, the pass reads the gradient factors
// when this step's KGC pass left them (else it writes them) and leaves its pair forces there.
template <int D>
void compute_momentum_rate(Particles<D>& p, const NeighbourGrid<D>& grid, const PairSettings& s,
                           PairCache<D>* cache = nullptr);

// Writes density_rate, energy_rate, velocity_gradient (when allocated) and xsph_velocity (when
// allocated, with epsilon) from the velocities at the half step v + dt a. With a cache that holds
// this step's momentum pass, it reuses its gradient factors and pair forces.
template <int D>
void compute_continuum_rates(Particles<D>& p, const NeighbourGrid<D>& grid, const PairSettings& s,
                             double dt, double xsph_epsilon, PairCache<D>* cache = nullptr);

}  // namespace grit::sph
