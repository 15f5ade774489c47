#pragma once
// Pair quantities a step computes once and its three pair passes share. Positions do not move
// between the first pair pass (KGC, or momentum without it) and the rates pass, so the kernel
// gradient factor W'(r)/r of every listed pair is the same in all three, and the rates pass can
// reuse the momentum pass's pair force A_ij g_ij for the energy instead of assembling it again.
//
// Memory: (D + 1) doubles per neighbour-list entry (2D ~20 entries: 480 B per particle; 3D ~78:
// 2.5 kB) plus a few per-particle arrays. numerics.pair_cache = false drops it and every pass
// recomputes what it needs: the same arithmetic on the same inputs, so the results are
// bit-identical either way (tests/sph/test_pair_cache.cpp) and only the cost differs.
#include <cstddef>
#include <vector>

#include "sph/types.hpp"

namespace grit::sph {

template <int D>
struct PairCache {
  // Per neighbour-list entry (NeighbourGrid::first_entry(i) + k for the k-th neighbour of i).
  std::vector<double> gradient_factor;  // W'(r)/r, 1/m^(D+2); exactly 0 at r = 0 and beyond the support
  Array<Vec<D>> pair_force;             // A_ij g_ij of the momentum pass, m^(D+2)/(kg s^2) (times m_j: m/s^2)
  // Per particle.
  std::vector<double> volume;           // m_j / rho_j, m^D
  Array<Mat<D>> stress_over_rho2;       // sigma / rho^2, Pa m^6/kg^2
  Array<Vec<D>> half_velocity;          // v + dt a (v^{n+1/2})
  Array<Vec<D>> mean_velocity;          // v + dt a / 2 (the time-centred velocity)

  // Which of the above hold this step's values; Target::compute_forces resets them.
  bool factors_ready = false;
  bool forces_ready = false;
  void begin_step() { factors_ready = forces_ready = false; }

  std::size_t bytes() const {
    return gradient_factor.capacity() * sizeof(double) + pair_force.capacity() * sizeof(Vec<D>) +
           volume.capacity() * sizeof(double) + stress_over_rho2.capacity() * sizeof(Mat<D>) +
           (half_velocity.capacity() + mean_velocity.capacity()) * sizeof(Vec<D>);
  }
};

}  // namespace grit::sph
