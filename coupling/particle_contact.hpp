#pragma once
// Contact between the impactors' surfaces and the target particles: the penalty law below, or, for
// fixed impactors, the kinematic wall of coupling/kinematic_wall.hpp (ContactModel::law).
//
// For a particle i at signed distance d from an impactor (negative inside), overlap
// delta = r_c - d > 0 gives the force on the particle
//   f = (k_n delta - c_n min(v_n, 0)) n + f_t,   c_n = 2 zeta sqrt(k_n m_i),
// n the outward surface normal at the particle, v_n = (v_i - v_surface) . n, and, with friction,
// a tangential spring with history f_t = -k_t xi, |f_t| <= mu |f_n| (slip beyond). The impactor
// receives -f, with moment (x_i - X) x (-f) about its centre of mass X: arm to the particle, so
// that angular momentum is exchanged exactly. Loads are summed in a fixed order, so 1 and 2
// threads give the same bits.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "coupling/contact_model.hpp"
#include "rigid/shape.hpp"
#include "rigid/solver.hpp"
#include "bytes/byte_stream.hpp"
#include "sph/neighbour_grid.hpp"
#include "sph/particles.hpp"

namespace grit::coupling {

// An impactor as the contact sees it during one step: shape and rigid motion at the step's start.
struct ImpactorState {
  const rigid::Shape* shape = nullptr;
  rigid::Pose pose;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // m/s, centre of mass
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s, world frame
};

struct ImpactorLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N (N/m in 2D), on the impactor
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // N m (N m/m in 2D), about its centre of mass
  std::size_t pairs = 0;                             // particles in contact
};

struct ContactPair {
  sph::Index particle = 0;
  std::size_t impactor = 0;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // on the particle
};

}  // namespace grit::coupling

// Plain aggregates of scalars and fixed-size vectors: checkpoints copy them as bytes.
template <>
struct grit::bytes::bitwise<grit::coupling::ImpactorLoad> : std::true_type {};
template <>
struct grit::bytes::bitwise<grit::coupling::ContactPair> : std::true_type {};

namespace grit::coupling {

template <int D>
class ParticleContact {
 public:
  // stiffness from the target: k_n = factor rho0 c^2 dx^(D-2), c its P-wave speed.
  ParticleContact(const ContactModel& model, double density, double p_wave_speed, double dx,
                 std::size_t impactors);

  // Finds the pairs (candidates from the grid's lists, widened by `slack`, the distance particles
  // may have moved since the last build), adds f/m to the particles' accelerations and sums the
  // loads. `last_dt` advances the friction history by the relative motion of the last step; `dt`,
  // the coming step, is the kinematic law's (the penalty law does not read it). The particles'
  // accelerations must hold everything else they feel this step: the kinematic law cancels them.
  void apply(sph::Particles<D>& particles, const sph::NeighbourGrid<D>& grid, double slack,
             std::span<const ImpactorState> impactors, double last_dt, double dt = 0.0);

  std::span<const ImpactorLoad> loads() const { return loads_; }
  std::span<const ContactPair> pairs() const { return pairs_; }
  ContactLaw law() const { return model_.law; }
  double normal_stiffness() const { return stiffness_; }  // N/m (N/m per metre in 2D)
  double contact_distance() const { return contact_distance_; }
  // The explicit limit factor sqrt(m/k_n), independent of the overlap (safe at zero overlap); none
  // (infinity) for the kinematic law.
  double time_step_limit(double particle_mass) const;

  // The friction histories and last loads, for checkpoints.
  void save_state(bytes::ByteWriter& out) const;
  void restore_state(bytes::ByteReader& in);

  // Diagnostics of the last apply().
  double spring_energy() const { return spring_energy_; }  // J, normal + tangential springs
  double damping_power() const { return damping_power_; }  // W dissipated by the normal damper
  double friction_power() const { return friction_power_; }  // W dissipated by sliding
  double deepest_penetration() const { return deepest_; }  // m inside the surface (0 if none)
  sph::Index deepest_particle() const { return deepest_particle_; }

 private:
  struct Candidate {
    sph::Index particle;
    bool touching;
    Eigen::Vector3d force;
    double spring, damping_power, friction_power, depth;
  };

  ContactModel model_;
  double stiffness_ = 0.0, tangential_stiffness_ = 0.0, contact_distance_ = 0.0;
  std::vector<Candidate> candidates_;
  std::vector<ImpactorLoad> loads_;
  std::vector<ContactPair> pairs_;
  // Friction history xi per (impactor, particle), only with friction; zero when not touching.
  std::vector<sph::Array<sph::Vec<D>>> history_;
  double spring_energy_ = 0.0, damping_power_ = 0.0, friction_power_ = 0.0, deepest_ = 0.0;
  sph::Index deepest_particle_ = 0;
};

}  // namespace grit::coupling
