#include "sph/effects.hpp"

#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>

namespace grit::sph {

// The table's rows are index-aligned with Effect: a row out of place is a compile error.
static_assert([] {
  for (std::size_t k = 0; k < std::size(kEffectTable); ++k)
    if (static_cast<std::size_t>(kEffectTable[k].effect) != k) return false;
  return true;
}());

bool Effects::on(Effect e) const {
  if (e == Effect::gravity) return gravity.has_value();
  const EffectInfo& row = info(e);
  return row.flag && this->*row.flag;
}

std::vector<std::string> Effects::active() const {
  std::vector<std::string> names;
  for (const EffectInfo& e : kEffectTable)
    if (on(e.effect)) names.emplace_back(e.name);
  return names;
}

const EffectInfo* find_effect(std::string_view name) {
  for (const EffectInfo& e : kEffectTable)
    if (e.name == name || (!e.alias.empty() && e.alias == name)) return &e;
  return nullptr;
}

ViscositySwitch parse_viscosity_switch(const std::string& name) {
  if (name == "none") return ViscositySwitch::none;
  if (name == "balsara") return ViscositySwitch::balsara;
  if (name == "morris_monaghan") return ViscositySwitch::morris_monaghan;
  if (name == "reconstruction") return ViscositySwitch::reconstruction;
  throw std::invalid_argument("numerics.viscosity_switch: '" + name +
                              "' is not one of \"none\", \"balsara\", \"morris_monaghan\", \"reconstruction\"");
}

const char* name_of(ViscositySwitch s) {
  switch (s) {
    case ViscositySwitch::balsara: return "balsara";
    case ViscositySwitch::morris_monaghan: return "morris_monaghan";
    case ViscositySwitch::reconstruction: return "reconstruction";
    default: return "none";
  }
}

KgcSurface parse_kgc_surface(const std::string& name) {
  if (name == "full") return KgcSurface::full;
  if (name == "tangential") return KgcSurface::tangential;
  throw std::invalid_argument("numerics.kgc_surface: '" + name + "' is not one of \"full\", \"tangential\"");
}

ArtificialStressWork parse_artificial_stress_work(const std::string& name) {
  if (name == "internal_energy") return ArtificialStressWork::internal_energy;
  if (name == "apart") return ArtificialStressWork::apart;
  throw std::invalid_argument("numerics.artificial_stress_work: '" + name +
                              "' is not one of \"internal_energy\", \"apart\"");
}

MlsResetHeat parse_mls_reset_heat(const std::string& name) {
  if (name == "own") return MlsResetHeat::own;
  if (name == "released") return MlsResetHeat::released;
  throw std::invalid_argument("numerics.mls_reset_heat: '" + name + "' is not one of \"own\", \"released\"");
}

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

void TargetModel::validate() const {
  const Numerics& n = numerics;
  require(std::isfinite(n.particle_spacing) && n.particle_spacing > 0.0,
          "numerics.particle_spacing must be a positive length in m");
  require(n.smoothing_ratio >= 1.0 && n.smoothing_ratio <= 2.0,
          "numerics.smoothing_ratio (h/dx) must lie in [1.0, 2.0]");
  require(n.cfl > 0.0 && n.cfl <= 1.0, "numerics.cfl must lie in (0, 1]");
  require(n.acceleration_factor > 0.0 && n.acceleration_factor <= 1.0,
          "numerics.acceleration_factor must lie in (0, 1]");
  require(n.viscosity_alpha >= 0.0 && n.viscosity_beta >= 0.0, "artificial viscosity alpha and beta must be >= 0");
  require(n.viscosity_minimum >= 0.0 && n.viscosity_minimum <= 1.0, "numerics.viscosity_minimum must lie in [0, 1]");
  require(n.viscosity_decay > 0.0 && n.viscosity_decay <= 1.0, "numerics.viscosity_decay must lie in (0, 1]");
  require(n.viscosity_limiter_mach >= 0.0 && n.viscosity_limiter_mach <= 1.0,
          "numerics.viscosity_limiter_mach must lie in [0, 1]");
  require(n.xsph_epsilon >= 0.0 && n.xsph_epsilon <= 1.0, "numerics.xsph_epsilon must lie in [0, 1]");
  require(n.artificial_stress_epsilon >= 0.0 && n.artificial_stress_epsilon <= 1.0,
          "numerics.artificial_stress_epsilon must lie in [0, 1]");
  require(n.artificial_stress_exponent > 0.0, "numerics.artificial_stress_exponent must be > 0");
  require(n.mls_interval >= 1, "numerics.mls_interval must be >= 1 step");
  require(n.neighbour_skin_ratio >= 0.0 && n.neighbour_skin_ratio <= 1.0,
          "numerics.neighbour_skin_ratio (skin/h) must lie in [0, 1]");
  require(n.kgc_min_conditioning >= 0.0 && n.kgc_min_conditioning < 1.0,
          "numerics.kgc_min_conditioning must lie in [0, 1)");
  require(n.kgc_min_fill >= 0.0 && n.kgc_min_fill < 1.0, "numerics.kgc_min_fill must lie in [0, 1)");
  require(n.kgc_min_direction_fill >= 0.0 && n.kgc_min_direction_fill < 1.0,
          "numerics.kgc_min_direction_fill must lie in [0, 1)");
  const Effects& e = effects;
  material.validate(e.plasticity, e.damage, e.thermal_softening);
  for (const EffectInfo& row : kEffectTable) {
    if (row.needs.empty()) continue;
    require(!e.on(row.effect) || e.on(find_effect(row.needs)->effect),
            "effect '" + std::string(row.name) + "' needs '" + std::string(row.needs) + "' (" + std::string(row.why) + ")");
  }
  if (e.gravity) require(e.gravity->allFinite(), "gravity must be a finite vector in m/s^2");
}

}  // namespace grit::sph
