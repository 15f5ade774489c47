#include "sph/kernel_correction.hpp"

#include <Eigen/LU>
#include <cmath>

namespace grit::sph {

namespace {

template <int D, class K>
std::size_t correction(const Particles<D>& p, const NeighbourGrid<D>& grid, const Numerics& num,
                       Array<Mat<D>>& B, PairCache<D>* cache) {
  const double h = num.smoothing_length();
  const std::size_t n = p.size();
  double* factor = nullptr;
  const double* volume = nullptr;
  if (cache) {
    cache->gradient_factor.resize(grid.pair_count());
    cache->volume.resize(n);
    double* vol = cache->volume.data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) vol[i] = p.mass[i] / p.density[i];
    factor = cache->gradient_factor.data();
    volume = vol;
  }
  std::size_t fallbacks = 0;
#pragma omp parallel for schedule(static) reduction(+ : fallbacks)
  for (std::size_t i = 0; i < n; ++i) {
    Mat<D> M = Mat<D>::Zero();
    const Vec<D> xi = p.position[i];
    const std::span<const Index> list = grid.neighbours(i);
    const std::size_t e0 = grid.first_entry(i);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const Index j = list[k];
      const Vec<D> xji = p.position[j] - xi;
      const double w = gradient_factor<K>(xji.squaredNorm(), h);
      if (factor) factor[e0 + k] = w;
      if (w == 0.0) continue;
      // grad_i W_ij = W'(r) x_ij / r = -W'(r) x_ji / r
      const double volume_j = volume ? volume[j] : p.mass[j] / p.density[j];
      M.noalias() += (-w * volume_j) * xji * xji.transpose();
    }
    const double mean = M.trace() / D;
    const double det = M.determinant();
    const double conditioning = mean > 0.0 ? det / std::pow(mean, D) : 0.0;
    if (mean < num.kgc_min_fill || !(conditioning >= num.kgc_min_conditioning)) {
      B[i].setIdentity();
      ++fallbacks;
    } else {
      B[i] = M.inverse();
    }
  }
  if (cache) cache->factors_ready = true;
  return fallbacks;
}

}  // namespace

template <int D>
std::size_t compute_gradient_correction(const Particles<D>& p, const NeighbourGrid<D>& grid,
                                        const Numerics& num, Array<Mat<D>>& B, PairCache<D>* cache) {
  B.resize(p.size());
  return with_kernel<D>(num.kernel, [&](auto k) { return correction<D, decltype(k)>(p, grid, num, B, cache); });
}

template std::size_t compute_gradient_correction<2>(const Particles<2>&, const NeighbourGrid<2>&,
                                                    const Numerics&, Array<Mat<2>>&, PairCache<2>*);
template std::size_t compute_gradient_correction<3>(const Particles<3>&, const NeighbourGrid<3>&,
                                                    const Numerics&, Array<Mat<3>>&, PairCache<3>*);

}  // namespace grit::sph
