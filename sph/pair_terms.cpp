#include "sph/pair_terms.hpp"

#include <cmath>
#include <cstdint>

namespace grit::sph {

template <int D>
PairSettings pair_settings(const TargetModel& model) {
  const Numerics& num = model.numerics;
  PairSettings s;
  s.kernel = num.kernel;
  s.smoothing_length = num.smoothing_length();
  s.viscosity = model.effects.artificial_viscosity;
  s.alpha = num.viscosity_alpha;
  s.beta = num.viscosity_beta;
  s.stress_exponent = num.artificial_stress_exponent;
  s.reference_kernel_value = with_kernel<D>(
      num.kernel, [&](auto k) { return decltype(k)::value(num.particle_spacing, s.smoothing_length); });
  return s;
}

template PairSettings pair_settings<2>(const TargetModel&);
template PairSettings pair_settings<3>(const TargetModel&);

namespace {

// Everything a pair term reads, with the optional fields resolved once. Its helpers are forced
// inline: called once per pair, an out-of-line call costs a third of the momentum pass (callgrind).
template <int D, class K, bool kCorrected>
struct PairContext {
  const Particles<D>& p;
  const PairSettings& s;
  double h, eta2, w_ref;
  bool strength, viscosity, art_stress, quartic_art_stress;

  PairContext(const Particles<D>& particles, const PairSettings& settings)
      : p(particles),
        s(settings),
        h(settings.smoothing_length),
        eta2(0.01 * h * h),
        w_ref(settings.reference_kernel_value),
        strength(!particles.deviatoric_stress.empty()),
        viscosity(settings.viscosity),
        art_stress(!particles.artificial_stress.empty()),
        quartic_art_stress(settings.stress_exponent == 4.0) {}

  [[gnu::always_inline]] double gradient_factor(double r2) const { return sph::gradient_factor<K>(r2, h); }

  // sigma_i / rho_i^2
  [[gnu::always_inline]] Mat<D> stress_over_rho2(std::size_t i) const {
    const double inv2 = 1.0 / (p.density[i] * p.density[i]);
    Mat<D> a = (-p.pressure[i] * inv2) * Mat<D>::Identity();
    if (strength) a.noalias() += inv2 * p.deviatoric_stress[i];
    return a;
  }

  // A_ij g_ij for the pair (i, j) at separation xij, with the old velocities for viscosity.
  [[gnu::always_inline]] Vec<D> force_term(std::size_t i, std::size_t j, const Mat<D>& Si, const Mat<D>& Sj, const Vec<D>& xij,
                    const Vec<D>& g) const {
    Mat<D> A = Si + Sj;
    if (viscosity) {
      const double vx = (p.velocity[i] - p.velocity[j]).dot(xij);
      if (vx < 0.0) {
        const double mu = h * vx / (xij.squaredNorm() + eta2);
        const double c = 0.5 * (p.sound_speed[i] + p.sound_speed[j]);
        const double rho = 0.5 * (p.density[i] + p.density[j]);
        A.diagonal().array() -= (-s.alpha * c * mu + s.beta * mu * mu) / rho;
      }
    }
    if (art_stress) {
      const double f = K::value(std::sqrt(xij.squaredNorm()), h) / w_ref;
      const double fn = quartic_art_stress ? (f * f) * (f * f) : std::pow(f, s.stress_exponent);
      A.noalias() += fn * (p.artificial_stress[i] + p.artificial_stress[j]);
    }
    return A * g;
  }

  // The pair gradient used by momentum and energy: symmetric correction keeps it antisymmetric.
  [[gnu::always_inline]] Vec<D> symmetric_gradient(std::size_t i, std::size_t j, const Vec<D>& grad) const {
    if constexpr (kCorrected)
      return 0.5 * ((p.gradient_correction[i] + p.gradient_correction[j]) * grad);
    else
      return grad;
  }
};

// Without a cache: every pair force assembled in each particle's loop, for both of its particles.
template <int D, class K, bool kCorrected>
void momentum_direct(Particles<D>& p, const NeighbourGrid<D>& grid, const PairSettings& s) {
  const PairContext<D, K, kCorrected> c(p, s);
  const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> xi = p.position[i];
    const Mat<D> Si = c.stress_over_rho2(i);
    Vec<D> a = Vec<D>::Zero();
    for (const Index j : grid.neighbours(i)) {
      const Vec<D> xij = xi - p.position[j];
      const double w = c.gradient_factor(xij.squaredNorm());
      if (w == 0.0) continue;
      const Vec<D> g = c.symmetric_gradient(i, j, w * xij);
      a.noalias() += p.mass[j] * c.force_term(i, j, Si, c.stress_over_rho2(j), xij, g);
    }
    p.acceleration[i] = a;
  }
}

// With a cache: each pair force once. f_ji = -f_ij to the bit (A_ij = A_ji: sums of the same two
// terms; g_ji = -g_ij: the same products of negated separations), so the first pass assembles the
// pairs j > i, and the second sums every particle's entries in list order, negating the mirrored
// ones, which is the direct pass's sum exactly. Both passes leave every entry's factor and force
// in the cache for the rates pass.
template <int D, class K, bool kCorrected>
void momentum_cached(Particles<D>& p, const NeighbourGrid<D>& grid, const PairSettings& s, PairCache<D>& cache) {
  const PairContext<D, K, kCorrected> c(p, s);
  const std::size_t n = p.size();
  update_reverse_entries(grid, cache);
  cache.stress_over_rho2.resize(n);
  cache.gradient_factor.resize(grid.pair_count());
  cache.pair_force.resize(grid.pair_count());
  Mat<D>* S = cache.stress_over_rho2.data();
  double* factor = cache.gradient_factor.data();
  Vec<D>* force = cache.pair_force.data();
  const std::uint32_t* reverse = cache.reverse_entry.data();
  const bool factors_ready = cache.factors_ready;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) S[i] = c.stress_over_rho2(i);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> xi = p.position[i];
    const std::span<const Index> list = grid.neighbours(i);
    const std::size_t e0 = grid.first_entry(i);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const Index j = list[k];
      if (j < i) continue;
      const Vec<D> xij = xi - p.position[j];
      double w;
      if (factors_ready)
        w = factor[e0 + k];
      else
        factor[e0 + k] = w = c.gradient_factor(xij.squaredNorm());
      if (w == 0.0) continue;
      force[e0 + k] = c.force_term(i, j, S[i], S[j], xij, c.symmetric_gradient(i, j, w * xij));
    }
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const std::span<const Index> list = grid.neighbours(i);
    const std::size_t e0 = grid.first_entry(i);
    Vec<D> a = Vec<D>::Zero();
    for (std::size_t k = 0; k < list.size(); ++k) {
      const Index j = list[k];
      const std::size_t e = e0 + k;
      if (j < i && !factors_ready) factor[e] = factor[reverse[e]];
      if (factor[e] == 0.0) continue;
      if (j < i) force[e] = -force[reverse[e]];
      a.noalias() += p.mass[j] * force[e];
    }
    p.acceleration[i] = a;
  }
  cache.factors_ready = cache.forces_ready = true;
}

// kCached: the gradient factors and pair forces of this step's momentum pass are in the cache.
template <int D, class K, bool kCorrected, bool kCached>
void rates(Particles<D>& p, const NeighbourGrid<D>& grid, const PairSettings& s, double dt,
           double xsph_epsilon, PairCache<D>* cache) {
  const PairContext<D, K, kCorrected> c(p, s);
  const double h = s.smoothing_length;
  const std::size_t n = p.size();
  const bool store_gradient = !p.velocity_gradient.empty();
  const bool xsph = !p.xsph_velocity.empty();
  const double* factor = nullptr;
  const Vec<D>* force = nullptr;
  const Vec<D>* v_half = nullptr;
  const Vec<D>* v_mean = nullptr;
  const double* volume = nullptr;
  if constexpr (kCached) {
    cache->half_velocity.resize(n);
    cache->mean_velocity.resize(n);
    cache->volume.resize(n);
    Vec<D>* vh = cache->half_velocity.data();
    Vec<D>* vm = cache->mean_velocity.data();
    double* vol = cache->volume.data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      vh[i] = p.velocity[i] + dt * p.acceleration[i];
      vm[i] = p.velocity[i] + 0.5 * dt * p.acceleration[i];
      vol[i] = p.mass[i] / p.density[i];
    }
    factor = cache->gradient_factor.data();
    force = cache->pair_force.data();
    v_half = vh;
    v_mean = vm;
    volume = vol;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> xi = p.position[i];
    const Vec<D> vi_half = p.velocity[i] + dt * p.acceleration[i];
    const Vec<D> vi_bar = p.velocity[i] + 0.5 * dt * p.acceleration[i];
    [[maybe_unused]] Mat<D> Si;
    if constexpr (!kCached) Si = c.stress_over_rho2(i);
    const std::span<const Index> list = grid.neighbours(i);
    const std::size_t e0 = grid.first_entry(i);
    Mat<D> G = Mat<D>::Zero();  // sum_j V_j v_ij (x) grad_i W_ij: L = -G B_i^T
    Vec<D> xsph_sum = Vec<D>::Zero();
    double work = 0.0;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const Index j = list[k];
      const Vec<D> xij = xi - p.position[j];
      const double w = kCached ? factor[e0 + k] : c.gradient_factor(xij.squaredNorm());
      if (w == 0.0) continue;
      const Vec<D> grad = w * xij;
      const Vec<D> vij_half = vi_half - (kCached ? v_half[j] : Vec<D>(p.velocity[j] + dt * p.acceleration[j]));
      const double volume_j = kCached ? volume[j] : p.mass[j] / p.density[j];
      G.noalias() += (volume_j * vij_half) * grad.transpose();
      Vec<D> f;
      if constexpr (kCached)
        f = force[e0 + k];
      else
        f = c.force_term(i, j, Si, c.stress_over_rho2(j), xij, c.symmetric_gradient(i, j, grad));
      const Vec<D> vij_bar = vi_bar - (kCached ? v_mean[j] : Vec<D>(p.velocity[j] + 0.5 * dt * p.acceleration[j]));
      work += p.mass[j] * vij_bar.dot(f);
      if (xsph)
        xsph_sum.noalias() -=
            p.mass[j] / (0.5 * (p.density[i] + p.density[j])) * K::value(std::sqrt(xij.squaredNorm()), h) * vij_half;
    }
    Mat<D> L;
    if constexpr (kCorrected)
      L.noalias() = -G * p.gradient_correction[i].transpose();
    else
      L = -G;
    p.energy_rate[i] = -0.5 * work;
    p.density_rate[i] = -p.density[i] * L.trace();
    if (store_gradient) p.velocity_gradient[i] = L;
    if (xsph) p.xsph_velocity[i] = vi_half + xsph_epsilon * xsph_sum;
  }
}

template <int D, class F>
void dispatch(const Particles<D>& p, KernelType kernel, bool cached, F&& f) {
  with_kernel<D>(kernel, [&](auto k) {
    const bool corrected = !p.gradient_correction.empty();
    if (corrected && cached) f(k, std::true_type{}, std::true_type{});
    if (corrected && !cached) f(k, std::true_type{}, std::false_type{});
    if (!corrected && cached) f(k, std::false_type{}, std::true_type{});
    if (!corrected && !cached) f(k, std::false_type{}, std::false_type{});
  });
}

}  // namespace

template <int D>
void compute_momentum_rate(Particles<D>& p, const NeighbourGrid<D>& grid, const PairSettings& s,
                           PairCache<D>* cache) {
  dispatch(p, s.kernel, cache != nullptr, [&](auto k, auto corrected, auto cached) {
    if constexpr (decltype(cached)::value)
      momentum_cached<D, decltype(k), decltype(corrected)::value>(p, grid, s, *cache);
    else
      momentum_direct<D, decltype(k), decltype(corrected)::value>(p, grid, s);
  });
}

template <int D>
void compute_continuum_rates(Particles<D>& p, const NeighbourGrid<D>& grid, const PairSettings& s,
                             double dt, double xsph_epsilon, PairCache<D>* cache) {
  const bool cached = cache != nullptr && cache->forces_ready;
  dispatch(p, s.kernel, cached, [&](auto k, auto corrected, auto use_cache) {
    rates<D, decltype(k), decltype(corrected)::value, decltype(use_cache)::value>(p, grid, s, dt, xsph_epsilon,
                                                                                   cache);
  });
}

template void compute_momentum_rate<2>(Particles<2>&, const NeighbourGrid<2>&, const PairSettings&,
                                       PairCache<2>*);
template void compute_momentum_rate<3>(Particles<3>&, const NeighbourGrid<3>&, const PairSettings&,
                                       PairCache<3>*);
template void compute_continuum_rates<2>(Particles<2>&, const NeighbourGrid<2>&, const PairSettings&, double,
                                         double, PairCache<2>*);
template void compute_continuum_rates<3>(Particles<3>&, const NeighbourGrid<3>&, const PairSettings&, double,
                                         double, PairCache<3>*);

}  // namespace grit::sph
