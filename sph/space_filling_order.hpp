#pragma once
// Orders particles along a Morton (Z-order) curve of cells of a given size, so that particles near
// in space are near in memory: a pair loop's gathers then stay within a few cache lines and the
// caches' working set is a small block instead of whole lattice layers. reorder() applies a
// permutation to every field (Particles::for_each_field), ids included: ids keep naming the
// original lattice, the index is only a storage place.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "sph/particles.hpp"

namespace grit::sph {

// Spreads the low 21 bits of v over every third bit (3D) or the low 32 over every second (2D).
inline std::uint64_t spread_bits(std::uint64_t v, int dimension) {
  if (dimension == 2) {
    v &= 0xffffffffull;
    v = (v | (v << 16)) & 0x0000ffff0000ffffull;
    v = (v | (v << 8)) & 0x00ff00ff00ff00ffull;
    v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0full;
    v = (v | (v << 2)) & 0x3333333333333333ull;
    v = (v | (v << 1)) & 0x5555555555555555ull;
    return v;
  }
  v &= 0x1fffffull;
  v = (v | (v << 32)) & 0x1f00000000ffffull;
  v = (v | (v << 16)) & 0x1f0000ff0000ffull;
  v = (v | (v << 8)) & 0x100f00f00f00f00full;
  v = (v | (v << 4)) & 0x10c30c30c30c30c3ull;
  v = (v | (v << 2)) & 0x1249249249249249ull;
  return v;
}

// The permutation that sorts x by the Morton code of its cell (cells of `cell` m, centred on the
// lower corner of x's bounding box); ties keep their order, so the result is fixed by x alone.
template <int D>
std::vector<std::uint32_t> morton_order(const Array<Vec<D>>& x, double cell) {
  const std::size_t n = x.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  if (n == 0) return order;
  Vec<D> lo = x[0];
  for (const Vec<D>& p : x) lo = lo.cwiseMin(p);
  const std::uint64_t max_cell = D == 2 ? 0xffffffffull : 0x1fffffull;
  std::vector<std::uint64_t> code(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t c = 0;
    for (int d = 0; d < D; ++d) {
      // Cells centred on the lowest particle's coordinates: a lattice of spacing `cell` has one
      // particle at each cell's centre, far from the faces where round-off would pick the neighbour.
      const double k = std::floor((x[i][d] - lo[d]) / cell + 0.5);
      const auto v = static_cast<std::uint64_t>(std::clamp(k, 0.0, static_cast<double>(max_cell)));
      c |= spread_bits(v, D) << d;
    }
    code[i] = c;
  }
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return code[a] < code[b]; });
  return order;
}

// Particle k of the result is particle order[k] of p, in every allocated field.
template <int D>
void reorder(Particles<D>& p, const std::vector<std::uint32_t>& order) {
  p.for_each_field([&](const FieldInfo&, auto& field) {
    if (field.empty()) return;
    auto copy = field;
    for (std::size_t k = 0; k < order.size(); ++k) field[k] = copy[order[k]];
  });
}

}  // namespace grit::sph
