#include "sph/pair_cache.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace grit::sph {

template <int D>
void update_reverse_entries(const NeighbourGrid<D>& grid, PairCache<D>& cache) {
  if (cache.reverse_generation == grid.generation() && cache.reverse_entry.size() == grid.pair_count()) return;
  if (grid.pair_count() >= std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("pair cache: more than 2^32 neighbour pairs; set numerics.pair_cache = false");
  cache.reverse_entry.resize(grid.pair_count());
  std::uint32_t* reverse = cache.reverse_entry.data();
  const std::size_t n = grid.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const std::span<const Index> list = grid.neighbours(i);
    const std::size_t e0 = grid.first_entry(i);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::span<const Index> back = grid.neighbours(list[k]);
      const auto at = std::find(back.begin(), back.end(), static_cast<Index>(i));
      reverse[e0 + k] = static_cast<std::uint32_t>(grid.first_entry(list[k]) + (at - back.begin()));
    }
  }
  cache.reverse_generation = grid.generation();
}

template void update_reverse_entries<2>(const NeighbourGrid<2>&, PairCache<2>&);
template void update_reverse_entries<3>(const NeighbourGrid<3>&, PairCache<3>&);

}  // namespace grit::sph
