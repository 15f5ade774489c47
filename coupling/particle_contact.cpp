#include "coupling/particle_contact.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "coupling/embed.hpp"
#include "coupling/kinematic_wall.hpp"
#include "coupling/surface_distance.hpp"

namespace grit::coupling {

namespace {

SurfacePoint distance_to(const rigid::Shape& shape, const Eigen::Vector3d& q_body) {
  return shape.dimension() == 2 ? polygon_distance(shape.polygon_vertices(), q_body)
                                : mesh_distance(shape.mesh_vertices(), shape.mesh_triangles(), q_body);
}

}  // namespace

template <int D>
ParticleContact<D>::ParticleContact(const ContactModel& model, double density, double p_wave_speed, double dx,
                                  std::size_t impactors)
    : model_(model) {
  model_.validate();
  stiffness_ = model_.stiffness_factor * density * p_wave_speed * p_wave_speed * std::pow(dx, D - 2);
  tangential_stiffness_ = model_.tangential_stiffness_ratio * stiffness_;
  contact_distance_ = model_.distance_ratio * dx;
  loads_.resize(impactors);
  // The kinematic law's friction is an impulse of the step: no spring, no history.
  if (model_.friction_coefficient > 0.0 && model_.law == ContactLaw::penalty) history_.resize(impactors);
}

template <int D>
double ParticleContact<D>::time_step_limit(double particle_mass) const {
  if (model_.law == ContactLaw::kinematic) return std::numeric_limits<double>::infinity();
  return model_.time_step_factor * std::sqrt(particle_mass / stiffness_);
}

template <int D>
void ParticleContact<D>::apply(sph::Particles<D>& p, const sph::NeighbourGrid<D>& grid, double slack,
                              std::span<const ImpactorState> impactors, double last_dt, double dt) {
  pairs_.clear();
  spring_energy_ = damping_power_ = friction_power_ = deepest_ = 0.0;
  const bool kinematic = model_.law == ContactLaw::kinematic;
  if (kinematic && !(dt > 0.0)) throw std::invalid_argument("kinematic contact: the coming time step must be positive");
  const bool friction = !history_.empty();
  const double rc = contact_distance_, k = stiffness_, kt = tangential_stiffness_;
  const double mu = model_.friction_coefficient, zeta = model_.damping_ratio;

  for (std::size_t b = 0; b < impactors.size(); ++b) {
    const ImpactorState& imp = impactors[b];
    ImpactorLoad& load = loads_[b];
    load = ImpactorLoad{};
    if (friction && history_[b].size() != p.size()) history_[b].assign(p.size(), sph::Vec<D>::Zero());

    // Candidates: particles in the box around the impactor's bounding sphere.
    const double reach = imp.shape->bounding_radius() + rc + slack;
    const sph::Vec<D> centre = imp.pose.position.head<D>();
    candidates_.clear();
    grid.for_each_in_box(centre - sph::Vec<D>::Constant(reach), centre + sph::Vec<D>::Constant(reach),
                         [&](sph::Index i) { candidates_.push_back({i, false, Eigen::Vector3d::Zero(), 0, 0, 0, 0}); });

    const Eigen::Quaterniond to_body = imp.pose.orientation.conjugate();
    const std::size_t nc = candidates_.size();
#pragma omp parallel for schedule(dynamic, 64)
    for (std::size_t c = 0; c < nc; ++c) {
      Candidate& cand = candidates_[c];
      const sph::Index i = cand.particle;
      const Eigen::Vector3d x = to3<D>(p.position[i]);
      const Eigen::Vector3d arm = x - imp.pose.position;
      SurfacePoint s;
      s.distance = rc;  // outside the bounding sphere: no contact, no distance query
      // The kinematic wall also takes a particle that would reach r_c within the coming step.
      const double sweep = kinematic ? dt * (p.velocity[i] + dt * p.acceleration[i]).norm() : 0.0;
      if (arm.norm() <= imp.shape->bounding_radius() + rc + sweep) s = distance_to(*imp.shape, to_body * arm);
      if (kinematic) {
        const WallImpulse wall = kinematic_wall(p.mass[i], to3<D>(p.velocity[i]), to3<D>(p.acceleration[i]),
                                                imp.pose.orientation * s.normal, s.distance - rc, mu, dt);
        if (!wall.touching) continue;
        cand.force = wall.force;
        cand.damping_power = wall.normal_power;
        cand.friction_power = wall.friction_power;
        cand.touching = true;
        cand.depth = -s.distance;
        continue;
      }
      const double overlap = rc - s.distance;
      if (overlap <= 0.0) {
        if (friction) history_[b][i].setZero();  // contact lost: the tangential spring is released
        continue;
      }
      const Eigen::Vector3d n = imp.pose.orientation * s.normal;
      const Eigen::Vector3d v_rel = to3<D>(p.velocity[i]) - (imp.velocity + imp.angular_velocity.cross(arm));
      const double vn = v_rel.dot(n);
      double fn = k * overlap;
      if (vn < 0.0 && zeta > 0.0) {
        const double cn = 2.0 * zeta * std::sqrt(k * p.mass[i]);
        fn -= cn * vn;
        cand.damping_power = cn * vn * vn;
      }
      Eigen::Vector3d f = fn * n;
      cand.spring = 0.5 * k * overlap * overlap;
      if (friction) {
        sph::Vec<D>& xi_d = history_[b][i];
        Eigen::Vector3d xi = to3<D>(xi_d);
        const Eigen::Vector3d vt = v_rel - vn * n;
        xi += last_dt * vt;
        xi -= xi.dot(n) * n;  // keep the spring in the current tangent plane
        Eigen::Vector3d ft = -kt * xi;
        const double cap = mu * fn;
        if (ft.norm() > cap) {  // sliding: the spring stretches no further than Coulomb allows
          ft *= cap / ft.norm();
          xi = -ft / kt;
          cand.friction_power = -ft.dot(vt);
        }
        cand.spring += 0.5 * kt * xi.squaredNorm();
        xi_d = xi.template head<D>();
        f += ft;
      }
      cand.force = f;
      cand.touching = true;
      cand.depth = -s.distance;
    }

    // Fixed-order reduction and application.
    for (const Candidate& cand : candidates_) {
      if (!cand.touching) continue;
      const sph::Index i = cand.particle;
      const Eigen::Vector3d arm = to3<D>(p.position[i]) - imp.pose.position;
      load.force -= cand.force;
      load.torque -= arm.cross(cand.force);
      ++load.pairs;
      spring_energy_ += cand.spring;
      damping_power_ += cand.damping_power;
      friction_power_ += cand.friction_power;
      if (cand.depth > deepest_) deepest_ = cand.depth, deepest_particle_ = p.id[i];
      p.acceleration[i] += cand.force.template head<D>() / p.mass[i];
      pairs_.push_back({i, b, cand.force});
    }
  }
}

template <int D>
void ParticleContact<D>::save_state(bytes::ByteWriter& out) const {
  out.value<std::uint64_t>(history_.size());
  for (const auto& h : history_) out.array(h);
  out.array(loads_);
  out.array(pairs_);
  out.value(spring_energy_);
  out.value(damping_power_);
  out.value(friction_power_);
  out.value(deepest_);
  out.value(deepest_particle_);
}

template <int D>
void ParticleContact<D>::restore_state(bytes::ByteReader& in) {
  if (in.value<std::uint64_t>() != history_.size())
    throw std::runtime_error("checkpoint: friction was not on for this contact");
  for (auto& h : history_) in.array(h);
  in.array(loads_);
  in.array(pairs_);
  spring_energy_ = in.value<double>();
  damping_power_ = in.value<double>();
  friction_power_ = in.value<double>();
  deepest_ = in.value<double>();
  deepest_particle_ = in.value<sph::Index>();
}

template class ParticleContact<2>;
template class ParticleContact<3>;

}  // namespace grit::coupling
