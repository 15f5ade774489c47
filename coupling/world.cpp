#include "coupling/world.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <stdexcept>

#include "coupling/embed.hpp"
#include "rigid/body_kinematics.hpp"
#include "rigid/registry.hpp"

namespace grit::coupling {

namespace {

rigid::SolverOptions solver_options(int dimension, const sph::Effects& effects, const rigid::CollisionOptions& collisions) {
  rigid::SolverOptions o;
  o.motion = dimension == 2 ? rigid::Motion::planar : rigid::Motion::spatial;
  o.collisions = collisions;
  if (effects.gravity) {
    o.gravity = *effects.gravity;
    if (dimension == 2) o.gravity.z() = 0.0;
  }
  return o;
}

constexpr rigid::BodyId no_body = static_cast<rigid::BodyId>(-1);  // a fixed impactor's entry

Eigen::Quaterniond rotated(const Eigen::Quaterniond& q, const Eigen::Vector3d& omega, double dt) {
  const double angle = omega.norm() * dt;
  if (angle == 0.0) return q;
  return (Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega.normalized())) * q).normalized();
}

}  // namespace

template <int D>
World<D>::World(sph::TargetModel target_model, sph::Particles<D> particles, std::string_view rigid_backend,
                std::vector<ImpactorSetup> impactors, CouplingOptions options)
    : target_(std::move(target_model), std::move(particles)),
      options_(options),
      solver_(rigid::make_solver(rigid_backend, solver_options(D, target_.model().effects, options.collisions))),
      impactors_(std::move(impactors)),
      contact_(options.contact, target_.model().material.elastic.density,
               target_.model().material.elastic.p_wave_speed(), target_.model().numerics.particle_spacing,
               impactors_.size()) {
  if (options_.sph_substeps < 1 || options_.rigid_substeps < 1)
    throw std::invalid_argument("coupling: sph_substeps and rigid_substeps must be >= 1");
  if (!(options_.surface_motion_factor > 0.0 && options_.surface_motion_factor <= 1.0))
    throw std::invalid_argument("coupling: surface_motion_factor must lie in (0, 1]");
  for (const ImpactorSetup& imp : impactors_) {
    if (imp.shape.dimension() != D)
      throw std::invalid_argument("impactor '" + imp.name + "': a " + std::to_string(imp.shape.dimension()) +
                                  "D shape cannot hit a " + std::to_string(D) + "D target");
    if (options_.contact.law == ContactLaw::kinematic && !imp.fixed)
      throw std::invalid_argument("impactor '" + imp.name + "' moves: the kinematic wall holds fixed impactors only");
    if (imp.fixed) {
      if (!imp.velocity.isZero(0.0) || !imp.angular_velocity.isZero(0.0))
        throw std::invalid_argument("impactor '" + imp.name + "': a fixed impactor cannot move");
      if (options_.collisions.enabled) solver_->add_wall(imp.shape, imp.pose);
      bodies_.push_back(no_body);
      continue;
    }
    const rigid::BodyId id = solver_->add_body(imp.shape, imp.density);
    solver_->set_pose(id, imp.pose);
    solver_->set_linear_velocity(id, imp.velocity);
    solver_->set_angular_velocity(id, imp.angular_velocity);
    bodies_.push_back(id);
  }
  states_.resize(impactors_.size());
  impulse_.resize(impactors_.size());
  angular_impulse_.resize(impactors_.size());
  v0_.resize(impactors_.size());
  w0_.resize(impactors_.size());
  const auto& m = target_.particles().mass;
  const double lightest = m.empty() ? 0.0 : *std::min_element(m.begin(), m.end());
  contact_dt_ = m.empty() ? std::numeric_limits<double>::infinity() : contact_.time_step_limit(lightest);
  const EnergyBudget start = energy();
  budget_.initial_total = start.mechanical();
  budget_.artificial_stress_apart_at_start = start.target.artificial_stress_apart;
}

template <int D>
rigid::BodyId World<D>::body(std::size_t k) const {
  if (impactors_.at(k).fixed) throw std::logic_error("impactor '" + impactors_[k].name + "' is fixed: no rigid body");
  return bodies_[k];
}

template <int D>
rigid::Pose World<D>::pose(std::size_t k) const {
  return impactors_.at(k).fixed ? impactors_[k].pose : solver_->pose(bodies_[k]);
}

template <int D>
Eigen::Vector3d World<D>::linear_velocity(std::size_t k) const {
  return impactors_.at(k).fixed ? Eigen::Vector3d::Zero() : solver_->linear_velocity(bodies_[k]);
}

template <int D>
Eigen::Vector3d World<D>::angular_velocity(std::size_t k) const {
  return impactors_.at(k).fixed ? Eigen::Vector3d::Zero() : solver_->angular_velocity(bodies_[k]);
}

template <int D>
double World<D>::mass(std::size_t k) const {
  return impactors_.at(k).fixed ? std::numeric_limits<double>::infinity()
                                : solver_->mass_properties(bodies_[k]).mass;
}

template <int D>
void World<D>::exempt_contact_from_xsph() {
  auto& p = target_.particles();
  p.xsph_exempt.assign(p.size(), 0);  // one byte a particle; no reallocation once sized
  for (const ContactPair& c : contact_.pairs()) p.xsph_exempt[c.particle] = 1;
}

template <int D>
double World<D>::time_step() {
  const sph::TimeStepLimit sph_limit = target_.stable_time_step();
  double dt = sph_limit.dt;
  limit_ = {sph_limit.criterion == sph::TimeStepCriterion::cfl ? TimeStepSource::cfl : TimeStepSource::acceleration,
            static_cast<long>(sph_limit.particle)};
  if (contact_dt_ < dt) dt = contact_dt_, limit_ = {TimeStepSource::contact_stiffness, -1};
  // The surface must not sweep through the contact layer in one step.
  for (std::size_t k = 0; k < states_.size(); ++k) {
    const ImpactorState& s = states_[k];
    const double speed = s.velocity.norm() + s.angular_velocity.norm() * s.shape->bounding_radius();
    if (speed > 0.0 && options_.surface_motion_factor * contact_.contact_distance() / speed < dt) {
      dt = options_.surface_motion_factor * contact_.contact_distance() / speed;
      limit_ = {TimeStepSource::surface_motion, static_cast<long>(k)};
    }
  }
  return dt;
}

template <int D>
std::string World<D>::time_step_limit() const {
  switch (limit_.kind) {
    case TimeStepSource::cfl: return "the CFL limit of particle " + std::to_string(target_.particles().id[limit_.index]);
    case TimeStepSource::acceleration:
      return "the acceleration limit of particle " + std::to_string(target_.particles().id[limit_.index]);
    case TimeStepSource::contact_stiffness: return "the penalty contact's stiffness limit";
    case TimeStepSource::surface_motion: return "the surface motion of impactor '" + impactors_[limit_.index].name + "'";
  }
  return "";
}

template <int D>
double World<D>::step() {
  rigid::Solver& rs = *solver_;
  for (std::size_t k = 0; k < impactors_.size(); ++k) {
    states_[k] = {&impactors_[k].shape, pose(k), linear_velocity(k), angular_velocity(k)};
    impulse_[k].setZero();
    angular_impulse_[k].setZero();
  }
  const double h = target_.model().numerics.smoothing_length();
  const double slack = 0.5 * target_.model().numerics.neighbour_skin_ratio * h;
  // The kinematic wall acts on the coming step's velocities, so it needs that step's dt first (it
  // sets no limit of its own, and its forces must not enter the acceleration limit); the
  // particles it may meet include those that reach it within the step, less than h away.
  const bool kinematic = contact_.law() == ContactLaw::kinematic;
  double exchange_dt = 0.0;
  bool rested = true;  // every substep of this step left the target at rest
  for (int s = 0; s < options_.sph_substeps; ++s) {
    if (!resting_) target_.compute_forces();  // at rest they stand as last computed, a = 0
    double dt = kinematic ? time_step() : 0.0;
    contact_.apply(target_.particles(), target_.grid(), kinematic ? slack + h : slack, states_, last_dt_, dt);
    if (target_.model().effects.xsph) exempt_contact_from_xsph();
    if (!kinematic) dt = time_step();
    // Work of the contact forces on the particles over this step, with the time-centred velocity
    // the leap-frog uses (clamped particles do not move and take no work).
    const auto& p = target_.particles();
    double work = 0.0;
    for (const ContactPair& c : contact_.pairs()) {
      if (p.motion[c.particle] == sph::Motion::clamped) continue;
      work += c.force.head<D>().dot(p.velocity[c.particle] + 0.5 * dt * p.acceleration[c.particle]);
    }
    budget_.contact_work += work * dt;
    budget_.damping_loss += contact_.damping_power() * dt;
    budget_.friction_loss += contact_.friction_power() * dt;
    for (std::size_t k = 0; k < impactors_.size(); ++k) {
      impulse_[k] += dt * contact_.loads()[k].force;
      angular_impulse_[k] += dt * contact_.loads()[k].torque;
      states_[k].pose.position += dt * states_[k].velocity;
      states_[k].pose.orientation = rotated(states_[k].pose.orientation, states_[k].angular_velocity, dt);
    }
    if (resting_ && contact_.pairs().empty()) {
      target_.rest(dt);
    } else {
      target_.advance(dt);
      resting_ = rested = false;
    }
    exchange_dt += dt;
    last_dt_ = dt;
  }

  double kinetic_before = 0.0;
  for (std::size_t k = 0; k < impactors_.size(); ++k) {
    v0_[k] = linear_velocity(k);
    w0_[k] = angular_velocity(k);
    if (!impactors_[k].fixed) kinetic_before += rigid::kinetic_energy(rs, bodies_[k]);
  }
  const double rigid_dt = exchange_dt / options_.rigid_substeps;
  bool collided = false;
  for (int r = 0; r < options_.rigid_substeps; ++r) {
    for (std::size_t k = 0; k < impactors_.size(); ++k) {
      if (impactors_[k].fixed) continue;
      rs.apply_force(bodies_[k], impulse_[k] / exchange_dt);
      rs.apply_torque(bodies_[k], angular_impulse_[k] / exchange_dt);
    }
    rs.step(rigid_dt);
    collided = collided || rs.contact_count() > 0;
  }
  double load_work = 0.0, kinetic_after = 0.0;
  for (std::size_t k = 0; k < impactors_.size(); ++k) {
    if (impactors_[k].fixed) continue;  // it does no work
    const Eigen::Vector3d v_mean = 0.5 * (v0_[k] + rs.linear_velocity(bodies_[k]));
    const Eigen::Vector3d w_mean = 0.5 * (w0_[k] + rs.angular_velocity(bodies_[k]));
    const double contact = impulse_[k].dot(v_mean) + angular_impulse_[k].dot(w_mean);
    const double gravity = exchange_dt * rs.mass_properties(bodies_[k]).mass * rs.gravity().dot(v_mean);
    budget_.contact_work += contact;
    budget_.gravity_work += gravity;
    load_work += contact + gravity;
    kinetic_after += rigid::kinetic_energy(rs, bodies_[k]);
  }
  // Without a rigid contact the loads' work is the impactors' kinetic energy change exactly (up to
  // rounding; and, in 3D, the rotational integrator's error, which is left to balance_error: only
  // exchanges with a contact are charged). With one, the difference is the collisions' doing.
  if (collided) budget_.collision_loss += kinetic_before + load_work - kinetic_after;
  time_ += exchange_dt;
  ++steps_;
  if (rested) ++resting_steps_;
  if (!rest_checked_) {
    resting_ = options_.rest_until_contact && contact_.pairs().empty() && target_.at_rest();
    rest_checked_ = true;
  }
  return exchange_dt;
}

namespace {
constexpr std::uint64_t state_magic = 0x3544574954495247ull;  // "GRITWD5" little-endian, version 5
constexpr std::uint64_t state_magic_v4 = 0x3444574954495247ull;  // before the resting steps were kept
constexpr std::uint64_t state_magic_v3 = 0x3344574954495247ull;  // before the layout-versioned energy budget
constexpr std::uint64_t state_magic_v1 = 0x3144574954495247ull;  // before EnergyBudget::collision_loss
constexpr std::uint64_t state_magic_v2 = 0x3244574954495247ull;  // before the energy ledger
}

template <int D>
std::vector<std::uint8_t> World<D>::save_state() const {
  bytes::ByteWriter out;
  out.value(state_magic);
  out.value<std::uint32_t>(D);
  target_.save_state(out);
  out.array(solver_->save().to_bytes());
  contact_.save_state(out);
  budget_.write(out);
  out.value(last_dt_);
  out.value(time_);
  out.value(steps_);
  out.value(resting_steps_);
  return out.take();
}

template <int D>
void World<D>::restore_state(std::span<const std::uint8_t> bytes) {
  bytes::ByteReader in(bytes);
  const auto magic = in.value<std::uint64_t>();
  if (magic == state_magic_v1)
    throw std::runtime_error("checkpoint: a world state of an older grit (version 1, before rigid collisions): "
                             "rerun from the start");
  if (magic == state_magic_v2)
    throw std::runtime_error("checkpoint: a world state of an older grit (version 2, before the energy ledger): "
                             "rerun from the start");
  if (magic == state_magic_v3)
    throw std::runtime_error("checkpoint: a world state of an older grit (version 3, before the layout-versioned "
                             "energy budget): rerun from the start");
  if (magic == state_magic_v4)
    throw std::runtime_error("checkpoint: a world state of an older grit (version 4, before the resting steps were "
                             "kept): rerun from the start");
  if (magic != state_magic) throw std::runtime_error("checkpoint: not a grit world state");
  if (in.value<std::uint32_t>() != D) throw std::runtime_error("checkpoint: saved from a world of another dimension");
  target_.restore_state(in);
  std::vector<std::uint8_t> rigid_bytes;
  in.array(rigid_bytes);
  solver_->restore(rigid::SolverState::from_bytes(rigid_bytes));
  contact_.restore_state(in);
  budget_ = EnergyBudget::read(in);
  last_dt_ = in.value<double>();
  time_ = in.value<double>();
  steps_ = in.value<long>();
  resting_steps_ = in.value<long>();
  resting_ = rest_checked_ = false;  // checked again after the next step, which is stepped in full
  if (!in.done()) throw std::runtime_error("checkpoint: trailing bytes after the world state");
}

template <int D>
EnergyBudget World<D>::energy() const {
  EnergyBudget e = budget_;
  for (std::size_t k = 0; k < impactors_.size(); ++k) {
    if (impactors_[k].fixed) continue;
    e.impactor_translational += rigid::translational_kinetic_energy(*solver_, bodies_[k]);
    e.impactor_rotational += rigid::rotational_kinetic_energy(*solver_, bodies_[k]);
  }
  e.target = target_.energy();
  e.target_kinetic = e.target.kinetic;
  e.target_internal = e.target.internal;
  e.plastic_work = e.target.plastic_work;
  e.contact_spring = contact_.spring_energy();
  e.gravity_work += target_.gravity_work();
  return e;
}

template <int D>
Eigen::Vector3d World<D>::total_momentum() const {
  Eigen::Vector3d total = to3<D>(target_.momentum());
  for (std::size_t k = 0; k < impactors_.size(); ++k)
    if (!impactors_[k].fixed) total += rigid::linear_momentum(*solver_, bodies_[k]);
  return total;
}

template <int D>
Eigen::Vector3d World<D>::total_angular_momentum() const {
  const auto& p = target_.particles();
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i)
    total += p.mass[i] * to3<D>(p.position[i]).cross(to3<D>(p.velocity[i]));
  for (std::size_t k = 0; k < impactors_.size(); ++k)
    if (!impactors_[k].fixed)
      total += rigid::angular_momentum(*solver_, bodies_[k]) +
             solver_->pose(bodies_[k]).position.cross(rigid::linear_momentum(*solver_, bodies_[k]));
  return total;
}

template class World<2>;
template class World<3>;

}  // namespace grit::coupling
