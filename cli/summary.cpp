#include "summary.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>

#include "rigid/body_kinematics.hpp"

namespace grit::cli {

template <int D>
Summary summarise(const scene::Scene& sc, const coupling::World<D>& world,
                  const std::vector<Eigen::Vector3d>& initial_velocity, const sph::Erosion& erosion,
                  const sph::CraterProfile& crater, double wall_time, const std::string& end_reason,
                  const std::string& failure) {
  Summary s;
  s.scene = sc.file.string();
  s.scene_hash = sc.hash_hex();
  s.title = sc.title;
  s.rigid_backend = sc.rigid_backend;
  s.end_reason = end_reason;
  s.failure = failure;
  s.dimension = D;
  s.active_effects = sc.effects;
  s.material = sc.target.material_name;
  s.resolution = sc.target.resolution;
  s.overrides = sc.overrides;
  s.particles = world.target().particles().size();
  s.steps = world.steps();
  s.resting_steps = world.resting_steps();
  s.simulated_time = world.time();
  s.wall_time = wall_time;
  for (std::size_t k = 0; k < world.impactor_count(); ++k) {
    ImpactorSummary m;
    m.name = world.impactor(k).name;
    m.initial_velocity = initial_velocity[k];
    m.rebound_velocity = world.linear_velocity(k);
    m.angular_velocity = world.angular_velocity(k);
    m.fixed = world.fixed(k);
    m.rebound_speed = m.rebound_velocity.norm();
    m.rebound_angle_deg = std::atan2(m.rebound_velocity.y(), m.rebound_velocity.x()) * 180.0 / std::numbers::pi;
    m.restitution = m.rebound_speed / m.initial_velocity.norm();
    if (m.fixed) m.rebound_angle_deg = m.restitution = std::numeric_limits<double>::quiet_NaN();  // a wall
    const scene::ImpactorSpec& spec = sc.impactors[k];
    const double nan = std::numeric_limits<double>::quiet_NaN();
    m.speed = spec.speed.value_or(nan);
    m.impact_angle_deg = spec.impact_angle_deg.value_or(nan);
    m.theta_deg = spec.theta_deg.value_or(nan);
    m.mass = world.mass(k);
    m.kinetic_energy = m.fixed ? 0.0 : rigid::kinetic_energy(world.solver(), world.body(k));
    m.shape_file = spec.shape_file.string();
    s.impactors.push_back(m);
  }
  s.crater = crater;
  s.target_hit = std::any_of(s.impactors.begin(), s.impactors.end(), [](const ImpactorSummary& m) { return !m.fixed; });
  {
    // The end face: towards the target's initial momentum (its dominant axis), else the top face.
    Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < sc.target.bodies.size(); ++k)
      momentum += static_cast<double>(sc.target.body_particles[k]) * sc.target.bodies[k].velocity;
    int axis = 1;
    bool upper_end = true;
    s.target_moves = momentum.norm() > 0.0;
    if (s.target_moves) {
      momentum.cwiseAbs().maxCoeff(&axis);
      upper_end = momentum[axis] > 0.0;
    }
    const double dx = sc.target.resolution;
    s.extent = sph::target_extent(world.target().particles(), erosion.attached, dx, axis, upper_end, 2.0 * dx);
    s.bodies = sph::body_motion(world.target().particles(), sc.target.body_particles);
  }
  s.eroded_mass = erosion.eroded_mass;
  s.eroded_particles = erosion.eroded_particles;
  s.energy = world.energy();
  if (world.target().particles().size() > 0) s.coolest = world.target().coolest();
  for (const auto& e : world.target().timers().entries()) s.stage_seconds.emplace_back(e.name, e.seconds);
  return s;
}

template Summary summarise<2>(const scene::Scene&, const coupling::World<2>&, const std::vector<Eigen::Vector3d>&,
                              const sph::Erosion&, const sph::CraterProfile&, double, const std::string&,
                              const std::string&);
template Summary summarise<3>(const scene::Scene&, const coupling::World<3>&, const std::vector<Eigen::Vector3d>&,
                              const sph::Erosion&, const sph::CraterProfile&, double, const std::string&,
                              const std::string&);

void print_summary(std::ostream& out, const Summary& s) {
  out << std::setprecision(4);
  out << "grit: " << (s.title.empty() ? s.scene : s.title) << " (" << s.dimension << "D, " << s.particles
      << " particles, " << s.rigid_backend << ")\n";
  out << "  " << s.steps << " steps to t = " << s.simulated_time * 1e6 << " us in " << s.wall_time << " s ("
      << s.end_reason << ")";
  if (s.resting_steps > 0) out << "; " << s.resting_steps << " of them before the first contact, the target at rest";
  out << "\n";
  for (const ImpactorSummary& m : s.impactors) {
    if (m.fixed) {
      out << "  " << m.name << ": fixed\n";
      continue;
    }
    const Eigen::Vector3d& v = m.rebound_velocity;
    const Eigen::Vector3d& w = m.angular_velocity;
    if (s.dimension == 2) {
      out << "  " << m.name << ": rebound (" << v.x() << ", " << v.y() << ") m/s, angle " << m.rebound_angle_deg
          << " deg, omega_z " << w.z() << " rad/s, restitution " << m.restitution << "\n";
    } else {
      out << "  " << m.name << ": rebound (" << v.x() << ", " << v.y() << ", " << v.z() << ") m/s, speed "
          << m.rebound_speed << " m/s, omega (" << w.x() << ", " << w.y() << ", " << w.z() << ") rad/s, restitution "
          << m.restitution << "\n";
    }
  }
  if (s.target_hit) {
    out << "  crater depth " << s.crater.depth * 1e6 << " um, length " << s.crater.length * 1e6 << " um, lip "
        << s.crater.lip_height * 1e6 << " um";
    if (s.dimension == 3) out << ", volume " << s.crater.volume * 1e9 << " mm^3";
    out << "; eroded " << s.eroded_particles << " particles (" << s.eroded_mass << (s.dimension == 2 ? " kg/m" : " kg")
        << ")\n";
  }
  if (s.target_moves) {
    const char axis_names[] = "xyz";
    out << "  target: " << s.extent.size()[0] * 1e3 << " x " << s.extent.size()[1] * 1e3;
    if (s.dimension == 3) out << " x " << s.extent.size()[2] * 1e3;
    out << " mm; width at its " << (s.extent.upper_end ? "upper " : "lower ") << axis_names[s.extent.axis]
        << " end " << 2.0 * s.extent.end_radius * 1e3 << " mm";
    if (s.extent.max_radius > s.extent.end_radius) out << " (widest " << 2.0 * s.extent.max_radius * 1e3 << " mm)";
    out << "\n";
  }
  for (std::size_t k = 0; k < s.bodies.size(); ++k)
    out << "  body " << k << ": centre of mass (" << s.bodies[k].centre_of_mass.x() << ", "
        << s.bodies[k].centre_of_mass.y() << ") m, velocity (" << s.bodies[k].velocity.x() << ", "
        << s.bodies[k].velocity.y() << ") m/s\n";
  if (const auto& q = s.sequence)
    out << "  sequence: " << q->impacts_done << " of " << q->impacts_planned << " impacts; eroded " << q->eroded_particles
        << " particles (" << q->eroded_mass << (s.dimension == 2 ? " kg/m" : " kg") << ") of " << q->initial_particles
        << "; plastic work " << q->plastic_work << (s.dimension == 2 ? " J/m" : " J") << "\n";
  const coupling::EnergyBudget& e = s.energy;
  out << "  energy [" << (s.dimension == 2 ? "J/m" : "J") << "]: initial " << e.initial_total << "; impactor "
      << e.impactor_translational + e.impactor_rotational << ", target kinetic " << e.target_kinetic << ", internal "
      << e.target_internal << " (plastic " << e.plastic_work << ")";
  if (e.collision_loss != 0.0) out << ", rigid collisions " << e.collision_loss;
  out << ", balance error " << e.balance_error() << "\n";
  const sph::TargetEnergy& t = e.target;
  out << "  ledger: pressure work " << t.volumetric_work << ", elastic " << t.elastic_deviatoric << ", plastic "
      << t.plastic_work;
  if (t.fracture_energy != 0.0) out << ", fracture " << t.fracture_energy;
  out << "; numerical: viscosity " << t.viscous_heat;
  if (t.artificial_stress_work != 0.0) out << ", artificial stress " << t.artificial_stress_work;
  if (t.artificial_stress_apart != 0.0) out << ", artificial stress (apart from e) " << t.artificial_stress_apart;
  if (t.xsph_work != 0.0) out << ", xsph " << -t.xsph_work;
  if (t.density_reset_heat != 0.0) out << ", density resets " << t.density_reset_heat;
  out << ", contact damping " << e.damping_loss << ", constitutive residual " << t.constitutive_residual() << " = "
      << (e.initial_total > 0.0 ? 100.0 * e.numerical_dissipation() / e.initial_total : 0.0)
      << "% of the initial energy\n";
  // Only where it says something: a particle below zero beyond round-off (1e-6 J/kg, a nanokelvin;
  // e's round-off is 1e-11 J/kg at 1e5 J/kg) is in a state no physical process reaches.
  if (s.coolest && s.coolest->specific_internal_energy < -1e-6)
    out << "  coolest particle: e = " << s.coolest->specific_internal_energy << " J/kg (particle " << s.coolest->id
        << ", t = " << s.coolest->time * 1e6 << " us), below zero (docs/energy.md 2b)\n";
}

}  // namespace grit::cli
