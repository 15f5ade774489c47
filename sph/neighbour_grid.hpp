#pragma once
// Cell-linked-list neighbour search with cell size = search radius, O(N). Cells are hashed into a
// table of about two buckets per particle, so memory stays O(N) however far particles fly apart
// (ejecta, a cloud of failed particles): buckets shared by distant cells only add candidates that
// the distance check rejects.
// The result is a full (both-ways) compressed neighbour list: every particle owns the list of
// particles within the radius, so pair loops run per particle with no write conflicts, and the
// order of each list is fixed by the grid, not by the thread count.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sph/types.hpp"

namespace grit::sph {

template <int D>
class NeighbourGrid {
 public:
  // Rebuilds the lists for positions x and search radius (the kernel support).
  // Capacity is kept between calls: after the first builds the step loop allocates nothing.
  void build(const Array<Vec<D>>& x, double radius);

  std::span<const Index> neighbours(std::size_t i) const {
    return {indices_.data() + offsets_[i], offsets_[i + 1] - offsets_[i]};
  }
  // Position of neighbours(i)[0] in the whole list: per-pair arrays are indexed by it.
  std::size_t first_entry(std::size_t i) const { return offsets_[i]; }
  // Calls f(i) once for every particle whose position at the last build lies in the box
  // [lo, hi], in an order fixed by the grid (not by threads). Callers that use the lists between
  // builds widen the box by the distance particles may have moved since.
  template <class F>
  void for_each_in_box(const Vec<D>& lo, const Vec<D>& hi, F&& f) const {
    if (sorted_.empty()) return;
    // A box of more cells than there are particles (a huge impactor over a small target: 1e14 cells
    // once) is scanned particle by particle instead, in the same sorted order.
    double cells = 1.0;
    for (int d = 0; d < D; ++d) cells *= std::max(0.0, std::floor((hi[d] - lo[d]) / radius_) + 2.0);
    if (!(cells <= static_cast<double>(sorted_.size()))) {
      for (std::size_t s = 0; s < sorted_.size(); ++s) {
        const Vec<D>& x = sorted_position_[s];
        if ((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all()) f(sorted_[s]);
      }
      return;
    }
    const Cell c0 = cell_of(lo), c1 = cell_of(hi);
    if ((c1.array() < c0.array()).any()) return;
    Cell c = c0;
    while (true) {
      const std::size_t b = bucket_of(c);
      for (std::size_t s = bucket_start_[b]; s < bucket_start_[b + 1]; ++s) {
        const Vec<D>& x = sorted_position_[s];
        // Only the particle's own cell reports it: buckets shared by several cells of the box
        // would otherwise report it twice.
        if (cell_of(x) == c && (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all()) f(sorted_[s]);
      }
      int d = 0;
      while (d < D && c[d] == c1[d]) c[d] = c0[d], ++d;
      if (d == D) break;
      ++c[d];
    }
  }

  // Counts the builds: per-pair data derived from the lists is current while it matches.
  std::uint64_t generation() const { return generation_; }
  std::size_t pair_count() const { return offsets_.empty() ? 0 : offsets_.back(); }
  std::size_t size() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  std::size_t bytes() const;
  double radius() const { return radius_; }

  // Positions beyond this many cells from the origin are rejected (the cell index would overflow).
  static constexpr double max_cell_coordinate = 1e15;

 private:
  using Cell = Eigen::Matrix<std::int64_t, D, 1>;
  Cell cell_of(const Vec<D>& x) const;
  std::size_t bucket_of(const Cell& c) const;
  template <class Visit>
  void for_each_candidate(const Vec<D>& xi, Visit&& visit) const;

  double radius_ = 0.0;
  std::uint64_t generation_ = 0;
  std::size_t mask_ = 0;                   // bucket count - 1 (a power of two)
  std::vector<Index> bucket_start_;  // first sorted slot of each bucket, size buckets + 1
  std::vector<Index> bucket_;        // bucket of each particle
  std::vector<Index> sorted_;            // particle indices ordered by cell
  Array<Vec<D>> sorted_position_;        // positions in sorted order, for contiguous distance checks
  std::vector<std::size_t> offsets_;     // CSR offsets, size N + 1
  std::vector<Index> indices_;           // CSR neighbour indices
};

}  // namespace grit::sph
