#include "sph/erosion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "sph/neighbour_grid.hpp"

namespace grit::sph {

namespace {

struct DisjointSets {
  std::vector<std::size_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace

template <int D>
Erosion find_erosion(const Particles<D>& p, double link_distance, std::span<const std::size_t> body_sizes) {
  const std::size_t n = p.size();
  Erosion e;
  e.attached.assign(n, false);
  if (n == 0) return e;
  NeighbourGrid<D> grid;
  grid.build(p.position, link_distance);
  DisjointSets sets(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (p.failed(i)) continue;
    for (const Index j : grid.neighbours(i))
      if (!p.failed(j)) sets.join(i, j);
  }
  std::vector<char> bulk(n, 0);
  bool any_clamped = false;
  for (std::size_t i = 0; i < n; ++i)
    if (p.motion[i] == Motion::clamped) bulk[sets.find(i)] = 1, any_clamped = true;
  if (!any_clamped) {
    // Body of each particle (one body without body_sizes), then the largest cluster of each.
    std::vector<std::size_t> end;
    for (const std::size_t size : body_sizes) end.push_back((end.empty() ? 0 : end.back()) + size);
    auto body_of = [&](std::size_t i) {
      return static_cast<std::size_t>(std::upper_bound(end.begin(), end.end(), p.id[i]) - end.begin());
    };
    const std::size_t bodies = std::max<std::size_t>(1, end.size());
    std::vector<std::size_t> count(n, 0);
    for (std::size_t k = 0; k < bodies; ++k) {
      std::fill(count.begin(), count.end(), 0);
      for (std::size_t i = 0; i < n; ++i)
        if (!p.failed(i) && (end.empty() || body_of(i) == k)) ++count[sets.find(i)];
      const auto largest = std::max_element(count.begin(), count.end());
      if (*largest > 0) bulk[largest - count.begin()] = 1;
    }
  }
  for (std::size_t i = 0; i < n; ++i) e.attached[i] = !p.failed(i) && bulk[sets.find(i)];
  // A failed particle still lying against the bulk is part of the surface, not debris.
  std::vector<bool> intact_attached = e.attached;
  for (std::size_t i = 0; i < n; ++i) {
    if (!p.failed(i)) continue;
    for (const Index j : grid.neighbours(i))
      if (intact_attached[j]) {
        e.attached[i] = true;
        break;
      }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!e.attached[i]) e.eroded_mass += p.mass[i], ++e.eroded_particles;
  return e;
}

template <int D>
CraterProfile crater_profile(const Particles<D>& p, const std::vector<bool>& attached, const Array<Vec<D>>& original,
                             double bin_width) {
  CraterProfile c;
  c.bin_width = bin_width;
  const std::size_t n = p.size();
  if (n == 0) return c;
  // Columns: x bins in 2D, (x, z) bins in 3D, laid over the original extent.
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_z = 0.0, hi_z = 0.0;
  if constexpr (D == 3) lo_z = lo_x, hi_z = hi_x;
  for (const auto& x : original) {
    lo_x = std::min(lo_x, x[0]), hi_x = std::max(hi_x, x[0]);
    if constexpr (D == 3) lo_z = std::min(lo_z, x[2]), hi_z = std::max(hi_z, x[2]);
  }
  c.x_min = lo_x - 0.5 * bin_width;
  const double z_min = lo_z - 0.5 * bin_width;
  const long nx = static_cast<long>(std::ceil((hi_x - lo_x) / bin_width)) + 1;
  const long nz = D == 3 ? static_cast<long>(std::ceil((hi_z - lo_z) / bin_width)) + 1 : 1;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> now(static_cast<std::size_t>(nx * nz), nan), before(now.size(), nan);
  auto column = [&](const Vec<D>& x) -> long {
    const long bx = static_cast<long>(std::floor((x[0] - c.x_min) / bin_width));
    long bz = 0;
    if constexpr (D == 3) bz = static_cast<long>(std::floor((x[2] - z_min) / bin_width));
    if (bx < 0 || bx >= nx || bz < 0 || bz >= nz) return -1;
    return bz * nx + bx;
  };
  auto raise = [](double& top, double y) { top = std::isnan(top) ? y : std::max(top, y); };
  for (std::size_t i = 0; i < n; ++i) {
    if (const long k = column(original[i]); k >= 0) raise(before[k], original[i][1]);
    if (!attached[i]) continue;
    if (const long k = column(p.position[i]); k >= 0) raise(now[k], p.position[i][1]);
  }
  double top = -std::numeric_limits<double>::infinity();
  for (double y : before)
    if (!std::isnan(y)) top = std::max(top, y);
  c.original_surface = top;
  // The profile along x is the deepest section: the lowest column top over z.
  c.surface.assign(static_cast<std::size_t>(nx), nan);
  std::vector<bool> below(static_cast<std::size_t>(nx), false);
  for (long k = 0; k < nx * nz; ++k) {
    const double y = now[k];
    if (std::isnan(y)) continue;
    const long bx = k % nx;
    c.surface[bx] = std::isnan(c.surface[bx]) ? y : std::min(c.surface[bx], y);
    c.depth = std::max(c.depth, top - y);
    c.lip_height = std::max(c.lip_height, y - top);
    if (D == 3 && y < top) c.volume += (top - y) * bin_width * bin_width;
    if (y < top - 0.25 * bin_width) below[bx] = true;
  }
  c.length = static_cast<double>(std::count(below.begin(), below.end(), true)) * bin_width;
  for (const double y : c.surface)
    if (!std::isnan(y) && y < top) c.area += (top - y) * bin_width;
  if (D == 2) c.volume = c.area;
  return c;
}

template Erosion find_erosion<2>(const Particles<2>&, double, std::span<const std::size_t>);
template Erosion find_erosion<3>(const Particles<3>&, double, std::span<const std::size_t>);
template CraterProfile crater_profile<2>(const Particles<2>&, const std::vector<bool>&, const Array<Vec<2>>&, double);
template CraterProfile crater_profile<3>(const Particles<3>&, const std::vector<bool>&, const Array<Vec<3>>&, double);

}  // namespace grit::sph
