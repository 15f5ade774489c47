#include "cli/sequence/carry.hpp"

#include <stdexcept>
#include <string>

namespace grit::cli {

template <int D>
Carried carry_over(sph::Particles<D>& p, const std::vector<bool>& attached, const CarryOptions& options) {
  const std::size_t n = p.size();
  if (attached.size() != n)
    throw std::invalid_argument("carry_over: " + std::to_string(attached.size()) + " flags for " + std::to_string(n) +
                                " particles");
  if (options.cool) {
    // e is the integrated stress power: the heat of plastic work and of the artificial viscosity,
    // plus elastic energy. Its only mechanical role is the Mie-Grueneisen term Gamma rho e, where
    // the elastic part is of second order (Gamma K eta^2 / 2 and Gamma s:s / 4G: a few MPa at the
    // flow stress of Al6061, against hundreds from the heat). Back to its initial 0 removes the
    // heat that conduction takes away in the milliseconds before the next impact, and leaves the
    // stress (s, rho) as it is.
    for (double& e : p.specific_internal_energy) e = 0.0;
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

template Carried carry_over<2>(sph::Particles<2>&, const std::vector<bool>&, const CarryOptions&);
template Carried carry_over<3>(sph::Particles<3>&, const std::vector<bool>&, const CarryOptions&);

}  // namespace grit::cli
