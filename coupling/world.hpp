#pragma once
// The assembled world: the SPH target, the rigid solver with one body per impactor, and the
// penalty contact between them. One call of step() is one rigid step:
//
//   for each of `sph_substeps` SPH steps:
//     target.compute_forces()                      SPH accelerations at x^n
//     contact.apply(impactor poses)                contact accelerations on particles, loads on bodies
//     dt = min(SPH limits, contact limit, impactor-motion limit)
//     target.advance(dt)                           leap-frog, constitutive updates
//   (with the kinematic wall, ContactModel::law, dt comes before the contact, which acts on the
//   step's velocities and sets no limit of its own)
//     the impactor surface moves on kinematically (V, omega held) for the next substep
//   each body gets the substeps' mean force and moment, and the rigid solver steps the summed dt
//   (in `rigid_substeps` equal steps); the next step reads poses and velocities back.
//
// A target that starts at rest (sph::Target::at_rest after the first step: an impactor still in
// flight towards it) stays as it is until a contact pair appears: those steps keep its forces as
// computed and only move its clock, and the step that finds the first pair advances it from them.
// The same bits as stepping it in full (tests/coupling/test_resting_target.cpp), without the SPH
// work of the flight (CouplingOptions::rest_until_contact).
//
// A fixed impactor (a rigid wall: infinite mass) is not a body of the rigid solver: it keeps its
// pose with zero velocity, its contact still pushes particles, and the load it takes is reported
// but moves nothing. It does no work, so the budget needs no term for it. With rigid collisions on
// (CouplingOptions::collisions) it is also a static solid of the rigid solver, which the moving
// impactors bounce off.
//
// Rigid collisions (impactor on impactor, impactor on wall) are the rigid engine's own: detected
// and resolved inside its step (docs/rigid.md section 11), while each impactor still meets the
// target through the penalty contact. Their energy is the budget's collision_loss.
//
// With one substep this is the symplectic-Euler exchange both halves already use: force at x^n,
// velocity to n+1/2, position to n+1, so the impulse the particles get is exactly the impulse
// the bodies lose.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "bytes/byte_stream.hpp"
#include "coupling/particle_contact.hpp"
#include "rigid/shape.hpp"
#include "rigid/solver.hpp"
#include "sph/target.hpp"

namespace grit::coupling {

struct ImpactorSetup {
  std::string name;
  rigid::Shape shape;
  double density = 0.0;  // kg/m^3
  rigid::Pose pose;      // centre of mass and orientation (planar: rotation about z, z = 0)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s
  bool fixed = false;  // infinite mass, never moves (velocities must be zero); density unused
};

struct CouplingOptions {
  ContactModel contact;
  int sph_substeps = 1;    // SPH steps per rigid step
  int rigid_substeps = 1;  // rigid steps per exchange
  // The impactor's surface may move at most this fraction of the contact distance per step.
  double surface_motion_factor = 0.25;
  // Impactor-impactor and impactor-wall collisions by the rigid engine (off: they pass through).
  rigid::CollisionOptions collisions;
  // Skip the SPH work while the target is at rest and nothing touches it (the results are the same
  // to the bit; off only to check that).
  bool rest_until_contact = true;
};

// Energies in J (J/m in 2D). contact_work, damping_loss, friction_loss, gravity_work and
// collision_loss are accumulated since the start; the rest are current values.
struct EnergyBudget {
  double impactor_translational = 0.0, impactor_rotational = 0.0;
  double target_kinetic = 0.0, target_internal = 0.0, plastic_work = 0.0;
  double contact_work = 0.0;    // net work of the contact forces on particles and bodies
  double contact_spring = 0.0;  // elastic energy now stored in the penalty springs
  double damping_loss = 0.0, friction_loss = 0.0;
  double gravity_work = 0.0;
  // Kinetic energy the rigid engine's collisions took from the impactors: over every exchange in
  // which its contact solver acted, the impactors' kinetic energy before, plus the work of the
  // coupling loads and gravity on them, minus their kinetic energy after. 0 with restitution 1
  // and no friction (to rounding); < 0 would mean the collisions created energy.
  double collision_loss = 0.0;
  double initial_total = 0.0;
  // The target's artificial_stress_apart line when this world started (a sequence's target carries
  // its ledger from the impacts before): the balance counts only this world's.
  double artificial_stress_apart_at_start = 0.0;
  // The target's ledger, term by term (sph/energy_ledger.hpp); target_kinetic, target_internal and
  // plastic_work above are three of its lines.
  sph::TargetEnergy target;

  // The budget's own lines by name, in declaration order (initial_total, the yardstick, and the
  // target's ledger apart): result.h5's energy series, summary.json's energy object and the
  // checkpoint walk these. `required`: a summary.json must hold it (collision_loss came later).
  struct Line {
    const char* name;
    double EnergyBudget::*value;
    bool required;
  };
  static constexpr Line lines[] = {
      {"impactor_translational", &EnergyBudget::impactor_translational, true},
      {"impactor_rotational", &EnergyBudget::impactor_rotational, true},
      {"target_kinetic", &EnergyBudget::target_kinetic, true},
      {"target_internal", &EnergyBudget::target_internal, true},
      {"plastic_work", &EnergyBudget::plastic_work, true},
      {"contact_work", &EnergyBudget::contact_work, true},
      {"contact_spring", &EnergyBudget::contact_spring, true},
      {"damping_loss", &EnergyBudget::damping_loss, true},
      {"friction_loss", &EnergyBudget::friction_loss, true},
      {"gravity_work", &EnergyBudget::gravity_work, true},
      {"collision_loss", &EnergyBudget::collision_loss, false},
  };
  // Every value by name, in checkpoint order (the budget's lines, initial_total, the target's
  // ledger): the checkpoint writes and reads them through bytes::write_members / read_members, so
  // they carry their layout and a checkpoint with other lines is refused.
  template <class S, class F>
  static void for_each_field(S& s, F&& f) {
    for (const Line& l : lines) f(l.name, s.*l.value);
    f("initial_total", s.initial_total);
    f("artificial_stress_apart_at_start", s.artificial_stress_apart_at_start);
    for (const auto& l : sph::TargetEnergy::lines) f(l.name, s.target.*l.value);
  }
  void write(bytes::ByteWriter& out) const { bytes::write_members(out, *this); }
  static EnergyBudget read(bytes::ByteReader& in) { return bytes::read_members<EnergyBudget>(in, "the energy budget"); }

  double mechanical() const { return impactor_translational + impactor_rotational + target_kinetic + target_internal; }
  // Zero up to the rigid integrators' rotational error: everything else is exact bookkeeping.
  // The artificial stress booked apart (not in e) changed the kinetic energy by minus its line's change.
  double artificial_stress_apart_here() const { return target.artificial_stress_apart - artificial_stress_apart_at_start; }
  double balance_error() const {
    return mechanical() + artificial_stress_apart_here() - initial_total - contact_work - gravity_work + collision_loss;
  }
  // Zero up to the time-integration error of the penalty springs.
  double contact_error() const { return contact_work + contact_spring + damping_loss + friction_loss; }
  // Every numerical term that took energy from the physics: artificial viscosity and stress, the
  // contact's damping, the XSPH motion correction, the density resets' heat, and the constitutive update's residual (deviatoric
  // work that is neither stored, dissipated plastically nor released at failure).
  double numerical_dissipation() const {
    return target.viscous_heat + target.artificial_stress_work + target.artificial_stress_apart - target.xsph_work +
           target.density_reset_heat +
           damping_loss + target.constitutive_residual();
  }
};

template <int D>
class World {
 public:
  World(sph::TargetModel target_model, sph::Particles<D> particles, std::string_view rigid_backend,
        std::vector<ImpactorSetup> impactors, CouplingOptions options);

  double step();  // one rigid step; returns the time advanced

  const sph::Target<D>& target() const { return target_; }
  // Mutable access: the caller may change the target, so the world no longer takes it to rest; the
  // next step is a full one and checks again (read through a const World to keep a rest going).
  sph::Target<D>& target() {
    resting_ = rest_checked_ = false;
    return target_;
  }
  const rigid::Solver& solver() const { return *solver_; }
  rigid::Solver& solver() { return *solver_; }
  std::size_t impactor_count() const { return impactors_.size(); }
  const ImpactorSetup& impactor(std::size_t k) const { return impactors_[k]; }
  bool fixed(std::size_t k) const { return impactors_[k].fixed; }
  // The rigid solver's body of a moving impactor (std::logic_error for a fixed one).
  rigid::BodyId body(std::size_t k) const;
  // Any impactor, fixed or moving: its pose, velocities and mass (infinite for a fixed one).
  rigid::Pose pose(std::size_t k) const;
  Eigen::Vector3d linear_velocity(std::size_t k) const;
  Eigen::Vector3d angular_velocity(std::size_t k) const;
  double mass(std::size_t k) const;
  const ParticleContact<D>& contact() const { return contact_; }
  const CouplingOptions& options() const { return options_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  bool in_contact() const { return !contact_.pairs().empty(); }
  // Steps (of steps()) in which the target rested: no SPH work (sph::Target::rest), since the
  // world's start (kept in its state: a restored world goes on counting).
  long resting_steps() const { return resting_steps_; }
  double last_time_step() const { return last_dt_; }
  // What set the last substep's dt, in words (a particle by its id, or an impactor by its name).
  std::string time_step_limit() const;

  EnergyBudget energy() const;

  // Checkpoints: the whole evolving state (target, rigid solver, contact history, budget). A
  // World built from the same scene and restored continues bit-identically.
  std::vector<std::uint8_t> save_state() const;
  void restore_state(std::span<const std::uint8_t> bytes);
  // Linear momentum of the target's free particles plus the moving impactors, kg m/s (per metre in 2D).
  Eigen::Vector3d total_momentum() const;
  // Angular momentum about the origin of the same, kg m^2/s.
  Eigen::Vector3d total_angular_momentum() const;

 private:
  double time_step();  // also records what set it
  void exempt_contact_from_xsph();  // marks this step's contact particles in xsph_exempt
  struct TimeStepSource {
    enum Kind { cfl, acceleration, contact_stiffness, surface_motion } kind = cfl;
    long index = -1;  // the particle (cfl, acceleration) or the impactor (surface motion)
  };
  TimeStepSource limit_;

  sph::Target<D> target_;
  CouplingOptions options_;
  std::unique_ptr<rigid::Solver> solver_;
  std::vector<ImpactorSetup> impactors_;
  std::vector<rigid::BodyId> bodies_;
  ParticleContact<D> contact_;
  std::vector<ImpactorState> states_;
  std::vector<Eigen::Vector3d> impulse_, angular_impulse_, v0_, w0_;
  double contact_dt_ = 0.0;
  double last_dt_ = 0.0;
  // The target rests (its forces stand, a step without a pair leaves it as it is) from the check
  // after the first step of this world's life (or of a restore) until its first contact pair.
  bool resting_ = false, rest_checked_ = false;
  long resting_steps_ = 0;
  double time_ = 0.0;
  long steps_ = 0;
  EnergyBudget budget_;
};

}  // namespace grit::coupling
