#pragma once
// Pair quantities a step computes once and its three pair passes share. Positions do not move
// between the first pair pass (KGC, or momentum without it) and the rates pass, so the kernel
// gradient factor W'(r)/r of every listed pair is the same in all three; the momentum pass assembles
// each pair force once (for j > i) and mirrors it, and leaves the pair's viscous pressure Pi_ij and
// artificial-stress factor f_ij^n for the rates pass, which books their work.
//
// Memory: D + 2 doubles (+1 with artificial stress) and a 4-byte index per
// neighbour-list entry, plus a few per-particle arrays. numerics.pair_cache = false drops it and every
// pass recomputes what it needs: the same arithmetic on the same inputs, so the results are
// bit-identical either way (tests/sph/test_pair_cache.cpp) and only the cost differs.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sph/neighbour_grid.hpp"
#include "sph/types.hpp"

namespace grit::sph {

// A pair's force A_ij grad_i W_ij (head<D>, m^(D+2)/(kg s^2): times m_j, m/s^2) and its viscous
// pressure Pi_ij ([D], m^5/(kg s^2); 0 without viscosity), side by side.
template <int D>
using PairTerm = Eigen::Matrix<double, D + 1, 1>;

template <int D>
struct PairCache {
  // Per neighbour-list entry (NeighbourGrid::first_entry(i) + k for the k-th neighbour of i).
  std::vector<double> gradient_factor;  // W'(r)/r, 1/m^(D+2); exactly 0 at r = 0 and beyond the support
  Array<PairTerm<D>> pair_term;         // the momentum pass's force and viscous pressure
  std::vector<double> stress_factor;    // f_ij^n of the artificial stress (with artificial stress)
  // The entry of the same pair in the other particle's list (j's entry for i), for the lists of
  // NeighbourGrid build `reverse_generation`: the momentum pass assembles each pair force once.
  std::vector<std::uint32_t> reverse_entry;
  std::uint64_t reverse_generation = 0;
  // Per particle.
  Array<Mat<D>> stress_term;            // sigma B / rho^2 (B = I without KGC), Pa m^6/kg^2
  Array<Vec<D>> half_velocity;          // v + dt a (v^{n+1/2})
  Array<Vec<D>> mean_velocity;          // v + dt a / 2 (the time-centred velocity)

  // Which of the above hold this step's values; Target::compute_forces resets them.
  bool factors_ready = false;
  bool forces_ready = false;
  void begin_step() { factors_ready = forces_ready = false; }

  std::size_t bytes() const {
    return reverse_entry.capacity() * sizeof(std::uint32_t) +
           (gradient_factor.capacity() + stress_factor.capacity()) * sizeof(double) +
           pair_term.capacity() * sizeof(PairTerm<D>) + stress_term.capacity() * sizeof(Mat<D>) +
           (half_velocity.capacity() + mean_velocity.capacity()) * sizeof(Vec<D>);
  }
};

// Fills cache.reverse_entry for the grid's current lists unless it already holds them. The lists are
// symmetric (the build tests |x_i - x_j| both ways with the same bits), so every entry has one.
template <int D>
void update_reverse_entries(const NeighbourGrid<D>& grid, PairCache<D>& cache);

}  // namespace grit::sph
