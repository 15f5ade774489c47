// The scene schema's keys, one section each (cli/scene/schema.cpp assembles them in order).
#include "cli/scene/schema_keys.hpp"

namespace grit::scene::schema_keys {

// [numerics], [rigid], [output] and [end].
void numerics_keys(std::vector<KeySpec>& s) {
  auto add = [&](KeySpec spec) { s.push_back(std::move(spec)); };
  // ---- [numerics]: sph::Numerics, plus the coupling's substeps ----
  add(Key("numerics.preset", T::string)
          .def("\"none\"")
          .one_of({"none", "fast", "balanced", "accurate"})
          .doc("A set of numerics keys chosen from the measured accuracy-cost ladder (docs/accuracy-cost.md), "
               "filling only the keys the scene leaves out: " + preset_text() + "."));
  add(Key("numerics.kernel", T::string)
          .def("\"cubic_spline\"")
          .one_of({"cubic_spline", "wendland_c2"})
          .doc("SPH kernel."));
  add(Key("numerics.smoothing_ratio", T::real)
          .unit("-")
          .def("1.3")
          .ge(1)
          .le(2)
          .doc("h / dx; with numerics.smoothing_reach_exponent, h / dx at numerics.smoothing_reference_spacing."));
  add(Key("numerics.smoothing_reach_exponent", T::real)
          .unit("-")
          .def("0.0")
          .ge(0)
          .lt(1)
          .doc("E: the kernel's reach in spacings grows as the spacing falls, h / dx = smoothing_ratio (dx_ref / "
               "dx)^E with dx_ref = numerics.smoothing_reference_spacing, so h ~ dx^(1 - E). 0: a fixed h / dx. "
               "SPH's discretisation error converges only if h / dx grows as dx falls; E = 1/2 is the classical "
               "path (docs/energy.md section 4d; the measured Taylor bars' scenes take it). The resulting h / dx "
               "must lie in [1, 2]. Written as 0 beside a reference spacing: a fixed h / dx on a scene that states "
               "its path."));
  add(Key("numerics.smoothing_reference_spacing", T::real)
          .unit("m")
          .optional("none: needed only with numerics.smoothing_reach_exponent (set, and > 0 to act)")
          .gt(0)
          .doc("dx_ref: the spacing at which h / dx = numerics.smoothing_ratio when the reach grows "
               "(numerics.smoothing_reach_exponent)."));
  add(Key("numerics.cfl", T::real).unit("-").def("0.25").gt(0).le(1).doc("dt <= cfl h / (c + |v|)."));
  add(Key("numerics.acceleration_factor", T::real)
          .unit("-")
          .def("0.25")
          .gt(0)
          .le(1)
          .doc("dt <= factor sqrt(h / |a|)."));
  add(Key("numerics.viscosity_alpha", T::real)
          .unit("-")
          .def("1.0")
          .ge(0)
          .with({"artificial_viscosity"})
          .doc("Monaghan artificial viscosity, linear term."));
  add(Key("numerics.viscosity_beta", T::real)
          .unit("-")
          .def("1.0")
          .ge(0)
          .with({"artificial_viscosity"})
          .doc("Monaghan artificial viscosity, quadratic term."));
  add(Key("numerics.viscosity_switch", T::string)
          .def("\"balsara\"")
          .one_of({"none", "balsara", "morris_monaghan", "reconstruction"})
          .with({"artificial_viscosity"})
          .doc("Where the artificial viscosity acts: everywhere (none), scaled by the volumetric part of the "
               "velocity gradient (balsara), with a per-particle alpha that rises in compression and decays "
               "behind it (morris_monaghan), or on what the particles' velocity gradients do not explain: "
               "each pair's approach less the limited linear reconstruction of it (reconstruction). "
               "docs/energy.md compares them."));
  add(Key("numerics.viscosity_minimum", T::real)
          .unit("-")
          .def("0.1")
          .ge(0)
          .le(1)
          .with({"artificial_viscosity"})
          .doc("morris_monaghan: the factor on alpha and beta far from compression (alpha_min / alpha)."));
  add(Key("numerics.viscosity_decay", T::real)
          .unit("-")
          .def("0.2")
          .gt(0)
          .le(1)
          .with({"artificial_viscosity"})
          .doc("morris_monaghan: l in the decay time h / (l c)."));
  add(Key("numerics.viscosity_limiter_mach", T::real)
          .unit("-")
          .def("0.0")
          .ge(0)
          .le(1)
          .with({"artificial_viscosity"})
          .doc("The low-dissipation limiter of the linear term: alpha scaled by min(w / (M c), 1), w the pair's "
               "approach speed, M this Mach number (Zhang, Hu & Adams 2017 take 1/3), so that a weak jump is "
               "damped as w^2 and a shock in full. 0: no limiter. docs/energy.md section 4j."));
  add(Key("numerics.xsph_epsilon", T::real).unit("-").def("0.5").ge(0).le(1).with({"xsph"}).doc("XSPH factor."));
  add(Key("numerics.artificial_stress_epsilon", T::real)
          .unit("-")
          .def("0.3")
          .ge(0)
          .le(1)
          .with({"artificial_stress"})
          .doc("Gray-Monaghan-Swift artificial stress factor."));
  add(Key("numerics.artificial_stress_exponent", T::real)
          .unit("-")
          .def("4.0")
          .gt(0)
          .with({"artificial_stress"})
          .doc("n of f_ij^n = (W(r)/W(dx))^n."));
  add(Key("numerics.artificial_stress_work", T::string)
          .def("\"internal_energy\"")
          .one_of({"internal_energy", "apart"})
          .with({"artificial_stress"})
          .doc("Where the repulsion's pair work goes. internal_energy: half of each pair's into each particle's "
               "e (kinetic plus internal energy conserved; where the repulsion pushes particles apart it pays "
               "their kinetic energy out of e and can take e below zero). apart: on its own ledger line "
               "(artificial_stress_apart), not into e, as the XSPH work (docs/energy.md section 2b)."));
  add(Key("numerics.mls_interval", T::integer)
          .unit("steps")
          .def("20")
          .ge(1)
          .le(1000000)
          .with({"mls_density"})
          .doc("Steps between MLS density re-initialisations."));
  add(Key("numerics.mls_reset_heat", T::string)
          .def("\"own\"")
          .one_of({"own", "released"})
          .with({"mls_density"})
          .doc("Where a reset's EOS energy goes. own: each particle keeps its e and takes its own change of "
               "compression energy as heat, of either sign (a particle the filter compresses is cooled, and "
               "can end below e = 0). released: each particle's e follows its own isentrope, and the net energy "
               "the reset released is heat in the particles that released it, in proportion: no particle is "
               "cooled while the net is positive; the same total heat (docs/energy.md section 2b)."));
  add(Key("numerics.neighbour_skin_ratio", T::real)
          .unit("-")
          .def("0.15")
          .ge(0)
          .le(1)
          .doc("Verlet skin / h: neighbour lists are rebuilt after a particle moved skin/2."));
  add(Key("numerics.pair_cache", T::boolean)
          .def("true")
          .doc("Keep each step's pair gradient factors and pair forces for the passes that follow: "
               "faster, (D + 1) doubles more per neighbour (~0.5 kB per particle in 2D, ~2.5 kB in 3D). "
               "The results are bit-identical either way, so the key is not part of the scene hash."));
  add(Key("numerics.kgc_min_conditioning", T::real)
          .unit("-")
          .def("0.05")
          .ge(0)
          .lt(1)
          .with({"kernel_gradient_correction"})
          .doc("KGC falls back to the plain gradient where det(M)/(tr(M)/D)^D is below this."));
  add(Key("numerics.kgc_min_fill", T::real)
          .unit("-")
          .def("0.2")
          .ge(0)
          .lt(1)
          .with({"kernel_gradient_correction"})
          .doc("KGC falls back to the plain gradient where tr(M)/D is below this."));
  add(Key("numerics.kgc_min_direction_fill", T::real)
          .unit("-")
          .def("0.0")
          .ge(0)
          .lt(1)
          .with({"kernel_gradient_correction"})
          .doc("KGC takes the plain gradient along each eigenvector of M whose eigenvalue is below this, and "
               "corrects the other directions: across a sheet one particle thick (0.001-0.03 at h/dx 1.3), "
               "where M^-1 would amplify the gradient 1/lambda times; a flat face has 0.5, a lattice corner 0.21, "
               "so 0.1 takes only such sheets. 0: off, the default (on A1 it moves omega by 21 % at 50 um, "
               "docs/energy.md 4j)."));
  add(Key("numerics.kgc_surface", T::string)
          .def("\"full\"")
          .one_of({"full", "tangential"})
          .with({"kernel_gradient_correction"})
          .doc("What KGC corrects at a free surface: every direction (full), or only the directions along "
               "the surface, the gradient across it left plain (tangential). Full conserves angular momentum "
               "to round-off but loads a face's layer with 1.4 times a uniform stress's traction and pulls the "
               "next layer back; tangential puts the traction on the face as plain SPH does, and like plain "
               "SPH does not give a rigid rotation a pure spin at the surface (docs/energy.md section 4f)."));
  add(Key("numerics.substeps", T::integer)
          .unit("-")
          .def("1")
          .ge(1)
          .le(10000)
          .doc("SPH steps per rigid-body step (the rigid solver takes the summed step)."));

  // ---- [rigid] ----
  add(Key("rigid.backend", T::string).def("\"bullet\"").one_of(names_of_backends()).doc("Rigid-body solver."));
  add(Key("rigid.collisions", T::boolean)
          .computed("true with two or more impactors of which at least one moves, false otherwise")
          .doc("Impactor-impactor and impactor-wall (fixed impactor) collisions by the rigid engine's own collision "
               "detection and response: bullet or ode (the reference backend has none). Off: impactors pass "
               "through each other. Either way each impactor meets the target through the penalty contact. "
               "Impactors collide as the convex hulls of their shapes."));
  add(Key("rigid.restitution", T::real)
          .unit("-")
          .def("0.5")
          .ge(0)
          .le(1)
          .doc("Newton's coefficient of restitution e of rigid collisions: the normal relative velocity after is -e "
               "times the one before (1 elastic, 0 the bodies stay together). Used only with collisions."));
  add(Key("rigid.friction", T::real)
          .unit("-")
          .def("0.3")
          .ge(0)
          .doc("Coulomb friction coefficient mu of rigid collisions: tangential impulse <= mu x normal impulse (in "
               "3D a four-sided pyramid). Used only with collisions."));

  // ---- [output] ----
  add(Key("output.interval", T::real)
          .unit("s")
          .optional("none")
          .gt(0)
          .doc("Simulated time between frames; with neither interval nor every_steps, only the first and last "
               "frames are written."));
  add(Key("output.every_steps", T::integer).unit("steps").optional("none").ge(1).doc("Steps between frames."));
  add(Key("output.fields", T::strings)
          .def("[\"position\", \"velocity\", \"density\", \"pressure\"]")
          .one_of(names_of_fields())
          .doc("Particle fields written in each frame; a field needs its effect (see Output fields). position is "
               "always written (the ParaView sidecar needs it), listed or not."));
  add(Key("output.checkpoint_every_steps", T::integer)
          .unit("steps")
          .optional("none: every checkpoint_every_seconds of wall time")
          .ge(1)
          .doc("Steps between checkpoints (deterministic: the same steps on every machine); replaces "
               "checkpoint_every_seconds."));
  add(Key("output.checkpoint_every_seconds", T::real)
          .unit("s")
          .def("60.0")
          .ge(0)
          .doc("Without checkpoint_every_steps: wall-clock seconds between checkpoints, stretched to at least 50 "
               "times the last checkpoint's write time, so that checkpoints cost under 2% of the run; 0: none "
               "(only at an interruption and at the end)."));

  // ---- [end] ----
  add(Key("end.time", T::real)
          .unit("s")
          .optional("none: give after_contact instead")
          .gt(0)
          .le(kMaxSimulatedTime)
          .doc("Stop at this time."));
  add(Key("end.after_contact", T::real)
          .unit("s")
          .optional("none: give time instead")
          .ge(0)
          .le(kMaxSimulatedTime)
          .doc("Stop this long after the end of contact (no contact pair for contact_free_steps steps)."));
  add(Key("end.max_time", T::real)
          .unit("s")
          .optional("required with after_contact")
          .gt(0)
          .le(kMaxSimulatedTime)
          .doc("With after_contact: stop here at the latest (e.g. when the impactor never touches or sticks)."));
  add(Key("end.contact_free_steps", T::integer)
          .unit("steps")
          .def("20")
          .ge(1)
          .le(1000000)
          .doc("With after_contact: contact has ended once no pair is in contact for this many steps in a row."));
  add(Key("end.moving_away", T::boolean)
          .def("false")
          .doc("With after_contact: contact counts as ended only once, in addition, every moving impactor moves away "
               "from the target (velocity y > 0), so that an impactor that grazes a lip or leaves a corner contact "
               "still falling goes on to its next contact (advised for [sequence] on a cratered surface)."));
}

}  // namespace grit::scene::schema_keys
