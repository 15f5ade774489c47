#pragma once
// Target particles as structure-of-arrays. The always-present fields are the state of a
// compressible continuum; the optional ones exist only when an effect that needs them is active
// (an empty array means "not allocated").
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/effect.hpp"
#include "sph/types.hpp"

namespace grit::sph {

// How a particle moves: free particles follow the momentum equation; clamped particles
// (the target's base and sides) keep zero velocity but still carry density and stress.
enum class Motion : std::uint8_t { free = 0, clamped = 1 };

// What a field is: the one declaration of each, in Particles::visit_fields. An optional field exists
// while its owner is on (refined by `when`) and starts at `start`; Target allocates by these.
enum class FieldWhen : std::uint8_t {
  owner_on,
  plane_strain,               // and in 2D only (the out-of-plane deviator)
  owner_or_viscosity_switch,  // or a viscosity switch is on (it reads the last velocity gradient too)
  viscosity_factor,           // a viscosity switch that keeps a factor (balsara, morris_monaghan)
  viscosity_reconstruction,   // the reconstruction switch (it keeps a gradient instead)
};
enum class FieldStart : std::uint8_t { zero, one, identity, initial_temperature };
struct FieldInfo {
  const char* name;
  const char* unit;             // SI
  std::optional<Effect> owner;  // none: always present
  const char* meaning;          // unit and meaning, for docs/scenes.md
  FieldWhen when = FieldWhen::owner_on;
  FieldStart start = FieldStart::zero;
};

template <int D>
struct Particles {
  // --- always present ---
  Array<Vec<D>> position;      // m
  Array<Vec<D>> velocity;      // m/s (at the half step: leap-frog)
  Array<Vec<D>> acceleration;  // m/s^2
  std::vector<double> mass;                      // kg (per metre of thickness in 2D)
  std::vector<double> density;                   // kg/m^3
  std::vector<double> density_rate;              // kg/m^3/s
  std::vector<double> specific_internal_energy;  // J/kg
  std::vector<double> energy_rate;               // J/kg/s
  std::vector<double> pressure;                  // Pa
  std::vector<double> sound_speed;               // m/s, P-wave speed used by viscosity and CFL
  std::vector<Motion> motion;
  std::vector<std::uint32_t> id;  // original index, stable for output

  // --- optional, owned by effects ---
  Array<Mat<D>> deviatoric_stress;    // Pa, in-plane part (strength)
  std::vector<double> stress_zz;      // Pa, out-of-plane deviator in plane strain (strength, D = 2)
  Array<Mat<D>> velocity_gradient;    // 1/s, L_ab = dv_a/dx_b (strength)
  Array<Mat<D>> gradient_correction;  // KGC matrix B (kernel gradient correction)
  Array<Mat<D>> artificial_stress;    // m^5/(kg s^2) (artificial stress), R_i of Gray et al.
  Array<Vec<D>> xsph_velocity;        // m/s, smoothed advection velocity (XSPH)
  // 1: the particle is in penalty contact this step and moves with its own velocity, not XSPH's
  // (set by the coupling before each step; not a state: never saved, empty without contact).
  std::vector<std::uint8_t> xsph_exempt;
  std::vector<double> plastic_strain;       // equivalent plastic strain (plasticity)
  std::vector<double> plastic_strain_increment;  // of the last step (plasticity)
  std::vector<double> plastic_work;         // J/kg dissipated by plastic flow (plasticity)
  std::vector<double> temperature;          // K (thermal softening)
  std::vector<double> damage;               // damage D, failed at >= 1 (damage)
  std::vector<double> damage_initiation;    // Johnson-Cook criterion sum (damage); the fracture_energy law softens past 1
  // The energy ledger (docs/energy.md): what the energy equation booked into e, term by term, J/kg.
  std::vector<double> volumetric_work;        // -int p tr(L) / rho dt: pressure (EOS) work (always)
  std::vector<double> deviatoric_work;        // int s : L / rho dt: deviatoric stress work (elasticity)
  std::vector<double> viscous_heat;           // artificial-viscosity heating (artificial_viscosity)
  std::vector<double> artificial_stress_work; // work of the artificial stress (artificial_stress)
  std::vector<double> fracture_energy;        // work of fracture: softening work and the deviator released at failure (damage)
  std::vector<double> xsph_work;              // work of the forces on the XSPH motion correction (xsph)
  std::vector<double> density_reset_heat;     // EOS energy the density resets released into e (mls_density)
  std::vector<double> viscosity_switch;       // per-particle factor on alpha and beta, [0, 1] (viscosity switch)
  Array<Mat<D>> viscosity_gradient;           // 1/s, the last step's L the reconstruction viscosity extrapolates with

  std::size_t size() const { return position.size(); }

  void add(const Vec<D>& x, const Vec<D>& v, double m, double rho, Motion mo = Motion::free) {
    position.push_back(x);
    velocity.push_back(mo == Motion::clamped ? Vec<D>::Zero() : v);
    acceleration.push_back(Vec<D>::Zero());
    mass.push_back(m);
    density.push_back(rho);
    density_rate.push_back(0.0);
    specific_internal_energy.push_back(0.0);
    energy_rate.push_back(0.0);
    pressure.push_back(0.0);
    sound_speed.push_back(0.0);
    motion.push_back(mo);
    id.push_back(static_cast<std::uint32_t>(id.size()));
  }

  bool failed(std::size_t i) const { return !damage.empty() && damage[i] >= 1.0; }
  // Past the damage criterion but not failed: the fracture_energy law's softening band (under the
  // instant law the criterion's sum reaching 1 is failure, so no particle is ever softening).
  bool softening(std::size_t i) const {
    return !damage_initiation.empty() && damage_initiation[i] >= 1.0 && !failed(i);
  }

  // Keeps the particles with keep[i] true and removes the others from every allocated field, in
  // place and in order (ids stay those of the original lattice). Returns how many were removed.
  // keep.size() must equal size() (std::invalid_argument otherwise).
  std::size_t keep_only(const std::vector<bool>& keep) {
    const std::size_t n = size();
    if (keep.size() != n)
      throw std::invalid_argument("Particles::keep_only: " + std::to_string(keep.size()) + " flags for " +
                                  std::to_string(n) + " particles");
    std::size_t kept = 0;
    for (std::size_t i = 0; i < n; ++i) kept += keep[i] ? 1 : 0;
    for_each_field([&](const FieldInfo&, auto& field) {
      if (field.empty()) return;
      std::size_t to = 0;
      for (std::size_t i = 0; i < n; ++i)
        if (keep[i]) field[to++] = field[i];
      field.resize(kept);
    });
    return n - kept;
  }

  // Calls f(info, array) for every field, allocated or not (empty when not), in a fixed order: the
  // one declaration of the fields. Output, checkpoints, memory accounting, the scene's output.fields
  // and the target's allocation (by each field's owner, FieldInfo) all walk this list.
  template <class F>
  void for_each_field(F&& f) {
    visit_fields(*this, f);
  }
  template <class F>
  void for_each_field(F&& f) const {
    visit_fields(*this, f);
  }

  // Bytes held by particle fields (capacity, not size: what the process really keeps).
  std::size_t bytes() const {
    std::size_t total = 0;
    for_each_field([&](const FieldInfo&, const auto& a) {
      total += a.capacity() * sizeof(typename std::decay_t<decltype(a)>::value_type);
    });
    return total;
  }

 private:
  template <class Self, class F>
  static void visit_fields(Self& p, F& f) {
    using enum Effect;
    using enum FieldWhen;
    using enum FieldStart;
    using I = FieldInfo;
    f(I{"position", "m", {}, "m"}, p.position);
    f(I{"velocity", "m/s", {}, "m/s (half step)"}, p.velocity);
    f(I{"acceleration", "m/s^2", {}, "m/s^2"}, p.acceleration);
    f(I{"mass", D == 2 ? "kg/m" : "kg", {}, "kg (kg per metre of thickness in 2D)"}, p.mass);
    f(I{"density", "kg/m^3", {}, "kg/m^3"}, p.density);
    f(I{"density_rate", "kg/(m^3 s)", {}, "kg/(m^3 s)"}, p.density_rate);
    f(I{"specific_internal_energy", "J/kg", {}, "J/kg"}, p.specific_internal_energy);
    f(I{"energy_rate", "W/kg", {}, "W/kg"}, p.energy_rate);
    f(I{"pressure", "Pa", {}, "Pa, compression positive"}, p.pressure);
    f(I{"sound_speed", "m/s", {}, "m/s"}, p.sound_speed);
    f(I{"motion", "1", {}, "0 free, 1 clamped"}, p.motion);
    f(I{"id", "1", {}, "original particle index"}, p.id);
    f(I{"deviatoric_stress", "Pa", elasticity, "Pa, in-plane deviator s"}, p.deviatoric_stress);
    f(I{"stress_zz", "Pa", elasticity, "Pa, out-of-plane deviator (2D only)", plane_strain}, p.stress_zz);
    f(I{"velocity_gradient", "1/s", elasticity, "1/s, L = dv/dx", owner_or_viscosity_switch}, p.velocity_gradient);
    f(I{"gradient_correction", "1", kernel_gradient_correction, "KGC matrix B", owner_on, identity},
      p.gradient_correction);
    f(I{"artificial_stress", "m^5/(kg s^2)", artificial_stress, "m^5/(kg s^2), R of Gray et al."}, p.artificial_stress);
    f(I{"xsph_velocity", "m/s", xsph, "m/s, smoothed advection velocity"}, p.xsph_velocity);
    f(I{"plastic_strain", "1", plasticity, "equivalent plastic strain"}, p.plastic_strain);
    f(I{"plastic_strain_increment", "1", plasticity, "of the last step"}, p.plastic_strain_increment);
    f(I{"plastic_work", "J/kg", plasticity, "J/kg dissipated by plastic flow"}, p.plastic_work);
    f(I{"temperature", "K", thermal_softening, "K", owner_on, initial_temperature}, p.temperature);
    f(I{"damage", "1", damage,
        "damage D: the Johnson-Cook sum (instant) or the softening (fracture_energy), failed at >= 1"},
      p.damage);
    f(I{"damage_initiation", "1", damage,
        "Johnson-Cook criterion sum: met at 1; evolution = fracture_energy softens from there"},
      p.damage_initiation);
    f(I{"volumetric_work", "J/kg", {}, "J/kg, pressure (EOS) work booked by the energy equation"}, p.volumetric_work);
    f(I{"deviatoric_work", "J/kg", elasticity, "J/kg, deviatoric stress work booked by the energy equation"},
      p.deviatoric_work);
    f(I{"viscous_heat", "J/kg", artificial_viscosity, "J/kg, artificial-viscosity heating"}, p.viscous_heat);
    f(I{"artificial_stress_work", "J/kg", artificial_stress, "J/kg, work of the artificial stress"},
      p.artificial_stress_work);
    f(I{"fracture_energy", "J/kg", damage,
        "J/kg, work of fracture: softening work and the deviator released at failure"},
      p.fracture_energy);
    f(I{"xsph_work", "J/kg", xsph, "J/kg, work of the forces on the XSPH correction of the motion"}, p.xsph_work);
    f(I{"density_reset_heat", "J/kg", mls_density, "J/kg, EOS energy the MLS density resets turned into heat"},
      p.density_reset_heat);
    f(I{"viscosity_switch", "1", artificial_viscosity, "factor on alpha and beta set by numerics.viscosity_switch",
        viscosity_factor, one},
      p.viscosity_switch);
    f(I{"viscosity_gradient", "1/s", artificial_viscosity,
        "the last step's velocity gradient the viscosity extrapolates with (viscosity_switch = \"reconstruction\")",
        viscosity_reconstruction},
      p.viscosity_gradient);
  }
};

}  // namespace grit::sph
