#include "sph/pair_terms.hpp"

#include "sph/pair_force.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace grit::sph {

template <int D>
PairSettings pair_settings(const TargetModel& model) {
  const Numerics& num = model.numerics;
  PairSettings s;
  s.kernel = num.kernel;
  s.smoothing_length = num.smoothing_length();
  s.strength = model.effects.elasticity;
  s.kernel_correction = model.effects.kernel_gradient_correction;
  s.artificial_stress = model.effects.artificial_stress;
  s.viscosity = model.effects.artificial_viscosity;
  s.alpha = num.viscosity_alpha;
  s.beta = num.viscosity_beta;
  s.viscosity_switch = num.viscosity_switch;
  s.viscosity_minimum = num.viscosity_minimum;
  s.viscosity_decay = num.viscosity_decay;
  s.limiter_mach = num.viscosity_limiter_mach;
  s.stress_exponent = num.artificial_stress_exponent;
  s.stress_work_into_e = num.artificial_stress_work == ArtificialStressWork::internal_energy;
  s.reference_kernel_value = with_kernel<D>(
      num.kernel, [&](auto k) { return decltype(k)::value(num.particle_spacing, s.smoothing_length); });
  return s;
}

template PairSettings pair_settings<2>(const TargetModel&);
template PairSettings pair_settings<3>(const TargetModel&);

namespace {

// balsara and morris_monaghan scale alpha and beta by a per-particle factor.
bool uses_factor(ViscositySwitch s) { return s == ViscositySwitch::balsara || s == ViscositySwitch::morris_monaghan; }

// The fields the switched-on terms read, one entry per particle each.
template <int D>
void check_fields(const Particles<D>& p, const PairSettings& s) {
  const std::size_t n = p.size();
  auto need = [&](bool on, std::size_t size, const char* field) {
    if (on && size != n)
      throw std::logic_error(std::string("SPH pair passes: the terms switched on read '") + field + "', which holds " +
                             std::to_string(size) + " entries for " + std::to_string(n) + " particles");
  };
  need(s.strength, p.deviatoric_stress.size(), "deviatoric_stress");
  need(s.kernel_correction, p.gradient_correction.size(), "gradient_correction");
  need(s.artificial_stress, p.artificial_stress.size(), "artificial_stress");
  need(s.viscosity && uses_factor(s.viscosity_switch), p.viscosity_switch.size(), "viscosity_switch");
  need(s.viscosity && s.viscosity_switch == ViscositySwitch::reconstruction, p.viscosity_gradient.size(),
       "viscosity_gradient");
}

// Everything a pair term reads, with the optional fields resolved once. Its helpers are forced
// inline: called once per pair, an out-of-line call costs a third of the momentum pass (callgrind).
// Every pair quantity is computed with the same bits from i's side and from j's (negated
// separations and velocity differences, commutative sums), which the cache's mirroring relies on.
template <int D, class K, bool kCorrected>
struct PairContext {
  const Particles<D>& p;
  const PairSettings& s;
  double h, eta2, w_ref;
  bool strength, viscosity, art_stress, quartic_art_stress;
  const double* switch_factor;  // per-particle viscosity factor, or null (factor 1)
  const Mat<D>* reconstruction; // per-particle gradient to extrapolate the velocities with, or null

  PairContext(const Particles<D>& particles, const PairSettings& settings)
      : p(particles),
        s(settings),
        h(settings.smoothing_length),
        eta2(0.01 * h * h),
        w_ref(settings.reference_kernel_value),
        strength(settings.strength),
        viscosity(settings.viscosity),
        art_stress(settings.artificial_stress),
        quartic_art_stress(settings.stress_exponent == 4.0),
        switch_factor(viscosity && uses_factor(settings.viscosity_switch) ? particles.viscosity_switch.data() : nullptr),
        reconstruction(viscosity && settings.viscosity_switch == ViscositySwitch::reconstruction
                           ? particles.viscosity_gradient.data()
                           : nullptr) {}

  [[gnu::always_inline]] double gradient_factor(double r2) const { return sph::gradient_factor<K>(r2, h); }

  // sigma_i / rho_i^2 (total stress), before the correction.
  [[gnu::always_inline]] Mat<D> stress_over_rho2(std::size_t i) const {
    const double inv2 = 1.0 / (p.density[i] * p.density[i]);
    Mat<D> a = (-p.pressure[i] * inv2) * Mat<D>::Identity();
    if (strength) a.noalias() += inv2 * p.deviatoric_stress[i];
    return a;
  }

  // T_i = sigma_i B_i / rho_i^2: the adjoint of the corrected velocity gradient.
  [[gnu::always_inline]] Mat<D> stress_term(std::size_t i) const {
    if constexpr (kCorrected)
      return stress_over_rho2(i) * p.gradient_correction[i];
    else
      return stress_over_rho2(i);
  }

  // Monaghan's Pi_ij (>= 0) from the old velocities, scaled by the pair's switch factor, its linear
  // term limited when numerics.viscosity_limiter_mach is set; 0 for separating pairs. With the
  // reconstruction, v_ij . x_ij less the part of it that the two gradients explain (sph/effects.hpp):
  // between 0 and the plain approach. The same bits from j's side, the limiter's too.
  [[gnu::always_inline]] double viscous_pressure(std::size_t i, std::size_t j, const Vec<D>& xij) const {
    double vx = (p.velocity[i] - p.velocity[j]).dot(xij);
    if (!(vx < 0.0)) return 0.0;
    if (reconstruction) {
      const double a = xij.dot(reconstruction[i] * xij), b = xij.dot(reconstruction[j] * xij);
      if (a * b > 0.0) {
        const double sum = a + b;
        const double limiter = 4.0 * (a * b) / (sum * sum);
        vx = std::max(vx, vx - 0.5 * limiter * sum);
        if (!(vx < 0.0)) return 0.0;
      }
    }
    const double r2 = xij.squaredNorm();
    const double mu = h * vx / (r2 + eta2);
    const double c = 0.5 * (p.sound_speed[i] + p.sound_speed[j]);
    const double rho = 0.5 * (p.density[i] + p.density[j]);
    // The limiter: the linear term in full from an approach Mach number M up, below it in proportion.
    const double alpha = s.limiter_mach > 0.0 ? s.alpha * std::min(-vx / (std::sqrt(r2) * s.limiter_mach * c), 1.0)
                                              : s.alpha;
    const double pi = (-alpha * c * mu + s.beta * mu * mu) / rho;
    return switch_factor ? 0.5 * (switch_factor[i] + switch_factor[j]) * pi : pi;
  }

  // f_ij^n = (W(r)/W(dx))^n of the artificial stress.
  [[gnu::always_inline]] double stress_factor(double r2) const {
    const double f = K::value(std::sqrt(r2), h) / w_ref;
    return quartic_art_stress ? (f * f) * (f * f) : std::pow(f, s.stress_exponent);
  }

  // The pair force [T_i + T_j - Pi I + fn (R_i + R_j)] g (sph/pair_force.hpp).
  [[gnu::always_inline]] Vec<D> force_term(std::size_t i, std::size_t j, const Mat<D>& Ti, const Mat<D>& Tj,
                                           double pi, double fn, const Vec<D>& g) const {
    const Mat<D>* R = p.artificial_stress.data();  // empty without the effect: read only with art_stress
    return pair_force<D>(Ti, Tj, viscosity, pi, art_stress, fn, art_stress ? R[i] : Ti, art_stress ? R[j] : Tj, g);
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
    const Mat<D> Ti = c.stress_term(i);
    Vec<D> a = Vec<D>::Zero();
    for (const Index j : grid.neighbours(i)) {
      const Vec<D> xij = xi - p.position[j];
      const double r2 = xij.squaredNorm();
      const double w = c.gradient_factor(r2);
      if (w == 0.0) continue;
      const double pi = c.viscosity ? c.viscous_pressure(i, j, xij) : 0.0;
      const double fn = c.art_stress ? c.stress_factor(r2) : 0.0;
      a.noalias() += p.mass[j] * c.force_term(i, j, Ti, c.stress_term(j), pi, fn, w * xij);
    }
    p.acceleration[i] = a;
  }
}

// With a cache: each pair force once. f_ji = -f_ij to the bit (the bracket is a sum of the same
// terms; g_ji = -g_ij: the same products of negated separations), so the first pass assembles the
// pairs j > i, and the second sums every particle's entries in list order, negating the mirrored
// ones, which is the direct pass's sum exactly. Both passes leave every entry's factor, force
// and Pi_ij (side by side: the mirror reads both with one access) and f_ij^n in the cache for the
// rates pass.
template <int D, class K, bool kCorrected>
void momentum_cached(Particles<D>& p, const NeighbourGrid<D>& grid, const PairSettings& s, PairCache<D>& cache) {
  // Where the mirrored half is written. In 3D the first pass stores it at once through the reverse
  // entry (each slot has one writer: the pair's lower index), so the summing pass reads its list
  // in order; in 2D the summing pass gathers it, as before. Measured both ways in each dimension
  // (performance.md, "The mirror written where it is computed"): the store is 3% faster in 3D and
  // 4% slower in 2D; the sums are the same to the bit either way.
  constexpr bool kMirrorAtOnce = D == 3;
  const PairContext<D, K, kCorrected> c(p, s);
  const std::size_t n = p.size();
  update_reverse_entries(grid, cache);
  cache.stress_term.resize(n);
  cache.gradient_factor.resize(grid.pair_count());
  cache.pair_term.resize(grid.pair_count());
  cache.stress_factor.resize(c.art_stress ? grid.pair_count() : 0);
  Mat<D>* T = cache.stress_term.data();
  double* factor = cache.gradient_factor.data();
  PairTerm<D>* term = cache.pair_term.data();
  double* sf = cache.stress_factor.data();
  const std::uint32_t* reverse = cache.reverse_entry.data();
  const bool factors_ready = cache.factors_ready;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) T[i] = c.stress_term(i);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> xi = p.position[i];
    const std::span<const Index> list = grid.neighbours(i);
    const std::size_t e0 = grid.first_entry(i);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const Index j = list[k];
      if (j < i) continue;
      const std::size_t e = e0 + k;
      const Vec<D> xij = xi - p.position[j];
      const double r2 = xij.squaredNorm();
      double w;
      if (factors_ready)
        w = factor[e];
      else
        factor[e] = w = c.gradient_factor(r2);
      if constexpr (kMirrorAtOnce)
        if (!factors_ready) factor[reverse[e]] = w;
      if (w == 0.0) continue;
      const double pi = c.viscosity ? c.viscous_pressure(i, j, xij) : 0.0;
      const double fn = c.art_stress ? (sf[e] = c.stress_factor(r2)) : 0.0;
      const Vec<D> f = c.force_term(i, j, T[i], T[j], pi, fn, w * xij);
      term[e].template head<D>() = f;
      term[e][D] = pi;
      if constexpr (kMirrorAtOnce) {
        PairTerm<D>& mirror = term[reverse[e]];
        mirror.template head<D>() = -f;
        mirror[D] = pi;
        if (c.art_stress) sf[reverse[e]] = fn;
      }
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
      if constexpr (!kMirrorAtOnce) {
        if (j < i && !factors_ready) factor[e] = factor[reverse[e]];
      }
      if (factor[e] == 0.0) continue;
      if (!kMirrorAtOnce && j < i) {
        const PairTerm<D>& mirror = term[reverse[e]];
        term[e].template head<D>() = -mirror.template head<D>();
        term[e][D] = mirror[D];
        if (c.art_stress) sf[e] = sf[reverse[e]];
      }
      a.noalias() += p.mass[j] * term[e].template head<D>();
    }
    p.acceleration[i] = a;
  }
  cache.factors_ready = cache.forces_ready = true;
}

// The ledger fields a step adds to, resolved once (null: not allocated).
struct LedgerFields {
  double *volumetric, *deviatoric, *viscous, *art_stress, *xsph;
  template <int D>
  explicit LedgerFields(Particles<D>& p)
      : volumetric(data(p.volumetric_work)),
        deviatoric(data(p.deviatoric_work)),
        viscous(data(p.viscous_heat)),
        art_stress(data(p.artificial_stress_work)),
        xsph(data(p.xsph_work)) {}
  static double* data(std::vector<double>& v) { return v.empty() ? nullptr : v.data(); }
};

// kCached: the gradient factors and pair terms of this step's momentum pass are in the cache.
template <int D, class K, bool kCorrected, bool kCached>
void rates(Particles<D>& p, const NeighbourGrid<D>& grid, const PairSettings& s, double dt,
           double xsph_epsilon, PairCache<D>* cache) {
  const PairContext<D, K, kCorrected> c(p, s);
  const double h = s.smoothing_length;
  const std::size_t n = p.size();
  const bool store_gradient = !p.velocity_gradient.empty();
  const bool xsph = !p.xsph_velocity.empty();
  const LedgerFields ledger(p);
  const double* factor = nullptr;
  const PairTerm<D>* term = nullptr;
  const double* sf = nullptr;
  const Vec<D>* v_half = nullptr;
  const Vec<D>* v_mean = nullptr;
  if constexpr (kCached) {
    cache->half_velocity.resize(n);
    cache->mean_velocity.resize(n);
    Vec<D>* vh = cache->half_velocity.data();
    Vec<D>* vm = cache->mean_velocity.data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      vh[i] = p.velocity[i] + dt * p.acceleration[i];
      vm[i] = p.velocity[i] + 0.5 * dt * p.acceleration[i];
    }
    factor = cache->gradient_factor.data();
    term = cache->pair_term.data();
    sf = cache->stress_factor.data();
    v_half = vh;
    v_mean = vm;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> xi = p.position[i];
    const Vec<D> vi_half = p.velocity[i] + dt * p.acceleration[i];
    const Vec<D> vi_bar = p.velocity[i] + 0.5 * dt * p.acceleration[i];
    const std::span<const Index> list = grid.neighbours(i);
    const std::size_t e0 = grid.first_entry(i);
    // sum_j m_j v_ij (x) grad_i W_ij at the half step and at the time-centred velocity:
    // L = -G B_i^T / rho_i.
    Mat<D> G_half = Mat<D>::Zero(), G_bar = Mat<D>::Zero();
    Vec<D> xsph_sum = Vec<D>::Zero();
    double heat = 0.0, stress_work = 0.0;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const Index j = list[k];
      const Vec<D> xij = xi - p.position[j];
      const double r2 = kCached ? 0.0 : xij.squaredNorm();
      const double w = kCached ? factor[e0 + k] : c.gradient_factor(r2);
      if (w == 0.0) continue;
      const Vec<D> grad = w * xij;
      const Vec<D> vij_half = vi_half - (kCached ? v_half[j] : Vec<D>(p.velocity[j] + dt * p.acceleration[j]));
      const Vec<D> vij_bar = vi_bar - (kCached ? v_mean[j] : Vec<D>(p.velocity[j] + 0.5 * dt * p.acceleration[j]));
      G_half.noalias() += (p.mass[j] * vij_half) * grad.transpose();
      G_bar.noalias() += (p.mass[j] * vij_bar) * grad.transpose();
      if (c.viscosity) {
        const double pi = kCached ? term[e0 + k][D] : c.viscous_pressure(i, j, xij);
        heat += p.mass[j] * pi * vij_bar.dot(grad);
      }
      if (c.art_stress) {
        const double fn = kCached ? sf[e0 + k] : c.stress_factor(r2);
        // The product into a vector first: as one expression Eigen evaluates the dot through an
        // out-of-line reduction, a call per pair (6% of the 3D step, perf); the sums are the same.
        const Vec<D> Rg = (p.artificial_stress[i] + p.artificial_stress[j]) * grad;
        stress_work += p.mass[j] * fn * vij_bar.dot(Rg);
      }
      if (xsph)
        xsph_sum.noalias() -= p.mass[j] / (0.5 * (p.density[i] + p.density[j])) *
                              K::value(std::sqrt(xij.squaredNorm()), h) * vij_half;
    }
    const double inv_rho = 1.0 / p.density[i];
    Mat<D> L, L_bar;
    if constexpr (kCorrected) {
      L.noalias() = (-inv_rho) * G_half * p.gradient_correction[i].transpose();
      L_bar.noalias() = (-inv_rho) * G_bar * p.gradient_correction[i].transpose();
    } else {
      L = (-inv_rho) * G_half;
      L_bar = (-inv_rho) * G_bar;
    }
    // The own stress on the own strain rate: -p tr(Lbar) / rho and s : Lbar / rho.
    const double volumetric_rate = -p.pressure[i] * L_bar.trace() * inv_rho;
    const double deviatoric_rate = c.strength ? (p.deviatoric_stress[i].cwiseProduct(L_bar)).sum() * inv_rho : 0.0;
    const double viscous_rate = 0.5 * heat, art_stress_rate = -0.5 * stress_work;
    // Booked apart, the artificial stress's work is on its ledger field only (Target::energy puts it
    // on the line artificial_stress_apart), not in e.
    p.energy_rate[i] = volumetric_rate + deviatoric_rate + viscous_rate + (s.stress_work_into_e ? art_stress_rate : 0.0);
    p.density_rate[i] = -p.density[i] * L.trace();
    if (ledger.volumetric) ledger.volumetric[i] += dt * volumetric_rate;
    if (ledger.deviatoric) ledger.deviatoric[i] += dt * deviatoric_rate;
    if (ledger.viscous) ledger.viscous[i] += dt * viscous_rate;
    if (ledger.art_stress) ledger.art_stress[i] += dt * art_stress_rate;
    if (store_gradient) p.velocity_gradient[i] = L;
    if (xsph) {
      // A particle a penalty contact pushes moves with its own velocity: the contact's spring energy
      // follows the positions, its work the velocities, and XSPH would part the two (issue 17).
      const bool exempt = !p.xsph_exempt.empty() && p.xsph_exempt[i];
      p.xsph_velocity[i] = exempt ? vi_half : Vec<D>(vi_half + xsph_epsilon * xsph_sum);
      // Positions move with the smoothed velocity, the energy equation with v: the forces' work on
      // the difference is booked nowhere else.
      if (ledger.xsph) ledger.xsph[i] += dt * p.acceleration[i].dot(p.xsph_velocity[i] - vi_half);
    }
  }
}

template <int D, class F>
void dispatch(const Particles<D>& p, const PairSettings& s, bool cached, F&& f) {
  check_fields(p, s);
  with_kernel<D>(s.kernel, [&](auto k) {
    const bool corrected = s.kernel_correction;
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
  dispatch(p, s, cache != nullptr, [&](auto k, auto corrected, auto cached) {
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
  dispatch(p, s, cached, [&](auto k, auto corrected, auto use_cache) {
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
