#include "sph/mls_density.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace grit::sph {

namespace {

enum class Phase { intact, softening, failed };

template <int D>
Phase phase_of(const Particles<D>& p, std::size_t i) {
  return p.failed(i) ? Phase::failed : p.softening(i) ? Phase::softening : Phase::intact;
}

// The filter works on the compression ratio rho / rho_ref: with the reference rho_ref,j folded into
// the mass, sum_j (m_j / rho_ref,j) (...) W_ij is the ratio's MLS sum, and rho_i = rho_ref,i times it.
template <int D, class K>
std::size_t mls(Particles<D>& p, const NeighbourGrid<D>& grid, const Numerics& num,
                const std::vector<double>* reference, std::vector<double>& rho_new) {
  using Vp = Eigen::Matrix<double, D + 1, 1>;
  using Mp = Eigen::Matrix<double, D + 1, D + 1>;
  const double h = num.smoothing_length();
  const double w0 = K::value(0.0, h);
  const std::size_t n = p.size();
  rho_new.resize(n);
  const double* ref = reference ? reference->data() : nullptr;
  auto ratio_mass = [&](std::size_t j) { return ref ? p.mass[j] / ref[j] : p.mass[j]; };
  std::size_t fallbacks = 0;
#pragma omp parallel for schedule(static) reduction(+ : fallbacks)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> xi = p.position[i];
    // Failed and intact particles are two phases: failed material opens voids freely (no tension),
    // so its density falls below rho0; averaging across the interface would pull the intact
    // particles' density down with it, i.e. put them in tension without any work done. A softening
    // particle is a crack opening: its density is the continuity equation's, not a neighbourhood's.
    const Phase phase_i = phase_of(p, i);
    if (phase_i == Phase::softening) {
      rho_new[i] = p.density[i];
      continue;
    }
    const double scale = ref ? ref[i] : 1.0;
    // Self term: x_ii = 0, p = e1.
    Mp A = Mp::Zero();
    A(0, 0) = p.mass[i] / p.density[i] * w0;
    double shepard_mass = ratio_mass(i) * w0, shepard_volume = A(0, 0);
    for (const Index j : grid.neighbours(i)) {
      if (phase_of(p, j) != phase_i) continue;
      const Vec<D> xij = xi - p.position[j];
      const double w = K::value(xij.norm(), h);
      Vp q;
      q[0] = 1.0;
      q.template tail<D>() = xij;
      const double vw = p.mass[j] / p.density[j] * w;
      A.noalias() += vw * q * q.transpose();
      shepard_mass += ratio_mass(j) * w;
      shepard_volume += vw;
    }
    // Scale-free conditioning check: compare the determinant with the product of diagonal terms.
    const double diag = A.diagonal().prod();
    const double det = A.determinant();
    if (!(diag > 0.0) || !(det > 1e-6 * diag)) {
      rho_new[i] = scale * (shepard_mass / shepard_volume);
      ++fallbacks;
      continue;
    }
    const Vp beta = A.ldlt().solve(Vp::Unit(0));
    double rho = ratio_mass(i) * beta[0] * w0;
    for (const Index j : grid.neighbours(i)) {
      if (phase_of(p, j) != phase_i) continue;
      const Vec<D> xij = xi - p.position[j];
      rho += ratio_mass(j) * (beta[0] + beta.template tail<D>().dot(xij)) * K::value(xij.norm(), h);
    }
    rho_new[i] = scale * rho;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) p.density[i] = rho_new[i];
  return fallbacks;
}

}  // namespace

template <int D>
std::size_t reinitialise_density_mls(Particles<D>& p, const NeighbourGrid<D>& grid, const Numerics& num,
                                     std::vector<double>& scratch, const std::vector<double>* reference_density) {
  return with_kernel<D>(num.kernel,
                        [&](auto k) { return mls<D, decltype(k)>(p, grid, num, reference_density, scratch); });
}

template std::size_t reinitialise_density_mls<2>(Particles<2>&, const NeighbourGrid<2>&, const Numerics&,
                                                 std::vector<double>&, const std::vector<double>*);
template std::size_t reinitialise_density_mls<3>(Particles<3>&, const NeighbourGrid<3>&, const Numerics&,
                                                 std::vector<double>&, const std::vector<double>*);

}  // namespace grit::sph
