#pragma once
// The two pair passes of a step: a variationally consistent pair (Bonet & Lok 1999), in which the
// momentum equation is the adjoint of the velocity gradient that the constitutive update uses, so
// that the work the energy equation books into a particle is the work of that particle's own stress
// on its own strain rate, with or without kernel gradient correction (docs/energy.md).
//
// Velocity gradient (B_i = I without KGC; B_i = M_i^-1 makes it exact for linear velocity fields):
//   L_i = -(1/rho_i) sum_j m_j v_ij (x) B_i grad_i W_ij
// Momentum, its adjoint (sum_i m_i a_i . v_i = -sum_i m_i sigma_i : L_i / rho_i for any v):
//   dv_i/dt = sum_j m_j [T_i + T_j - Pi_ij I + f_ij^n (R_i + R_j)] grad_i W_ij,  T_i = sigma_i B_i / rho_i^2
//   (the bracket is symmetric in ij and grad_i W_ij antisymmetric: linear momentum to round-off;
//   and, where B_i is exact, a rigid rotation does no work, so angular momentum too).
// Rates, after the forces are known and with dt, v^{n+1/2} = v + dt a and vbar = v + dt a / 2:
//   L_i from v^{n+1/2}                        (the constitutive update's strain rate and spin)
//   drho_i/dt = -rho_i tr L_i                  (continuity)
//   de_i/dt = sigma_i : Lbar_i / rho_i          (Lbar_i: L_i of vbar; the own-stress work)
//           + 1/2 sum_j m_j Pi_ij vbar_ij . grad_i W_ij                (viscous heating)
//           - 1/2 sum_j m_j f_ij^n vbar_ij . (R_i + R_j) grad_i W_ij   (artificial stress)
// With the time-centred vbar, kinetic plus internal energy is conserved to round-off by the
// leap-frog step, and each term is booked on its own ledger line (Particles::volumetric_work, ...).
#include "sph/effects.hpp"
#include "sph/neighbour_grid.hpp"
#include "sph/pair_cache.hpp"
#include "sph/particles.hpp"

namespace grit::sph {

// What the pair passes assemble, from the model's effects (pair_settings): the flags decide, and the
// passes check that the fields each flag reads are allocated (std::logic_error otherwise).
struct PairSettings {
  KernelType kernel = KernelType::cubic_spline;
  double smoothing_length = 0.0;
  bool strength = false;           // the deviatoric stress in the momentum and energy equations (elasticity)
  bool kernel_correction = false;  // B_i = M_i^-1 (kernel_gradient_correction)
  bool artificial_stress = false;  // Gray et al.'s R_i (artificial_stress)
  bool viscosity = false;
  double alpha = 1.0, beta = 1.0;
  ViscositySwitch viscosity_switch = ViscositySwitch::balsara;
  double viscosity_minimum = 0.1, viscosity_decay = 0.2;  // morris_monaghan's f_min and l
  double limiter_mach = 0.0;  // M of the linear term's limiter min(w / (M c), 1); 0: none (Numerics)
  double stress_exponent = 4.0;        // n of the artificial stress factor f^n
  bool stress_work_into_e = true;      // the artificial stress's pair work into e (else booked apart)
  double reference_kernel_value = 1.0; // W(dx, h) for f_ij = W(r)/W(dx)
};

template <int D>
PairSettings pair_settings(const TargetModel& model);

// Writes the SPH acceleration of every particle into p.acceleration, with the terms s switches on.
// With a cache, the pass reads the gradient factors when this step's KGC pass left them (else it
// writes them) and leaves its pair terms there.
template <int D>
void compute_momentum_rate(Particles<D>& p, const NeighbourGrid<D>& grid, const PairSettings& s,
                           PairCache<D>* cache = nullptr);

// Writes density_rate, energy_rate, velocity_gradient (when allocated) and xsph_velocity (when
// allocated, with epsilon) from the velocities at the half step v + dt a; adds this step's share of
// each energy term (dt times its rate) to the ledger fields that are allocated, and updates the
// viscosity switch for the next step. With a cache that holds this step's momentum pass, it reuses
// its gradient factors and pair terms.
template <int D>
void compute_continuum_rates(Particles<D>& p, const NeighbourGrid<D>& grid, const PairSettings& s,
                             double dt, double xsph_epsilon, PairCache<D>* cache = nullptr);

}  // namespace grit::sph
