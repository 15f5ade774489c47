#pragma once
// Nonlocal (integral) average of a per-particle field over a fixed material length R
// (Pijaudier-Cabot & Bazant 1987; Bazant & Jirasek 2002):
//   f_bar_i = sum_j V_j w(r_ij) f_j / sum_j V_j w(r_ij),   w(r) = (1 - r^2/R^2)^2 for r < R,
// the sums over particle i itself and its neighbours within R that are still material (not
// failed: a crack is no material to average over). The bell-shaped weight is the one of Bazant &
// Jirasek; the normalisation makes the average of a uniform field that field, at a free surface too.
// R is a length of the material, not of the discretisation: the average converges once dx is a
// few times smaller than R (docs/constitutive.md, section 6b).
//
// The list is built with R plus a skin and rebuilt whenever the SPH neighbour lists are (when a
// particle has moved half the skin), so every pair within R is listed between builds.
#include <cstddef>
#include <vector>

#include "sph/neighbour_grid.hpp"
#include "sph/particles.hpp"

namespace grit::sph {

// w(r) / w(0) of the bell-shaped weight [-], 0 at and beyond r = R.
[[nodiscard]] constexpr double bell_weight(double r_squared, double radius_squared) noexcept {
  if (!(r_squared < radius_squared)) return 0.0;
  const double a = 1.0 - r_squared / radius_squared;
  return a * a;
}

template <int D>
class NonlocalAverage {
 public:
  // radius R [m] (> 0); skin [m]: how far a particle may move between builds (the SPH skin).
  void build(const Array<Vec<D>>& x, double radius, double skin);

  // The local field to average, one value per particle (resized at the first call, then reused).
  std::vector<double>& local(std::size_t n) {
    if (local_.size() != n) local_.assign(n, 0.0);
    return local_;
  }
  // Averages local() over the material of p (positions of now, volumes m/rho). Failed particles get 0.
  const std::vector<double>& average(const Particles<D>& p);

  std::size_t bytes() const {
    return grid_.bytes() + (local_.capacity() + averaged_.capacity()) * sizeof(double);
  }

 private:
  NeighbourGrid<D> grid_;
  double radius_ = 0.0;
  std::vector<double> local_, averaged_;
};

}  // namespace grit::sph
