#include "sph/target.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "sph/kernel_correction.hpp"
#include "sph/material_update.hpp"
#include "sph/mls_density.hpp"
#include "sph/particle_state.hpp"
#include "sph/reduce.hpp"
#include "sph/viscosity_switch.hpp"

namespace grit::sph {

namespace {

template <class A>
void ensure(A& field, std::size_t n, const typename A::value_type& value) {
  if (field.size() != n) field.assign(n, value);
}

}  // namespace

template <int D>
Target<D>::Target(TargetModel model, Particles<D> particles)
    : model_(std::move(model)), particles_(std::move(particles)) {
  // The thermal term of the flow stress exists only with the thermal effect.
  model_.material.flow.thermal_softening = model_.effects.thermal_softening;
  model_.validate();
  if (model_.effects.gravity) gravity_ = model_.effects.gravity->template head<D>();
  pair_ = pair_settings<D>(model_);
  allocate_effect_fields();
  build_stage_list();
  update_pressure(particles_, model_.material, model_.effects.elasticity);
  coolest_ = coolest_particle(particles_, time_);
}

template <int D>
bool Target<D>::field_exists(const FieldInfo& f) const {
  if (!f.owner) return true;
  const bool owner = model_.effects.on(*f.owner);
  const bool reconstruction = model_.numerics.viscosity_switch == ViscositySwitch::reconstruction;
  switch (f.when) {
    case FieldWhen::owner_on:
      return owner;
    case FieldWhen::plane_strain:
      return owner && D == 2;
    case FieldWhen::owner_or_viscosity_switch:
      return owner || viscosity_switch_on();
    case FieldWhen::viscosity_factor:
      return owner && viscosity_switch_on() && !reconstruction;
    case FieldWhen::viscosity_reconstruction:
      return owner && viscosity_switch_on() && reconstruction;
  }
  return false;
}

// Every field its declaration (Particles::visit_fields) says exists, at its start value where it is
// not filled yet (the always-present ones are, by Particles::add, but for the ledger's
// volumetric_work): a viscosity switch starts at full viscosity (factor 1, no gradient yet).
template <int D>
void Target<D>::allocate_effect_fields() {
  Particles<D>& p = particles_;
  const std::size_t n = p.size();
  p.for_each_field([&](const FieldInfo& f, auto& field) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    if (!field_exists(f)) return;
    if constexpr (std::is_same_v<T, double>) {
      const double start = f.start == FieldStart::one                   ? 1.0
                           : f.start == FieldStart::initial_temperature ? model_.material.initial_temperature
                                                                        : 0.0;
      ensure(field, n, start);
    } else if constexpr (std::is_same_v<T, Mat<D>>) {
      ensure(field, n, f.start == FieldStart::identity ? Mat<D>(Mat<D>::Identity()) : Mat<D>(Mat<D>::Zero()));
    } else if constexpr (std::is_same_v<T, Vec<D>>) {
      ensure(field, n, Vec<D>::Zero());
    } else if (f.owner) {
      throw std::logic_error(std::string("Target: field '") + f.name + "' has an owner but no start value of its type");
    }  // else: motion and id, which Particles::add fills
  });
  for (std::size_t i = 0; i < n; ++i)
    if (p.motion[i] == Motion::clamped) p.velocity[i].setZero();
}

template <int D>
void Target<D>::build_stage_list() {
  stages_.clear();
  for (const StageInfo& stage : kStageTable) {
    const bool on = !stage.effect || (stage.stage == Stage::viscosity_switch ? viscosity_switch_on()
                                                                             : model_.effects.on(*stage.effect));
    if (on) stages_.emplace_back(stage.name);
  }
}

template <int D>
void Target<D>::compute_forces() {
  const Effects& fx = model_.effects;
  const Numerics& num = model_.numerics;
  Particles<D>& p = particles_;
  pair_cache_.begin_step();
  if (neighbours_outdated()) {
    timers_.time(Stage::neighbour_search, [&] {
      build_neighbour_lists(p.position);
      listed_position_ = p.position;
    });
  }
  if (fx.mls_density && steps_ > 0 && steps_ % num.mls_interval == 0) {
    timers_.time(Stage::mls_density, [&] {
      density_before_reset_ = p.density;  // sized once: no allocation after the first reset
      zero_pressure_densities(p, model_.material, mls_reference_);
      reinitialise_density_mls(p, grid_, num, mls_scratch_, &mls_reference_);
      book_density_reset(p, density_before_reset_, model_.material, num.mls_reset_heat, reset_energy_,
                         scalar_scratch_);
    });
  }
  timers_.time(Stage::equation_of_state, [&] { update_pressure(p, model_.material, fx.elasticity); });
  if (fx.kernel_gradient_correction)
    timers_.time(Stage::kernel_gradient_correction,
                 [&] { kgc_fallbacks_ = compute_gradient_correction(p, grid_, num, p.gradient_correction, pair_cache()); });
  if (fx.artificial_stress)
    timers_.time(Stage::artificial_stress, [&] { compute_artificial_stress(p, num.artificial_stress_epsilon); });
  timers_.time(Stage::momentum, [&] { compute_momentum_rate(p, grid_, pair_, pair_cache()); });
  if (fx.gravity) {
    timers_.time(Stage::gravity, [&] {
      const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i) p.acceleration[i] += gravity_;
    });
  }
}

template <int D>
void Target<D>::build_neighbour_lists(const Array<Vec<D>>& x) {
  const double h = model_.numerics.smoothing_length();
  const double skin = model_.numerics.neighbour_skin_ratio * h;
  grid_.build(x, support_factor * h + skin);
  if (nonlocal_damage()) nonlocal_.build(x, model_.material.damage.nonlocal_radius, skin);
}

template <int D>
bool Target<D>::neighbours_outdated() const {
  const Particles<D>& p = particles_;
  const std::size_t n = p.size();
  if (listed_position_.size() != n || grid_.size() != n) return true;
  const double half_skin = 0.5 * model_.numerics.neighbour_skin_ratio * model_.numerics.smoothing_length();
  const double limit = half_skin * half_skin;
  bool moved = false;
#pragma omp parallel for schedule(static) reduction(|| : moved)
  for (std::size_t i = 0; i < n; ++i) moved = moved || (p.position[i] - listed_position_[i]).squaredNorm() > limit;
  return moved;
}

template <int D>
TimeStepLimit Target<D>::stable_time_step() const {
  return sph::stable_time_step(particles_, model_.numerics);
}

template <int D>
void Target<D>::advance(double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("Target::advance: the time step must be positive");
  const Effects& fx = model_.effects;
  Particles<D>& p = particles_;
  const std::size_t n = p.size();

  timers_.time(Stage::integration, [&] {
    // The clamp holds its particles: what they would have gained is the clamp's reaction.
    clamp_impulse_ -= dt * deterministic_sum<Vec<D>>(
                               n,
                               [&](std::size_t i) {
                                 return p.motion[i] == Motion::clamped ? Vec<D>(p.mass[i] * p.acceleration[i])
                                                                       : Vec<D>(Vec<D>::Zero());
                               },
                               Vec<D>::Zero(), vec_scratch_);
    if (fx.gravity)
      gravity_work_ += dt * deterministic_sum<double>(
                                n,
                                [&](std::size_t i) {
                                  if (p.motion[i] == Motion::clamped) return 0.0;
                                  return p.mass[i] * gravity_.dot(p.velocity[i] + 0.5 * dt * p.acceleration[i]);
                                },
                                0.0, scalar_scratch_);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (p.motion[i] == Motion::clamped) p.acceleration[i].setZero();
  });
  timers_.time(Stage::continuum_rates, [&] { compute_continuum_rates(p, grid_, pair_, dt, model_.numerics.xsph_epsilon, pair_cache()); });
  if (viscosity_switch_on()) timers_.time(Stage::viscosity_switch, [&] { update_viscosity_switch(p, pair_, dt); });
  timers_.time(Stage::integration, [&] {
    const bool xsph = fx.xsph;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      p.velocity[i] += dt * p.acceleration[i];
      if (p.motion[i] != Motion::clamped) p.position[i] += dt * (xsph ? p.xsph_velocity[i] : p.velocity[i]);
      p.density[i] += dt * p.density_rate[i];
      p.specific_internal_energy[i] += dt * p.energy_rate[i];
    }
  });
  if (fx.elasticity)
    timers_.time(Stage::deviatoric_stress, [&] { advance_deviatoric_stress(p, model_.material.elastic, dt); });
  if (fx.plasticity) timers_.time(Stage::plasticity, [&] { return_to_yield_surface(p, model_.material, dt); });
  if (fx.thermal_softening) timers_.time(Stage::adiabatic_heating, [&] { heat_adiabatically(p, model_.material); });
  if (fx.damage)
    timers_.time(Stage::damage, [&] {
      accumulate_damage(p, model_.material, model_.numerics.particle_spacing, dt,
                        nonlocal_damage() ? &nonlocal_ : nullptr);
    });
  time_ += dt;
  ++steps_;
  if (const CoolestParticle now = coolest_particle(p, time_); now.cooler_than(coolest_)) coolest_ = now;
}

template <int D>
bool Target<D>::at_rest() const {
  if (model_.effects.mls_density) return false;
  if (viscosity_switch_on() && model_.numerics.viscosity_switch == ViscositySwitch::morris_monaghan) return false;
  const Particles<D>& p = particles_;
  const std::size_t n = p.size();
  bool moving = false;
#pragma omp parallel for schedule(static) reduction(|| : moving)
  for (std::size_t i = 0; i < n; ++i)
    moving = moving || !p.velocity[i].isZero(0.0) || !p.acceleration[i].isZero(0.0) || p.density_rate[i] != 0.0 ||
             p.energy_rate[i] != 0.0;
  return !moving && steps_ > 0;
}

template <int D>
void Target<D>::rest(double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("Target::rest: the time step must be positive");
  time_ += dt;
  ++steps_;
}

template <int D>
double Target<D>::step(double max_dt) {
  compute_forces();
  double dt = stable_time_step().dt;
  if (max_dt > 0.0) dt = std::min(dt, max_dt);
  advance(dt);
  return dt;
}

template <int D>
void Target<D>::save_state(bytes::ByteWriter& out) const {
  out.value<std::uint32_t>(D);
  write_fields(out, particles_);
  out.array(listed_position_);
  out.value(time_);
  out.value(steps_);
  out.value(clamp_impulse_);
  out.value(gravity_work_);
  out.value(coolest_.specific_internal_energy);
  out.value(coolest_.id);
  out.value(coolest_.time);
  timers_.write(out);
}

template <int D>
void Target<D>::restore_state(bytes::ByteReader& in) {
  if (in.value<std::uint32_t>() != D) throw std::runtime_error("checkpoint: the target's dimension differs");
  read_fields(in, particles_, "checkpoint");
  in.array(listed_position_);
  time_ = in.value<double>();
  steps_ = in.value<long>();
  clamp_impulse_ = in.value<Vec<D>>();
  gravity_work_ = in.value<double>();
  coolest_.specific_internal_energy = in.value<double>();
  coolest_.id = in.value<std::uint32_t>();
  coolest_.time = in.value<double>();
  timers_.read(in);
  if (!listed_position_.empty()) build_neighbour_lists(listed_position_);
}

template <int D>
double Target<D>::kinetic_energy() const {
  const Particles<D>& p = particles_;
  return deterministic_sum<double>(
      p.size(), [&](std::size_t i) { return 0.5 * p.mass[i] * p.velocity[i].squaredNorm(); }, 0.0,
      scalar_scratch_);
}

template <int D>
double Target<D>::internal_energy() const {
  const Particles<D>& p = particles_;
  return deterministic_sum<double>(
      p.size(), [&](std::size_t i) { return p.mass[i] * p.specific_internal_energy[i]; }, 0.0, scalar_scratch_);
}

template <int D>
double Target<D>::plastic_work() const {
  return total_plastic_work(particles_, scalar_scratch_);
}

template <int D>
TargetEnergy Target<D>::energy() const {
  const Particles<D>& p = particles_;
  const double G = model_.material.elastic.shear_modulus();
  auto at = [](const std::vector<double>& field, std::size_t i) { return field.empty() ? 0.0 : field[i]; };
  const bool into_e = model_.numerics.artificial_stress_work == ArtificialStressWork::internal_energy;
  return deterministic_sum<TargetEnergy>(
      p.size(),
      [&](std::size_t i) {
        const double m = p.mass[i];
        TargetEnergy e;
        e.kinetic = 0.5 * m * p.velocity[i].squaredNorm();
        e.internal = m * p.specific_internal_energy[i];
        e.volumetric_work = m * at(p.volumetric_work, i);
        e.deviatoric_work = m * at(p.deviatoric_work, i);
        e.elastic_deviatoric = m * stored_deviatoric_energy(p, i, G);
        e.plastic_work = m * at(p.plastic_work, i);
        e.fracture_energy = m * at(p.fracture_energy, i);
        e.viscous_heat = m * at(p.viscous_heat, i);
        (into_e ? e.artificial_stress_work : e.artificial_stress_apart) = m * at(p.artificial_stress_work, i);
        e.xsph_work = m * at(p.xsph_work, i);
        e.density_reset_heat = m * at(p.density_reset_heat, i);
        return e;
      },
      TargetEnergy{}, energy_scratch_);
}

template <int D>
Vec<D> Target<D>::momentum() const {
  const Particles<D>& p = particles_;
  return deterministic_sum<Vec<D>>(
      p.size(), [&](std::size_t i) { return Vec<D>(p.mass[i] * p.velocity[i]); }, Vec<D>::Zero(), vec_scratch_);
}

template <int D>
double Target<D>::mass() const {
  return total_mass(particles_, scalar_scratch_);
}

template class Target<2>;
template class Target<3>;

}  // namespace grit::sph
