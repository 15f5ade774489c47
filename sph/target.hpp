#pragma once
// The SPH target: particle state, neighbour grid and the step pipeline built from the model's
// effects. One step (leap-frog / explicit central difference, as in explicit solid dynamics):
//
//   compute_forces():  neighbours(x^n) when a particle has moved half the skin; [MLS density]; p(rho, e); [KGC B]; [artificial stress R];
//                      a^n = SPH momentum [+ gravity]          <- the coupling adds contact here
//   advance(dt):       clamped particles: a = 0 (their reaction is recorded);
//                      rates with v^{n+1/2} = v + dt a: L, drho, de, [XSPH];
//                      [viscosity switch]; v += dt a; x += dt v; rho += dt drho; e += dt de;
//                      [deviatoric stress (Jaumann)]; [plastic return]; [heating]; [damage]
//
// Only the stages of the active effects exist; each is timed under its name.
#include <cstddef>
#include <string>
#include <vector>

#include "bytes/byte_stream.hpp"
#include "sph/effects.hpp"
#include "sph/energy_ledger.hpp"
#include "sph/neighbour_grid.hpp"
#include "sph/nonlocal_average.hpp"
#include "sph/pair_terms.hpp"
#include "sph/particles.hpp"
#include "sph/time_step.hpp"
#include "sph/timers.hpp"

namespace grit::sph {

template <int D>
class Target {
 public:
  // Validates the model, allocates the fields of the active effects (keeping any already given
  // with the right size, e.g. an initial stress) and sets the first pressures.
  Target(TargetModel model, Particles<D> particles);

  void compute_forces();
  TimeStepLimit stable_time_step() const;
  void advance(double dt);
  // compute_forces, the stable dt (or max_dt if smaller), advance. Returns the dt taken.
  double step(double max_dt = 0.0);

  // True when a step with no external load leaves every field as it is, to the bit: every particle
  // still (v = 0, a = 0) with no density or energy rate, after a step. Then p, s, B, R and the
  // Balsara factor, functions of that state, come out the same again. The effects that change a
  // state at rest rule it out: the MLS resets (a periodic filter) and the Morris-Monaghan
  // switch's decay; gravity does, through a. O(N); for the coupling (coupling/world.hpp).
  bool at_rest() const;
  // The step of a target at rest with no load: only the clock moves (at_rest() is the caller's check).
  void rest(double dt);

  const TargetModel& model() const { return model_; }
  const Particles<D>& particles() const { return particles_; }
  Particles<D>& particles() { return particles_; }
  const NeighbourGrid<D>& grid() const { return grid_; }
  const Timers& timers() const { return timers_; }
  double time() const { return time_; }
  long step_count() const { return steps_; }
  // Names of the stages in the pipeline, in order.
  const std::vector<std::string>& stages() const { return stages_; }
  std::size_t kgc_fallbacks() const { return kgc_fallbacks_; }
  long neighbour_builds() const { return timers_.calls(Stage::neighbour_search); }
  std::size_t bytes() const {
    return particles_.bytes() + grid_.bytes() + listed_position_.capacity() * sizeof(Vec<D>) + pair_cache_.bytes() +
           nonlocal_.bytes();
  }

  // The whole evolving state, for checkpoints: restoring it into a Target built from the same
  // model continues bit-identically (the neighbour lists are rebuilt from the positions of their
  // last build, so they come back in the same order).
  void save_state(bytes::ByteWriter& out) const;
  void restore_state(bytes::ByteReader& in);

  // Global balances (deterministic sums, independent of the thread count).
  double kinetic_energy() const;   // J (per metre in 2D), from the half-step velocities
  double internal_energy() const;  // J, sum m e (elastic, compressive and dissipated work)
  double plastic_work() const;     // J, sum m w_p (0 without plasticity)
  TargetEnergy energy() const;     // the whole ledger, J
  Vec<D> momentum() const;         // kg m/s, of the free particles
  double mass() const;
  // Impulse the clamped particles exerted on the rest of the target so far, N s.
  const Vec<D>& clamp_impulse() const { return clamp_impulse_; }
  // Work done on the target by gravity so far, J.
  double gravity_work() const { return gravity_work_; }
  // The coolest particle seen at the start and at the end of every step since (energy_ledger.hpp):
  // its lowest e, the particle, when.
  const CoolestParticle& coolest() const { return coolest_; }

 private:
  void allocate_effect_fields();
  bool field_exists(const FieldInfo& f) const;  // under this model
  bool neighbours_outdated() const;
  void build_stage_list();
  bool viscosity_switch_on() const {
    return model_.effects.artificial_viscosity && model_.numerics.viscosity_switch != ViscositySwitch::none;
  }
  PairCache<D>* pair_cache() { return model_.numerics.pair_cache ? &pair_cache_ : nullptr; }
  bool nonlocal_damage() const { return model_.effects.damage && model_.material.damage.nonlocal_radius > 0.0; }
  // Builds the neighbour lists (and the nonlocal damage's) for positions x.
  void build_neighbour_lists(const Array<Vec<D>>& x);

  TargetModel model_;
  Particles<D> particles_;
  NeighbourGrid<D> grid_;
  NonlocalAverage<D> nonlocal_;  // the damage criterion's average (only with a nonlocal radius)
  PairSettings pair_;
  PairCache<D> pair_cache_;
  Timers timers_;
  std::vector<std::string> stages_;
  std::vector<double> mls_scratch_;
  std::vector<double> mls_reference_;  // each particle's zero-pressure density, what the filter compares with
  std::vector<double> density_before_reset_;  // the densities a reset replaced, for the ledger
  std::vector<double> reset_energy_;          // each particle's change of compression energy at a reset, J/kg
  Array<Vec<D>> listed_position_;  // positions at the last neighbour build
  mutable std::vector<Vec<D>, Eigen::aligned_allocator<Vec<D>>> vec_scratch_;
  mutable std::vector<double> scalar_scratch_;
  mutable std::vector<TargetEnergy> energy_scratch_;  // energy()'s per-thread partial sums
  Vec<D> gravity_ = Vec<D>::Zero();
  Vec<D> clamp_impulse_ = Vec<D>::Zero();
  double gravity_work_ = 0.0;
  CoolestParticle coolest_;
  double time_ = 0.0;
  long steps_ = 0;
  std::size_t kgc_fallbacks_ = 0;
};

}  // namespace grit::sph
