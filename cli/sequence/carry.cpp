#include "cli/sequence/carry.hpp"

#include <stdexcept>
#include <string>

namespace grit::cli {

template <int D>
Carried carry_over(sph::Particles<D>& p, const std::vector<bool>& attached,
                   std::span<const double> plastic_work_at_launch, const CarryOptions& options) {
  const std::size_t n = p.size();
  if (attached.size() != n)
    throw std::invalid_argument("carry_over: " + std::to_string(attached.size()) + " flags for " + std::to_string(n) +
                                " particles");
  if (options.cool) {
    // The plastic work dissipated in this impact is heat in e (the energy equation integrates the
    // whole stress power); conduction takes it away in the milliseconds before the next impact.
    // What stays in e: the elastic energy of the residual stress and the compression work.
    if (!p.plastic_work.empty()) {
      if (plastic_work_at_launch.size() != n)
        throw std::invalid_argument("carry_over: the plastic work at launch has " +
                                    std::to_string(plastic_work_at_launch.size()) + " entries for " +
                                    std::to_string(n) + " particles");
      for (std::size_t i = 0; i < n; ++i)
        p.specific_internal_energy[i] -= p.plastic_work[i] - plastic_work_at_launch[i];
    }
    for (double& t : p.temperature) t = options.initial_temperature;
  }
  Carried c;
  for (std::size_t i = 0; i < n; ++i)
    if (!attached[i]) c.removed_mass += p.mass[i];
  c.removed = p.keep_only(attached);
  // At rest: the elastic ringing of a real target has died out long before the next impact.
  for (auto& v : p.velocity) v.setZero();
  for (auto& a : p.acceleration) a.setZero();
  for (auto& v : p.xsph_velocity) v.setZero();
  return c;
}

template Carried carry_over<2>(sph::Particles<2>&, const std::vector<bool>&, std::span<const double>,
                               const CarryOptions&);
template Carried carry_over<3>(sph::Particles<3>&, const std::vector<bool>&, std::span<const double>,
                               const CarryOptions&);

}  // namespace grit::cli
