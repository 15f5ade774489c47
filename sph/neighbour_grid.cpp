#include "sph/neighbour_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace grit::sph {

template <int D>
typename NeighbourGrid<D>::Cell NeighbourGrid<D>::cell_of(const Vec<D>& x) const {
  Cell c;
  for (int d = 0; d < D; ++d) c[d] = static_cast<std::int64_t>(std::floor(x[d] / radius_));
  return c;
}

// splitmix64 finaliser over a linear combination of the cell coordinates.
template <int D>
std::size_t NeighbourGrid<D>::bucket_of(const Cell& c) const {
  std::uint64_t k = static_cast<std::uint64_t>(c[0]) * 0x9E3779B97F4A7C15ull;
  k ^= static_cast<std::uint64_t>(c[1]) * 0xC2B2AE3D27D4EB4Full;
  if constexpr (D == 3) k ^= static_cast<std::uint64_t>(c[2]) * 0x165667B19E3779F9ull;
  k ^= k >> 30;
  k *= 0xBF58476D1CE4E5B9ull;
  k ^= k >> 27;
  k *= 0x94D049BB133111EBull;
  k ^= k >> 31;
  return static_cast<std::size_t>(k) & mask_;
}

template <int D>
void NeighbourGrid<D>::build(const Array<Vec<D>>& x, double radius) {
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw std::invalid_argument("neighbour search radius must be positive and finite");
  radius_ = radius;
  ++generation_;
  const std::size_t n = x.size();
  offsets_.assign(n + 1, 0);
  if (n == 0) return;
  if (n >= std::numeric_limits<Index>::max() / 4) throw std::length_error("neighbour search: too many particles");

  std::size_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad)
  for (std::size_t i = 0; i < n; ++i)
    if (!x[i].allFinite() || x[i].cwiseAbs().maxCoeff() > max_cell_coordinate * radius) bad = std::min(bad, i);
  if (bad < n) {
    std::ostringstream msg;
    msg << "neighbour search: particle " << bad << " has position (" << x[bad].transpose()
        << "), which is not finite or too far from the origin";
    throw std::runtime_error(msg.str());
  }

  std::size_t buckets = 1;
  while (buckets < 2 * n) buckets <<= 1;
  mask_ = buckets - 1;

  // Bucket of each particle, then a stable counting sort by bucket.
  bucket_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) bucket_[i] = static_cast<Index>(bucket_of(cell_of(x[i])));
  bucket_start_.assign(buckets + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++bucket_start_[bucket_[i] + 1];
  for (std::size_t b = 0; b < buckets; ++b) bucket_start_[b + 1] += bucket_start_[b];
  sorted_.resize(n);
  sorted_position_.resize(n);
  // bucket_start_ doubles as the fill cursor, then is shifted back.
  for (std::size_t i = 0; i < n; ++i) sorted_[bucket_start_[bucket_[i]]++] = static_cast<Index>(i);
  for (std::size_t b = buckets; b > 0; --b) bucket_start_[b] = bucket_start_[b - 1];
  bucket_start_[0] = 0;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) sorted_position_[k] = x[sorted_[k]];

  // Two passes over the candidates: count, then fill. Both are per particle and conflict-free.
  const double r2 = radius * radius;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t count = 0;
    const Vec<D> xi = x[i];
    for_each_candidate(xi, [&](std::size_t k) {
      if (sorted_[k] != i && (sorted_position_[k] - xi).squaredNorm() < r2) ++count;
    });
    offsets_[i + 1] = count;
  }
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
  if (indices_.size() < offsets_[n]) indices_.resize(offsets_[n] + offsets_[n] / 8);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t slot = offsets_[i];
    const Vec<D> xi = x[i];
    for_each_candidate(xi, [&](std::size_t k) {
      if (sorted_[k] != i && (sorted_position_[k] - xi).squaredNorm() < r2) indices_[slot++] = sorted_[k];
    });
  }
}

// Visits the sorted slots of the buckets of the 3^D cells around xi, each bucket once.
template <int D>
template <class Visit>
void NeighbourGrid<D>::for_each_candidate(const Vec<D>& xi, Visit&& visit) const {
  constexpr int around = D == 2 ? 9 : 27;
  std::array<std::size_t, around> seen;
  int n_seen = 0;
  const Cell c = cell_of(xi);
  Cell o;
  for (int k = 0; k < around; ++k) {
    o[0] = c[0] + k % 3 - 1;
    o[1] = c[1] + (k / 3) % 3 - 1;
    if constexpr (D == 3) o[2] = c[2] + k / 9 - 1;
    const std::size_t b = bucket_of(o);
    if (std::find(seen.begin(), seen.begin() + n_seen, b) != seen.begin() + n_seen) continue;
    seen[n_seen++] = b;
    for (std::size_t s = bucket_start_[b]; s < bucket_start_[b + 1]; ++s) visit(s);
  }
}

template <int D>
std::size_t NeighbourGrid<D>::bytes() const {
  return bucket_start_.capacity() * sizeof(Index) + bucket_.capacity() * sizeof(Index) +
         sorted_.capacity() * sizeof(Index) + sorted_position_.capacity() * sizeof(Vec<D>) +
         offsets_.capacity() * sizeof(std::size_t) + indices_.capacity() * sizeof(Index);
}

template class NeighbourGrid<2>;
template class NeighbourGrid<3>;

}  // namespace grit::sph
