#include "sph/nonlocal_average.hpp"

#include <stdexcept>

namespace grit::sph {

template <int D>
void NonlocalAverage<D>::build(const Array<Vec<D>>& x, double radius, double skin) {
  if (!(radius > 0.0)) throw std::invalid_argument("NonlocalAverage: the radius must be positive");
  radius_ = radius;
  grid_.build(x, radius + skin);
}

template <int D>
const std::vector<double>& NonlocalAverage<D>::average(const Particles<D>& p) {
  const std::size_t n = p.size();
  if (grid_.size() != n || local_.size() != n)
    throw std::logic_error("NonlocalAverage: built or filled for another particle count");
  averaged_.resize(n);
  const double r2 = radius_ * radius_;
  const bool damage = !p.damage.empty();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (damage && p.damage[i] >= 1.0) {
      averaged_[i] = 0.0;
      continue;
    }
    // Most of a target has no increment within R: its average is exactly 0, found without weights.
    bool any = local_[i] != 0.0;
    for (const Index j : grid_.neighbours(i)) any = any || local_[j] != 0.0;
    if (!any) {
      averaged_[i] = 0.0;
      continue;
    }
    const Vec<D>& xi = p.position[i];
    double weighted = p.mass[i] / p.density[i] * local_[i];  // self: w(0) = 1
    double weights = p.mass[i] / p.density[i];
    for (const Index j : grid_.neighbours(i)) {
      if (damage && p.damage[j] >= 1.0) continue;
      const double w = bell_weight((p.position[j] - xi).squaredNorm(), r2);
      if (w == 0.0) continue;
      const double vw = p.mass[j] / p.density[j] * w;
      weighted += vw * local_[j];
      weights += vw;
    }
    averaged_[i] = weighted / weights;
  }
  return averaged_;
}

template class NonlocalAverage<2>;
template class NonlocalAverage<3>;

}  // namespace grit::sph
