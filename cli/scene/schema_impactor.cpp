// The scene schema's keys, one section each (cli/scene/schema.cpp assembles them in order).
#include "cli/scene/schema_keys.hpp"

namespace grit::scene::schema_keys {

// [[impactor]], [contact] and [stability].
void impactor_keys(std::vector<KeySpec>& s) {
  auto add = [&](KeySpec spec) { s.push_back(std::move(spec)); };
  // ---- [[impactor]] ----
  add(Key("impactor[].name", T::string).computed("\"impactor N\" (N from 0)").doc("Name in the output."));
  add(Key("impactor[].shape", T::string)
          .required()
          .doc("Shape file, relative to the scene file's folder: .xy polygon (2D), .obj or .stl closed triangle "
               "mesh (3D)."));
  add(Key("impactor[].length_unit", T::length_unit)
          .unit("m per file unit")
          .required()
          .one_of({"m", "mm", "um"})
          .gt(0)
          .doc("Unit of the shape file's coordinates: \"m\", \"mm\", \"um\", or a number of metres (1e-3 = mm)."));
  add(Key("impactor[].fixed", T::boolean)
          .def("false")
          .doc("true: a rigid wall of infinite mass that never moves (no density, velocity or angular velocity); "
               "its contact still pushes the particles, and the load it takes is recorded."));
  add(Key("impactor[].density", T::real)
          .unit("kg/m^3")
          .optional("required unless fixed")
          .gt(0)
          .le(kMaxDensity)
          .doc("Density of the rigid body (2D: its mass per metre of thickness is density x area)."));
  add(Key("impactor[].position", T::reals)
          .unit("m")
          .length(-1)
          .optional("none: give gap instead")
          .doc("Centre of mass at t = 0."));
  add(Key("impactor[].gap", T::real)
          .unit("m")
          .optional("none: give position instead")
          .ge(0)
          .doc("Height of the lowest vertex above the target's top face at t = 0; the centre of mass is placed over "
               "the centre of the top face (its x, and its z in 3D)."));
  add(Key("impactor[].theta_deg", T::real)
          .unit("deg")
          .def("0.0")
          .only_in(2)
          .doc("Orientation: counter-clockwise rotation about z from the shape file's pose."));
  add(Key("impactor[].axis_angle", T::reals)
          .unit("-, deg")
          .length(4)
          .optional("identity")
          .only_in(3)
          .doc("Orientation [ax, ay, az, angle_deg]: right-handed rotation by angle about the axis (any length > "
               "0) from the file's pose."));
  add(Key("impactor[].euler_zyx_deg", T::reals)
          .unit("deg")
          .length(3)
          .optional("identity")
          .only_in(3)
          .doc("Orientation [z, y, x]: R = Rz(z) Ry(y) Rx(x) from the file's pose (intrinsic z-y'-x'')."));
  add(Key("impactor[].speed", T::real)
          .unit("m/s")
          .optional("none: give velocity instead")
          .ge(0)
          .le(kMaxSpeed)
          .doc("Impact speed V, with impact_angle_deg: velocity (V cos a, -V sin a) in 2D, (V cos a, -V sin a, 0) "
               "in 3D."));
  add(Key("impactor[].impact_angle_deg", T::real)
          .unit("deg")
          .optional("required with speed")
          .gt(0)
          .lt(180)
          .doc("Impact angle a from the target surface (90 = normal impact; the impactor travels in +x for a < "
               "90)."));
  add(Key("impactor[].velocity", T::reals)
          .unit("m/s")
          .length(-1)
          .optional("none: give speed and impact_angle_deg instead")
          .ge(-kMaxSpeed)
          .le(kMaxSpeed)
          .doc("Velocity of the centre of mass at t = 0."));
  add(Key("impactor[].angular_velocity", T::angular_velocity)
          .unit("rad/s")
          .computed("0 (2D), [0, 0, 0] (3D)")
          .doc("2D: omega_z (counter-clockwise positive; forward, lip-forming rotation is omega_z < 0); 3D: the "
               "vector, world frame."));

  // ---- [contact]: every field of coupling::ContactModel ----
  add(Key("contact.law", T::string)
          .def("\"penalty\"")
          .one_of({"penalty", "kinematic"})
          .doc("penalty: a spring per particle in contact (the keys below). kinematic: a rigid, inelastic wall "
               "for fixed impactors only (every impactor fixed = true): a particle that would cross r_c "
               "within the step lands on it, friction is Coulomb's in impulse form; no stiffness, no time-step "
               "limit, no rebound (docs/coupling.md, the kinematic wall). It takes distance_ratio and "
               "friction_coefficient, none of the penalty's other keys."));
  add(Key("contact.distance_ratio", T::real)
          .unit("-")
          .def("0.5")
          .gt(0)
          .le(2)
          .doc("Contact distance r_c / dx: a particle closer than r_c to the impactor surface feels the penalty."));
  add(Key("contact.stiffness_factor", T::real)
          .unit("-")
          .def("0.5")
          .gt(0)
          .le(100)
          .doc("Normal stiffness k_n = factor rho0 c^2 dx^(D-2), c the target's P-wave speed."));
  add(Key("contact.damping_ratio", T::real)
          .unit("-")
          .def("0.0")
          .ge(0)
          .le(2)
          .doc("zeta: normal damping c_n = 2 zeta sqrt(k_n m_i), on approach only."));
  add(Key("contact.friction_coefficient", T::real)
          .unit("-")
          .def("0.0")
          .ge(0)
          .le(2)
          .doc("Coulomb mu: > 0 exactly when `effects` lists friction."));
  add(Key("contact.tangential_stiffness_ratio", T::real)
          .unit("-")
          .def(detail::number_text(2.0 / 7.0))
          .gt(0)
          .le(1)
          .with({"friction"})
          .doc("k_t / k_n of the tangential spring (2/7)."));
  add(Key("contact.time_step_factor", T::real)
          .unit("-")
          .def("0.2")
          .gt(0)
          .le(0.5)
          .doc("Contact time-step limit dt <= factor sqrt(m_i / k_n) (leap-frog is unstable above 2 sqrt(m/k))."));

  // ---- [stability]: coupling::StabilityLimits (docs/stability.md) ----
  add(Key("stability.min_density_ratio", T::real)
          .unit("-")
          .def("0.5")
          .ge(0)
          .lt(1)
          .doc("Stop when a free, intact particle's rho/rho0 falls below this (torn apart without the damage model)."));
  add(Key("stability.max_density_ratio", T::real)
          .unit("-")
          .def("2.0")
          .gt(1)
          .le(100)
          .doc("Stop when a free, intact particle's rho/rho0 exceeds this (particles interpenetrating)."));
  add(Key("stability.max_energy_growth", T::real)
          .unit("-")
          .def("0.05")
          .gt(0)
          .le(100)
          .doc("Stop when the total energy (with the contact springs) exceeds its initial value plus the work of "
               "gravity by this fraction of that sum."));
  add(Key("stability.max_unpaid_work", T::real)
          .unit("-")
          .def("0.02")
          .gt(0)
          .le(100)
          .doc("Stop when the plastic work, the stored elastic energy and the energy released at failure exceed the "
               "deviatoric work that paid for them by this fraction of the initial energy plus the work of gravity "
               "(a thermodynamically inconsistent step; docs/energy.md)."));
  add(Key("stability.min_time_step_ratio", T::real)
          .unit("-")
          .def("0.001")
          .gt(0)
          .lt(1)
          .doc("Stop when the time step falls below this fraction of the first step's."));
  add(Key("stability.max_penetration_ratio", T::real)
          .unit("-")
          .def("1.0")
          .gt(0)
          .le(100)
          .doc("Stop when a particle lies deeper than this many particle spacings inside an impactor."));
  add(Key("stability.energy_interval", T::integer)
          .unit("steps")
          .def("10")
          .ge(1)
          .le(1e6)
          .doc("Steps between energy checks (each sums over every particle)."));
}

}  // namespace grit::scene::schema_keys
