#include "cli/sequence/carry.hpp"

#include <stdexcept>
#include <string>
#include <variant>

#include "sph/energy_ledger.hpp"

namespace grit::cli {

template <int D>
Carried carry_over(sph::Particles<D>& p, const std::vector<bool>& attached, const CarryOptions& options) {
  const std::size_t n = p.size();
  if (attached.size() != n)
    throw std::invalid_argument("carry_over: " + std::to_string(attached.size()) + " flags for " + std::to_string(n) +
                                " particles");
  if (options.cool) {
    if (!options.material) throw std::invalid_argument("carry_over: cooling needs the target's material");
    // e is the integrated stress power: the heat of plastic work and of the artificial viscosity,
    // plus the elastic energy the residual stress holds. Conduction takes the heat away in the
    // milliseconds before the next impact; the elastic energy stays with the stress (s, rho), which
    // is carried. So e goes down to that energy, the isentrope's at the particle's density (no heat)
    // plus s:s / (4 G rho), not to 0: at 0 the next impact's first unloading paid the stored energy
    // back out of nothing and took e below zero (the shipped sequence: -2 585 J/kg, docs/energy.md 2b).
    const double G = options.material->elastic.shear_modulus();
    std::visit(
        [&](const auto& eos) {
          for (std::size_t i = 0; i < n; ++i) {
            // A failed particle carries no tension: dilated, its extra volume is void, not stretched metal.
            const bool holds = !(p.failed(i) && p.density[i] < eos.reference_density);
            p.specific_internal_energy[i] =
                (holds ? eos.isentrope_energy(p.density[i]) : 0.0) + sph::stored_deviatoric_energy(p, i, G);
          }
        },
        options.material->eos);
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
