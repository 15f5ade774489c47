#pragma once
// Parameters of the contact between an impactor's surface and the target particles.
// Immutable during a run. The defaults come from the target material (see docs/coupling.md).
#include <string>

namespace grit::coupling {

// penalty: a spring (and optional damper) per particle, for every impactor. kinematic: a rigid,
// inelastic wall in impulse form (coupling/kinematic_wall.hpp), for fixed impactors only: no
// stiffness, no time-step limit, no rebound of the particles it stops.
enum class ContactLaw { penalty, kinematic };
ContactLaw parse_contact_law(const std::string& name);  // std::invalid_argument naming the accepted

struct ContactModel {
  ContactLaw law = ContactLaw::penalty;
  // Contact distance r_c = ratio * dx: a particle closer than r_c to the surface feels the penalty.
  double distance_ratio = 0.5;
  // Normal stiffness k_n = factor * rho0 c^2 dx^(D-2) (N/m per particle; per metre in 2D), c the
  // target's P-wave speed. With the default, the contact time-step limit 0.2 sqrt(m/k_n) is
  // 0.28 dx/c, against the CFL limit 0.325 dx/c at h/dx = 1.3: contact tightens dt by <= 1.15x.
  // The stiffness, the damping, the tangential spring and the time-step factor are the penalty law's;
  // the distance and the friction coefficient serve both laws.
  double stiffness_factor = 0.5;
  double damping_ratio = 0.0;            // zeta: c_n = 2 zeta sqrt(k_n m_i), acts on approach only
  double friction_coefficient = 0.0;     // Coulomb mu; 0 switches friction off (no history kept)
  double tangential_stiffness_ratio = 2.0 / 7.0;  // k_t / k_n of the tangential spring
  double time_step_factor = 0.2;         // dt <= factor sqrt(m_i / k_n)

  void validate() const;  // std::invalid_argument naming the parameter and its accepted range
};

}  // namespace grit::coupling
